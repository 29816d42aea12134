"""Runs: one projected run of a semspec or program (``run``), and explorations over many seeds and
parameter values (``explore``), with statistics, the parameter store and plots."""

from semplan.experiment.explore import Exploration, exploration_key, explore
from semplan.experiment.single import Prepared, ProgramError, prepare, run
from semplan.experiment.worker import Job, Spec, Worker

__all__ = ["Exploration", "Job", "Prepared", "ProgramError", "Spec", "Worker", "explore", "exploration_key",
           "prepare", "run"]
