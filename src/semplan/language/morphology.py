"""Word forms from lemminflect (a well-kept English inflection library whose tables ship inside the
package: nothing is downloaded at run time): a noun's plurals, a verb's forms ("picks", "picked",
"picking"), so a lexicon lists base forms only, the shipped one and a user's alike.

The shipped lexicon's forms are also kept, as lemminflect gives them, in ``data/lexicon/forms.yaml``
(regenerate it with ``python -m semplan.language.formstable``; a test checks it is current): looking
them up there spares every ``semplan`` call the half second lemminflect takes to load (numpy and its
tables): ``semplan.language.inflection`` loads it only for a word that file lacks (a user lexicon's, a
new scene's type).
"""

from __future__ import annotations

import functools
from importlib import resources

import semplan.language as language  # its lazy names load lemminflect (semplan.language.inflection) when asked for
from semplan.inputs import load_yaml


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
        forms = language.noun_plurals(last)
    return tuple(f"{head} {f}" if head else f for f in forms)


def verb_forms(phrase: str) -> tuple[str, ...]:
    """The inflected forms of a verb or verb phrase, its first word inflected ("pick up" -> "picks up",
    "picked up", "picking up"), the base form excluded."""
    first, _, rest = phrase.partition(" ")
    forms = shipped_forms()["verbs"].get(first)
    if forms is None:
        forms = language.word_forms(first)
    return tuple(f"{f} {rest}" if rest else f for f in forms)


__all__ = ["plurals", "shipped_forms", "verb_forms"]
