"""Superlatives and orders said after or around a noun, rewritten into the words the grammar reads:
"the cup furthest from the tray" (a farthest-from phrase, ``(farthest X)``), "the cup closest to the
edge (of the table)" and "the middle cup" (sides the run measures, ``(side edge)``, ``(side middle)``),
"the second cup from the left" (the n-th in that order, ``(rank 2)``). Which thing they mean is told
only once the robot looks; the world resolves them then.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

FARTHEST = ("furthest", "farthest", "further", "farther", "furthest away", "farthest away", "further away",
            "farther away")
NEAREST = ("nearest", "closest", "nearer", "closer")
ONES = ("one", "the one", "that one", "this one")
BY_SIDE = ("left", "right")   # "the second cup from the left"
OPPOSITE = {"left": "right", "right": "left"}   # "the last cup from the left" is the first from the right


def _noun_before(out: list[Any]) -> bool:
    """Whether the words so far end in a noun (or "one") a phrase after it may describe."""
    return bool(out) and (out[-1].category == "NOUN" or (out[-1].category == "PRON" and out[-1].text in ONES))


def _described(out: list[Any]) -> bool:
    """Whether the words so far end in a noun, or a noun and a relative's "that is" ("the cup that's
    furthest from ..."), which says nothing more and goes."""
    if len(out) > 1 and out[-1].category == "REL" and _noun_before(out[:-1]):
        out.pop()
        return True
    return _noun_before(out)


def _noun_of(out: list[Any]) -> list[Any]:
    """"the one" as a determiner and the noun "one" (the phrase the grammar reads), else as it is."""
    if out and out[-1].category == "PRON":
        one = out.pop()
        out.extend([replace(one, category="DET", text="the", meaning="definite"),
                    replace(one, category="NOUN", text="one", meaning=(None, False))])
    return out


def _is_part(tokens: list[Any], k: int, part: str) -> int:
    """How many tokens from ``k`` say the part ``part`` ("the edge", "edge"), or 0."""
    if k < len(tokens) and tokens[k].category in ("PART", "REGION") and tokens[k].meaning == part:
        return 1
    if k + 1 < len(tokens) and tokens[k].category == "DET" and tokens[k + 1].category == "PART" \
            and tokens[k + 1].meaning == part:
        return 2
    return 0


def _side(token: Any, pole: str) -> Any:
    """An adjective of the side the run measures (``(side pole)``), said as ``token``."""
    return replace(token, category="ADJ", meaning=("side", pole))


def superlatives(tokens: list[Any]) -> list[Any]:
    """The token pass: each superlative phrase after a noun, or an order around it, as the grammar's
    words (an adjective before the noun, or a phrase the noun takes)."""
    out: list[Any] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        # "the cup furthest (away) from the tray": farthest from a thing
        if t.category in ("ADJ", "ADJ_AFTER") and t.text in FARTHEST and nxt is not None and nxt.category == "FROM" \
                and i + 2 < len(tokens) and tokens[i + 2].category in ("DET", "NAME", "NOUN") and _described(out):
            _noun_of(out).append(replace(t, category="PREP", meaning="farthest"))
            i += 2
            continue
        # "the cup closest to the edge (of the dining table)": nearest the edge of what it stands on
        k = i + 1 + (nxt is not None and nxt.category == "PREP_DIR" and nxt.text == "to")
        edge = _is_part(tokens, k, "edge") if t.category == "ADJ" and t.text in NEAREST else 0
        edge = edge if edge and _described(out) else 0
        if edge:
            noun = _noun_of(out).pop()
            out.extend([_side(t, "edge"), noun])
            i = k + edge
            if tokens[i - 1].text.endswith(" of") or (i < len(tokens) and tokens[i].category == "OF"):
                out.append(replace(tokens[i - 1], category="ON", text="on", meaning="on"))   # "... of the dining table": on it
                i += tokens[i - 1].category == "OF"
            continue
        # "the middle cup", "the middle one": the middle one from left to right
        if t.category == "DET" and nxt is not None and nxt.category in ("PART", "REGION") and nxt.meaning == "middle" \
                and i + 2 < len(tokens) and (tokens[i + 2].category == "NOUN" or tokens[i + 2].text in ONES):
            out.extend([t, _side(nxt, "middle")])
            if tokens[i + 2].category == "PRON":
                out.append(replace(tokens[i + 2], category="NOUN", text="one", meaning=(None, False)))
                i += 3
            else:
                i += 2
            continue
        if t.category == "REGION" and t.meaning == "middle" and nxt is not None and nxt.category == "NOUN":
            out.extend([replace(t, category="DET", text="the", meaning="definite"), _side(t, "middle")])
            i += 1
            continue
        # "the second cup from the left": the n-th from that side
        if t.category == "FROM" and len(out) >= 2 and (out[-1].category == "NOUN" or out[-1].text in ONES) \
                and out[-2].category == "ADJ" \
                and isinstance(out[-2].meaning, tuple) and out[-2].meaning[0] == "ordinal" and out[-2].meaning[1] != 0:
            k = i + 1 + (nxt is not None and nxt.category == "DET")
            side = tokens[k] if k < len(tokens) else None
            if side is not None and ((side.category == "ADJ" and side.meaning in (("side", "left"), ("side", "right")))
                                     or (side.category in ("PART", "REGION") and side.meaning in BY_SIDE)):
                pole = side.meaning[1] if side.category == "ADJ" else side.meaning
                noun, ordinal = out.pop(), out.pop()
                if noun.category != "NOUN":   # "the second one from the left": one of the kind said
                    noun = replace(noun, category="NOUN", text="one", meaning=(None, False))
                rank = ordinal.meaning[1]
                if rank < 0:   # "the last cup from the left": the first from the right
                    pole, rank = OPPOSITE[pole], 1
                out.extend([replace(ordinal, meaning=("rank", rank)), _side(side, pole), noun])
                i = k + 1
                continue
        out.append(t)
        i += 1
    return out


__all__ = ["superlatives"]
