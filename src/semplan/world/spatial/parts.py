"""The parts of a place an instruction may name ("the end of the table", "the left side of the table"),
as location designators carry them (``(a location (on TABLE) (part end))``) and as they are said; their
regions are in ``regions`` (this module loads no simulator, so the reader can use it)."""

from __future__ import annotations

from typing import Any

PARTS = ("end", "side", "middle", "corner", "edge", "left", "right", "near-end", "far-end", "near-side", "far-side")


def part_of(desig: Any) -> str | None:
    """The ``(part P)`` of a location designator, if it has one."""
    for p in getattr(desig, "properties", ()):
        if p[0].name == "part" and len(p) == 2:
            return str(getattr(p[1], "name", p[1]))
    return None


WORDS = {"end": "an end", "side": "a side", "middle": "the middle", "corner": "a corner", "edge": "the edge",
         "left": "the left side", "right": "the right side", "near-end": "the near end", "far-end": "the far end",
         "near-side": "the near side", "far-side": "the far side"}


def part_words(part: str) -> str:
    """How a part is said: "an end", "the left side"."""
    return WORDS.get(part, part)


__all__ = ["PARTS", "part_of", "part_words"]
