"""The lexicon: words and multi-word phrases with their grammatical category and meaning, read from
data files (the shipped ``english.yaml`` and a user's ``--lexicon FILE``), and the tokenizer that
turns a sentence into categorized tokens (longest phrase first).
"""

from __future__ import annotations

import difflib
import functools
import itertools
import re
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from semplan.errors import SemplanError
from semplan.inputs import InputError, load_yaml, read_input
from semplan.language.colournames import LONGEST, colour_phrase
from semplan.language.exclusions import set_off_exceptions
from semplan.language.morphology import plurals, verb_forms
from semplan.language.normalise import (
    Word,
    abbreviated,
    drop_vocative,
    expand,
    levenshtein,
    near_words,
    sound_key,
    sounds_like,
    split_run_together,
    words_of,
)
from semplan.language.realwords import is_english
from semplan.language.scenewords import SceneFacts, scene_facts
from semplan.language.superlatives import superlatives
from semplan.language.verbclasses import VerbSense, VerbTableError, sense_of_entry, senses_of_classes
from semplan.world.spatial.parts import PARTS


class SentenceError(SemplanError, ValueError):
    """A sentence semplan cannot read: names the word or position and suggests what was meant."""

    def __init__(self, message: str, sentence: str = "", position: int | None = None) -> None:
        self.message = message
        self.sentence = sentence
        self.position = position
        super().__init__(self.describe())

    def describe(self) -> str:
        message = _shortened(self.message, 400)
        if self.position is None or not self.sentence:
            return message
        start = max(0, self.position - 60)   # the sentence around the place, a line long
        end = min(len(self.sentence), self.position + 60)
        before, after = ("..." if start else ""), ("..." if end < len(self.sentence) else "")
        return (f"{message}\n  {before}{self.sentence[start:end]}{after}\n"
                f"  {' ' * (len(before) + self.position - start)}^")


def _shortened(text: str, most: int) -> str:
    """``text`` with its middle left out when it is longer than ``most`` characters."""
    if len(text) <= most:
        return text
    return f"{text[:most // 2]} ... ({len(text) - most} characters) ... {text[-most // 2:]}"


@dataclass(frozen=True)
class Token:
    """A word or phrase of the sentence: its category (a grammar terminal), text, meaning, position."""

    category: str
    text: str
    meaning: Any
    position: int


SECTIONS = ("verbs", "classes", "nouns", "plurals", "clients", "generic", "modifiers", "sizes", "shapes", "sides", "parts",
            "names", "determiners", "numbers", "colours", "colors", "prepositions", "directions", "instruments",
            "manners", "pronouns", "sources", "people", "here", "partitives", "conjunctions", "times",
            "goal-verbs", "wishes", "assurances", "existentials", "copulas", "contractions", "ignored", "everything",
            "exceptions", "needs", "there", "ordinals", "sides-after", "corrections", "relatives", "uses",
            "persons", "questions", "sayings", "person-pronouns", "others", "stays", "settings")
PUNCTUATION = (",", ".", ";", "!", "?", ":")
NP_WORDS = ("NOUN", "NAME", "COLOUR", "ADJ", "MOD", "NUM", "OF")   # what may follow a determiner in a noun phrase


@dataclass(frozen=True)
class Reading:
    """A sentence read into tokens, with what the reader did to it on the way ("read 'fro' as 'from'"),
    and the misspellings it corrected (word as typed, its position): if the corrected sentence cannot
    be read, the first of them is named as the unknown word instead."""

    tokens: list[Token]
    notes: tuple[str, ...] = ()
    corrected: tuple[tuple[str, int], ...] = ()
    choices: tuple[tuple[int, int], ...] = ()   # per misspelling corrected (its position): how many words were as near


@dataclass
class Lexicon:
    """Phrases by category; ``entries`` maps a lower-case phrase to (category, meaning). ``derived``
    holds the phrases made by morphology (an explicit entry always wins over a derived one);
    ``furniture`` the types of the scene's furniture and ``facts`` what adjectives mean in it."""

    entries: dict[str, tuple[str, Any]] = field(default_factory=dict)
    nouns: dict[str, str] = field(default_factory=dict)
    derived: set[str] = field(default_factory=set)
    contractions: dict[str, str] = field(default_factory=dict)
    irregular: dict[str, list[str]] = field(default_factory=dict)
    furniture: frozenset[str] = frozenset()
    facts: SceneFacts | None = None
    base_nouns: set[str] = field(default_factory=set)
    base_verbs: set[str] = field(default_factory=set)
    _cache: tuple[int, Any] | None = field(default=None, repr=False, compare=False)
    _scene_cache: tuple[Any, int, Any] | None = field(default=None, repr=False, compare=False)
    scene_name: str = ""   # "the cup in the kitchen": the scene itself, no place within it
    sayings: set[str] = field(default_factory=set)   # what a saying verb may say ("say hello to Anna")
    person_pronouns: set[str] = field(default_factory=set)   # "him", "her": the person named last
    places: int = 0   # the scene's goal places ("the sixth place" where there are four is none)

    def copy(self) -> Lexicon:
        """A copy to extend (the entries' meanings are immutable and shared)."""
        return Lexicon(dict(self.entries), dict(self.nouns), set(self.derived), dict(self.contractions),
                       {k: list(v) for k, v in self.irregular.items()}, self.furniture, self.facts,
                       set(self.base_nouns), set(self.base_verbs), sayings=set(self.sayings),
                       person_pronouns=set(self.person_pronouns), places=self.places)

    def put(self, phrase: str, category: str, meaning: Any, derived: bool = False) -> None:
        """Add a phrase; a derived form never replaces an entry of its own."""
        phrase = " ".join(phrase.lower().split())
        if derived:
            if phrase in self.entries and phrase not in self.derived:
                return
            self.derived.add(phrase)
        else:
            self.derived.discard(phrase)
        self.entries[phrase] = (category, meaning)

    def put_verb(self, word: str, sense: VerbSense) -> None:
        """A verb and its inflected forms ("picks up", "picked up", "picking up")."""
        self.put(word, sense.category, sense)
        self.base_verbs.add(word)
        for form in verb_forms(word):
            self.put(form, sense.category, sense, derived=True)

    def put_noun(self, word: str, category: str, kind: Any) -> None:
        """A noun, singular and plural (the library's plurals and the lexicon's irregular ones)."""
        self.put(word, category, (kind, False) if category == "NOUN" else None)
        self.base_nouns.add(word)
        for plural in (*plurals(word), *self.irregular.get(word, ())):
            self.put(plural, category, (kind, True) if category == "NOUN" else None, derived=True)

    def add_yaml(self, text: str, source: str) -> None:
        try:
            data = load_yaml(text, source) or {}
        except InputError as e:
            raise SentenceError(str(e)) from None
        if not isinstance(data, dict):
            raise SentenceError(f"{source}: expected sections verbs, nouns, names, ...")
        for section in data:
            if section not in SECTIONS:
                raise SentenceError(f"{source}: unknown section {section!r} (expected {', '.join(sorted(SECTIONS))})")

        def mapping(name: str) -> dict:
            value = data.get(name) or {}
            if not isinstance(value, dict):
                raise SentenceError(f"{source}: {name}: expected a mapping")
            for word, meaning in value.items():   # words, and (but in these) words as their meanings
                _scalar(source, name, word, word)
                if name not in ("verbs", "names", "determiners", "plurals"):
                    _scalar(source, f"{name}.{word}", meaning, word)
            return value

        def listing(name: str) -> list:
            value = data.get(name) or []
            if not isinstance(value, list):
                raise SentenceError(f"{source}: {name}: expected a list")
            for word in value:
                _scalar(source, name, word, word)
                if isinstance(word, bool):
                    raise SentenceError(f"{source}: {name}: {word!r} is how YAML reads an unquoted yes, no, on or "
                                        f"off: quote the word (\"no\")")
            return value

        try:
            if data.get("classes") is not None:
                for word, sense in senses_of_classes(data["classes"], source).items():
                    self.put_verb(word, sense)
            for word, meaning in mapping("verbs").items():
                self.put_verb(str(word).lower(), sense_of_entry(str(word), meaning, source))
        except VerbTableError as e:
            raise SentenceError(str(e)) from None
        for word, plural in mapping("plurals").items():
            self.irregular.setdefault(str(word).lower(), []).extend(
                str(p).lower() for p in (plural if isinstance(plural, list) else [plural]))
        for word, kind in mapping("nouns").items():
            self.nouns[str(word).lower()] = str(kind)
            self.put_noun(str(word).lower(), "NOUN", str(kind))
        for word in listing("generic"):
            self.put_noun(str(word).lower(), "NOUN", None)
        for word in listing("everything"):
            self.put(str(word), "NOUN", (None, True))
        for word in listing("clients"):
            self.put_noun(str(word).lower(), "IGNORED", None)
        for word in listing("modifiers"):
            self.put(str(word), "MOD", None)
        for section, dimension in (("sizes", "size"), ("shapes", "shape"), ("sides", "side")):
            for word, pole in mapping(section).items():
                self.put(str(word), "ADJ", (dimension, str(pole)))
        for phrase, pole in mapping("sides-after").items():
            self.put(str(phrase), "ADJ_AFTER", ("side", str(pole)))
        for word, n in mapping("ordinals").items():
            if type(n) is not int:
                raise SentenceError(f"{source}: ordinals.{word}: expected a whole number, got {n!r}")
            self.put(str(word), "ADJ", ("ordinal", n))
        parts = data.get("parts") or {}
        for word, part in (parts.items() if isinstance(parts, dict) else ((w, "whole") for w in listing("parts"))):
            if str(part) not in (*PARTS, "whole"):
                raise SentenceError(f"{source}: parts.{word}: expected one of {', '.join((*PARTS, 'whole'))}, "
                                    f"got {part!r}")
            for phrase in (f"{word} of", f"the {word} of", f"a {word} of"):
                self.put(phrase, "PART", str(part))
            if str(part) != "whole" and self.entries.get(str(word), ("",))[0] != "ADJ":
                # "at the far end", "on the near side": a part of the place named ("the right table" stays a side)
                for phrase in (f"the {word}", f"a {word}", f"one {word}"):
                    if phrase not in self.entries:
                        self.put(phrase, "REGION", str(part))
        for phrase, meaning in mapping("names").items():
            if not (isinstance(meaning, list) and len(meaning) == 2):
                raise SentenceError(f"{source}: names.{phrase}: expected [type, scene name]")
            self.put(str(phrase), "NAME", (str(meaning[0]), str(meaning[1])))
        for word, meaning in mapping("determiners").items():
            self.put(str(word), "DET", meaning if not isinstance(meaning, list) else tuple(meaning))
        for word, n in mapping("numbers").items():
            if type(n) is not int or not 0 <= n <= 1000:
                raise SentenceError(f"{source}: numbers.{word}: expected a whole number from 0 to 1000, got {n!r}")
            self.put(str(word), "NUM", n)
        for colour in listing("colours") + listing("colors"):
            self.put(str(colour), "COLOUR", str(colour).lower())
        for phrase, modality in mapping("prepositions").items():
            self.put(str(phrase), "ON" if str(modality) == "on" and str(phrase) == "on" else "PREP", str(modality))
        for phrase, modality in mapping("directions").items():
            self.put(str(phrase), "PREP_DIR", str(modality))
        for word in listing("instruments"):
            self.put(str(word), "INSTR", str(word).lower())
        for word, manner in mapping("manners").items():
            self.put(str(word), "MANNER", str(manner))
        for word, when in mapping("times").items():
            self.put(str(word), "TIME", str(when))
        for section, category in (("sources", "FROM"), ("people", "PERSON"), ("here", "HERE"), ("there", "THERE"), ("partitives", "OF"),
                                  ("pronouns", "PRON"), ("conjunctions", "AND"), ("goal-verbs", "GOES"),
                                  ("wishes", "WANT"), ("assurances", "ENSURE"), ("existentials", "EXIST"),
                                  ("copulas", "BE"), ("exceptions", "EXCEPT"), ("needs", "HAS"),
                                  ("ignored", "IGNORED"), ("corrections", "CORR"), ("relatives", "REL"),
                                  ("uses", "USE"), ("others", "OTHERS"), ("stays", "STAY"), ("settings", "PLACES")):
            meaning_of = {"FROM": lambda w: "on", "PERSON": str.lower, "HERE": lambda w: "me",
                          "PRON": str.lower}.get(category, lambda w: None)
            for word in listing(section):
                self.put(str(word), category, meaning_of(str(word)))
        for word in listing("persons"):   # "a person in the bedroom", "someone" (semplan.language: who)
            self.put_noun(str(word).lower(), "WHO", "person")
        for phrase, query in mapping("questions").items():
            self.put(str(phrase), "QUESTION", str(query))
        for phrase in listing("sayings"):
            self.sayings.add(" ".join(str(phrase).lower().split()))
        for word in listing("person-pronouns"):   # "him"; "her" before no noun (_person_pronouns)
            self.person_pronouns.add(str(word).lower())
            if str(word).lower() not in self.entries:
                self.put(str(word), "PERSON", str(word).lower())
        for word, full in mapping("contractions").items():
            self.contractions[str(word).lower()] = " ".join(str(full).lower().split())
        self.entries.setdefault("for", ("FOR", None))
        self.entries.setdefault("and", ("AND", None))
        self.entries.setdefault("at a time", ("AT_A_TIME", None))

    def for_scene(self, scene: Any) -> Lexicon:
        """This lexicon with the scene's words: its object types as nouns (singular and plural), its
        colours, and its things' names and aliases as names ("cup-2", "the counter", "the dining table")."""
        out = self.copy()
        out.furniture = frozenset(f.type for f in scene.furniture)
        out.facts = scene_facts(scene)
        out.places = len(getattr(scene, "goal", ()) or ())
        things = [(f.name, f.type, f.aliases) for f in scene.furniture] + \
                 [(o.name, o.type, o.aliases) for o in scene.objects]
        kinds = {type_.lower() for _, type_, _ in things}
        for _name, type_, _aliases in things:
            if out.nouns.get(type_.lower()) not in (None, type_) and type_.lower() in kinds \
                    and out.nouns[type_.lower()] in kinds:   # a scene with mugs and cups: "mug" is a mug
                out.nouns[type_.lower()] = type_
                out.put_noun(type_.lower(), "NOUN", type_)
            if type_.lower() not in out.nouns and (type_.lower() not in out.entries or type_.lower() in out.derived):
                out.nouns[type_.lower()] = type_
                out.put_noun(type_.lower(), "NOUN", type_)
        out.scene_name = str(getattr(scene, "name", "") or "").lower()
        for o in scene.objects:   # the scene's own colours are words ("the orange duck")
            if o.color and o.color.lower() not in out.entries:
                out.put(o.color, "COLOUR", o.color.lower())
        for name, type_, aliases in things:
            # a name that is also a word ("tray" the object is a tray) stays that word
            names = () if name.lower() in out.entries else (name.lower(), f"the {name.lower()}")
            for phrase in (*names, *aliases):
                out.entries.setdefault(phrase, ("NAME", (type_, name)))
        for room in getattr(scene, "rooms", ()):   # "go to the kitchen", "the cup in the living room"
            for phrase in (room.name.lower(), room.name.lower().replace("-", " "), f"the {room.name.lower()}",
                           f"the {room.name.lower().replace('-', ' ')}", *room.aliases):
                out.entries.setdefault(phrase, ("NAME", ("room", room.name)))
        if getattr(scene, "people", ()):   # "the person in the bedroom": a person described, looked for there
            for phrase, (category, _meaning) in list(out.entries.items()):
                words = phrase.split()
                if category == "PERSON" and len(words) == 2 and out.entries.get(words[0], ("",))[0] == "DET" \
                        and out.entries.get(words[1], ("",))[0] == "WHO":
                    del out.entries[phrase]
        for person in getattr(scene, "people", ()):   # "give it to Anna": a person, as "me" is
            for phrase in (person.name.lower(), *person.aliases):
                if out.entries.get(phrase, ("IGNORED",))[0] in ("IGNORED", "NAME") or phrase not in out.entries:
                    out.entries[phrase] = ("PERSON", person.name)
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

    def reading_scene(self, scene: Any) -> Lexicon:
        """``for_scene(scene)``, kept while the scene is the same object and the entries keep their
        number: reading many sentences for one scene builds its words (and their index) once. The
        lexicon returned is for reading; extend a ``for_scene`` copy instead."""
        cached = self._scene_cache
        if cached is None or cached[0] is not scene or cached[1] != len(self.entries):
            cached = self._scene_cache = (scene, len(self.entries), self.for_scene(scene))
        return cached[2]

    @property
    def longest(self) -> int:
        return self._index()[0]

    def _index(self) -> tuple[int, frozenset[str], frozenset[str], tuple[str, ...]]:
        """What reading looks up in the entries as a whole (the longest phrase's length, every word, the
        words a misspelling may be corrected to, the phrases of several words), kept while the entries
        keep their number (they are a plain mapping that callers may change)."""
        if self._cache is None or self._cache[0] != len(self.entries):
            words = frozenset(w for phrase in self.entries for w in phrase.split())
            targets = {p for p in self.entries if " " not in p and p not in self.derived}
            targets |= {w for p, (category, _) in self.entries.items() if category == "NAME" for w in p.split()}
            targets |= {p.split()[0] for p, (category, _) in self.entries.items()   # "lok for": "look for"
                        if " " in p and category.startswith("VERB_") and p not in self.derived}
            phrases = tuple(p for p, (category, _) in self.entries.items() if " " in p and category != "NAME")
            longest = max((len(p.split()) for p in self.entries), default=1)
            self._cache = (len(self.entries), (longest, words, frozenset(targets), phrases))
        return self._cache[1]

    def tokenize(self, sentence: str) -> list[Token]:
        """Categorized tokens, longest phrase first; an unknown word is a ``SentenceError``."""
        return self.read(sentence).tokens

    def read(self, sentence: str, choice: dict[int, int] | None = None) -> Reading:
        """The sentence as tokens (longest phrase first) after the normalising pass, with its notes: an
        unknown content word is a ``SentenceError`` naming it. A misspelling as near to several words is
        read as the likeliest (``choice``: the misspelling at that position as its n-th nearest word
        instead, when the likeliest leaves no reading)."""
        words, notes = expand(words_of(sentence), self.contractions)
        words = drop_vocative(words, self._vocabulary())
        notes = list(notes)
        corrected: list[tuple[str, int]] = []
        choices: list[tuple[int, int]] = []
        tokens: list[Token] = []
        longest = self.longest
        i = 0
        while i < len(words):
            word, pos = words[i].text, words[i].position
            if word == ":" and tokens and (tokens[-1].category.startswith("VERB_") or tokens[-1].category == "PREP_DIR"):
                i += 1   # "Navigate: source table", "go to: the dining table": what follows is its object
                continue
            if word in OPENING and (not tokens or tokens[-1].category == "AND") and i + 1 < len(words) \
                    and words[i + 1].text == ",":
                notes.append(f"skipped {words[i].typed!r}")   # "Right, cups on the table": not the right cups
                i += 2
                continue
            if word in PUNCTUATION:   # a clause ends: the next command (or phrase) follows
                if tokens and tokens[-1].category != "AND":
                    tokens.append(Token("AND", word, None, pos))
                i += 1
                continue
            said = self._saying(words, i, tokens)
            if said:   # "say good morning to Anna": what is said, as said
                tokens.append(Token("SAYING", " ".join(w.text for w in words[i:i + said]), None, pos))
                i += said
                continue
            for n in range(min(longest, len(words) - i), 0, -1):
                phrase = " ".join(w.text for w in words[i:i + n])
                entry = self.entries.get(phrase)
                if entry is not None:
                    category, meaning = entry
                    repeated = category == "AND" and bool(tokens) and tokens[-1].category == "AND"
                    if category == "PART" and meaning == "whole":
                        pass   # "the top of the table": the table's top is where things are put on it
                    elif category != "IGNORED" and not repeated:   # ". Then ...": one step to the next command
                        tokens.append(Token(category, phrase, meaning, pos))
                    elif phrase == "back":   # "bring it back": the clause's verb of moving, back where it was
                        _moved_back(tokens)
                    i += n
                    break
            else:
                if word.isascii() and word.isdigit():
                    if len(word) > 4 or int(word) > 1000:
                        raise SentenceError(f"{word}: semplan counts up to 1000", sentence, pos)
                    tokens.append(Token("NUM", word, int(word), pos))
                    i += 1
                    continue
                if word == self.scene_name and len(tokens) >= 2 and tokens[-1].category == "DET" \
                        and tokens[-2].category in ("PREP", "ON", "FROM"):
                    del tokens[-2:]   # "find the cup in the kitchen": where everything is
                    i += 1
                    continue
                coloured = self._colour_name(words, i, tokens, sentence)
                if coloured is not None:   # "the crimson cup", "a sky-blue mug": a basic colour's shade
                    n, colour = coloured
                    notes.append(f"read {' '.join(w.typed for w in words[i:i + n])!r} as {colour!r}")
                    tokens.append(Token("COLOUR", colour, colour, pos))
                    i += n
                    continue
                repaired = self._phrase_repair(words, i)
                if repaired is not None:   # "dining tabel": the phrase "dining table", one word misspelt
                    n, phrase = repaired
                    notes.append(f"read {' '.join(w.typed for w in words[i:i + n])!r} as {phrase!r}")
                    words[i:i + n] = [Word(part, part, w.position) for part, w in zip(phrase.split(), words[i:i + n])]
                    continue
                options = self._corrections(word, words[i + 1].text if i + 1 < len(words) else "")
                if options and is_english(word) and self.entries.get(options[0], ("",))[0] in LINKS \
                        and not (tokens and tokens[-1].category in ("NOUN", "NAME", "PRON", "COLOUR")):
                    options = ()   # a real word read as a preposition only right after a noun phrase
                heard = self._homophone(words, i, tokens) if not options else None
                if heard is not None:   # "the blew cup": between a determiner and its noun, only a colour can stand
                    notes.append(f"read {words[i].typed!r} as {heard!r}, as it sounds (the word itself cannot stand "
                                 f"before a noun)")
                    words[i:i + 1] = [Word(heard, heard, pos)]
                    corrected.append((word, pos))
                    choices.append((pos, 1))
                    continue
                if not options:
                    why = self.unknown_words(words, i)
                    typed = next((w for w, p in corrected if p == pos), None)
                    if typed is not None and ("only as part of" in why or why.startswith("unknown")):
                        # "let the dog out": 'dog' read as 'do' leaves no reading; the word as typed is unknown
                        why = self.unknown_words([Word(typed, typed, pos)], 0)
                    guessed = {p for _, p in corrected}
                    refused = next((t for k, t in enumerate(tokens) if getattr(t.meaning, "refuse", None) is not None
                                    and t.position not in guessed and t.text in self.base_verbs
                                    and (k == 0 or tokens[k - 1].category == "AND")), None)
                    if refused is not None and "only as part of" in why:
                        # "vacuum around the table": what no plan does is the reason, not a word out of place
                        raise SentenceError(f"{refused.text!r}: {refused.meaning.refuse}", sentence, refused.position)
                    if refused is not None and why.startswith("unknown word"):   # "vacuum under the table"
                        unknown = [w.typed for w in words[i:] if w.text not in self._vocabulary()
                                   and w.text not in PUNCTUATION and not w.text.isdigit()][:3]
                        raise SentenceError(f"{refused.text!r}: {refused.meaning.refuse}; also unknown: "
                                            f"{', '.join(repr(u) for u in dict.fromkeys(unknown))}", sentence, refused.position)
                    raise SentenceError(why + self._also_unknown(words, i, 3 if why.startswith("unknown words") else 1),
                                        sentence, pos)
                fixed = options[min((choice or {}).get(pos, 0), len(options) - 1)]
                heard_so = " " not in fixed and levenshtein(word, fixed, 3) > 1 and sound_key(word) == sound_key(fixed) \
                    and _unstretched(word, frozenset((fixed,))) is None
                notes.append(f"read {words[i].typed!r} as {fixed!r}" + (", as it sounds" if heard_so else ""))
                if " " not in fixed:
                    corrected.append((word, pos))
                    choices.append((pos, len(options)))
                words[i:i + 1] = [Word(part, part, pos) for part in fixed.split()]
        no_pointing(words, sentence)
        while tokens and tokens[-1].category == "AND" and tokens[-1].text in PUNCTUATION:
            tokens.pop()   # a final "?", or "..., please.": nothing follows
        while tokens and tokens[0].category == "AND":
            tokens.pop(0)  # "and then ..." after a dropped greeting
        tokens = _members_said_after(tokens, notes)
        tokens = _appositives(_relatives(_dislocations(_said_where(_left_alone(_nearest_to(superlatives(_repeats(_self_corrections(
            _contrasts(set_off_exceptions(tokens), notes), self.facts, notes)))), notes)))))
        put = self.entries.get("put", ("", None))
        put_sense = put[1] if put[0] == "VERB_MOVE" else None
        set_entry = self.entries.get("set", ("", None))
        set_sense = set_entry[1] if set_entry[0] == "VERB_SET" else None
        tokens = _telegraphic(_uses(_verb_gaps(_late_exceptions(_perfects(_settings(_wished_done(tokens), put_sense, self.furniture, set_sense, notes, self.places))))),
                              self.furniture, put_sense)
        tokens = _regions(_there_then_place(tokens), self.furniture)
        carry = self.entries.get("carry", ("", None))
        tokens = _driven(_serial_verbs(_particles(_trailing_phrases(_sides_after(tokens)))),
                         carry[1] if carry[0] == "VERB_MOVE" else None)
        tokens = _demonstratives(_looked_at(_others(_the_same(_floating_quantifiers(_set_sizes(_goal_said_first(tokens, notes), notes)), notes),
                                                    notes), notes))
        tokens = _person_pronouns(tokens, self.person_pronouns)
        while tokens and tokens[0].category == "AND":
            tokens.pop(0)  # "first, ...": what the step word left
        if not tokens:
            raise SentenceError("empty instruction: say what to do, e.g. \"set the table\"", sentence, 0)
        return Reading(tokens, tuple(dict.fromkeys(notes)), tuple(corrected), tuple(choices))

    def numbers_as_said(self, text: str, sentence: str) -> str:
        """``text`` (a refusal of ``sentence``) with each number the sentence spelled out as a word said
        as that word ("not for 6" where the user said "six": "not for six"); numbers said as digits, and
        numbers the sentence does not hold, stay as they are."""
        said = [w.text for w in expand(words_of(sentence), self.contractions)[0]]
        words: dict[int, str] = {}
        for w in said:
            entry = self.entries.get(w)
            if entry is not None and entry[0] == "NUM" and isinstance(entry[1], int) and str(entry[1]) not in said:
                words.setdefault(entry[1], w)
        for n, w in words.items():
            text = re.sub(rf"(?<![\w.-]){n}(?![\w.-])", w, text)
        return text

    def _saying(self, words: list[Word], i: int, tokens: list[Token]) -> int:
        """How many words from ``i`` are a saying said by the saying verb just before ("say hello",
        "tell Bob good night"); 0 where none is (a greeting elsewhere is politeness, and dropped)."""
        cats = [t.category for t in tokens[-2:]]
        if len(tokens) >= 2 and cats == ["VERB_SAY", "DET"] and tokens[-1].text in self.person_pronouns:
            cats = ["VERB_SAY", "PERSON"]   # "tell her good night"
        if not self.sayings or not cats or not (cats[-1] == "VERB_SAY" or cats == ["VERB_SAY", "PERSON"]):
            return 0
        for n in range(min(6, len(words) - i), 0, -1):
            if " ".join(w.text for w in words[i:i + n]) in self.sayings:
                return n
        return 0

    def unknown_words(self, words: list[Word], i: int) -> str:
        """Why the word at ``i`` is not understood; with the unknown words right after it, named
        together ("the living room", "the kitchen counter": the thing the lexicon lacks)."""
        j = i + 1
        while j < len(words) and j - i < 3 and words[j].text not in PUNCTUATION and words[j].text not in self.entries \
                and self._correction(words[j].text, words[j + 1].text if j + 1 < len(words) else "") is None:
            j += 1
        if j == i + 1:
            return self._unknown(words[i].text)
        span = " ".join(w.text for w in words[i:j])
        return f"unknown words {span!r} (not in the lexicon; add them with --lexicon FILE)"

    def _also_unknown(self, words: list[Word], i: int, named: int = 3) -> str:
        """The other words of the sentence the lexicon lacks, after the first ("... a sponge": the
        refusal names every thing the scene or the lexicon lacks, not only the first; ``named``: how
        many words from ``i`` the refusal names already)."""
        vocabulary = self._vocabulary()
        first = {w.text for w in words[i:i + named]}
        rest = [w.text for k, w in enumerate(words[i + 1:], i + 1) if w.text not in vocabulary
                and w.text not in PUNCTUATION and w.text not in first and not w.text.isdigit()
                and w.text not in self.contractions
                and self._correction(w.text, words[k + 1].text if k + 1 < len(words) else "") is None]
        rest = list(dict.fromkeys(rest))[:4]
        return f"; also unknown: {', '.join(repr(w) for w in rest)}" if rest else ""

    def _vocabulary(self) -> frozenset[str]:
        return self._index()[1]

    def _correction(self, word: str, after: str | None = None) -> str | None:
        """What a word not in the lexicon was meant to be, where that is clear (the likeliest of
        ``_corrections``)."""
        options = self._corrections(word, after)
        return options[0] if options else None

    def _corrections(self, word: str, after: str | None = None) -> tuple[str, ...]:
        """What a word not in the lexicon may have been meant to be, likeliest first: a known phrase
        run together ("pickup"), or the words one edit away ("fro": "for" or "from"; "grren": "green"):
        a word of its own or of a name ("dinning" -> "dining", of "dining table"), never a derived form.
        A word is read as an adjective (a colour, a size) only before what may follow one (``after``,
        the next word, "" at the end: "the grren cup"; "the sink" is not "the pink")."""
        _, vocabulary, targets, phrases = self._index()
        split = split_run_together(word, phrases)
        if split is not None:
            return (split,)
        parts = word.split("-")
        if len(parts) > 1 and all(p in vocabulary for p in parts):
            return (" ".join(parts),)   # "red-coloured": its words
        if word in vocabulary:   # a word known only inside phrases ("dining"): not a typo
            return ()
        stretched = _unstretched(word, vocabulary)
        if stretched is not None:   # "pleeease", "sooo": a letter held, as in speech
            return (stretched,)
        if is_english(word):
            # "light" is not a typo of "eight": a real word is never made another, but where the words
            # after it make a phrase of the nearer word ("dinning table": "dining table")
            # after it make a phrase of the nearer word ("dinning table": "dining table"), or it stands
            # between a noun phrase and a determiner, where only a preposition can ("the cup fro the table")
            near = near_words(word, sorted(t for t in targets if abs(len(t) - len(word)) <= 1))
            between = self.entries.get(after or "", ("",))[0] in ("DET", "NUM")
            return tuple(t for t in sorted(targets) if _same_word(word, t))[:1] or \
                tuple(t for t in near if after and self._begins_phrase(t, after))[:1] or \
                tuple(t for t in near if between and self.entries.get(t, ("",))[0] in LINKS)
        options = near_words(word, sorted(t for t in targets if abs(len(t) - len(word)) <= 1))
        if not options:   # "tbl", "grn": typed without vowels, as in a text message
            short = abbreviated(word, sorted(targets))
            options = (short,) if short is not None else ()
        if not options:   # "bloo", "yello", "trey": spelt as it sounds
            heard = sounds_like(word, sorted(targets))
            options = (heard,) if heard is not None else ()
        elif len(options) > 1:   # of words as near, one that sounds like it first ("grean": "green")
            key = sound_key(word)
            options = tuple(sorted(options, key=lambda o: sound_key(o) != key))
        if len(word) == 2 and word.isalpha() and not options:   # "th bkue mug": a determiner, a letter left out
            options = tuple(t for t in targets if len(t) == 3 and self.entries.get(t, ("",))[0] == "DET"
                            and levenshtein(word, t, 2) == 1)[:1]
        if after is not None and not self._may_follow_adjective(after):
            options = tuple(o for o in options if self.entries.get(o, ("",))[0] not in ("COLOUR", "ADJ"))
        # a word that carries nothing ("great" for "grean") or a verb semplan refuses ("mop") is the last guess
        return tuple(sorted(options, key=lambda o: self.entries.get(o, ("",))[0] == "IGNORED"
                            or getattr(self.entries.get(o, ("", None))[1], "refuse", None) is not None))

    def _colour_name(self, words: list[Word], i: int, tokens: list[Token], sentence: str) -> tuple[int, str] | None:
        """The colour a colour name the lexicon lacks names, said where an adjective may stand (before a
        noun, "one" or another adjective, or after "is"): how many words it takes and the lexicon's colour
        word for its basic term ("crimson": red; ``semplan.language.colournames``). A term the scene has
        no thing of, or a name between two terms ("turquoise"), is a ``SentenceError`` naming the word."""
        found = colour_phrase([w.text for w in words[i:i + LONGEST]])
        if found is None:
            return None
        n, terms = found
        after = words[i + n].text if i + n < len(words) else ""
        if not (after and self._may_follow_adjective(after)) and not (tokens and tokens[-1].category in ("BE", "REL")):
            return None   # "the lemon on the tray": a thing, not a colour
        said = " ".join(w.typed for w in words[i:i + n])
        own = {str(m) for c, m in self.entries.values() if c == "COLOUR"}
        scene = sorted({str(t.color) for t in self.facts.things if t.color}) if self.facts is not None else None
        words_for = [next((w for w in (t, "gray", "silver") if w in (scene or own)), t) if t == "grey" else t
                     for t in terms]
        if len(terms) > 1:
            raise SentenceError(f"{said!r} is a colour between {' and '.join(words_for)}: say which", sentence,
                                words[i].position)
        colour = words_for[0]
        if scene is not None and colour not in scene:
            raise SentenceError(f"{said!r} (read as {colour}): the scene has no {colour} "
                                f"{self._head_noun(words, i + n) or 'thing'}; its colours are "
                                f"{', '.join(scene) or 'none'}", sentence, words[i].position)
        if scene is None and colour not in own:
            return None
        return n, colour

    def _head_noun(self, words: list[Word], j: int) -> str | None:
        """The noun of the lexicon (or a thing's name), as said, that heads the noun phrase going on at
        ``words[j]`` past its adjectives and colours ("tall cup", "dining table", "cups"); None where
        none follows."""
        while j < len(words):
            for n in (3, 2, 1):   # a noun, or a thing's name ("the dining table") said with a colour inside
                phrase = " ".join(w.text for w in words[j:j + n])
                if len(words[j:j + n]) == n and (self.entries.get(phrase, ("",))[0] == "NOUN"
                                                 or self.entries.get(f"the {phrase}", ("",))[0] == "NAME"):
                    return " ".join(w.typed for w in words[j:j + n])
            if self.entries.get(words[j].text, ("",))[0] not in ("ADJ", "COLOUR"):
                return None
            j += 1
        return None

    def _homophone(self, words: list[Word], i: int, tokens: list[Token]) -> str | None:
        """The colour or adjective a real word the lexicon lacks sounds like ("blew": "blue", "read":
        "red"), where it stands between a determiner (and adjectives) and a noun of the lexicon: there
        only a word of the noun phrase can stand, and the word itself is none (never a verb)."""
        word = words[i].text
        after = words[i + 1].text if i + 1 < len(words) else ""
        if not is_english(word) or not tokens or tokens[-1].category not in ("DET", "NUM", "COLOUR", "ADJ") \
                or self.entries.get(after, ("",))[0] != "NOUN":
            return None
        targets = sorted(t for t in self._index()[2] if self.entries.get(t, ("",))[0] in ("COLOUR", "ADJ"))
        return sounds_like(word, targets)

    def _begins_phrase(self, word: str, after: str) -> bool:
        """Whether a phrase of the lexicon has ``word`` followed by ``after`` or a word one edit from it
        ("dining tbale" of "the dining table"; the nearby word only where ``after`` is no word of the lexicon)."""
        misspelt = after not in self._vocabulary()
        for p in self.entries:
            parts = p.split()
            for a, b in zip(parts, parts[1:]):
                if a == word and (b == after or (misspelt and len(after) > 2 and levenshtein(after, b, 2) == 1)):
                    return True
        return False

    def _phrase_repair(self, words: list[Word], i: int) -> tuple[int, str] | None:
        """A phrase of the lexicon that the words from ``i`` (the first known only inside phrases) are, with
        one of the others misspelt by one edit ("dining tabel", "dining tbale"): its length and text, when
        one phrase is that near."""
        first = words[i].text
        found: set[str] = set()
        for phrase in self.entries:
            parts = phrase.split()
            if parts[0] != first or len(parts) < 2 or i + len(parts) > len(words):
                continue
            said = [w.text for w in words[i:i + len(parts)]]
            misses = [(a, b) for a, b in zip(said[1:], parts[1:]) if a != b]
            if len(misses) == 1 and len(misses[0][0]) > 2 and misses[0][0] not in self.entries and \
                    (near_words(misses[0][0], [misses[0][1]]) or abbreviated(misses[0][0], [misses[0][1]])
                     or sounds_like(misses[0][0], [misses[0][1]])):
                found.add(phrase)
        if len(found) != 1:
            return None
        phrase = found.pop()
        return len(phrase.split()), phrase

    def _may_follow_adjective(self, word: str) -> bool:
        """Whether a word may follow an adjective in a noun phrase (a noun, another adjective, a name's
        word), or is unknown itself (and may be a misspelt noun)."""
        entry = self.entries.get(word)
        if entry is None:
            return word != "" and word not in PUNCTUATION and not any(p.split()[0] == word for p in self._index()[3])
        return entry[0] in ("NOUN", "COLOUR", "ADJ", "MOD", "NAME", "NUM") or word == "one"

    def _unknown(self, word: str) -> str:
        """Why ``word`` is not understood: the phrases it belongs to when it is only part of some
        ("dining" is part of "the dining table"), else the nearest words (never ``word`` itself)."""
        order = {p: i for i, p in enumerate(self.entries)}   # shorter phrases first, then as the lexicon lists them
        inside = sorted((p for p in self.entries if " " in p and word in p.split()
                         and self.entries[p][0] not in ("IGNORED", "PART") and p not in self.derived),
                        key=lambda p: (len(p.split()), order[p]))
        if inside:
            shown = " or ".join(repr(p) for p in inside[:3])
            return f"{word!r} is understood only as part of {shown}"
        # suggestions from the lexicon's own words (not derived forms: "lugged" for "juggle" helps nobody),
        # and only close ones: the lexicon is large enough that loose matches are noise
        # (only words long enough to reach the cutoff are compared: the same matches, much faster)
        vocabulary = sorted(w for w in {w for p in self.entries if p not in self.derived for w in p.split()} - {word}
                            if 2 * min(len(w), len(word)) >= 0.7 * (len(w) + len(word)))
        close = difflib.get_close_matches(word, vocabulary, n=3, cutoff=0.7)
        if close:
            return f"unknown word {word!r} — did you mean {' or '.join(repr(c) for c in close)}?"
        return f"unknown word {word!r} (not in the lexicon; add it with --lexicon FILE)"


def _set_sizes(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"two of the three cups", "one of the four mugs": the number of the whole said after "of the" is
    how many the speaker thinks there are, not which ones: the part is taken from all of them (noted)."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        if t.category == "NUM" and i >= 3 and [x.category for x in tokens[i - 3:i]] == ["NUM", "OF", "DET"] \
                and tokens[i - 1].meaning == "definite" and i + 1 < len(tokens) \
                and tokens[i + 1].category in ("NOUN", "COLOUR", "ADJ", "MOD"):
            notes.append(f"read {' '.join(x.text for x in tokens[i - 3:i + 2])!r} as "
                         f"{' '.join(x.text for x in (*tokens[i - 3:i], tokens[i + 1]))!r}")
            continue
        out.append(t)
    return out


LINKS = ("PREP", "ON", "PREP_DIR", "FROM", "FOR")   # what a real word may be read as between two noun phrases


INFLECTIONS = ("s", "es", "d", "ed", "ing")   # the endings a real word may differ from its lexicon form by


def _same_word(word: str, target: str) -> bool:
    """Whether a real word the lexicon lacks is a lexicon word of four letters or more with an
    inflection's ending more or less ("announced": "announce", "afterward": "afterwards"): the same
    word, not another."""
    short, long = sorted((word, target), key=len)
    return len(short) >= 4 and any(long == short + e for e in INFLECTIONS)


def _unstretched(word: str, vocabulary: frozenset[str]) -> str | None:
    """The known word a word is with its held letters (a letter said three times or more, "pleeease")
    said once or twice; the shortest such word that the lexicon knows, else None."""
    if not re.search(r"(.)\1\1", word):
        return None
    runs = [(m.group(1), len(m.group(0))) for m in re.finditer(r"(.)\1*", word)]
    held = [k for k, (_, n) in enumerate(runs) if n >= 3]
    if len(held) > 4:
        return None
    for lengths in itertools.product((1, 2), repeat=len(held)):
        counts = {k: n for k, n in zip(held, lengths)}
        candidate = "".join(c * counts.get(k, n) for k, (c, n) in enumerate(runs))
        if candidate in vocabulary:
            return candidate
    return None


OPENING = ("right", "alright", "righty")   # a sentence's first word set off by a comma that only opens it


PLACE_WORDS = ("PREP", "ON", "PREP_DIR")
NP_STARTS = ("DET", "NAME", "PRON", "NUM")
SAME_KIND = {**{c: PLACE_WORDS for c in PLACE_WORDS}, **{c: NP_STARTS for c in NP_STARTS},
             "COLOUR": ("COLOUR", "ADJ"), "ADJ": ("COLOUR", "ADJ"), "NOUN": ("NOUN",), "MOD": ("MOD",)}


def _self_corrections(tokens: list[Token], facts: SceneFacts | None = None,
                      notes: list[str] | None = None) -> list[Token]:
    """"the red, no, the blue cup", "on the tray, sorry, on the dining table": a correction word says
    the words before it are taken back, from the last word of the same kind as the one after it (a noun
    phrase's start, a place's preposition, a colour) up to it; with none such, only the word goes. A
    whole noun phrase said as the correction, at a clause's end, takes the place of the last phrase of
    its kind (``_corrected_phrase``)."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.category != "CORR":
            out.append(t)
            i += 1
            continue
        j = i + 1
        while j < len(tokens) and tokens[j].category in ("AND", "CORR"):
            j += 1
        replaced = _corrected_phrase(out, tokens, j, facts)
        if replaced is not None:   # "put the red cup on the tray. actually make that the blue cup"
            out, i = replaced
            if notes is not None:
                notes.append(f"read {t.text!r} as correcting what was said before")
            continue
        if j < len(tokens) and tokens[j].category.startswith("VERB_"):   # "take the blue mug there, no, take the green one"
            back = max((k for k in range(len(out)) if out[k].category.startswith("VERB_")), default=None)
            if back is not None:
                old_place = _place_of(out[back:])
                stop = next((k for k in range(j, len(tokens)) if tokens[k].category == "AND"), len(tokens))
                if old_place and tokens[j].category == out[back].category == "VERB_MOVE" and \
                        not any(o.category in (*PLACE_WORDS, "HERE", "THERE") for o in tokens[j:stop]):
                    tokens = [*tokens[:stop], *old_place, *tokens[stop:]]   # the new command goes where the old one did
                thing = out[back + 1:next((k for k in range(back + 1, len(out)) if out[k].category in
                                           (*PLACE_WORDS, "AND", "FROM")), len(out))]
                if thing and j + 1 < len(tokens) and tokens[j + 1].category == "PRON" and tokens[j + 1].text in ("it", "them"):
                    tokens = [*tokens[:j + 1], *thing, *tokens[j + 2:]]   # "..., oops, put it on the table": the same thing
                    stop += len(thing) - 1
                noun = next((o for o in out[back:] if o.category == "NOUN" and _kind(o) is not None), None)
                one = next((k for k in range(j, stop) if _noun_one(tokens, k)), None)
                if noun is not None and one is not None:   # "..., no, take the green one": the green mug
                    tokens = [*tokens[:one], noun, *tokens[one + 1:]]
                if notes is not None:
                    notes.append(f"read {t.text!r} as taking back "
                                 f"{' '.join(o.text for o in out[back:] if o.category != 'AND')!r}")
                del out[back:]
                while out and out[-1].category == "AND":
                    out.pop()
                i = j
                continue
        kinds = SAME_KIND.get(tokens[j].category, ()) if j < len(tokens) else ()
        back = next((k for k in range(len(out) - 1, -1, -1) if out[k].category in kinds
                     and not _noun_one(out, k)), None)   # "the yellow one, correction, the red one"
        while back is None and out and out[-1].category == "AND" and out[-1].text in PUNCTUATION:
            out.pop()
        taken: list[Token] = []
        if back is not None and not any(o.category.startswith("VERB_") or o.category == "TIME" for o in out[back:]):
            taken = out[back:]
            del out[back:]
            if notes is not None and taken:
                notes.append(f"read {t.text!r} as taking back {' '.join(o.text for o in taken if o.category != 'AND')!r}")
        elif notes is not None:   # "No, not that one. The green mug. ...": nothing said before it to take back
            notes.append(f"skipped {t.text!r}: nothing said before it to take back")
        i = j
        said = next((s for s in _noun_phrases(tokens[j:]) if s[0] == 0), None)
        end = j + said[1] if said is not None else j
        noun = next((o for o in taken if o.category == "NOUN" and _kind(o) is not None), None)
        if said is not None and noun is not None and tokens[end - 1].category == "NUM":
            tokens = [*tokens[:end - 1], noun, *tokens[end:]]   # "the green mug, or rather the yellow one": a mug
        if said is not None and end + 1 < len(tokens) and tokens[end].category == "AND" and \
                tokens[end].text in PUNCTUATION and tokens[end + 1].category in PLACE_WORDS:
            out.extend(tokens[j:end])   # "the green mug, or rather the yellow one, to the table": its commas go with it
            i = end + 1
    return out


def _place_of(tokens: list[Token]) -> list[Token]:
    """A command's place phrase (its preposition and noun phrase), if it says one."""
    for p, t in enumerate(tokens):
        if t.category in PLACE_WORDS:
            end = p + 1
            while end < len(tokens) and tokens[end].category in ("PART", *NP_WORDS, "DET", "ADJ"):
                end += 1
            if end > p + 1:
                return tokens[p:end]
    return []


def _noun_one(tokens: list[Token], k: int) -> bool:
    """Whether ``tokens[k]`` is "one" as a noun ("the red one"), not a number starting a phrase."""
    return tokens[k].category == "NUM" and tokens[k].text == "one" and k > 0 and \
        tokens[k - 1].category in ("DET", "COLOUR", "ADJ", "MOD")


def _noun_phrases(tokens: list[Token]) -> list[tuple[int, int]]:
    """The spans (start, end) of the noun phrases of ``tokens`` that end at a noun: a determiner or
    number, its adjectives, its noun ("the red cup", "two mugs", "the blue one")."""
    out = []
    for end, t in enumerate(tokens):
        if not (t.category == "NOUN" or (t.category == "NUM" and t.text == "one" and end
                                         and tokens[end - 1].category in ("DET", "COLOUR", "ADJ", "MOD"))):
            continue
        start = end
        while start > 0 and tokens[start - 1].category in ("COLOUR", "ADJ", "MOD"):
            start -= 1
        while start > 0 and tokens[start - 1].category in ("DET", "NUM"):
            start -= 1
        if start < end and tokens[start].category in ("DET", "NUM"):
            out.append((start, end + 1))
    return out


def _corrected_phrase(out: list[Token], tokens: list[Token], j: int,
                      facts: SceneFacts | None) -> tuple[list[Token], int] | None:
    """"put the red cup on the tray. actually make that the blue cup", "..., no wait, the blue one": a
    noun phrase said after a correction word at a clause's end replaces the last phrase before it whose
    noun is of its type (a "one" with a colour: the last whose type has things of that colour, its noun
    kept), not the last phrase said (the place). The words kept, and where reading goes on; None where
    the correction is not such a phrase, or its phrase is the one right before it (then the plain rule
    takes back the same words)."""
    said = next((s for s in _noun_phrases(tokens[j:]) if s[0] == 0), None)
    if said is None:
        return None
    end = j + said[1]
    if end < len(tokens) and tokens[end].category != "AND":
        return None
    new = tokens[j:end]
    head = new[-1]
    colours = [t.meaning for t in new if t.category == "COLOUR"]
    for start, stop in reversed(_noun_phrases(out)):
        noun = out[stop - 1]
        if head.category == "NOUN":
            if noun.category != "NOUN" or _kind(noun) != _kind(head) or _kind(head) is None:
                continue
        elif noun.category != "NOUN" or _kind(noun) is None or (facts is not None and colours and not any(
                facts.candidates(str(_kind(noun)), str(c)) for c in colours)):
            continue
        if all(t.category == "AND" for t in out[stop:]):
            return None   # the phrase right before: the plain rule takes it back
        if head.category != "NOUN":
            new = [*new[:-1], noun]   # "the blue one": the blue cup
        kept = [*out[:start], *new, *out[stop:]]
        while kept and kept[-1].category == "AND":
            kept.pop()
        return kept, end
    return None


def _repeats(tokens: list[Token]) -> list[Token]:
    """"take the uh the red cup": a word said twice in a row (a filler between them dropped) once."""
    return [t for i, t in enumerate(tokens)
            if not (i and t.category != "AND" and (t.category, t.text) == (tokens[i - 1].category, tokens[i - 1].text))]


def _said_where(tokens: list[Token]) -> list[Token]:
    """"grab the red cup, it's on the kitchen table": where the thing just named stands, said as a
    clause of its own, describes it ("the red cup on the kitchen table")."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.text in ("it", "its", "they") and out and i + 1 < len(tokens):
            k = i + 1 + (tokens[i + 1].category == "BE")
            before = out[-2] if out[-1].category == "AND" and len(out) > 1 else out[-1]
            if (k > i + 1 or t.text == "its") and k < len(tokens) and tokens[k].category in ("PREP", "ON") \
                    and before.category in ("NOUN", "NAME", "COLOUR"):
                if out[-1].category == "AND":
                    out.pop()
                i = k
                continue
        out.append(t)
        i += 1
    return out


def _dislocations(tokens: list[Token]) -> list[Token]:
    """"the green cup, it goes on the tray": a thing named, then "it" as the subject of a goal, is
    that thing ("the green cup goes on the tray")."""
    return [t for i, t in enumerate(tokens)
            if not (0 < i < len(tokens) - 1 and t.category in ("PRON", "AND") and _dislocated(tokens, i - (t.category == "PRON")))]


def _dislocated(tokens: list[Token], i: int) -> bool:
    """Whether ``tokens[i]`` is the comma of "the green cup, it goes ...", "it" after it."""
    return 0 < i < len(tokens) - 2 and tokens[i].category == "AND" and tokens[i].text in PUNCTUATION \
        and tokens[i - 1].category in ("NOUN", "NAME", "COLOUR") and tokens[i + 1].category == "PRON" \
        and tokens[i + 2].category in ("GOES", "BE", "HAS", "VERB_GO")


ONES = ("one", "the one", "that one", "this one")


def _appositives(tokens: list[Token]) -> list[Token]:
    """"take the cup, the red one, to the dining table", "the red cup, the one on the kitchen table,
    ...": a "one" phrase set off by commas after a noun says more of it ("the red cup", "the red cup
    on the kitchen table")."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.category == "AND" and t.text in PUNCTUATION and out and out[-1].category in ("NOUN", "NAME"):
            j = next((k for k in range(i + 1, len(tokens)) if tokens[k].category == "AND"), len(tokens))
            mid = tokens[i + 1:j]
            after = tokens[j + 1] if j + 1 < len(tokens) else None
            verb = max((k for k, o in enumerate(out) if o.category.startswith("VERB_")), default=-1)
            placed = any(o.category in (*PLACE_WORDS, "FROM") for o in out[verb + 1:])   # the noun of a place: not the thing
            if mid and not placed and any(m.text in ONES and m.category in ("NOUN", "PRON", "NUM") for m in mid) \
                    and mid[0].category in ("DET", "PRON") and (after is None or after.category in (*PLACE_WORDS, "AND")):
                where = next((k for k, m in enumerate(mid) if m.category in ("PREP", "ON")), len(mid))
                out[len(out) - 1:len(out) - 1] = [m for m in mid[:where] if m.category in ("COLOUR", "ADJ")]
                out.extend(mid[where:])
                i = j + 1
                continue
        out.append(t)
        i += 1
    return out


def _members_said_after(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"we need a cup on the dining table, the green one", "the table needs two cups, the red one and the
    yellow one": colour phrases said last, after a comma, are which of the things named before they are
    (the thing acted on, never a place; their number must be the things' number)."""
    comma = max((k for k, t in enumerate(tokens) if t.category == "AND" and t.text == ","), default=-1)
    if comma < 2:
        return tokens
    items: list[list[Token]] = [[]]
    for t in tokens[comma + 1:]:
        if t.category == "AND" and t.text == "and":
            items.append([])
        else:
            items[-1].append(t)
    if not all(len(x) == 3 and x[0].category == "DET" and x[0].meaning == "definite" and x[1].category == "COLOUR"
               and x[2].text == "one" for x in items):
        return tokens
    candidates = [(a, b) for a, b in _noun_phrases(tokens[:comma])
                  if tokens[b - 1].category == "NOUN" and not any(t.category in ("COLOUR", "NAME") for t in tokens[a:b])
                  and (a == 0 or tokens[a - 1].category not in (*PLACE_WORDS, "FROM", "OF", "EXCEPT"))
                  and tokens[b].category != "HAS"]   # "the tray needs ...": the place, not the things
    if len(candidates) != 1:
        return tokens
    a, b = candidates[0]
    noun = tokens[b - 1]
    number = next((t.meaning for t in tokens[a:b] if t.category == "NUM"), None)
    plural = isinstance(noun.meaning, tuple) and len(noun.meaning) > 1 and bool(noun.meaning[1])
    if (number if isinstance(number, int) else (2 if plural else 1)) != len(items) and not (plural and number is None):
        return tokens
    said: list[Token] = []
    for x in items:
        said += [*([Token("AND", "and", None, x[0].position)] if said else []), x[0], x[1],
                 Token("NOUN", noun.text, (noun.meaning[0], False) if isinstance(noun.meaning, tuple) else noun.meaning,
                       x[2].position)]
    notes.append(f"read {' '.join(t.text for t in tokens[a:b])!r} as "
                 f"{' and '.join(' '.join(t.text for t in x) for x in items)!r}, said after it")
    return [*tokens[:a], *said, *tokens[b:comma]]


def _relatives(tokens: list[Token]) -> list[Token]:
    """"the cup that is red", "the cups which are small": a relative clause's adjectives describe the
    noun before it, as if said before it; "the cup that is on the tray" is the cup on the tray."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.category != "REL":
            out.append(t)
            i += 1
            continue
        j = i + 1
        while j < len(tokens) and tokens[j].category in ("COLOUR", "ADJ"):
            j += 1
        noun = next((k for k in range(len(out) - 1, max(len(out) - 3, -1), -1) if out[k].category == "NOUN"), None)
        if j > i + 1 and noun is not None and (j == len(tokens) or tokens[j].category not in NP_WORDS):
            out[noun:noun] = tokens[i + 1:j]
            i = j
            continue
        i += 1
    return out


def _verb_gaps(tokens: list[Token]) -> list[Token]:
    """"put the yellow cup on the tray and the green cup on the dining table", "go to the kitchen table
    then to the dining table": a command after "and" or "then" that says what and where (or only where)
    but no verb has the verb of the one before."""
    out: list[Token] = []
    verb: Token | None = None
    placed = False   # the command so far has said where
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.category.startswith("VERB_"):
            verb, placed = t, False
        elif verb is not None and (t.category in PLACE_WORDS or (verb.category == "VERB_GO" and t.category != "AND")):
            placed = True   # "go to the table": the going verb's own word says where
        out.append(t)
        i += 1
        if t.category != "AND" or verb is None or not placed:
            continue
        j = i
        while j < len(tokens) and tokens[j].category not in ("AND", "TIME") and not tokens[j].category.startswith("VERB_"):
            j += 1
        gap = tokens[i:j]
        if not gap or (j < len(tokens) and tokens[j].category.startswith("VERB_")):
            continue
        where = next((k for k, g in enumerate(gap) if g.category in PLACE_WORDS), None)
        said = gap[:where] if where is not None else gap
        if where is None or (said and not all(g.category in (*NP_WORDS, "DET", "PRON", "ADJ") for g in said)):
            continue
        if not said and verb.category != "VERB_GO":
            continue   # "put it on the tray and then on the table": what is put again is not said
        if _with_list(out, gap):
            continue   # "..., with the red, green and blue cups on it": the with-phrase's list goes on
        if said or verb.category == "VERB_GO":
            out.append(Token(verb.category, verb.text, verb.meaning, gap[0].position))
            placed = False
    return out


def _with_list(before: list[Token], gap: list[Token]) -> bool:
    """Whether ``gap``, said after "and", ends a list begun by "with" before it that ends "on it" ("...
    with the red, green and blue cups on it": what the moved thing holds, not a new command)."""
    if len(gap) < 2 or gap[-1].category != "PRON" or gap[-2].category not in PLACE_WORDS \
            or any(g.category in PLACE_WORDS for g in gap[:-2]):
        return False
    for t in reversed(before[:-1]):
        if t.text == "with" and t.category in ("WITH", "INSTR"):
            return True
        if t.category not in (*NP_WORDS, "DET", "ADJ", "AND"):
            return False
    return False


COMMAND_WORDS = ("WANT", "ENSURE", "GOES", "HAS", "EXIST", "BE", "TIME", "FROM", "HERE", "THERE", "INSTR", *PLACE_WORDS)


def _telegraphic(tokens: list[Token], furniture: frozenset[str] = frozenset(), put: Any = None) -> list[Token]:
    """"red mug, dining table": two noun phrases and no verb, as a note says it,
    are the thing and where it goes ("red mug to the dining table"; furniture said first is still the
    place: "dining table, blue mug"); "red mug on the tray, blue mug on the dining table": goals side by
    side, each put there; "the red cup, take it, dining table": furniture said after a command with no
    place is its place."""
    if put is not None:
        tokens = _goals_side_by_side(_place_said_last(tokens, furniture), put)
    if any(t.category.startswith("VERB_") or t.category in COMMAND_WORDS for t in tokens):
        return tokens
    commas = [i for i, t in enumerate(tokens) if t.category == "AND"]
    if len(commas) != 1 or tokens[commas[0]].text not in PUNCTUATION:
        return tokens
    i = commas[0]
    if not (0 < i < len(tokens) - 1 and all(t.category in (*NP_WORDS, "DET", "ADJ") for t in tokens if t.category != "AND")):
        return tokens
    parts = [tokens[:i], tokens[i + 1:]]
    kinds = [{_kind(t) for t in part if t.category in ("NOUN", "NAME")} for part in parts]
    if not kinds[1] or kinds[0] & kinds[1]:
        return tokens   # "the red cup, the blue cup": two of a kind, not a thing and its place
    if kinds[0] and kinds[0] <= furniture and not kinds[1] <= furniture:
        parts.reverse()   # "dining table, blue mug": the place said first
    return [*parts[0], Token("PREP_DIR", "to", "on", tokens[i].position), *parts[1]]


def _place_said_last(tokens: list[Token], furniture: frozenset[str]) -> list[Token]:
    """"the red cup, take it, dining table": furniture said by itself after a moving command that says
    no place is where the command takes its thing."""
    if len(tokens) < 3 or tokens[-1].category not in ("NAME", "NOUN") or _kind(tokens[-1]) not in furniture:
        return tokens
    start = len(tokens) - 1
    while start > 0 and tokens[start - 1].category in (*NP_WORDS, "DET"):
        start -= 1
    if tokens[start - 1].category != "AND" or tokens[start - 1].text not in PUNCTUATION:
        return tokens
    verb = max((k for k in range(start) if tokens[k].category.startswith("VERB_")), default=None)
    if verb is None or tokens[verb].category != "VERB_MOVE" or any(
            t.category in (*PLACE_WORDS, "HERE", "THERE") or t.category.startswith("VERB_") for t in tokens[verb + 1:start]):
        return tokens
    return [*tokens[:start - 1], Token("PREP_DIR", "to", "on", tokens[start - 1].position), *tokens[start:]]


def _goals_side_by_side(tokens: list[Token], put: Any) -> list[Token]:
    """"red mug on the tray, blue mug on the dining table": with no verb, goals said one after another
    (each a thing and its place) are each a command to put it there."""
    if any(t.category.startswith("VERB_") or t.category in COMMAND_WORDS and t.category not in PLACE_WORDS
           for t in tokens):
        return tokens
    parts: list[list[Token]] = [[]]
    for t in tokens:
        if t.category == "AND":
            parts.append([])
        else:
            parts[-1].append(t)
    if len(parts) < 2:
        return tokens
    for part in parts:
        places = [k for k, t in enumerate(part) if t.category in PLACE_WORDS]
        if len(places) != 1 or places[0] == 0 or places[0] == len(part) - 1 or not all(
                t.category in (*NP_WORDS, "DET", "ADJ", "PART") for k, t in enumerate(part) if k != places[0]):
            return tokens
    out: list[Token] = []
    for part in parts:
        if out:
            out.append(Token("AND", "and", None, part[0].position))
        out.extend([Token("VERB_MOVE", "put", put, part[0].position), *part])
    return out


def _kind(t: Token) -> Any:
    """The type a noun or a name names."""
    return t.meaning[0] if isinstance(t.meaning, tuple) else t.meaning


def _perfects(tokens: list[Token]) -> list[Token]:
    """"once you have picked up the cup": "have" before another verb only makes its tense."""
    return [t for i, t in enumerate(tokens) if not (t.text in ("have", "has", "had") and t.category.startswith("VERB_")
                                                    and i + 1 < len(tokens) and tokens[i + 1].category.startswith("VERB_"))]


def _late_exceptions(tokens: list[Token]) -> list[Token]:
    """"move the cups to the dining table except the red one": an exception said after the place
    belongs to the things moved ("the cups except the red one to the dining table")."""
    for e, t in enumerate(tokens):
        if t.category != "EXCEPT" or not e:
            continue
        end = e + 1
        while end < len(tokens) and (tokens[end].category in (*NP_WORDS, "DET", "ADJ", "PRON") or (
                tokens[end].category == "AND" and tokens[end].text not in PUNCTUATION and end + 1 < len(tokens)
                and tokens[end + 1].category in (*NP_WORDS, "DET", "ADJ"))):   # "except the red and blue ones"
            end += 1
        if end == e + 1 or (end < len(tokens) and tokens[end].category != "AND"):
            continue
        if tokens[e - 1].category == "AND" and tokens[e - 1].text in PUNCTUATION:   # ", except the red one"
            tokens = [*tokens[:e - 1], *tokens[e:]]
            e -= 1
            end -= 1
        verb = max((i for i in range(e) if tokens[i].category.startswith("VERB_") or tokens[i].category in
                    ("WANT", "ENSURE")), default=-1)   # "what I want is all the cups on the tray except the red one"
        place = next((i for i in range(verb + 1, e) if tokens[i].category in PLACE_WORDS), None) if verb >= 0 else None
        if place is None or place == verb + 1 or tokens[place - 1].category not in ("NOUN", "NAME", "COLOUR"):
            continue
        return [*tokens[:place], *tokens[e:end], *tokens[place:e], *tokens[end:]]
    return tokens


def _uses(tokens: list[Token]) -> list[Token]:
    """"use the tray to bring the mugs ...", "... and use the tray": using a thing is the manner of the
    command it goes with ("bring the mugs ... using the tray")."""
    out = list(tokens)
    for i in range(len(out) - 1, -1, -1):
        t = out[i]
        if t.category == "INSTR" and (i == 0 or out[i - 1].category == "AND"):
            j = i + 1   # "with the help of the tray, move the cups ...": said before the command it goes with
            while j < len(out) and out[j].category in (*NP_WORDS, "DET", "ADJ"):
                j += 1
            verb = j + (j < len(out) and out[j].category == "AND")
            if j > i + 1 and verb < len(out) and out[verb].category.startswith("VERB_"):
                end = verb + 1
                while end < len(out) and not (out[end].category == "AND" and end + 1 < len(out)
                                              and out[end + 1].category.startswith("VERB_")):
                    end += 1
                out[i:end] = [*out[verb:end], *out[i:j]]
            continue
        if t.category != "USE":
            continue
        j = i + 1
        while j < len(out) and out[j].category in (*NP_WORDS, "DET", "ADJ"):
            j += 1
        using = [Token("INSTR", "using", "using", t.position), *out[i + 1:j]]
        if j < len(out) and out[j].text in ("to", "and") and j + 1 < len(out) and out[j + 1].category.startswith("VERB_"):
            end = j + 2
            while end < len(out) and not (out[end].category == "AND" and end + 1 < len(out)
                                          and out[end + 1].category.startswith("VERB_")):
                end += 1
            out[i:end] = [*out[j + 1:end], *using]   # "use the tray to bring the mugs": "bring the mugs using the tray"
        elif i and out[i - 1].category == "AND" and (j == len(out) or out[j].category == "AND"):
            out[i - 1:j] = using                   # "..., and use the tray": the command before uses it
    return out


def _regions(tokens: list[Token], furniture: frozenset[str]) -> list[Token]:
    """"put the cup on the dining table at the far end", "put it on the table, on the left side": a part
    said after its place, or alone ("set it down near the end": of the place named last), is that part
    of the place ("on the far end of the dining table"); a side said after furniture is its side."""
    out = list(tokens)
    i = 0
    while i < len(out):
        t = out[i]
        nxt = out[i + 1] if i + 1 < len(out) else None
        if t.category == "ADJ_AFTER" and t.meaning[1] in ("left", "right") and nxt is not None \
                and nxt.category == "PART" and t.text.split()[0] in ("on", "to", "at"):
            # "on the left end of the table": on its left part
            out[i:i + 2] = [Token("ON", "on", "on", t.position), Token("PART", nxt.text, t.meaning[1], nxt.position)]
            continue
        if t.category == "PART" and nxt is not None and nxt.category == "REGION":
            out[i:i + 2] = [Token("REGION", f"{t.text} {nxt.text}", nxt.meaning, t.position)]   # "the middle of the long side"
            continue
        before = i - 1 - (i > 1 and out[i - 1].category == "AND" and out[i - 1].text in PUNCTUATION)
        side = t.category == "ADJ_AFTER" and t.meaning[1] in ("left", "right") and before >= 0 and \
            out[before].category in ("NAME", "NOUN") and _kind(out[before]) in furniture
        if t.category != "REGION" and not side:
            i += 1
            continue
        part = Token("PART", t.text, t.meaning if t.category == "REGION" else t.meaning[1], t.position)
        k = i - 1 if t.category == "REGION" and i and out[i - 1].category in (*PLACE_WORDS, "FROM") else i
        lo = k - 1 if k and out[k - 1].category == "AND" and out[k - 1].text in PUNCTUATION else k
        verb = max((j for j in range(lo) if out[j].category.startswith("VERB_") or out[j].category == "AND"
                    and out[j].text not in PUNCTUATION), default=-1)
        place = max((j for j in range(verb + 1, lo) if out[j].category in (*PLACE_WORDS, "FROM")), default=None)
        if place is not None and all(o.category in (*NP_WORDS, "DET") for o in out[place + 1:lo]) and lo > place + 1:
            out[lo:i + 1] = []   # said after its place: "on the dining table at the far end"
            out.insert(place + 1, part)
            i = place + 2
            continue
        said = _last_place(out[:lo])
        if t.category == "REGION" and k < i and said:   # "near the end": of the place named last
            out[i:i + 1] = [part, *said]
            i += 1 + len(said)
            continue
        i += 1
    return out


def _last_place(tokens: list[Token]) -> list[Token]:
    """The noun phrase of the last place said in ``tokens`` (after its preposition), or none."""
    for p in range(len(tokens) - 1, -1, -1):
        if tokens[p].category in (*PLACE_WORDS, "VERB_GO"):   # "walk to the table": the place of a going verb too
            end = p + 1
            while end < len(tokens) and tokens[end].category in ("PART", *NP_WORDS, "DET"):
                end += 1
            said = [o for o in tokens[p + 1:end] if o.category != "PART"]
            if said and said[-1].category in ("NAME", "NOUN"):
                return said
    return []


LEAVING = ("leave", "keep", "leaving", "keeping", "leaves", "keeps", "left", "kept")
KEEPING = ("keep", "keeping", "keeps", "kept")   # "but keep the red one here (on the kitchen table)": it stays


def _is_places(t: Token) -> bool:
    """"places", "settings": the places a table is set with (the scene's goal places)."""
    return t.category == "PLACES" or (t.category == "VERB_MOVE" and t.text in ("place", "places")) or (
        t.category == "VERB_SET" and t.text == "setting")   # "at the first setting": the noun


def _np_end(tokens: list[Token], i: int) -> int:
    """Where the noun phrase starting at ``i`` ends (``i`` itself when none starts there)."""
    while i < len(tokens) and tokens[i].category in (*NP_WORDS, "DET", "ADJ"):
        i += 1
    return i


def _wished_done(tokens: list[Token]) -> list[Token]:
    """"I'd like the kitchen table cleared", "I want the table set for two": a wish for a thing with
    the verb said after it, as a participle, is that command ("clear the kitchen table")."""
    out = list(tokens)
    for i, t in enumerate(out):
        if t.category not in ("WANT", "ENSURE"):
            continue
        end = _np_end(out, i + 1)
        if end > i + 1 and end < len(out) and out[end].category in ("VERB_MOVE", "VERB_SET", "VERB_DMA") and \
                out[end].text.endswith(("ed", "set", "put")) and \
                (end + 1 == len(out) or out[end + 1].category in ("AND", "FOR")):
            return [*out[:i], out[end], *out[i + 1:end], *out[end + 1:]]
    return out


def _settings(tokens: list[Token], put: Any, furniture: frozenset[str], set_sense: Any = None,
              notes: list[str] | None = None, places: int = 0) -> list[Token]:
    """Setting a table said as people say it: "set two places (at the dining table)" is setting it for
    two; "set the table with the red and blue cups" puts those cups on it (each on its place there);
    "make the dining table ready for four" sets it; "to one of the places on the dining table", "at
    each place on it" is on the table."""
    out = list(tokens)
    notes = notes if notes is not None else []
    i = 0
    while i < len(out):
        t = out[i]
        end = _np_end(out, i + 1)
        if t.category in ("VERB_DMA", "VERB_MOVE") and t.text in ("make", "get", "have", "got", "made") and end > i + 1 \
                and end < len(out) and out[end].category == "VERB_SET":   # "make the dining table ready"
            out[i:end + 1] = [out[end], *out[i + 1:end]]
            continue
        if t.category == "VERB_SET" and i + 1 < len(out):
            later = _places_said_after(out, i)
            if later is not None:   # "set the table, four places please": for four
                n_at, p_at = later
                notes.append(f"read {out[n_at].text + ' ' + out[p_at].text!r} as for {out[n_at].text}")
                count = out[n_at]
                del out[n_at - 1:p_at + 1]
                out[i + 1:i + 1] = []
                stop = _np_end(out, i + 1)
                out[stop:stop] = [Token("FOR", "for", None, count.position), count]
                continue
            one = out[i + 1].category == "DET" and out[i + 1].meaning == "indefinite" and i + 2 < len(out) \
                and _is_places(out[i + 2])
            if one:   # "set a place (for one) at the dining table": one place
                count = Token("NUM", "one", 1, out[i + 1].position)
                if i + 4 < len(out) and out[i + 3].category == "FOR" and out[i + 4].category == "NUM":
                    count = out[i + 4]
                    del out[i + 3:i + 5]
                out[i + 1] = count
            k = i + 1 + (out[i + 1].category == "NUM")
            if k < len(out) and _is_places(out[k]):   # "set two places (at the dining table)"
                n = out[i + 1] if k > i + 1 else None
                table: list[Token] = [Token("DET", "the", "definite", out[k].position),
                                      Token("NOUN", "table", ("table", False), out[k].position)]
                after = k + 1
                if after < len(out) and out[after].category in ("PREP", "ON") and _np_end(out, after + 1) > after + 1:
                    stop = _np_end(out, after + 1)
                    table, after = out[after + 1:stop], stop
                counted = [Token("FOR", "for", None, n.position), n] if n is not None else []
                out[i + 1:after] = [*table, *counted]
                continue
            stop = _np_end(out, i + 1)
            w = stop + 2 if stop + 1 < len(out) and out[stop].category == "FOR" and out[stop + 1].category == "NUM" else stop
            w += w + 1 < len(out) and out[w].category == "AND" and out[w].text in PUNCTUATION   # ", using the cups"
            kinds = {_kind(o) for o in out[i + 1:stop] if o.category in ("NOUN", "NAME")}
            if put is not None and kinds and kinds <= furniture and w < len(out) and out[w].category == "INSTR":
                things_end = w + 1
                while things_end < len(out) and (out[things_end].category in (*NP_WORDS, "DET", "ADJ") or (
                        out[things_end].category == "AND" and things_end + 1 < len(out)
                        and out[things_end + 1].category in (*NP_WORDS, "DET", "ADJ"))):
                    things_end += 1
                things = out[w + 1:things_end]
                plural = any(o.category == "NOUN" and isinstance(o.meaning, tuple) and o.meaning[1] for o in things)
                if things and (plural or any(o.category == "COLOUR" for o in things)):
                    # "set the table with the red and blue cups": those cups on it
                    out[i:things_end] = [Token("VERB_MOVE", "put", put, t.position), *things,
                                         Token("ON", "on", "on", out[w].position), *out[i + 1:stop]]
                    continue
        if t.category in PLACE_WORDS or t.category == "FOR":   # "to one of the places on the dining table": on it
            k = i + 1
            while k < len(out) and (out[k].category in ("NUM", "OF", "DET") or _ordinal(out[k])):
                k += 1
            one = all(o.category in ("NUM", "OF", "DET") and (o.category != "DET" or o.meaning in ("indefinite", "definite")
                                                               or _possessive(o)) or _ordinal(o)
                      for o in out[i + 1:k])   # "one of the places", "a place": not "each place" (a thing for each)
            each = k > i + 1 and any(o.category == "DET" and o.meaning == "all" for o in out[i + 1:k])
            if each and k < len(out) and _is_places(out[k]) and set_sense is not None:
                setting = _each_place_table(out, i, k)
                if setting is not None:   # "put a cup at each place on the dining table": setting it
                    first, last, what = setting
                    notes.append(f"read {' '.join(o.text for o in out[first:last])!r} as setting {what!r}")
                    out[first:last] = [Token("VERB_SET", "set", set_sense, out[first].position),
                                       *_table_tokens(out, i, k, last)]
                    i = first + 1
                    continue
            if t.category == "FOR":
                i += 1
                continue
            if one and k < len(out) and k > i + 1 and _is_places(out[k]) and (k + 1 == len(out) or (
                    out[k + 1].category == "AND" and any(o.category in PLACE_WORDS for o in out[:i]))):
                # "..., at their places.", "set it at one of the places": of the place named before
                notes.append(f"read {' '.join(o.text for o in out[i:k + 1])!r} as on the place named before")
                del out[i:k + 1]
                if i < len(out) and i > 0 and out[i - 1].category == "AND" and out[i - 1].text in PUNCTUATION:
                    del out[i - 1]
                continue
            if any(_ordinal(o) for o in out[i + 1:k]) and k < len(out) and _is_places(out[k]):
                beyond = [o for o in out[i + 1:k] if _ordinal(o) and places and o.meaning[1] > places]
                if beyond:   # "the sixth place" where the scene has four
                    raise SentenceError(f"there is no {beyond[0].text} place: the scene has {places} places",
                                        position=beyond[0].position)
                notes.append(f"read {' '.join(o.text for o in out[i + 1:k + 1])!r} as any place: places are not "
                             f"told apart by their order")
            if one and k < len(out) and k > i + 1 and _is_places(out[k]) and k + 1 < len(out) and \
                    out[k + 1].category in PLACE_WORDS:
                out[i + 1:k + 2] = []
                continue
            if one and k < len(out) and k > i + 1 and _is_places(out[k]) and k + 1 < len(out) and \
                    out[k + 1].category == "ADJ_AFTER" and out[k + 1].meaning[1] in ("left", "right"):
                side = out[k + 1]   # "at one of the places on the left side": on the left part of the table
                out[i + 1:k + 2] = [Token("REGION", side.text, side.meaning[1], side.position)]
                continue
        i += 1
    return out


def _contrasts(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"put the red cup, not the blue one, on the tray", "the red one, not the blue one": a thing said
    with a colour or name and then, set off by a comma, "not" another of its kind says which it is: the
    contrast goes (noted). Not after a plural or "all" ("all the cups, not the red one" is an exception)."""
    out = list(tokens)
    for a, b in _noun_phrases(out):
        if not (b + 2 < len(out) and out[b].category == "AND" and out[b].text == "," and out[b + 1].category == "EXCEPT"
                and out[b + 1].text == "not"):
            continue
        said = out[a:b]
        several = any((o.category == "DET" and o.meaning == "all") or (o.category == "NOUN" and isinstance(o.meaning, tuple)
                      and o.meaning[1]) for o in said)
        if several or not any(o.category in ("COLOUR", "NAME", "ADJ") for o in said):
            continue
        other = next(((c, d) for c, d in _noun_phrases(out) if c == b + 2), None)
        if other is None or not (other[1] == len(out) or out[other[1]].category == "AND"):
            continue
        c, d = other
        notes.append(f"read {' '.join(o.text for o in out[b + 1:d])!r} as saying which {' '.join(o.text for o in said)!r} is")
        end = d + (d < len(out) and out[d].text == ",")
        return _contrasts([*out[:b], *out[end:]], notes)
    return out


def _places_said_after(out: list[Token], i: int) -> tuple[int, int] | None:
    """Where "NUM places" is said as a clause of its own after the setting verb's table ("set the
    table, four places please"): the number's and the places' positions."""
    stop = _np_end(out, i + 1)
    if stop + 2 < len(out) + 0 and out[stop].category == "AND" and out[stop].text in PUNCTUATION and \
            out[stop + 1].category == "NUM" and _is_places(out[stop + 2]) and \
            (stop + 3 == len(out) or out[stop + 3].category == "AND"):
        return stop + 1, stop + 2
    return None


def _ordinal(t: Token) -> bool:
    return t.category == "ADJ" and isinstance(t.meaning, tuple) and t.meaning[0] == "ordinal"


def _possessive(t: Token) -> bool:
    return isinstance(t.meaning, tuple) and t.meaning[0] == "possessive"


def _each_place_table(out: list[Token], i: int, k: int) -> tuple[int, int, str] | None:
    """"put a cup at each place on the dining table", "I need a mug on the table for each of the
    places": one thing at each place of a table is the table set. The command's span (from its verb or
    wish to the places' end, its place after them) and the table's words; None where the thing is not one
    thing said with "a" or "one", or the verb is not one of putting."""
    start = next((j for j in range(i - 1, -1, -1) if out[j].category in ("VERB_MOVE", "VERB_SET", "WANT", "AND")), None)
    if start is None or out[start].category == "AND":
        return None
    things = [o for o in out[start + 1:i] if o.category not in PLACE_WORDS]
    one = bool(things) and things[0].category in ("DET", "NUM") and (
        things[0].meaning == "indefinite" or things[0].meaning == 1)
    if not one or not any(o.category == "NOUN" and not o.meaning[1] for o in things):
        return None
    stop = k + 1
    if stop < len(out) and out[stop].category in PLACE_WORDS:
        stop = _np_end(out, stop + 1)
    words = _table_tokens(out, i, k, stop)
    return start, stop, " ".join(o.text for o in words)


def _table_tokens(out: list[Token], i: int, k: int, stop: int) -> list[Token]:
    """The table whose places are meant: the one named after "places", else the place said before them
    in the command, else the table."""
    if stop > k + 1:
        return out[k + 2:stop]
    before = next((j for j in range(i - 1, -1, -1) if out[j].category in PLACE_WORDS), None)
    if before is not None and _np_end(out, before + 1) > before + 1:
        return out[before + 1:_np_end(out, before + 1)]
    return [Token("DET", "the", "definite", out[k].position), Token("NOUN", "table", ("table", False), out[k].position)]


def _left_alone(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"..., and leave the others where they are", "the tray stays here", "but keep the rest": a clause
    that asks for things to stay as they are asks nothing of the robot (it moves only what it is asked
    to): it goes, and the reading says so. "except leave the red one" is "except the red one"."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.category == "EXCEPT" and i + 1 < len(tokens) and tokens[i + 1].text in KEEPING:
            k = _np_end(tokens, i + 2)
            end = k
            while end < len(tokens) and tokens[end].category in ("STAY", "HERE", "THERE"):
                end += 1
            if end > k and end < len(tokens) and tokens[end].category in PLACE_WORDS:
                end = _np_end(tokens, end + 1)   # "but keep the blue one here on the kitchen table"
            several = any((o.category == "DET" and o.meaning == "all") or (o.category == "NOUN" and isinstance(
                o.meaning, tuple) and o.meaning[1]) for o in out)   # "all the cups but keep the red one here": except it
            if k > i + 2 and end > k and not several and (end == len(tokens) or tokens[end].category == "AND"):
                notes.append(f"read {' '.join(o.text for o in tokens[i:end])!r} as leaving them as they are")
                i = end
                continue
        if t.category == "EXCEPT" and i + 1 < len(tokens) and tokens[i + 1].text in LEAVING:
            out.append(t)   # "move the cups, except leave the red one": except the red one
            k = _np_end(tokens, i + 2)
            end = k
            while end < len(tokens) and tokens[end].category in ("STAY", "HERE", "THERE"):
                end += 1   # "but keep the blue one here": where it stays, not where the others go
            if end > k and end < len(tokens) and tokens[end].category in PLACE_WORDS and \
                    _np_end(tokens, end + 1) > end + 1 and (_np_end(tokens, end + 1) == len(tokens) or
                                                            tokens[_np_end(tokens, end + 1)].category == "AND"):
                end = _np_end(tokens, end + 1)   # "... but keep the blue one here on the kitchen table"
            if end > k > i + 2:
                out.extend(tokens[i + 2:k])
                notes.append(f"read {' '.join(o.text for o in tokens[k:end])!r} as where "
                             f"{' '.join(o.text for o in tokens[i + 2:k])} stays")
                i = end
                continue
            i += 2
            continue
        starts = not out or out[-1].category in ("AND", "EXCEPT")
        if not starts:
            out.append(t)
            i += 1
            continue
        j = i + (t.text in LEAVING and t.category.startswith("VERB_"))
        k = j
        while k < len(tokens) and tokens[k].category in (*NP_WORDS, "DET", "OTHERS", "PRON"):
            k += 1
        end = k
        while end < len(tokens) and (tokens[end].category in ("STAY", "HERE", "THERE") or tokens[end].text in ("can", "could")):
            end += 1   # "the rest can stay put"
        others = any(o.category == "OTHERS" for o in tokens[j:k])
        kept_here = j > i and tokens[i].text in KEEPING and any(o.category in ("HERE", "THERE") for o in tokens[k:end])
        if (others or kept_here) and j > i and end < len(tokens) and tokens[end].category in PLACE_WORDS:
            end += 1   # "leave the other two on the table": where they are
            while end < len(tokens) and tokens[end].category in (*NP_WORDS, "DET"):
                end += 1
        stays = any(o.category == "STAY" for o in tokens[k:end])
        closed = end == len(tokens) or tokens[end].category == "AND"
        if k > j and closed and (stays or kept_here or (others and j > i)) and (j > i or stays) and (out or end < len(tokens)):
            notes.append(f"read {' '.join(o.text for o in tokens[i:end])!r} as leaving them as they are")
            while out and out[-1].category in ("AND", "EXCEPT"):
                out.pop()
            i = end
            continue
        out.append(t)
        i += 1
    return out


def _others(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"bring the rest of the cups", "put the other two on the tray", "the others go to the dining
    table": the things not named before, as things to act on, are all of their type except those the
    sentence named before it by colour or name ("all the cups except the red cup"; ``_except`` tells which
    they are in the scene). Where nothing was named so, the words stay as they are (and are refused)."""
    out = list(tokens)
    i = 0
    while i < len(out):
        t = out[i]
        if t.category != "OTHERS" or (i and out[i - 1].category in ("EXCEPT", "OTHERS")):
            i += 1
            continue
        k = i + 1
        if k < len(out) and out[k].category == "OF" and k + 1 < len(out) and out[k + 1].category == "DET":
            k += 2   # "the rest of the cups"
        number = out[k] if k < len(out) and out[k].category == "NUM" else None
        k += number is not None
        noun = out[k] if k < len(out) and out[k].category == "NOUN" and _kind(out[k]) is not None else None
        if noun is None and number is not None and number.text == "one" and k > i + 1:
            noun = None   # "the other one": its noun is the one named before
        k += noun is not None
        if k < len(out) and out[k].category in ("NOUN", "COLOUR", "ADJ", "NAME"):
            i += 1
            continue   # "the other red cups": not a phrase this reads
        named = sorted([(a, b) for a, b in _noun_phrases(out[:i])
                        if any(o.category in ("COLOUR", "NAME") for o in out[a:b])] + _colours_alone(out[:i]))
        kind = _kind(noun) if noun is not None else next(
            (_kind(o) for a, b in reversed(named) for o in out[a:b] if o.category == "NOUN" and _kind(o) is not None), None)
        if t.text == "another" and noun is not None and not any(o.category == "NOUN" and _kind(o) == _kind(noun) for o in out[:i]):
            notes.append(f"read 'another {noun.text}' as 'a {noun.text}' (nothing named before says which it is not)")
            out[i:k] = [Token("DET", "a", "indefinite", t.position), noun]
            i += 2
            continue
        if kind is None:
            i += 1
            continue
        head = noun or next(o for a, b in reversed(named) for o in out[a:b] if o.category == "NOUN" and _kind(o) == kind)
        plural = Token("NOUN", head.text, (kind, number is None or number.meaning != 1), head.position)
        buts: list[Token] = []
        for a, b in named:
            if all(_kind(o) in (None, kind) for o in out[a:b] if o.category == "NOUN"):
                phrase = [head if o.category == "NUM" and o.text == "one" and o is out[b - 1] else o for o in out[a:b]]
                if not any(o.category == "NOUN" for o in phrase):
                    phrase.append(Token("NOUN", head.text, (kind, False), head.position))
                buts += [*([Token("AND", "and", None, t.position)] if buts else []), *phrase]
        if not buts and noun is not None and number is None and not t.text.endswith((" one", "other")) \
                and not any(o.category == "NOUN" and _kind(o) == kind for o in out[:i]):
            # "put the rest of the cups on the tray" with no cup named before: all of them
            rewritten = [Token("DET", "all the", "all", t.position), Token("NOUN", noun.text, (kind, True), noun.position)]
            notes.append(f"read {' '.join(o.text for o in out[i:k])!r} as 'all the {noun.text}' "
                         f"(nothing named before is left out)")
            out[i:k] = rewritten
            i += len(rewritten)
            continue
        if not buts:
            i += 1
            continue
        if number is None and (t.text.endswith(" one") or t.text == "another"):   # "the other one": one of them
            number = Token("NUM", "one", 1, t.position)
            plural = Token("NOUN", head.text, (kind, False), head.position)
        whole = [Token("DET", "all the", "all", t.position)] if number is None else \
            [Token("DET", "a", "indefinite", t.position)] if t.text.startswith("another") else \
            [Token("DET", "the", "definite", t.position), number]
        rewritten = [*whole, plural, Token("EXCEPT", "except", None, t.position), *buts]
        notes.append(f"read {' '.join(o.text for o in out[i:k])!r} as "
                     f"{' '.join(o.text for o in rewritten)!r}")
        out[i:k] = rewritten
        i += len(rewritten)
    return out


POINTED = ("that", "this", "those", "these")
ALSO = (("too",), ("as", "well"), ("also",))


def no_pointing(words: list[Word], sentence: str) -> None:
    """"... and that one too", "this one as well": a thing pointed at besides the one named is one semplan
    cannot see (it is not the one named before: that one is done already): a refusal asking which."""
    for i, w in enumerate(words):
        if w.text not in POINTED or (i and words[i - 1].text in ("the", "of", "like")):
            continue
        k = i + 1 + (i + 1 < len(words) and words[i + 1].text in ("one", "ones"))
        also = next((a for a in ALSO if tuple(x.text for x in words[k:k + len(a)]) == a), None)
        if also is not None and (k + len(also) == len(words) or words[k + len(also)].text in PUNCTUATION):
            said = " ".join(x.typed for x in words[i:k + len(also)])
            raise SentenceError(f"{said!r}: semplan cannot see what is pointed at; say which thing (its colour, or "
                                f"where it is)", sentence, w.position)


def _floating_quantifiers(tokens: list[Token]) -> list[Token]:
    """"put them both on the table", "take them all to the tray": a quantifier after "them" says only that
    it is all of them."""
    return [t for i, t in enumerate(tokens)
            if not (i and t.category == "DET" and t.text in ("both", "all") and tokens[i - 1].category == "PRON"
                    and tokens[i - 1].text in ("them", "they") and (i + 1 == len(tokens) or tokens[i + 1].category not in NP_WORDS))]


def _the_same(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"put the same one back", "the same ones go on the tray": the thing named before, as "it" ("them")
    is (where nothing is named before, the refusal says so)."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        if t.category == "DET" and t.text == "the same" and nxt is not None and nxt.text in ("one", "ones") and \
                (i + 2 == len(tokens) or tokens[i + 2].category not in NP_WORDS):
            said = f"{t.text} {nxt.text}"
            out.append(Token("PRON", said, "them" if nxt.text == "ones" else "it", t.position))
            notes.append(f"read {said!r} as {'them' if nxt.text == 'ones' else 'it'!r}")
            i += 2
            continue
        out.append(t)
        i += 1
    return out


def _goal_said_first(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"Dining table. Go.", "the kitchen table, head there": a place said as a clause of its own and then
    a going verb with no place of its own (or "there") is where to go."""
    out = list(tokens)
    for i, t in enumerate(out):
        if t.category != "VERB_GO" or getattr(t.meaning, "to_start", False) or i < 2 or out[i - 1].category != "AND":
            continue
        end = i + 1 + (i + 1 < len(out) and out[i + 1].category == "THERE")
        if end < len(out) and out[end].category != "AND":
            continue
        start = max((k + 1 for k in range(i - 1) if out[k].category == "AND"), default=0)
        said = out[start:i - 1]
        if not said or not all(o.category in ("DET", "NAME", "NOUN", "COLOUR", "ADJ") for o in said) or \
                sum(o.category in ("NAME", "NOUN") for o in said) != 1:
            continue
        notes.append(f"read {' '.join(o.text for o in said)!r} as where {t.text!r} goes to")
        return [*out[:start], t, *said, *out[end:]]
    return out


def _looked_at(tokens: list[Token], notes: list[str]) -> list[Token]:
    """"the green cup is on the kitchen table, can you check", "is the cup still there? have a look": a
    verb of looking with nothing after it, at a clause's end, looks at the thing named last ("check it")."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        out.append(t)
        sense = t.meaning if t.category == "VERB_DMA" else None
        if getattr(sense, "value", None) == "find" and (i + 1 == len(tokens) or tokens[i + 1].category == "AND") \
                and i > 0 and tokens[i - 1].category == "AND" and any(o.category in ("NOUN", "NAME") for o in tokens[:i]):
            out.append(Token("PRON", "it", "it", t.position))
            notes.append(f"read {t.text!r} as {t.text + ' it'!r}: what was named before")
    return out


def _colours_alone(tokens: list[Token]) -> list[tuple[int, int]]:
    """The spans of "the red" in "the red and the blue cup": a colour whose noun is the next phrase's."""
    out = []
    for a, t in enumerate(tokens):
        b = a + 1
        while b < len(tokens) and tokens[b].category == "COLOUR":
            b += 1
        if t.category == "DET" and b > a + 1 and b < len(tokens) and tokens[b].category == "AND":
            out.append((a, b))
    return out


def _there_then_place(tokens: list[Token]) -> list[Token]:
    """"move the cup over there to the dining table": "there" right before the place it points at says
    nothing more."""
    return [t for i, t in enumerate(tokens) if not (t.category == "THERE" and i + 1 < len(tokens)
                                                    and tokens[i + 1].category in PLACE_WORDS)]


NEAREST = ("nearest", "closest", "nearer", "closer")


def _nearest_to(tokens: list[Token]) -> list[Token]:
    """"the red mug closest to the tray", "the one nearest the tray": nearest to a thing, said after a
    noun, is where it stands beside that thing ("the red mug next to the tray")."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        k = i + 1 + (i + 1 < len(tokens) and tokens[i + 1].category == "PREP_DIR" and tokens[i + 1].text == "to")
        if t.category == "ADJ" and t.text in NEAREST and len(out) > 1 and out[-1].category == "REL" and \
                out[-2].category == "NOUN" and k < len(tokens) and tokens[k].category in ("DET", "NAME", "NOUN"):
            out.pop()   # "the mug that is nearest the tray": the relative's words say nothing more
        if t.category == "ADJ" and t.text in NEAREST and out and k < len(tokens) and \
                tokens[k].category in ("DET", "NAME", "NOUN") and (out[-1].category == "NOUN" or (
                    out[-1].category == "PRON" and out[-1].text in ONES[1:])):
            if out[-1].category == "PRON":   # "the one nearest the tray": the thing nearest it
                one = out.pop()
                out.extend([Token("DET", "the", "definite", one.position), Token("NOUN", "one", (None, False), one.position)])
            out.append(Token("PREP", t.text, "nearest", t.position))   # the nearest to it: (nearest X)
            i = k
            continue
        out.append(t)
        i += 1
    return out


def _sides_after(tokens: list[Token]) -> list[Token]:
    """"the table on your right": a side said right after a noun is an adjective of it ("the right
    table"); anywhere else it is an adjective the grammar will not take there (and says so)."""
    out: list[Token] = []
    for t in tokens:
        if t.category == "ADJ_AFTER" and out and out[-1].category == "PRON" and out[-1].text in ONES[1:]:
            one = out.pop()   # "the one on the far left": the leftmost thing
            out.extend([Token("DET", "the", "definite", one.position), Token("ADJ", t.text, t.meaning, t.position),
                        Token("NOUN", "one", (None, False), one.position)])
        elif t.category == "ADJ_AFTER" and out and out[-1].category == "NOUN":
            out.insert(len(out) - 1, Token("ADJ", t.text, t.meaning, t.position))
        elif t.category == "ADJ_AFTER":
            out.append(Token("ADJ", t.text, t.meaning, t.position))
        else:
            out.append(t)
    return out


def _trailing_phrases(tokens: list[Token]) -> list[Token]:
    """"..., two at a time", "..., using the tray", "..., for two": a comma before a phrase that cannot
    begin a command only sets it off; the phrase belongs to the command before it."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        nxt = tokens[i + 1:i + 3]
        if t.category == "AND" and t.text in PUNCTUATION and out and nxt and (
                nxt[0].category in ("INSTR", "FOR", "AT_A_TIME")
                or (nxt[0].category == "NUM" and len(nxt) > 1 and nxt[1].category == "AT_A_TIME")
                or (nxt[0].category == "MANNER" and (len(nxt) == 1 or not nxt[1].category.startswith("VERB_")))):
            continue
        out.append(t)
    return out


def _moved_back(tokens: list[Token]) -> None:
    """"bring it back", "put the cup back": the verb of moving of the clause so far is said with its
    particle ("bring back"), which puts the thing where it was when no place is said."""
    for k in range(len(tokens) - 1, -1, -1):
        t = tokens[k]
        if t.category == "AND" or t.category.startswith("VERB_") and t.category != "VERB_MOVE":
            return
        if t.category == "VERB_MOVE":
            if not t.text.endswith(" back"):
                tokens[k] = Token(t.category, t.text + " back", t.meaning, t.position)
            return


def _particles(tokens: list[Token]) -> list[Token]:
    """"drop the mug off at the table": "off" before a place (or at the end) is the verb's particle,
    not where the thing is taken from."""
    ends = ("PREP", "PREP_DIR", "ON", "AND", "HERE")
    return [t for i, t in enumerate(tokens)
            if not (t.category == "FROM" and t.text == "off" and (i + 1 == len(tokens) or tokens[i + 1].category in ends))]


def _driven(tokens: list[Token], carry: Any) -> list[Token]:
    """"drive the tray over to the dining table", "walk it to the table": a verb of going with a thing
    as its object, and a place, is carrying the thing there."""
    out = list(tokens)
    for i, t in enumerate(out):
        if t.category != "VERB_GO" or carry is None or i + 1 >= len(out) or out[i + 1].category not in \
                ("PRON", "DET", "NUM", "COLOUR", "NOUN") or (out[i + 1].category == "PRON" and out[i + 1].text not in
                                                             ("it", "them", "that one", "this one")):
            continue
        end = i + 1
        while end < len(out) and out[end].category in (*NP_WORDS, "DET", "PRON", "ADJ"):
            end += 1
        if end < len(out) and out[end].category in PLACE_WORDS and " " not in t.text:
            out[i] = Token("VERB_MOVE", t.text, carry, t.position)
    return out


def _serial_verbs(tokens: list[Token]) -> list[Token]:
    """"go get the cup", "come and pick it up": a bare go or come before another verb adds nothing."""
    out: list[Token] = []
    skip = 0
    for i, t in enumerate(tokens):
        if skip:
            skip -= 1
            continue
        if t.category == "VERB_GO" and t.text in ("go", "come", "run", "hurry"):
            rest = tokens[i + 1:i + 3]
            if rest and rest[0].category.startswith("VERB_"):
                continue
            if len(rest) == 2 and rest[0].category == "AND" and rest[1].category.startswith("VERB_"):
                skip = 1
                continue
        out.append(t)
    return out


def _person_pronouns(tokens: list[Token], pronouns: set[str]) -> list[Token]:
    """"give her the cup", "tell her hello": a possessive that is not before a noun is the person."""
    out = list(tokens)
    for i, t in enumerate(tokens):
        nxt = tokens[i + 1].category if i + 1 < len(tokens) else None
        if t.category == "DET" and t.text in pronouns and nxt not in NP_WORDS and i > 0:
            out[i] = Token("PERSON", t.text, t.text, t.position)
    return out


def _demonstratives(tokens: list[Token]) -> list[Token]:
    """"this cup" is the cup; "this" or "that" alone is what was named before ("put that on the tray")."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        if t.category == "DET" and t.meaning == "demonstrative":
            nxt = tokens[i + 1].category if i + 1 < len(tokens) else None
            if nxt in NP_WORDS:
                out.append(Token("DET", t.text, "definite", t.position))
            else:
                out.append(Token("PRON", t.text, "it", t.position))
            continue
        if t.category == "ADJ" and t.meaning[0] == "ordinal" and (i + 1 == len(tokens) or tokens[i + 1].category
                                                                 not in (*NP_WORDS, "ADJ")):
            continue   # "first, pick up the cup": a step, not an ordinal
        if t.category == "NUM" and t.text == "one" and out and (out[-1].category in ("COLOUR", "ADJ", "DET", "MOD")
                                                               or out[-1].category.startswith("VERB_")) \
                and (i + 1 == len(tokens) or tokens[i + 1].category not in NP_WORDS):
            out.append(Token("NOUN", t.text, (None, False), t.position))   # "the red one": a thing
            continue
        out.append(t)
    return out


def _scalar(source: str, where: str, value: Any, word: Any) -> None:
    """A lexicon's word or meaning is a word (text or a number), never a mapping or list (whose Python
    text would otherwise land in semspecs)."""
    if isinstance(value, dict | list | tuple) or value is None:
        shown = "nothing" if value is None else "a mapping" if isinstance(value, dict) else "a list"
        raise SentenceError(f"{source}: {where}: expected a word, got {shown}")


def load_lexicon(extra: str | Path | None = None, shipped: bool = True) -> Lexicon:
    """The shipped English lexicon (its verb classes, then its words), extended by a user's lexicon file
    (``shipped=False``: that file alone)."""
    lexicon = _shipped_lexicon().copy() if shipped else Lexicon()
    if extra is not None:
        path = Path(extra)
        try:
            text = read_input(path)
        except InputError as e:
            raise SentenceError(str(e)) from None
        lexicon.add_yaml(text, str(path))
    return lexicon


@functools.lru_cache(maxsize=1)
def _shipped_lexicon() -> Lexicon:
    """The shipped lexicon, read once (callers get a copy: a lexicon is extended in place)."""
    lexicon = Lexicon()
    folder = resources.files("semplan") / "data" / "lexicon"
    lexicon.add_yaml((folder / "verbs.yaml").read_text(encoding="utf-8"), "verbs.yaml")
    lexicon.add_yaml((folder / "english.yaml").read_text(encoding="utf-8"), "english.yaml")
    lexicon.add_yaml((folder / "home.yaml").read_text(encoding="utf-8"), "home.yaml")
    for phrase in [p for p in lexicon.derived if lexicon.entries[p][0] == "VERB_SAY"]:
        del lexicon.entries[phrase]   # a command says "say"; "I said put ..." is a correction (robust.yaml)
        lexicon.derived.discard(phrase)
    return lexicon
