"""Colour names beyond a scene's own colour words ("crimson", "navy", "sky blue", "grass-green",
"reddish", "light blue"): each names one of Berlin and Kay's basic colour terms, or lies between two
("turquoise": green or blue). The names and their terms are the shipped table
``data/lexicon/colours.tsv`` (made by ``semplan.language.colourtable`` from the XKCD colour survey and
CSS4), loaded only when a word the lexicon lacks is met."""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from importlib import resources

BASIC = ("red", "orange", "yellow", "green", "blue", "purple", "pink", "brown", "grey", "black", "white")
SPELLINGS = {"gray": "grey", "grey": "grey", "violet": "violet"}   # a basic term's other spelling
LONGEST = 4   # words in the longest colour phrase looked for


@functools.lru_cache(maxsize=1)
def colour_names() -> dict[str, tuple[str, ...]]:
    """The shipped table: a colour name (its words joined by spaces) and the basic term (or two) it names."""
    text = (resources.files("semplan") / "data" / "lexicon" / "colours.tsv").read_text(encoding="utf-8")
    rows = (line.split("\t") for line in text.splitlines() if line and not line.startswith("#"))
    return {name: tuple(terms.split()) for name, terms in rows}


@functools.lru_cache(maxsize=1)
def shades() -> frozenset[str]:
    """The words the survey's names put before a basic term ("light", "dark", "pale", "sky", "navy"):
    a shade of that term."""
    return frozenset(w for name in colour_names() for w in name.split()[:-1] if name.split()[-1] in BASIC)


def ish(word: str) -> str | None:
    """The basic term a word in "-ish" or "-y" makes vague ("reddish", "bluish", "greenish", "orangey")."""
    m = re.fullmatch(r"([a-z]+?)(?:e?ish|e?y)", word)
    if m is None:
        return None
    stem = m.group(1)
    for candidate in (stem, stem + "e", stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2] else ""):
        term = SPELLINGS.get(candidate, candidate)
        if term in BASIC:
            return term
    return None


def colour_phrase(words: Sequence[str]) -> tuple[int, tuple[str, ...]] | None:
    """The longest colour phrase the words start with (a hyphen joins words: "grass-green"): how many
    of ``words`` it takes and the basic term (or two) it names; None where they start none. A survey
    or CSS name is its table's terms; shades before a colour name and "-ish" words name the head's."""
    table = colour_names()
    parts: list[tuple[int, str]] = []   # (index in words, one word of it)
    for k, w in enumerate(words[:LONGEST]):
        parts.extend((k, p) for p in w.split("-") if p)
    for n in range(len(parts), 0, -1):
        said = [SPELLINGS.get(p, p) for _, p in parts[:n]]
        if n < len(parts) and parts[n][0] == parts[n - 1][0]:
            continue   # a phrase ends where a word does: not inside "grass-green"
        terms = _terms(said, table)
        if terms is not None:
            return parts[n - 1][0] + 1, terms
    return None


def _terms(said: list[str], table: dict[str, tuple[str, ...]]) -> tuple[str, ...] | None:
    """The terms of a phrase's words: a basic term, a table name, an "-ish" word, or shades before one."""
    phrase = " ".join(said)
    if phrase in BASIC:
        return (phrase,)
    if phrase in table:
        return table[phrase]
    if len(said) == 1:
        term = ish(said[0])
        return (term,) if term is not None else None
    *before, head = said
    terms = _terms([head], table)
    if terms is None or not all(w in shades() or w in table or ish(w) for w in before):
        return None
    return terms


__all__ = ["BASIC", "colour_names", "colour_phrase", "ish", "shades"]
