"""Exceptions set off in commas, rewritten into the words the grammar reads: "the cups, except the
red one, to the table" and "the mugs, all but the green one, ..." are "the cups except the red one
to the table" (the commas only set the exception off; "all but" is "but" after a plural)."""

from __future__ import annotations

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
        out.append(t)
        i += 1
    return out


__all__ = ["set_off_exceptions"]
