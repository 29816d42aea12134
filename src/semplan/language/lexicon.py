"""The lexicon: words and multi-word phrases with their grammatical category and meaning, read from
data files (the shipped ``english.yaml`` and a user's ``--lexicon FILE``), and the tokenizer that
turns a sentence into categorized tokens (longest phrase first).
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from semplan.errors import SemplanError
from semplan.inputs import InputError, load_yaml, read_input


class SentenceError(SemplanError, ValueError):
    """A sentence semplan cannot read: names the word or position and suggests what was meant."""

    def __init__(self, message: str, sentence: str = "", position: int | None = None) -> None:
        self.message = message
        self.sentence = sentence
        self.position = position
        super().__init__(self.describe())

    def describe(self) -> str:
        if self.position is None or not self.sentence:
            return self.message
        return f"{self.message}\n  {self.sentence}\n  {' ' * self.position}^"


@dataclass(frozen=True)
class Token:
    """A word or phrase of the sentence: its category (a grammar terminal), text, meaning, position."""

    category: str
    text: str
    meaning: Any
    position: int


@dataclass
class Lexicon:
    """Phrases by category; ``entries`` maps a lower-case phrase to (category, meaning)."""

    entries: dict[str, tuple[str, Any]] = field(default_factory=dict)
    nouns: dict[str, str] = field(default_factory=dict)

    def add_yaml(self, text: str, source: str) -> None:
        try:
            data = load_yaml(text, source) or {}
        except InputError as e:
            raise SentenceError(str(e)) from None
        if not isinstance(data, dict):
            raise SentenceError(f"{source}: expected sections verbs, nouns, names, ...")
        known = {"verbs", "nouns", "names", "determiners", "numbers", "colours", "colors", "prepositions", "directions",
                 "instruments", "manners", "pronouns", "conjunctions", "ignored", "sources", "people",
                 "partitives"}
        for section in data:
            if section not in known:
                raise SentenceError(f"{source}: unknown section {section!r} (expected {', '.join(sorted(known))})")

        def mapping(name: str) -> dict:
            value = data.get(name) or {}
            if not isinstance(value, dict):
                raise SentenceError(f"{source}: {name}: expected a mapping")
            return value

        def listing(name: str) -> list:
            value = data.get(name) or []
            if not isinstance(value, list):
                raise SentenceError(f"{source}: {name}: expected a list")
            return value

        for word, meaning in mapping("verbs").items():
            alone = meaning[2] if isinstance(meaning, list) and len(meaning) == 3 else None
            if not (isinstance(meaning, list) and len(meaning) in (2, 3)) or (
                    alone is not None and not (isinstance(alone, list) and len(alone) == 2)):
                raise SentenceError(f"{source}: verbs.{word}: expected [process type, value] or [process type, "
                                    f"value, [process type, value without a place]]")
            process = str(meaning[0])
            category = {"dispositivematerialaction": "VERB_DMA", "affectingspatialaction": "VERB_MOVE",
                        "nonaffectingdirectedmotion": "VERB_GO"}.get(process, "VERB_DMA")
            if str(meaning[1]) == "set":
                category = "VERB_SET"
            sense: tuple = (process, str(meaning[1]))
            if alone is not None:
                sense += ((str(alone[0]), str(alone[1])),)
            self.entries[str(word).lower()] = (category, sense)
        for word, kind in mapping("nouns").items():
            self.nouns[str(word).lower()] = str(kind)
            self.entries[str(word).lower()] = ("NOUN", (str(kind), False))
            self.entries[_plural(str(word).lower())] = ("NOUN", (str(kind), True))
        for phrase, meaning in mapping("names").items():
            if not (isinstance(meaning, list) and len(meaning) == 2):
                raise SentenceError(f"{source}: names.{phrase}: expected [type, scene name]")
            self.entries[str(phrase).lower()] = ("NAME", (str(meaning[0]), str(meaning[1])))
        for word, meaning in mapping("determiners").items():
            self.entries[str(word).lower()] = ("DET", meaning if not isinstance(meaning, list) else tuple(meaning))
        for word, n in mapping("numbers").items():
            if type(n) is not int or not 0 <= n <= 1000:
                raise SentenceError(f"{source}: numbers.{word}: expected a whole number from 0 to 1000, got {n!r}")
            self.entries[str(word).lower()] = ("NUM", n)
        for colour in listing("colours") + listing("colors"):
            self.entries[str(colour).lower()] = ("COLOUR", str(colour).lower())
        for phrase, modality in mapping("prepositions").items():
            category = "ON" if str(modality) == "on" else "PREP"
            self.entries[str(phrase).lower()] = (category, str(modality))
        for phrase, modality in mapping("directions").items():
            self.entries[str(phrase).lower()] = ("PREP_DIR", str(modality))
        for word in listing("instruments"):
            self.entries[str(word).lower()] = ("INSTR", str(word).lower())
        for word, manner in mapping("manners").items():
            self.entries[str(word).lower()] = ("MANNER", str(manner))
        for word in listing("sources"):
            self.entries[str(word).lower()] = ("FROM", "on")
        for word in listing("people"):
            self.entries[str(word).lower()] = ("PERSON", str(word).lower())
        for word in listing("partitives"):
            self.entries[str(word).lower()] = ("OF", None)
        for word in listing("pronouns"):
            self.entries[str(word).lower()] = ("PRON", str(word).lower())
        for word in listing("conjunctions"):
            self.entries[str(word).lower()] = ("AND", None)
        for word in listing("ignored"):
            self.entries[str(word).lower()] = ("IGNORED", None)
        self.entries.setdefault("for", ("FOR", None))
        self.entries.setdefault("and", ("AND", None))
        self.entries.setdefault("at a time", ("AT_A_TIME", None))

    def for_scene(self, scene: Any) -> Lexicon:
        """This lexicon with the scene's words: its object types as nouns, and its things' names and
        aliases as names ("cup-2", "the counter", "the dining table")."""
        out = Lexicon(dict(self.entries), dict(self.nouns))
        things = [(f.name, f.type, f.aliases) for f in scene.furniture] + \
                 [(o.name, o.type, o.aliases) for o in scene.objects]
        for name, type_, aliases in things:
            if type_.lower() not in out.nouns and type_.lower() not in out.entries:
                out.nouns[type_.lower()] = type_
                out.entries[type_.lower()] = ("NOUN", (type_, False))
                out.entries.setdefault(_plural(type_.lower()), ("NOUN", (type_, True)))
            # a name that is also a word ("tray" the object is a tray) stays that word
            names = () if name.lower() in out.entries else (name.lower(), f"the {name.lower()}")
            for phrase in (*names, *aliases):
                out.entries.setdefault(phrase, ("NAME", (type_, name)))
        # "on dining table": an alias without its article, where only one thing has it
        bare: dict[str, set] = {}
        for name, type_, aliases in things:
            for phrase in aliases:
                if phrase.startswith("the "):
                    bare.setdefault(phrase[4:], set()).add((type_, name))
        for phrase, meant in bare.items():
            if len(meant) == 1 and phrase not in out.entries:
                out.entries[phrase] = ("NAME", next(iter(meant)))
        return out

    @property
    def longest(self) -> int:
        return max((len(p.split()) for p in self.entries), default=1)

    def tokenize(self, sentence: str) -> list[Token]:
        """Categorized tokens, longest phrase first; an unknown word is a ``SentenceError``."""
        words = [(m.group(0).lower(), m.start()) for m in re.finditer(r"[A-Za-z0-9'-]+|[^\sA-Za-z0-9'-]", sentence)]
        tokens: list[Token] = []
        i = 0
        while i < len(words):
            word, pos = words[i]
            if word in (",", ".", ";", "!", "?"):   # a clause ends: the next command (or phrase) follows
                if tokens and tokens[-1].category != "AND":
                    tokens.append(Token("AND", word, None, pos))
                i += 1
                continue
            for n in range(min(self.longest, len(words) - i), 0, -1):
                phrase = " ".join(w for w, _ in words[i:i + n])
                entry = self.entries.get(phrase)
                if entry is not None:
                    category, meaning = entry
                    repeated = category == "AND" and bool(tokens) and tokens[-1].category == "AND"
                    if category != "IGNORED" and not repeated:   # ". Then ...": one step to the next command
                        tokens.append(Token(category, phrase, meaning, pos))
                    i += n
                    break
            else:
                if word.isascii() and word.isdigit():
                    if len(word) > 4 or int(word) > 1000:
                        raise SentenceError(f"{word}: semplan counts up to 1000", sentence, pos)
                    tokens.append(Token("NUM", word, int(word), pos))
                    i += 1
                    continue
                raise SentenceError(self._unknown(word), sentence, pos)
        while tokens and tokens[-1].category == "AND" and tokens[-1].text in (",", ".", ";", "!", "?"):
            tokens.pop()   # a final "?", or "..., please.": nothing follows
        if not tokens:
            raise SentenceError("empty instruction: say what to do, e.g. \"set the table\"", sentence, 0)
        return tokens

    def _unknown(self, word: str) -> str:
        """Why ``word`` is not understood: the phrases it belongs to when it is only part of some
        ("dining" is part of "the dining table"), else the nearest words (never ``word`` itself)."""
        inside = sorted(p for p in self.entries if " " in p and word in p.split())
        if inside:
            shown = " or ".join(repr(p) for p in inside[:3])
            return f"{word!r} is understood only as part of {shown}"
        vocabulary = sorted({w for phrase in self.entries for w in phrase.split()} - {word})
        close = difflib.get_close_matches(word, vocabulary, n=3, cutoff=0.6)
        if close:
            return f"unknown word {word!r} — did you mean {' or '.join(repr(c) for c in close)}?"
        return f"unknown word {word!r} (not in the lexicon; add it with --lexicon FILE)"


def _plural(word: str) -> str:
    if word.endswith(("s", "x", "ch", "sh")):
        return word + "es"
    return word + "s"


def load_lexicon(extra: str | Path | None = None, shipped: bool = True) -> Lexicon:
    """The shipped English lexicon, extended by a user's lexicon file (``shipped=False``: that file alone)."""
    lexicon = Lexicon()
    if shipped:
        text = (resources.files("semplan") / "data" / "lexicon" / "english.yaml").read_text(encoding="utf-8")
        lexicon.add_yaml(text, "english.yaml")
    if extra is not None:
        path = Path(extra)
        try:
            text = read_input(path)
        except InputError as e:
            raise SentenceError(str(e)) from None
        lexicon.add_yaml(text, str(path))
    return lexicon
