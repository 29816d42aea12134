"""Runs: one projected run of a semspec or program (``run``); experiments over many build on it."""

from semplan.experiment.run import Prepared, ProgramError, prepare, run

__all__ = ["Prepared", "ProgramError", "prepare", "run"]
