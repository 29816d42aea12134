"""Whose task trees an exploration keeps (``--keep-trees``): every run's, the failed runs', or the failed
runs' and a sample of N others per varied value, spread evenly over the seeds. Every run's row and
events are kept whatever the choice; only the task trees of the others are left out of the store."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from semplan.errors import SemplanError

ALL = "all"
FAILED = "failed"
SAMPLE = "sample"


class KeepTreesError(SemplanError, ValueError):
    """A ``--keep-trees`` choice that is not all, failed or sample:N."""


@dataclass(frozen=True)
class KeepTrees:
    """One ``--keep-trees`` choice: ``what`` is all, failed or sample (with ``sample`` runs per value)."""

    what: str = ALL
    sample: int = 0

    def __str__(self) -> str:
        return f"{SAMPLE}:{self.sample}" if self.what == SAMPLE else self.what

    def keeps(self, record: dict[str, Any], index: int, runs: int) -> bool:
        """Whether the tree of ``record``, the run of seed number ``index`` (from 0) of ``runs`` seeds
        per value, is kept. A failed run's (not ``ok``, or the goal not reached) always is: failures
        are what one looks at."""
        if self.what == ALL or record.get("status") != "ok" or not record.get("goal_reached"):
            return True
        if self.what == FAILED:
            return False
        # (index * N) mod runs < N holds for exactly N of the indices 0..runs-1, evenly spread
        return runs <= self.sample or (index * self.sample) % runs < self.sample


def parse_keep_trees(text: str | None) -> KeepTrees:
    """``all``, ``failed`` or ``sample:N`` (N ≥ 1) as a ``KeepTrees``; ``None`` or empty is ``all``."""
    if not text:
        return KeepTrees()
    word, sep, count = text.strip().partition(":")
    if word in (ALL, FAILED) and not sep:
        return KeepTrees(word)
    if word == SAMPLE and sep and count.strip().isdigit() and int(count) >= 1:
        return KeepTrees(SAMPLE, int(count))
    raise KeepTreesError(f"--keep-trees {text!r}: expected all, failed or sample:N (N at least 1)")
