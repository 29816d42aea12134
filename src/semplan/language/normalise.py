"""The pre-pass over a sentence's words before the lexicon reads them: contractions expanded, a name or
greeting that addresses the robot dropped, and the one clearly nearest word found for a misspelling.
A normalising pass over words is much cheaper than a bigger Earley grammar."""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable
from dataclasses import dataclass

from semplan.language.realwords import is_english

WORD = re.compile(r"(?i:w/)(?![A-Za-z])|->|=>|[A-Za-z0-9'-]+|[^\sA-Za-z0-9'-]")
SYMBOLS = {"w/": "with", "->": "to", "=>": "to", "&": "and", "+": "and"}   # notes' shorthand: "tray -> other table"
APOSTROPHES = str.maketrans({"\u2019": "'", "\u2018": "'", "`": "'", "\u2014": ",", "\u2013": ","})
DASH = re.compile(r"-+")
GREETINGS = ("hey", "hi", "hello", "yo", "ok", "okay", "dear", "thanks", "thank")
PUNCTUATION = (",", ".", ";", "!", "?", ":")
REQUESTS = ("could", "can", "would", "will", "please", "pls", "kindly")   # a request's first word, after a name


@dataclass(frozen=True)
class Word:
    """A word of the sentence: lower-cased text, as typed, and where it starts."""

    text: str
    typed: str
    position: int


def words_of(sentence: str) -> list[Word]:
    """The sentence's words and punctuation marks, curly apostrophes made straight; a dash between
    words ("... tray - thanks", "OK robot \u2014 move ...") is a comma; a note's shorthand is its word
    ("w/ the tray", "tray -> other table", "&")."""
    plain = sentence.translate(APOSTROPHES)
    return [Word("," if DASH.fullmatch(m.group(0)) else SYMBOLS.get(m.group(0).lower(), m.group(0).lower()),
                 m.group(0), m.start()) for m in WORD.finditer(plain)]


def expand(words: list[Word], contractions: dict[str, str]) -> tuple[list[Word], list[str]]:
    """Contractions and run-together words as their words ("that's" -> "that is", "goto" -> "go to"),
    each with a note."""
    out: list[Word] = []
    notes: list[str] = []
    for w in words:
        full = contractions.get(w.text) or _subject_contraction(w.text)
        if full is None:
            out.append(w)
            continue
        if "'" not in w.text:
            notes.append(f"read {w.typed!r} as {full!r}")
        out.extend(Word(part, part, w.position) for part in full.split())
    return out, notes


SUBJECT_CONTRACTIONS = {"'d": "would", "'ll": "will"}   # after any subject: "they'd", "the guests'll"
PRONOUN_IS = ("he", "she")   # "'s" is "is" only after these ("the cup's handle" is a possessive)


def _subject_contraction(word: str) -> str | None:
    """"they'd" -> "they would", "the guests'll" -> "... guests will", "she's" -> "she is": a contraction
    of a subject the contractions table does not list; None for any other word."""
    stem, mark, tail = word.rpartition("'")
    if not stem.isalpha() or not mark:
        return None
    verb = SUBJECT_CONTRACTIONS.get("'" + tail)
    if verb is not None:
        return f"{stem} {verb}"
    return f"{stem} is" if tail == "s" and stem in PRONOUN_IS else None


def drop_vocative(words: list[Word], known: Iterable[str]) -> list[Word]:
    """The words without a name or greeting addressing the robot: "Tiago, ...", "hey robot, ...",
    "hey Tiago bring ...", "..., Tiago." (a name is a word the lexicon does not know; at the end of the
    sentence it must be capitalized or greeted)."""
    vocab = set(known)

    def unknown(w: Word) -> bool:   # a name is no English word: "toaster, tray" keeps 'toaster' to refuse
        return w.text not in vocab and w.text not in PUNCTUATION and not w.text.isdigit() and not is_english(w.text)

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
    # "Jarvis could you move ...": a capitalized name right before a request
    if len(words) > 2 and unknown(words[0]) and words[0].typed[:1].isupper() and words[1].text in REQUESTS:
        words = words[1:]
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
    """The edit distance of two words (insertions, deletions, substitutions and swaps of two letters
    side by side: "teh" is one edit from "the"), or ``bound`` when it is at least that."""
    if abs(len(a) - len(b)) >= bound:
        return bound
    before: list[int] = []
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            d = min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb))
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                d = min(d, before[j - 2] + 1)
            current.append(d)
        if min(current) >= bound:
            return bound
        before, previous = previous, current
    return min(previous[-1], bound)


def swapped(a: str, b: str) -> bool:
    """Whether ``b`` is ``a`` with two letters side by side swapped ("teh", "the"): every letter typed
    is there, the likeliest slip of the fingers."""
    if len(a) != len(b) or a == b:
        return False
    diff = [i for i in range(len(a)) if a[i] != b[i]]
    return len(diff) == 2 and diff[1] == diff[0] + 1 and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]]


def nearest(word: str, vocabulary: Iterable[str]) -> tuple[str | None, int]:
    """The one word one edit from ``word`` and its distance; ``None`` when none is that near or two
    are (a word two edits away is as likely another word: "purple" is not "people")."""
    found = near_words(word, vocabulary)
    return (found[0], 1) if len(found) == 1 else (None, 0)


MAX_NEAR = 3   # more words one edit away than this: the word could be anything


def near_words(word: str, vocabulary: Iterable[str]) -> tuple[str, ...]:
    """The words one edit from ``word``, likeliest first: a swap of two letters side by side ("teh":
    "the" before "tea": every letter typed is there), then the others in the vocabulary's order; none
    when more than ``MAX_NEAR`` are. A word of two letters is near only by such a swap ("ot": "to")."""
    if len(word) < 2 or not word.isalpha():
        return ()
    if len(word) == 2:
        return tuple(v for v in vocabulary if swapped(word, v))[:1]
    found = [v for v in vocabulary if v != word and levenshtein(word, v, 2) == 1]
    swaps = [v for v in found if swapped(word, v)]
    if len(found) > MAX_NEAR:
        return tuple(swaps) if len(swaps) == 1 else ()
    return (*swaps, *(v for v in found if v not in swaps))


VOWELS = frozenset("aeiou")


def skeleton(word: str) -> str:
    """A word's consonants in order, a letter doubled said once ("table": "tbl", "dinner": "dnr")."""
    out = ""
    for c in word:
        if c not in VOWELS and not (out and out[-1] == c):
            out += c
    return out


def abbreviated(word: str, vocabulary: Iterable[str]) -> str | None:
    """The one word of ``vocabulary`` that ``word``, typed without its vowels, abbreviates ("tbl":
    "table", "grn": "green", "cn": "can"); None when the word has a vowel or two words fit."""
    if len(word) < 2 or not word.isalpha() or not word.isascii() or VOWELS & set(word) or "y" in word:
        return None
    found = [v for v in vocabulary if len(v) > len(word) and v[0] == word[0] and skeleton(v) == word]
    return found[0] if len(found) == 1 else None


SOUNDS = (("tch", "ch"), ("ph", "f"), ("gh", ""), ("ck", "k"), ("qu", "kw"), ("wh", "w"), ("wr", "r"),
          ("kn", "n"), ("x", "ks"), ("q", "k"), ("z", "s"))   # spellings of one sound, in that order


@functools.lru_cache(maxsize=65536)
def sound_key(word: str) -> str:
    """A rough key of how a word sounds, so that misspellings said as the word ("bloo": "blue", "grean":
    "green", "yello": "yellow", "trey": "tray", "kup": "cup") share it: spellings of one sound made one,
    "c" as "k" or "s", "g" as "j" before "e" or "i", a final "le" as "el", "y" and "w" after a vowel as vowels, each run of vowels one "a", doubled letters
    once, a final silent "e" dropped."""
    w = word.lower()
    for spelt, sound in SOUNDS:
        w = w.replace(spelt, sound)
    w = re.sub(r"c(?=[eiy])", "s", w).replace("c", "k").replace("dg", "j")
    w = re.sub(r"g(?=[ei])", "j", w)
    w = re.sub(r"(?<=[^aeiou])le$", "al", w)   # "table" as "tabel"
    if len(w) > 2 and w.endswith("e") and w[-2] not in VOWELS:
        w = w[:-1]   # "cube", "plate"
    w = re.sub(r"(?<=[aeiou])[yw]|(?<=[^aeiou])y", "a", w)
    w = re.sub(r"[aeiou]+", "a", w)
    return re.sub(r"(.)\1+", r"\1", w)


def sounds_like(word: str, vocabulary: Iterable[str]) -> str | None:
    """The one word of ``vocabulary`` that sounds like ``word`` (the same ``sound_key``) and is within
    two edits of it, nearer than any other that does; None when none or two are as near."""
    if len(word) < 3 or not word.isalpha():
        return None
    key = sound_key(word)
    found = sorted((levenshtein(word, v, 3), v) for v in vocabulary if v != word and v[:1].isalpha()
                   and abs(len(v) - len(word)) <= 2 and sound_key(v) == key)
    found = [(d, v) for d, v in found if d <= 2]
    if not found or (len(found) > 1 and found[1][0] == found[0][0]):
        return None
    return found[0][1]


def split_run_together(word: str, phrases: Iterable[str]) -> str | None:
    """A known phrase typed without its spaces ("pickup" -> "pick up"), when exactly one fits."""
    found = [p for p in phrases if " " in p and p.replace(" ", "") == word]
    return found[0] if len(found) == 1 else None


__all__ = ["Word", "abbreviated", "drop_vocative", "expand", "levenshtein", "near_words", "nearest", "skeleton", "sound_key", "sounds_like", "split_run_together", "swapped", "words_of"]
