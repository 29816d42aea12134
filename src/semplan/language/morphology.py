"""Word forms from lemminflect (a well-kept English inflection library whose tables ship inside the
package: nothing is downloaded at run time): a noun's singular and plurals, a verb's forms ("picks",
"picked", "picking"), so a lexicon lists base forms only, the shipped one and a user's alike."""

from __future__ import annotations

import functools

from lemminflect import getAllInflections, getAllInflectionsOOV

VERB_TAGS = ("VB", "VBP", "VBZ", "VBD", "VBN", "VBG")


@functools.lru_cache(maxsize=4096)
def plurals(noun: str) -> tuple[str, ...]:
    """The plural forms of a noun (its last word, in a phrase: "coffee cup" -> "coffee cups"), regular
    ones by rule where the library's tables do not know the word."""
    head, _, last = noun.rpartition(" ")
    forms = getAllInflections(last, upos="NOUN").get("NNS") or getAllInflectionsOOV(last, upos="NOUN").get("NNS", ())
    out = tuple(dict.fromkeys(f for f in forms if f != last)) or (_regular_plural(last),)
    return tuple(f"{head} {f}" if head else f for f in out)


def _regular_plural(word: str) -> str:
    if word.endswith(("s", "x", "z", "ch", "sh")):
        return word + "es"
    if word.endswith("y") and len(word) > 1 and word[-2] not in "aeiou":
        return word[:-1] + "ies"
    return word + "s"


@functools.lru_cache(maxsize=4096)
def verb_forms(phrase: str) -> tuple[str, ...]:
    """The inflected forms of a verb or verb phrase, its first word inflected ("pick up" -> "picks up",
    "picked up", "picking up"), the base form excluded."""
    first, _, rest = phrase.partition(" ")
    table = getAllInflections(first, upos="VERB") or getAllInflectionsOOV(first, upos="VERB")
    forms = dict.fromkeys(f for tag in VERB_TAGS for f in table.get(tag, ()) if f != first)
    return tuple(f"{f} {rest}" if rest else f for f in forms)


__all__ = ["plurals", "verb_forms"]
