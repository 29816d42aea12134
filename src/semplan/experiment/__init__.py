"""Many runs: explorations over seeds and parameter values (a process pool or Ray), statistics, the
parameter store, plots, the report, and the paper's replication.

Names load from their modules when first asked for, so a command that makes one run does not load the
trace store and SQLAlchemy."""

from __future__ import annotations

from typing import TYPE_CHECKING

from semplan.lazy import lazy_names

if TYPE_CHECKING:   # what the names are, for type checkers (at run time they load when asked for)
    from semplan.experiment.exploration import Exploration, ExploreOptions, exploration_key, explore
    from semplan.experiment.replication import Replication, replicate
    from semplan.experiment.worker import Job, Spec, Worker

__getattr__, __dir__ = lazy_names(__name__, {
    "Exploration": "semplan.experiment.exploration", "exploration_key": "semplan.experiment.exploration",
    "explore": "semplan.experiment.exploration", "ExploreOptions": "semplan.experiment.exploration",
    "Replication": "semplan.experiment.replication", "replicate": "semplan.experiment.replication",
    "Job": "semplan.experiment.worker", "Spec": "semplan.experiment.worker", "Worker": "semplan.experiment.worker",
})

__all__ = ["Exploration", "ExploreOptions", "Job", "Replication", "Spec", "Worker", "explore", "exploration_key",
           "replicate"]
