"""Word forms from lemminflect (a well-kept English inflection library whose tables ship inside the
package: nothing is downloaded at run time): a noun's plurals, a verb's forms ("picks", "picked",
"picking"), so a lexicon lists base forms only, the shipped one and a user's alike.

The shipped lexicon's forms are also kept, as lemminflect gives them, in ``data/lexicon/forms.yaml``
(regenerate it with ``python -m semplan.language.formstable``; a test checks it is current): looking
them up there spares every ``semplan`` call the half second lemminflect takes to load (numpy and its
tables): it is imported only for a word that file lacks (a user lexicon's, a new scene's type).
"""

from __future__ import annotations

import functools
from importlib import resources

from semplan.inputs import load_yaml

VERB_TAGS = ("VB", "VBP", "VBZ", "VBD", "VBN", "VBG")


@functools.lru_cache(maxsize=1)
def shipped_forms() -> dict[str, dict[str, tuple[str, ...]]]:
    """The forms of the shipped lexicon's words: ``{"nouns": {noun: plurals}, "verbs": {verb: forms}}``."""
    text = (resources.files("semplan") / "data" / "lexicon" / "forms.yaml").read_text(encoding="utf-8")
    data = load_yaml(text, "forms.yaml") or {}
    return {kind: {str(w): tuple(str(f) for f in forms) for w, forms in (data.get(kind) or {}).items()}
            for kind in ("nouns", "verbs")}


def plurals(noun: str) -> tuple[str, ...]:
    """The plural forms of a noun (its last word, in a phrase: "coffee cup" -> "coffee cups")."""
    head, _, last = noun.rpartition(" ")
    forms = shipped_forms()["nouns"].get(last)
    if forms is None:
        forms = noun_plurals(last)
    return tuple(f"{head} {f}" if head else f for f in forms)


def verb_forms(phrase: str) -> tuple[str, ...]:
    """The inflected forms of a verb or verb phrase, its first word inflected ("pick up" -> "picks up",
    "picked up", "picking up"), the base form excluded."""
    first, _, rest = phrase.partition(" ")
    forms = shipped_forms()["verbs"].get(first)
    if forms is None:
        forms = word_forms(first)
    return tuple(f"{f} {rest}" if rest else f for f in forms)


@functools.lru_cache(maxsize=4096)
def noun_plurals(word: str) -> tuple[str, ...]:
    """lemminflect's plurals of one noun (regular ones by rule where its tables do not know the word)."""
    from lemminflect import getAllInflections, getAllInflectionsOOV  # noqa: PLC0415 - heavy: only for new words

    forms = getAllInflections(word, upos="NOUN").get("NNS") or getAllInflectionsOOV(word, upos="NOUN").get("NNS", ())
    return tuple(dict.fromkeys(f for f in forms if f != word)) or (_regular_plural(word),)


@functools.lru_cache(maxsize=4096)
def word_forms(word: str) -> tuple[str, ...]:
    """lemminflect's forms of one verb, the base form excluded."""
    from lemminflect import getAllInflections, getAllInflectionsOOV  # noqa: PLC0415 - heavy: only for new words

    table = getAllInflections(word, upos="VERB") or getAllInflectionsOOV(word, upos="VERB")
    return tuple(dict.fromkeys(f for tag in VERB_TAGS for f in table.get(tag, ()) if f != word))


def _regular_plural(word: str) -> str:
    if word.endswith(("s", "x", "z", "ch", "sh")):
        return word + "es"
    if word.endswith("y") and len(word) > 1 and word[-2] not in "aeiou":
        return word[:-1] + "ies"
    return word + "s"


__all__ = ["noun_plurals", "plurals", "shipped_forms", "verb_forms", "word_forms"]
