"""lemminflect's word forms of one word: a noun's plurals, a verb's inflections. Loading lemminflect
(numpy and its tables) takes about half a second, so this module is reached only through the package's
lazy names (``semplan.language.noun_plurals``), for a word the shipped forms table lacks."""

from __future__ import annotations

import functools

from lemminflect import getAllInflections, getAllInflectionsOOV

VERB_TAGS = ("VB", "VBP", "VBZ", "VBD", "VBN", "VBG")


@functools.lru_cache(maxsize=4096)
def noun_plurals(word: str) -> tuple[str, ...]:
    """lemminflect's plurals of one noun (regular ones by rule where its tables do not know the word)."""
    forms = getAllInflections(word, upos="NOUN").get("NNS") or getAllInflectionsOOV(word, upos="NOUN").get("NNS", ())
    return tuple(dict.fromkeys(f for f in forms if f != word)) or (_regular_plural(word),)


@functools.lru_cache(maxsize=4096)
def word_forms(word: str) -> tuple[str, ...]:
    """lemminflect's forms of one verb, the base form excluded."""
    table = getAllInflections(word, upos="VERB") or getAllInflectionsOOV(word, upos="VERB")
    return tuple(dict.fromkeys(f for tag in VERB_TAGS for f in table.get(tag, ()) if f != word))


def _regular_plural(word: str) -> str:
    if word.endswith(("s", "x", "z", "ch", "sh")):
        return word + "es"
    if word.endswith("y") and len(word) > 1 and word[-2] not in "aeiou":
        return word[:-1] + "ies"
    return word + "s"


__all__ = ["noun_plurals", "word_forms"]
