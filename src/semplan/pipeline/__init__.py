"""The pipeline: a sentence, semspec or program → readings → programs → projections → the chosen run.

``settings`` is how a run is projected (one value, passed whole), ``worlds`` opens a run's world,
``single`` prepares and projects one run, ``projecting`` is one projection of a program in a world,
``choice`` projects every reading of a sentence and chooses among them. Names load on first use, so
``import semplan.pipeline`` does not start a simulator.
"""

from semplan.lazy import lazy_names

__getattr__, __dir__ = lazy_names(__name__, {
    "Candidate": "semplan.pipeline.choice", "Choice": "semplan.pipeline.choice",
    "choose": "semplan.pipeline.choice", "learn": "semplan.pipeline.choice",
    "load_scores": "semplan.pipeline.choice", "save_scores": "semplan.pipeline.choice",
    "Prepared": "semplan.pipeline.single", "ProgramError": "semplan.pipeline.single",
    "prepare": "semplan.pipeline.single", "run": "semplan.pipeline.single", "project": "semplan.pipeline.single",
    "RunSettings": "semplan.pipeline.settings", "opened_world": "semplan.pipeline.worlds",
    "RunResult": "semplan.pipeline.projecting",
})

__all__ = ["Candidate", "Choice", "Prepared", "ProgramError", "RunResult", "RunSettings", "choose", "learn",
           "load_scores", "opened_world", "prepare", "project", "run", "save_scores"]
