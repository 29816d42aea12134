"""Exceptions set off in commas, rewritten into the words the grammar reads: "the cups, except the
red one, to the table" and "the mugs, all but the green one, ..." are "the cups except the red one
to the table" (the commas only set the exception off; "all but" is "but" after a plural); "the mug
that is not red, not blue, not yellow": an exception said again is one more thing it leaves out."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

PHRASE = ("DET", "NUM", "COLOUR", "ADJ", "MOD", "NOUN", "NAME", "OF")   # words of the exception's phrases


def set_off_exceptions(tokens: list[Any]) -> list[Any]:
    """The token pass: a comma before an exception (and "all" right after it) after a plural noun goes, and
    so does the comma that closes the exception before the rest of the command."""
    out: list[Any] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        k = i + 1
        if k < len(tokens) and tokens[k].category == "DET" and tokens[k].meaning == "all":
            k += 1   # "the mugs, all but the green one"
        if t.category == "AND" and t.text == "," and out and out[-1].category == "NOUN" and out[-1].meaning[1] \
                and k < len(tokens) and tokens[k].category == "EXCEPT":   # after a plural: a contrast is the contrasts'
            end = k + 1
            while end < len(tokens) and (tokens[end].category in PHRASE or (
                    tokens[end].category == "AND" and tokens[end].text != "," and end + 1 < len(tokens)
                    and tokens[end + 1].category in PHRASE)):
                end += 1
            if end > k + 1:
                out.extend(tokens[k:end])
                closes = end < len(tokens) and tokens[end].category == "AND" and tokens[end].text == ","
                i = end + closes
                continue
        if t.category == "BE" and _next_is(tokens, i + 1, "EXCEPT") and _in_exception(out):
            i += 1   # "isn't blue, isn't red": the verb said again says nothing more
            continue
        if t.category == "EXCEPT" and _in_exception(out):   # "not red, not blue": "not red and blue"
            if out[-1].category == "AND":
                out.pop()
            out.append(replace(t, category="AND", text="and", meaning=None))
            i += 1
            continue
        out.append(t)
        i += 1
    return out


def _next_is(tokens: list[Any], k: int, category: str) -> bool:
    """Whether token ``k`` is of ``category``."""
    return k < len(tokens) and tokens[k].category == category


def _in_exception(out: list[Any]) -> bool:
    """Whether the words so far end in an exception's phrase (and perhaps a comma after it)."""
    k = len(out) - 1
    if k >= 0 and out[k].category == "AND" and out[k].text in (",", "and", "or"):
        k -= 1   # "not red, not blue", "not red and not blue"
    if k < 0 or out[k].category not in PHRASE:
        return False
    while k >= 0 and (out[k].category in PHRASE or (out[k].category == "AND" and out[k].text == "and")):
        k -= 1   # "not red and blue, not ...": the exception's phrases so far
    return k >= 0 and out[k].category == "EXCEPT"


__all__ = ["set_off_exceptions"]
