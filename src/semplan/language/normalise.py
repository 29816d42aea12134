"""The pre-pass over a sentence's words before the lexicon reads them: contractions expanded, a name or
greeting that addresses the robot dropped, and the one clearly nearest word found for a misspelling.
A normalising pass over words is much cheaper than a bigger Earley grammar."""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

WORD = re.compile(r"[A-Za-z0-9'-]+|[^\sA-Za-z0-9'-]")
APOSTROPHES = str.maketrans({"\u2019": "'", "\u2018": "'", "`": "'"})
GREETINGS = ("hey", "hi", "hello", "yo", "ok", "okay", "dear", "thanks", "thank")
PUNCTUATION = (",", ".", ";", "!", "?", ":")


@dataclass(frozen=True)
class Word:
    """A word of the sentence: lower-cased text, as typed, and where it starts."""

    text: str
    typed: str
    position: int


def words_of(sentence: str) -> list[Word]:
    """The sentence's words and punctuation marks, curly apostrophes made straight."""
    plain = sentence.translate(APOSTROPHES)
    return [Word(m.group(0).lower(), m.group(0), m.start()) for m in WORD.finditer(plain)]


def expand(words: list[Word], contractions: dict[str, str]) -> tuple[list[Word], list[str]]:
    """Contractions and run-together words as their words ("that's" -> "that is", "goto" -> "go to"),
    each with a note."""
    out: list[Word] = []
    notes: list[str] = []
    for w in words:
        full = contractions.get(w.text)
        if full is None:
            out.append(w)
            continue
        if "'" not in w.text:
            notes.append(f"read {w.typed!r} as {full!r}")
        out.extend(Word(part, part, w.position) for part in full.split())
    return out, notes


def drop_vocative(words: list[Word], known: Iterable[str]) -> list[Word]:
    """The words without a name or greeting addressing the robot: "Tiago, ...", "hey robot, ...",
    "hey Tiago bring ...", "..., Tiago." (a name is a word the lexicon does not know; at the end of the
    sentence it must be capitalized or greeted)."""
    vocab = set(known)

    def unknown(w: Word) -> bool:
        return w.text not in vocab and w.text not in PUNCTUATION and not w.text.isdigit()

    words = list(words)
    # at the start: up to two words before a comma, all unknown or greetings
    comma = next((i for i, w in enumerate(words[:4]) if w.text == ","), None)
    if comma:
        head = words[:comma]
        if all(unknown(w) or w.text in GREETINGS or w.text == "robot" for w in head) and any(unknown(w) for w in head):
            words = words[comma + 1:]
    # "hey Tiago bring ...": a greeting and the name after it
    if len(words) > 2 and words[0].text in GREETINGS[:5] and unknown(words[1]):
        words = words[2:]
    # at the end: ", Tiago." or ", thanks Tiago"
    end = len(words)
    while end and words[end - 1].text in PUNCTUATION:
        end -= 1
    last_comma = max((i for i, w in enumerate(words[:end]) if w.text == ","), default=None)
    if last_comma is not None and 0 < end - last_comma - 1 <= 2:
        tail = words[last_comma + 1:end]
        named = [w for w in tail if unknown(w)]
        if named and all(unknown(w) or w.text in GREETINGS for w in tail) and \
                (any(w.text in GREETINGS for w in tail) or all(w.typed[:1].isupper() for w in named)):
            words = words[:last_comma] + words[end:]
    return words


def levenshtein(a: str, b: str, bound: int = 3) -> int:
    """The edit distance of two words (insertions, deletions, substitutions), or ``bound`` when it is
    at least that."""
    if abs(len(a) - len(b)) >= bound:
        return bound
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        if min(current) >= bound:
            return bound
        previous = current
    return min(previous[-1], bound)


def nearest(word: str, vocabulary: Iterable[str]) -> tuple[str | None, int]:
    """The one word one edit from ``word`` and its distance; ``None`` when none is that near or two
    are (a word two edits away is as likely another word: "purple" is not "people")."""
    if len(word) < 3 or not word.isalpha():
        return None, 0
    bound = 2
    best: list[str] = []
    distance = bound
    for v in vocabulary:
        if v == word:
            continue
        d = levenshtein(word, v, distance + 1)
        if d < distance:
            best, distance = [v], d
        elif d == distance and d < bound:
            best.append(v)
    if len(best) != 1 or distance >= bound:
        return None, 0
    return best[0], distance


def split_run_together(word: str, phrases: Iterable[str]) -> str | None:
    """A known phrase typed without its spaces ("pickup" -> "pick up"), when exactly one fits."""
    found = [p for p in phrases if " " in p and p.replace(" ", "") == word]
    return found[0] if len(found) == 1 else None


__all__ = ["Word", "drop_vocative", "expand", "levenshtein", "nearest", "split_run_together", "words_of"]
