"""What people say around a request: where no reader reads a sentence, it is split into clauses (at
punctuation, "so", "because", "since", "while", "and" before a new subject, ...) and each clause is told
a request (an imperative, a request frame, a wish, a goal said of the scene's things) or context (a
reason, a feeling, a plan, a time, a state of things said by a person). The requests alone are read
again by the readers, with what the context said dropped and its note ("took 'My father always drinks
from the red mug' as context"); "it", "them" and "there" in a request may mean a thing of the scene
the context named. Context is told by word classes in data (``data/lexicon/discourse.yaml``: subject
pronouns, person, time and event nouns, subordinators, wish verbs) and lemminflect's word classes, not
by sentences; a clause they do not mark as context is a request, read or refused as it is said."""

from __future__ import annotations

import copy
import dataclasses
import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from importlib import resources

from semplan.inputs import load_yaml
from semplan.language.lexicon import Lexicon, SentenceError
from semplan.language.morphology import plurals
from semplan.language.normalise import PUNCTUATION, Word, expand, words_of
from semplan.language.robust import INFLECTED, robust_words
from semplan.semspec.semspec import Semspec

Phrase = tuple[str, ...]
MAX_CLAUSES = 12   # a sentence of more clauses is not split: what the readers said of it stands
MAX_TRIES = 4      # readings of the request tried, a pronoun resolved between two
MAX_WORDS = 160    # words (and marks) of a sentence the layer looks at

PERSON, LISTENER, EXPLETIVE, THING = "person", "listener", "expletive", "thing"
PLACE_WORDS = ("PREP", "ON", "PREP_DIR")
GOAL_WORDS = ("GOES", "HAS", "WANT", "ENSURE", "EXIST")   # a goal said of the scene's things, or a wish
MODALS = ("should", "must", "needs", "need", "ought")       # "the mugs need to be ...": a goal
SEMI_MODALS = ("ought", "supposed", "meant", "got", "gotta", "better", "has", "have", "had", "to", "is", "are")
PRONOUNS = {"it": False, "them": True, "they": True, "this": False, "that": False, "this one": False,
            "that one": False}   # what may name a thing of the context, and whether it is plural


@dataclass(frozen=True)
class DiscourseWords:
    """The word classes that tell context from request (``data/lexicon/discourse.yaml``)."""

    person_pronouns: frozenset[str]
    listener: frozenset[str]
    expletives: frozenset[str]
    possessives: frozenset[str]
    persons: frozenset[str]
    events: frozenset[str]
    time_words: frozenset[str]
    time_nouns: frozenset[str]
    time_heads: tuple[Phrase, ...]
    time_fillers: frozenset[str]
    reasons: tuple[Phrase, ...]
    times: tuple[Phrase, ...]
    purposes: tuple[Phrase, ...]
    joiners: tuple[Phrase, ...]
    interjections: frozenset[str]
    copulas: frozenset[str]
    auxiliaries: frozenset[str]
    wishes: frozenset[str]
    wish_after: frozenset[str]
    rhetorical: tuple[Phrase, ...]
    beneficiaries: tuple[Phrase, ...]
    thing_markers: frozenset[str]
    frames: frozenset[str]
    questions: frozenset[str]
    sequence: frozenset[str]
    referring: frozenset[str]
    greetings: frozenset[str] = frozenset()
    social_verbs: frozenset[str] = frozenset()
    address: frozenset[str] = frozenset()
    speech_verbs: frozenset[str] = frozenset()
    choice_leads: frozenset[str] = frozenset()
    choice_words: frozenset[str] = frozenset()
    choice_verbs: frozenset[str] = frozenset()
    start_leads: frozenset[str] = frozenset()
    start_words: frozenset[str] = frozenset()
    dictated: dict[Phrase, str] = dataclasses.field(default_factory=dict)


def _phrases(items: Sequence[object]) -> tuple[Phrase, ...]:
    return tuple(sorted({tuple(str(p).lower().split()) for p in items}, key=lambda p: -len(p)))


def _words(items: Sequence[object]) -> frozenset[str]:
    return frozenset(str(w).lower() for w in items)


@functools.lru_cache(maxsize=1)
def discourse_words() -> DiscourseWords:
    """The shipped word classes, read once (person nouns with their plurals)."""
    text = (resources.files("semplan") / "data" / "lexicon" / "discourse.yaml").read_text(encoding="utf-8")
    data = load_yaml(text, "discourse.yaml") or {}

    def get(name: str) -> list:
        return list(data.get(name) or [])
    persons = _words(get("persons"))
    events = _words(get("events"))
    return DiscourseWords(
        person_pronouns=_words(get("person-pronouns")), listener=_words(get("listener")),
        expletives=_words(get("expletives")), possessives=_words(get("possessives")),
        persons=persons | {p for w in persons for p in plurals(w)},
        events=events | {p for w in events for p in plurals(w)},
        time_words=_words(get("time-words")),
        time_nouns=(t := _words(get("time-nouns"))) | {p for w in t for p in plurals(w)},
        time_heads=_phrases(get("time-heads")), time_fillers=_words(get("time-fillers")),
        reasons=_phrases(get("reasons")), times=_phrases(get("times")), purposes=_phrases(get("purposes")),
        joiners=_phrases(get("joiners")), interjections=_words(get("interjections")),
        copulas=_words(get("copulas")), auxiliaries=_words(get("auxiliaries")), wishes=_words(get("wishes")),
        wish_after=_words(get("wish-after")), rhetorical=_phrases(get("rhetorical")),
        beneficiaries=_phrases(get("beneficiaries")), thing_markers=_words(get("thing-markers")),
        referring=_words(get("referring")), frames=_words(get("frames")), questions=_words(get("questions")), sequence=_words(get("sequence")),
        greetings=_words(get("greetings")), social_verbs=_words(get("social-verbs")),
        address=(a := _words(get("address"))) | {p for w in a for p in plurals(w)},
        speech_verbs=_words(get("speech-verbs")),
        choice_leads=_words(get("choice-leads")), choice_words=_words(get("choice-words")),
        choice_verbs=_words(get("choice-verbs")),
        start_leads=_words(get("start-leads")), start_words=_words(get("start-words")),
        dictated={tuple(str(k).lower().split()): str(v) for k, v in (data.get("dictated") or {}).items()})


@dataclass(frozen=True)
class Clause:
    """A clause of the sentence, as word indexes: its lead (a joining or subordinating word, from
    ``lo``), its body (from ``body``) to ``hi``; ``context`` when it asks for nothing."""

    lo: int
    body: int
    hi: int
    context: bool = False
    aside: bool = False   # context that holds no request at all (a greeting, an address, filler words)


@dataclass(frozen=True)
class Referent:
    """A thing of the scene a context clause names ("the red mug"), as said."""

    words: tuple[Word, ...]
    plural: bool
    furniture: bool
    place: bool   # named as where something is or happens ("at the dining table")
    kind: str = ""   # its type ("cup")

    @property
    def text(self) -> str:
        return " ".join(w.text for w in self.words)


class _Sentence:
    """A sentence's words with what the lexicon and the word classes say of them."""

    def __init__(self, sentence: str, lexicon: Lexicon, data: DiscourseWords) -> None:
        self.sentence = sentence
        self.lexicon = lexicon
        self.data = data
        self.vocabulary = lexicon._vocabulary()
        typed = words_of(sentence)
        self.dictated: list[str] = []   # the notes of punctuation said aloud
        self.words = self._marks(self._copulas(expand(typed, lexicon.contractions)[0]))
        self.ends = {w.position: w.position + len(w.typed) for w in typed}
        self._first: dict[int, dict[str, tuple[Phrase, ...]]] = {}   # a phrase table by first word
        self._entries: dict[tuple[int, int | None], tuple[int, str | None, object]] = {}

    def _copulas(self, words: list[Word]) -> list[Word]:
        """"the dining table's looking bare", "dinner's at eight": a known word or a person's with "'s"
        before no noun is that word and "is" ("my son's cup" stays a possessive)."""
        out: list[Word] = []
        for i, w in enumerate(words):
            stem = w.text[:-2]
            after = words[i + 1].text if i + 1 < len(words) else ""
            if w.text.endswith("'s") and (stem in self.vocabulary or self.person_word(stem)) and \
                    self.lexicon.entries.get(after, ("",))[0] not in ("NOUN", "COLOUR", "ADJ", "MOD", "NAME"):
                out += [Word(stem, w.typed[:-2], w.position), Word("is", "is", w.position)]
            else:
                out.append(w)
        return out

    def _marks(self, words: list[Word]) -> list[Word]:
        """"put the cup on the tray comma then ...": punctuation said aloud (``dictated``: "comma", "full
        stop", "question mark") is that mark, where it is no word of the lexicon's and ends a phrase (not
        after a determiner, an adjective or a number: "the period" is a word)."""
        table = self.data.dictated
        if not table or not any(w.text in {p[0] for p in table} for w in words):
            return words
        out: list[Word] = []
        i = 0
        while i < len(words):
            said = next((p for p in sorted(table, key=len, reverse=True)
                         if tuple(w.text for w in words[i:i + len(p)]) == p), None)
            before = self.lexicon.entries.get(out[-1].text, ("",))[0] if out else ""
            if said is None or not out or before in ("DET", "COLOUR", "ADJ", "NUM", "MOD") or \
                    out[-1].text in self.data.possessives or \
                    (len(said) == 1 and said[0] in self.lexicon.entries):
                out.append(words[i])
                i += 1
                continue
            mark = table[said]
            if out[-1].text in PUNCTUATION:
                out.pop()
            out.append(Word(mark, mark, words[i].position))
            self.dictated.append(f"read {_quoted(' '.join(w.typed for w in words[i:i + len(said)]))} as "
                                 f"{_quoted(mark)}, punctuation said aloud")
            i += len(said)
        return out

    def said_words(self, words: list[Word]) -> str:
        """The words as typed, one after another."""
        return " ".join(w.typed for w in words)

    def over(self, words: list[Word]) -> _Sentence:
        """The same sentence's reading over other words (a request's, rewritten)."""
        view = copy.copy(self)
        view.words = words
        view._entries = {}
        return view

    def entry(self, i: int, hi: int | None = None) -> tuple[int, str | None, object]:
        """The longest lexicon phrase at word ``i`` (before ``hi``): its length, category and meaning."""
        key = (i, hi)
        found = self._entries.get(key)
        if found is None:
            found = self._entries[key] = _entry(self.lexicon, self.words, i, hi)
        return found

    def category(self, i: int) -> str | None:
        return self.entry(i)[1] if i < len(self.words) else None

    def text(self, i: int) -> str:
        return self.words[i].text if i < len(self.words) else ""

    def at(self, i: int, phrases: tuple[Phrase, ...]) -> Phrase | None:
        """The longest of ``phrases`` said at word ``i`` (the table looked up by the word, not read whole)."""
        if i >= len(self.words):
            return None
        table = self._first.get(id(phrases))
        if table is None:
            grouped: dict[str, list[Phrase]] = {}
            for p in (p for p in phrases if p):   # longest first, as the table is
                grouped.setdefault(p[0], []).append(p)
            table = self._first[id(phrases)] = {k: tuple(v) for k, v in grouped.items()}
        return next((p for p in table.get(self.words[i].text, ())
                     if tuple(w.text for w in self.words[i:i + len(p)]) == p), None)

    def known(self, i: int) -> bool:
        text = self.words[i].text
        return text in self.vocabulary or text.isdigit() or text in PUNCTUATION

    def said(self, lo: int, hi: int) -> str:
        """The words ``lo`` to ``hi`` as typed."""
        start = self.words[lo].position
        end = max(self.ends.get(w.position, w.position + len(w.typed)) for w in self.words[lo:hi])
        return self.sentence[start:end]

    def person_word(self, text: str) -> bool:
        stem = text[:-2] if text.endswith("'s") else text
        return stem in self.data.persons or stem in self.data.events


def _entry(lexicon: Lexicon, words: list[Word], i: int, hi: int | None = None) -> tuple[int, str | None, object]:
    """The longest lexicon phrase at ``words[i]`` (before ``hi``): its length, category and meaning."""
    hi = len(words) if hi is None else hi
    for n in range(min(lexicon.longest, hi - i), 0, -1):
        found = lexicon.entries.get(" ".join(w.text for w in words[i:i + n]))
        if found is not None:
            return n, found[0], found[1]
    return 0, None, None


def _lemmas(word: str) -> dict[str, tuple[str, ...]]:
    return dict(_all_lemmas(word)) if word.isalpha() else {}


@functools.lru_cache(maxsize=4096)
def _all_lemmas(word: str) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """The word's lemmas by word class (lemminflect's tables; loaded only when a sentence needs them)."""
    import lemminflect  # noqa: PLC0415 -- half a second to load: only on a sentence no reader read

    return tuple(lemminflect.getAllLemmas(word).items())


# -- clauses ------------------------------------------------------------------------------------------

def clauses(s: _Sentence) -> list[Clause]:
    """The sentence's clauses (punctuation between them is in none), each told request or context."""
    out: list[Clause] = []
    lo = 0
    for i, w in enumerate(s.words):
        if w.text in PUNCTUATION:
            if i > lo:
                out.append(_clause(s, lo, i))
            lo = i + 1
        elif i > lo and ((_opens(s, i) and not _only_subject(s, lo, i)) or _aside_begins(s, lo, i)):
            out.append(_clause(s, lo, i))
            lo = i
        elif i > lo + 1 and (_asks(s, i) or _goal_begins(s, lo, i)) and _lead(s, lo) is not None and \
                _lead(s, lo) not in s.data.joiners:
            out.append(_clause(s, lo, i))   # "while you're at the table could you ...": the request begins at its frame
            lo = i
    if lo < len(s.words):
        out.append(_clause(s, lo, len(s.words)))
    return out


def _aside_begins(s: _Sentence, lo: int, i: int) -> bool:
    """Where a segment that holds no request begins or ends with no mark between: after a name said
    first, before a filler or an address ("Siri um robot, ..."); at "and" or "but" before words that hold
    no request, after a verb of the robot's ("... please and thank you"); before an address said last,
    after a request's tag ("... would you love", "... please mate")."""
    d = s.data
    text = s.text(i)
    if i == lo + 1 and (text in d.interjections or text in d.address) and not s.known(lo) and \
            not _lemmas(s.text(lo)) and not s.lexicon._corrections(s.text(lo)):
        return True
    if text not in ("and", "but") and text not in d.address:
        return False
    end = next((k for k in range(i, len(s.words)) if s.text(k) in PUNCTUATION), len(s.words))
    if text in ("and", "but") and end > i + 1 and _acts(s, lo, i) and _holds_no_request(s, i + 1, end):
        return True
    return text in d.address and end == i + 1 and i > lo + 1 and \
        (s.text(i - 1) in d.listener or s.text(i - 1) in d.greetings) and _acts(s, lo, i)


def _asks(s: _Sentence, i: int) -> bool:
    """Whether a request's frame begins at word ``i`` ("could you", "can you", "would you", "please"
    before a verb of the robot's)."""
    if s.text(i) in s.data.frames and s.text(i + 1) in s.data.listener:
        return True
    if s.text(i) in s.data.listener and (s.category(i + 1) or "").startswith("VERB_") and \
            s.text(i - 1) not in s.data.listener and _lead(s, i - 1) is None:
        return True   # "after dinner you bring back the mugs": the robot told what to do, after the time
    return s.text(i) == "please" and (s.category(i + 1) or "").startswith("VERB_")


def _goal_begins(s: _Sentence, lo: int, i: int) -> bool:
    """Whether a goal said of the scene's things begins at word ``i``, after a subordinate clause with
    a subject and a verb of its own ("by the time I get back the dining table should be set"): a thing
    of the scene, then a modal or a goal's word."""
    lead = _lead(s, lo)
    body = lo + len(lead) if lead else lo
    if lead is None or lead in s.data.purposes or _subject(s, body, i)[0] is None or i < body + 2:
        return False
    kind, k = _one_subject(s, i, len(s.words))
    return kind == THING and k < len(s.words) and (s.text(k) in MODALS or s.category(k) in GOAL_WORDS)


def _only_subject(s: _Sentence, lo: int, i: int) -> bool:
    """Whether the words ``lo`` to ``i`` are only a subject, joined at ``i`` by "and" to more of it ("my
    sister and I are ...")."""
    lead = _lead(s, lo)
    body = lo + len(lead) if lead else lo
    return s.text(i) == "and" and body < i and _one_subject(s, body, i)[1] == i


def _lead(s: _Sentence, i: int) -> Phrase | None:
    d = s.data
    return s.at(i, d.reasons) or s.at(i, d.times) or s.at(i, d.purposes) or s.at(i, d.joiners)


def _opens(s: _Sentence, i: int) -> bool:
    """Whether a clause begins at word ``i``: a reason's or purpose's word, a time's word or a joining
    word before a new subject (a person, or "it is ..."); "as" only before a person."""
    d = s.data
    lead = _lead(s, i)
    if lead is None:
        return False
    after = i + len(lead)
    kind = _subject(s, after, len(s.words))[0]
    if lead == ("as",):
        return kind == PERSON
    if lead == ("so",) and kind is None and after < len(s.words) and s.entry(after)[0] <= 1 and \
            not (s.category(after) or "").startswith("VERB_") and \
            ("ADJ" in _lemmas(s.text(after)) or s.text(after).endswith("ed")) \
            and not (s.category(after + 1) or "").startswith("VERB_"):
        return False   # "it looks so nice", "it is so cluttered": a degree, no clause
    if s.at(i, d.reasons) or s.at(i, d.purposes):
        return True
    if s.at(i, d.times):
        return kind == PERSON
    return kind in (PERSON, LISTENER) or (kind == EXPLETIVE and s.text(after + 1) in d.copulas)


def _clause(s: _Sentence, lo: int, hi: int) -> Clause:
    lead = _lead(s, lo)
    body = lo + len(lead) if lead else lo
    if _is_context(s, lead, body, hi):
        return Clause(lo, body, hi, True)
    aside = _holds_no_request(s, body, hi)
    return Clause(lo, body, hi, aside, aside)


CONTENT = ("NOUN", "NAME", "COLOUR", "NUM", "PRON", "HERE", "THERE", *GOAL_WORDS)   # what a request is about


def _holds_no_request(s: _Sentence, lo: int, hi: int) -> bool:
    """Whether the segment holds no request: no action verb, thing or place of the lexicon's, no wish,
    no thing the lexicon lacks said as one ("a coffee", "my glasses"), and it is shaped as talk around a
    request: greetings, thanks and fillers alone ("good evening", "cheers"); a social verb's phrase
    ("excuse my english", "thank you", "sorry to bother you"); an address ("young man", "love"); a
    remark on what is said ("how you say"); words no dictionary of English holds ("je voudrais",
    "Alexa"). A segment led by a verb of another kind ("pour me a coffee") is a request."""
    d = s.data
    if hi <= lo or hi - lo > 8:
        return False
    if s.text(lo) in ("how", "what", "as", "like") and hi - lo <= 5 and \
            any(x in d.speech_verbs for i in range(lo, hi) for x in _lemmas(s.text(i)).get("VERB", ())) and \
            not any(s.category(i) in ("NOUN", "NAME", "COLOUR") for i in range(lo, hi)):
        return True   # "how you say", "what do you call it", "as I said": a remark on what is said
    if _any_will_do(s, lo, hi):
        return True
    for i in range(lo, hi):
        category = s.category(i)
        if category is not None and (category.startswith("VERB_") or category in CONTENT) and \
                s.text(i) not in d.greetings:
            return False
    texts = [s.text(i) for i in range(lo, hi) if s.text(i) not in PUNCTUATION]
    if not texts or _wishes(s, lo, hi):
        return False
    lemmas = [_lemmas(w) for w in texts]
    social = [w in d.social_verbs or any(x in d.social_verbs for ls in ls_.values() for x in ls)
              for w, ls_ in zip(texts, lemmas, strict=True)]
    if social[0] and "VERB" in lemmas[0]:
        return True   # "excuse my english", "thank you for the help": said to a person, of no thing to act on
    talk = [w in d.greetings or w in d.interjections or w in d.time_nouns for w in texts]
    adjective = ["ADJ" in ls for ls in lemmas]
    first = next((k for k, a in enumerate(adjective) if not a or talk[k] or social[k]), 0)
    led = talk[first] or social[first]   # "many thanks ...", "oops ...", "apologies ...": led by talk
    if _things_said(s, lo, hi, about=led):
        return False
    if led and not any(w in ("please", "pls", "plz", "kindly") for w in texts[first + 1:]):
        return True   # "bye for now", "many thanks in advance", "apologies for the confusion"
    if (any(talk) and all(t or a for t, a in zip(talk, adjective, strict=True))) or \
            (any(social) and (social[0] or talk[0] or adjective[0] or texts[0] in d.possessives)):
        return True   # "good evening", "cheers", "excuse my english", "sorry to bother you", "thank you"
    head = [w in d.address or w in d.persons for w in texts]
    if head[-1] and all(h or "ADJ" in ls or t for h, ls, t in zip(head, lemmas, talk, strict=True)):
        return True   # "young man", "love", "my dear", "old chap"
    at = [i for i in range(lo, hi) if s.text(i) not in PUNCTUATION]
    if any(ls or s.known(i) for i, ls in zip(at, lemmas, strict=True)):
        return False
    guessed = sum(bool(s.lexicon._corrections(s.text(i))) for i in at)
    return 2 * guessed < len(at)   # words no dictionary holds, most of them near no word of the lexicon's either


ANY = ("any", "whichever", "either")   # "..., any three", "... any cup": which of them does not matter


def _any_will_do(s: _Sentence, lo: int, hi: int) -> bool:
    """"put 3 of the cups on the tray, any 3", "I need a cup on the table. any cup.": after a request, a
    segment that only says any of the things will do (what the request's reading already means)."""
    if s.text(lo) not in ANY or hi - lo > 4 or \
            not any((s.category(i) or "").startswith("VERB_") or s.category(i) in ("WANT", "NOUN") for i in range(lo)):
        return False
    rest = [k for k in range(lo + 1, hi) if s.text(k) not in PUNCTUATION]
    return all(s.category(k) == "NUM" or s.text(k).isdigit() or s.text(k) in ("one", "ones", "of", "them", "will", "do")
               for k in rest)


def _things_said(s: _Sentence, lo: int, hi: int, about: bool = False) -> bool:
    """Whether the words name a thing the lexicon lacks as a thing ("a coffee", "my glasses", "some
    biscuits"): a determiner or possessive, then a noun that is no person, time or address."""
    d = s.data
    for i in range(lo, hi - 1):
        if s.category(i) != "DET" and s.text(i) not in d.possessives and s.text(i) not in d.thing_markers:
            continue
        if about and i > lo and s.text(i - 1) in ("for", "about", "of", "in"):
            continue   # ``about``: what thanks or an apology is for ("sorry about the mess") is no thing asked for
        k = i + 1
        while k < hi and "ADJ" in _lemmas(s.text(k)) and "NOUN" not in _lemmas(s.text(k)):
            k += 1
        if k >= hi:
            continue
        text = s.text(k)
        if s.known(k) or text in d.time_nouns or text in d.address or s.person_word(text) or text in d.greetings:
            continue
        if "NOUN" in _lemmas(text) and "ADJ" not in _lemmas(text) and \
                not any(x in d.social_verbs for ls in _lemmas(text).values() for x in ls):
            return True
    return False


def _subject(s: _Sentence, j: int, hi: int) -> tuple[str | None, int]:
    """What the clause from ``j`` begins with (see ``_one_subject``), subjects joined by "and" taken
    together ("my sister and I": a person; "the red cup and the blue cup": things)."""
    kind, k = _one_subject(s, j, hi)
    while kind in (PERSON, THING) and s.text(k) == "and":
        other, end = _one_subject(s, k + 1, hi)
        if other not in (PERSON, THING):
            break
        kind = PERSON if PERSON in (kind, other) else THING
        k = end
    return kind, k


def _one_subject(s: _Sentence, j: int, hi: int) -> tuple[str | None, int]:
    """What the clause from ``j`` begins with: a person (a pronoun, "my father", "the guests",
    "dinner"), the robot ("you"), an expletive ("it is late", "there are four of us"), a thing (the
    scene's "the dining table", "these mugs", or one it lacks, "my plate"); and where that ends."""
    d = s.data
    if j >= hi:
        return None, j
    text = s.text(j)
    if text in d.person_pronouns:
        return PERSON, j + 1
    if text in d.listener:
        return LISTENER, j + 1
    if s.person_word(text):
        return PERSON, j + 1
    n, category, _ = s.entry(j, hi)
    if category == "NAME":
        return THING, j + n
    if category == "PERSON" and text not in ("me", "us"):   # "the guests", "everyone"
        return PERSON, j + n
    if text in d.possessives or category in ("DET", "NUM"):   # "my father", "the guests", "two friends"
        k = j + max(n, 1)
        while k < hi and (s.category(k) in ("COLOUR", "ADJ", "MOD", "NUM") or s.text(k) in d.thing_markers or
                          (not s.known(k) and set(_lemmas(s.text(k))) == {"ADJ"})):   # "one more guest"
            k += 1
        if k > j + 1 and s.text(k - 1) in ("one", "ones") and s.category(k - 2) in ("COLOUR", "ADJ"):
            return THING, k   # "the red one is fine": a thing said by how it looks
        if k < hi:
            head = s.text(k)
            if s.person_word(head):
                return PERSON, k + 1
            if s.category(k) == "NOUN":
                return THING, k + s.entry(k, hi)[0]
            if (not s.known(k) or text in d.possessives) and "NOUN" in _lemmas(head):
                return THING, k + 1   # "my hands are full": a possessive's noun, whatever else it may be
    if text in d.expletives:
        return EXPLETIVE, j + 1
    return None, j


def _is_context(s: _Sentence, lead: Phrase | None, body: int, hi: int) -> bool:
    """Whether the clause asks for nothing: a reason, a purpose or a time said of people; a person's
    statement that is no wish ("I'm thirsty", "my father always drinks from the red mug"); what the
    robot is told that names none of its actions; a state of things ("the dining table is empty",
    "it's my favourite", "there are four of us"); a rhetorical question; a time alone."""
    d = s.data
    j = body
    while j < hi - 1 and s.text(j) in d.interjections:
        j += 1
    if j >= hi:
        return False
    if lead is not None and lead in d.reasons:
        return True
    if _only_time(s, j, hi):
        return True
    if lead is None and _asked_before(s, j, hi):
        return True
    kind, k = _subject(s, j, hi)
    if lead is not None and lead in d.times:
        return kind == PERSON
    if lead is not None and lead in d.purposes and kind in (PERSON, LISTENER) and not _wishes(s, j, hi):
        return True   # "so we can eat"; a sentence's first "so" may only open it: told as any clause
    asked = s.at(j, d.rhetorical)
    if asked is not None:   # "why is the cup still here?" asks for nothing; "why don't you ..." asks
        after = j + len(asked)
        subject, end = _subject(s, after, hi)   # "how come the cup is ...": the copula after the subject
        return s.text(after) in d.copulas or (subject is not None and s.text(end) in d.copulas)
    if kind == PERSON:
        return not _wishes(s, j, hi) and not _asks_if(s, j, hi)
    if kind == LISTENER:
        return not _acts(s, j, hi) and not _wishes(s, j, hi)
    if kind in (EXPLETIVE, THING) and _addressed(s, k, hi):
        return False   # "the plan is you grab the cup ...": the robot is told what to do
    if kind == EXPLETIVE:   # "there is a cup on the tray" says where a thing is; "there are four of us" does not
        return not (_acts(s, j, hi) or _goal(s, j, hi, exist=False) or _place(s, k, hi))
    if kind == THING and k < hi:   # "the dining table is empty", "the table looks bare"
        said = s.text(k)
        state = _state(s, k, hi)
        if state:   # "the kitchen table needs to be free": how a thing should be, which the request sees to
            return True
        if _goal(s, k, hi) or s.text(k + 1) == "to":
            return False
        if said in d.copulas and s.text(k + 1) in ("supposed", "meant", "to") and \
                any(s.text(x) in GOAL_VERBS for x in range(k + 2, min(hi, k + 4))):
            return False   # "the cup is supposed to go on the tray": where it should be
        if said in d.copulas:   # what follows a copula says how the thing is ("empty"), not what to do
            return True
        return said in d.auxiliaries and not _acts(s, k, hi) or (s.category(k) is None and "VERB" in _lemmas(said))
    return False


def _asks_if(s: _Sentence, lo: int, hi: int) -> bool:
    """"I should be grateful if you would place the cup ...", "I'd be glad if you could ...": a person's
    clause that puts an action of the robot's after "if" or "that" and "you" asks for it."""
    return any(s.text(i) in ("if", "that", "whether") and s.text(i + 1) in s.data.listener and
               _acts(s, i + 2, hi) for i in range(lo, hi - 2))


def _asked_before(s: _Sentence, j: int, hi: int) -> bool:
    """A question before the request that asks it nothing ("which table is the red cup on? go find it",
    "is the tray free? put the cups on it"): a question word of the speaker's, no verb of the robot's,
    its "?" said; or talk about what follows ("let me show you how we do it here: ..."): no thing
    of the scene and no verb of the robot's, before a colon. Its things may be what the request means."""
    end = s.text(hi)
    if end not in ("?", ":") or hi + 1 >= len(s.words):
        return False
    if end == "?" and s.text(j) in s.data.copulas:   # "is the tray empty?": what follows is how it is
        return s.text(j) in s.data.questions
    if _acts(s, j, hi):
        return False
    if end == "?":
        return s.text(j) in s.data.questions
    if s.category(j) is None and "VERB" in _lemmas(s.text(j)) and s.category(j + 1) in ("PRON", "DET", "THERE"):
        return False   # "polish it: ...": an action the robot does not know, asked first, is not talk
    return not _referents(s, j, hi)[0] and not any(s.category(k) in ("NOUN", "NAME") for k in range(j, hi))


def _addressee(s: _Sentence, c: Clause) -> int | None:
    """Where a request clause says "you" before a verb of the robot's, as people tell how a thing is done
    ("you take a cup, you put it on the tray", "then you carry it over"): that word, which asks."""
    j = c.body
    while j < c.hi and (s.text(j) in s.data.interjections or s.text(j) in s.data.sequence):
        j += 1
    if j + 1 < c.hi and s.text(j) in s.data.listener and (s.category(j + 1) or "").startswith("VERB_"):
        return j
    return None


def _state(s: _Sentence, lo: int, hi: int) -> bool:
    """Whether the words from ``lo`` say how a thing should be, not where: a goal's phrase ("needs to be",
    "should be") before an adjective, not a place ("free", "tidy")."""
    n, category, _ = s.entry(lo, hi)
    if category != "GOES" or not s.words[lo + n - 1].text == "be" or lo + n >= hi:
        return False
    k = lo + n
    return s.category(k) not in (*PLACE_WORDS, "HERE", "THERE", "NAME", "DET") and "ADJ" in _lemmas(s.text(k))


def _addressed(s: _Sentence, lo: int, hi: int) -> bool:
    """Whether the words tell the robot an action of its own ("you grab the cup", "you can take it")."""
    return any(s.text(i) in s.data.listener and _acts(s, i + 1, min(hi, i + 4)) for i in range(lo, hi))


def _only_time(s: _Sentence, j: int, hi: int) -> bool:
    spans = _time_spans(s, j, hi)
    return bool(spans) and spans[0][0] == j and sum(b - a for a, b in spans) == hi - j


def _acts(s: _Sentence, lo: int, hi: int) -> bool:
    """Whether the words name an action of the robot's (a verb of the lexicon not said of a person:
    "that is where I sit" names what the speaker does)."""
    i = lo
    while i < hi:
        if s.text(i) in s.data.person_pronouns:
            return False
        n, category, _ = s.entry(i, hi)
        if category is not None and category.startswith("VERB_"):
            return True
        i += max(n, 1)
    return False


def _goal(s: _Sentence, lo: int, hi: int, exist: bool = True) -> bool:
    """Whether the words state a goal or a wish ("goes on", "should be", "needs", "I want"; ``exist``:
    or that a thing is somewhere, "there is")."""
    i = lo
    while i < hi:
        n, category, _ = s.entry(i, hi)
        if (category in GOAL_WORDS and (exist or category != "EXIST")) or s.text(i) in MODALS:
            return True
        i += max(n, 1)
    return False


def _place(s: _Sentence, lo: int, hi: int) -> bool:
    """Whether the words say where a thing of the scene is ("on the kitchen table")."""
    return any(r.place for r in _referents(s, lo, hi)[0])


def _wishes(s: _Sentence, lo: int, hi: int) -> bool:
    """Whether a person's clause asks for something: the lexicon's wishes ("I would like"), or a verb of
    wishing ("my son wants the blue one", "I need a plate"), unless what is wished is a plan of the
    person's own ("I need to cook")."""
    d = s.data
    if _goal(s, lo, hi) and any(s.entry(i, hi)[1] == "WANT" for i in range(lo, hi)):
        return True
    for i in range(lo, hi):
        lemma = _wish_lemma(s.text(i), d.wishes)
        if lemma is None:
            continue
        if lemma in ("like", "love", "use") and (i == lo or s.text(i - 1) not in d.wish_after):
            continue
        if s.text(i + 1) == "to" and not (s.category(i + 2) or "").startswith("VERB_") and \
                s.text(i + 2) not in ("have", "see", "get"):
            return False   # "I need to cook": a plan of the person's own
        return True
    return False


def _wish_lemma(word: str, wishes: frozenset[str]) -> str | None:
    """The verb of wishing ``word`` is a form of ("wants", "needed", "preferred"), by regular endings."""
    if word in wishes:
        return word
    for ending in ("ing", "ed", "es", "s", "d"):
        if word.endswith(ending) and len(word) > len(ending) + 2:
            stem = word[:-len(ending)]
            return next((w for w in (stem, stem + "e", stem[:-1]) if w in wishes), None)
    return None


# -- phrases inside a request ---------------------------------------------------------------------------

def _time_spans(s: _Sentence, lo: int, hi: int) -> list[tuple[int, int]]:
    """The time phrases of the words ("tonight", "for a minute", "this afternoon", "before dinner"),
    each with a word the lexicon does not know (what it reads, "later", stays)."""
    d = s.data
    out: list[tuple[int, int]] = []
    i = lo
    while i < hi:
        end = None
        if s.text(i) in d.time_words:
            end = i + 1
        head = s.at(i, d.time_heads)
        if end is None and head is not None:
            k = i + len(head)
            while k < hi and (s.text(k) in d.time_fillers or s.category(k) == "NUM" or s.text(k).isdigit()):
                k += 1
            if k < hi and (s.text(k) in d.time_nouns or s.text(k) in d.events or s.text(k) in d.time_words):
                end = k + 1
        if end is not None:
            while end < hi and (s.text(end) in d.time_nouns or s.text(end) in d.time_words):
                end += 1   # "tomorrow morning", "tonight later"
            if not all(s.known(k) for k in range(i, end)):
                out.append((i, end))
                i = end
                continue
        i += 1
    return out


def _purpose_spans(s: _Sentence, lo: int, hi: int) -> list[tuple[int, int]]:
    """"... for me to use", "... for the kids to drink from": who will do what with the thing, to the clause's
    end, after a verb of the robot's: no more to do."""
    d = s.data
    for i in range(lo + 1, hi - 2):
        if s.text(i) != "for" or not _acts(s, lo, i):
            continue
        k = i + 1
        who = s.at(k, d.beneficiaries)
        if who is not None:
            k += len(who)
        else:
            if s.text(k) in d.possessives or s.category(k) == "DET":
                k += 1
            if not (k < hi and s.person_word(s.text(k))):
                continue
            k += 1
        if s.text(k) == "to" and k + 1 < hi and "VERB" in _lemmas(s.text(k + 1)):
            return [(i, hi)]
    return []


def _beneficiary_spans(s: _Sentence, lo: int, hi: int) -> list[tuple[int, int]]:
    """"for him", "for us", "for my son", "for the kids": who a thing is for (not "for four": how many)."""
    d = s.data
    out: list[tuple[int, int]] = []
    for i in range(lo, hi - 1):
        if s.text(i) != "for":
            continue
        who = s.at(i + 1, d.beneficiaries)
        if who is not None:
            out.append((i, i + 1 + len(who)))
            continue
        k = i + 1
        if s.text(k) in d.possessives or s.category(k) == "DET":
            k += 1
        if k < hi and s.person_word(s.text(k)) and s.text(k) not in d.events:
            out.append((i, k + 1))
    return out


# -- referents -------------------------------------------------------------------------------------------

def _referents(s: _Sentence, lo: int, hi: int) -> tuple[list[Referent], list[int]]:
    """The things of the scene the words name (a noun phrase of the lexicon's: "the red mug", "the dining
    table"), and where they name a thing the lexicon lacks after a determiner ("the spoon")."""
    out: list[Referent] = []
    unknown: list[int] = []
    furniture = s.lexicon.furniture
    i = lo
    while i < hi:
        start = i
        n, category, meaning = s.entry(i, hi)
        place = i > lo and s.entry(i - 1, hi)[1] in PLACE_WORDS   # "at the dining table": where a thing is
        if category == "DET" or s.text(i) in s.data.possessives:
            i += max(n, 1)
            while i < hi and s.category(i) in ("COLOUR", "ADJ", "MOD", "NUM"):
                i += s.entry(i, hi)[0]
            n, category, meaning = s.entry(i, hi) if i < hi else (0, None, None)
            if i - 1 > start and s.text(i - 1) in ("one", "ones") and s.category(i - 2) in ("COLOUR", "ADJ"):
                out.append(Referent(tuple(s.words[start:i]), s.text(i - 1) == "ones", False, place))
                continue   # "the green one": a thing of the scene said by how it looks
            if i < hi and category is None and not s.known(i) and not s.person_word(s.text(i)) and \
                    s.text(i) not in s.data.time_nouns and "NOUN" in _lemmas(s.text(i)):
                unknown.append(i)
        elif i > lo and s.text(i - 1) in s.data.thing_markers and category is None and not s.known(i) and \
                not s.person_word(s.text(i)) and s.text(i) not in s.data.time_nouns and "NOUN" in _lemmas(s.text(i)):
            unknown.append(i)   # "we are out of napkins", "there are no more spoons"
        if category == "NAME" and isinstance(meaning, tuple):
            kind = str(meaning[0])
            out.append(Referent(tuple(s.words[start:i + n]), False, kind in furniture, place, kind))
        elif category == "NOUN" and isinstance(meaning, tuple) and meaning[0] is not None:
            out.append(Referent(tuple(s.words[start:i + n]), bool(meaning[1]), str(meaning[0]) in furniture, place,
                                str(meaning[0])))
        i += max(n, 1)
    return out, unknown


# -- reading -----------------------------------------------------------------------------------------------

@dataclass
class _Request:
    """The request's words as they are read (the sentence's words, context dropped), and the notes."""

    words: list[Word]
    notes: list[str]


def discourse_readings(sentence: str, lexicon: Lexicon, read: Callable[[str], list[Semspec]], error: SentenceError,
                       people: bool = False) -> list[Semspec]:
    """The readings of ``sentence``'s requests alone (``read`` reads a sentence as the readers do), with
    what was taken as context in their note; none where nothing in it is context. A ``SentenceError``
    where the requests say why they are not read (an unknown content word of theirs, a pronoun that
    may mean two things the context named). ``people``: the scene has people a thing may be for."""
    s = _Sentence(sentence, lexicon, discourse_words())
    if not s.words or len(s.words) > MAX_WORDS:
        return []
    found = clauses(s)
    if len(found) > MAX_CLAUSES:
        return []
    described = {k: d for k, c in enumerate(found) if (d := _description(s, c, found)) is not None}
    found = [dataclasses.replace(c, context=True) if k in described else c for k, c in enumerate(found)]
    described = {id(found[k]): d for k, d in described.items()}
    requests = [c for c in found if not c.context]
    context = [c for c in found if c.context]
    if all(c.context or _a_state(s, c) for c in found) and any(_a_state(s, c) for c in found):
        c = next(c for c in found if _a_state(s, c))
        raise SentenceError(f"{_quoted(s.said(c.body, c.hi))} says how things are, not what to do: say what the robot "
                            f"should do (\"put two cups on the dining table\")", s.sentence, s.words[c.body].position)
    if not requests:
        _only_aside(s, found)
        return []   # context alone asks for nothing: what the readers said stands
    drop: set[int] = set()
    notes: list[str] = list(s.dictated)
    _named_before_it(s, found, error)
    if context:
        said = [s.said(c.body if s.at(c.lo, s.data.joiners) else c.lo, c.hi) for c in context
                if id(c) not in described and not c.aside]
        if said:
            notes.append("took " + " and ".join(_quoted(x) for x in said) + " as context")
        aside = [s.said(c.body if s.at(c.lo, s.data.joiners) else c.lo, c.hi) for c in context
                 if c.aside and id(c) not in described]
        if aside:
            notes.append("set aside " + " and ".join(_quoted(x) for x in aside) + " (holds no request)")
        for c in context:
            drop.update(range(c.lo, c.hi))
    for c in requests:
        you = _addressee(s, c)
        if you is not None:   # "first you put the cups on the tray, then you take ...": "you" asks
            notes.append(f"read {_quoted(s.said(you, you + 2))} as asking to {_quoted(s.text(you + 1))}")
            drop.add(you)
        for a, b in _time_spans(s, c.body, c.hi):
            notes.append(f"took {_quoted(s.said(a, b))} as context (a time)")
            drop.update(range(a, b))
        for a, b in _purpose_spans(s, c.body, c.hi):
            notes.append(f"took {_quoted(s.said(a, b))} as context (what it is for)")
            drop.update(range(a, b))
        if not people:
            for a, b in (span for span in _beneficiary_spans(s, c.body, c.hi) if span[0] not in drop):
                notes.append(f"took {_quoted(s.said(a, b))} as context (the scene has no person it is for)")
                drop.update(range(a, b))
    _wished(s, found)
    kept = _kept(s, found, drop)
    framed = _framed(s, kept, notes)
    if not drop and not s.dictated and framed is kept:
        return []
    kept = framed
    if not kept or all(w.text in PUNCTUATION for w in kept):
        return []
    referents: list[Referent] = []
    unknown: list[int] = []
    for c in context:
        r, u = _referents(s, c.body, c.hi)
        referents += r
        unknown += u
    request = _Request(kept, notes)
    for c in context:
        if id(c) in described:
            _narrow(s, request, c, described[id(c)])
    _referred(s, request, referents, unknown + [k for c in context for k in range(c.body, c.hi) if _unknown_noun(s, k)])
    _party(s, request, context)
    _there(s, request, referents, unknown)
    _place_pronoun(s, request, referents, unknown)
    if _still_unknown(request.words, error):
        raise error   # what reading the request would end in: the readers' refusal of that word stands
    for _ in range(MAX_TRIES):
        text, where = _text(request.words)
        try:
            readings = read(text)
        except SentenceError as e:
            index = _index(where, e.position)
            if index is not None and "refers to nothing named before it" in e.message and \
                    _resolve(s, request, index, referents, unknown):
                continue
            raise _in_sentence(s, e, where, error, drop) from None
        return [_noted(r, request.notes) for r in readings]
    return []


WISH_AS = {"need": "i need", "require": "i need", "want": "i want", "fancy": "i want", "wish": "i want",
           "like": "i would like", "love": "i would like", "prefer": "i would prefer"}   # the lexicon's wish
GOAL_VERBS = ("be", "go", "sit", "stay", "end")   # after a thing's modal: where it should be


def _framed(s: _Sentence, words: list[Word], notes: list[str]) -> list[Word]:
    """The request's wishes and goals said in a frame the lexicon lacks, in one it has, by structure: a
    person's subject, auxiliaries and a verb of wishing before a thing ("we'll want the tray on ...",
    "the guests are going to need two cups ...": "i want ...", "i need ..."); a thing, a modal's
    words and a verb of being somewhere ("the tray ought to be on ...", "the cup is supposed to go
    ..."): "should". The words as they were where no clause is so framed (the same list)."""
    view = s.over(words)
    d = s.data
    out = words
    for start in [0, *(i + 1 for i, w in enumerate(words) if w.text in PUNCTUATION or (w.text,) in d.joiners)]:
        if start >= len(words) or out is not words:
            continue
        kind, k = _one_subject(view, start, len(words))
        if kind is None and view.text(start) == "they":
            kind, k = PERSON, start + 1
        if kind not in (PERSON, THING) or view.category(start) == "WANT":
            continue
        aux = k
        while aux < len(words) and view.text(aux) not in GOAL_VERBS and \
                not (kind == PERSON and _wish_lemma(view.text(aux), d.wishes) in WISH_AS) and \
                (view.text(aux) in d.auxiliaries or view.text(aux) in d.copulas or view.text(aux) in MODALS or
                 view.text(aux) in SEMI_MODALS):
            aux += 1
        if aux >= len(words):
            continue
        verb = view.text(aux)
        if kind == PERSON:
            lemma = _wish_lemma(verb, d.wishes)
            after = view.category(aux + 1)
            if lemma not in WISH_AS or after not in ("DET", "NUM", "COLOUR", "NOUN", "NAME", "ADJ"):
                continue   # "we are going to need to cook": a plan; "we will want it": no thing said
            said = s.said_words(words[start:aux + 1])
            frame = [Word(x, x, words[start].position) for x in WISH_AS[lemma].split()]
            out = words[:start] + frame + words[aux + 1:]
            notes.append(f"read {_quoted(said)} as a wish, {_quoted(WISH_AS[lemma])}")
        elif verb in GOAL_VERBS and any(view.text(x) in SEMI_MODALS for x in range(k, aux)):
            said = s.said_words(words[k:aux])
            out = words[:k] + [Word("should", "should", words[k].position)] + words[aux:]
            notes.append(f"read {_quoted(said)} as 'should', where the thing is to be")
    return out


LINKING = ("look", "seem", "appear", "feel", "get", "remain", "stay")   # verbs (lemmas) that say how a thing is


def _a_state(s: _Sentence, c: Clause) -> bool:
    """"the dining table looks empty", "the tray is bare": a clause that only says how a thing of the scene
    is (its subject, a copula or a linking verb, adverbs, an adjective to the end): a lack it may imply
    is not guessed into a command."""
    kind, k = _one_subject(s, c.body, c.hi)
    things, unknown = _referents(s, c.body, k)
    if kind != THING or not things or unknown or k >= c.hi - 1:
        return False
    verb = s.text(k)
    if verb not in s.data.copulas and not any(x in LINKING for x in _lemmas(verb).get("VERB", ())):
        return False
    rest = [s.text(i) for i in range(k + 1, c.hi)]
    return bool(rest) and all("ADJ" in _lemmas(w) or "ADV" in _lemmas(w) for w in rest) and "ADJ" in _lemmas(rest[-1])


def _only_aside(s: _Sentence, found: list[Clause]) -> None:
    """"good evening": where every segment holds no request and some were set aside, the refusal names
    those words (what the readers said of a word in them would name no reason)."""
    aside = [c for c in found if c.aside]
    if aside and all(c.aside or c.context for c in found):
        said = " and ".join(_quoted(s.said(c.body, c.hi)) for c in aside)
        verb = "holds" if len(aside) == 1 else "hold"
        raise SentenceError(f"{said} {verb} no request: say what the robot should do", s.sentence,
                            s.words[aside[0].body].position)


def _still_unknown(words: list[Word], error: SentenceError) -> bool:
    """Whether the readers' refusal names an unknown word the request keeps as it was said: reading the
    request would stop at that same word (the refusal shown is theirs, as the word was not context),
    so it is not read again."""
    if not error.message.startswith("unknown word") or error.position is None:
        return False
    word = next((w for w in words if w.position == error.position), None)
    return word is not None and _unread(word.text)


@functools.lru_cache(maxsize=1024)
def _unread(word: str) -> bool:
    """Whether no reader reads ``word`` whatever is said around it: a bare word (no ending whose lemma a
    reader may know: "s", "ed", "ing", "ly") that none of the robust reader's word tables holds."""
    return word.isalpha() and not word.endswith(INFLECTED) and word not in _robust_vocabulary()


@functools.lru_cache(maxsize=1)
def _robust_vocabulary() -> frozenset[str]:
    """Every word the robust reader's tables name (what it may skip or rewrite)."""
    out: set[str] = set()

    def add(item: object) -> None:
        if isinstance(item, str):
            out.update(item.split())
        elif isinstance(item, dict):
            for k, v in item.items():
                add(k)
                add(v)
        elif isinstance(item, tuple | frozenset | list | set):
            for x in item:
                add(x)
    data = robust_words()
    for f in fields(data):
        add(getattr(data, f.name))
    return frozenset(out)


FRAGMENT = ("DET", "COLOUR", "ADJ", "MOD", "NUM", "NOUN", "NAME", "OF")   # what a thing said alone is made of
REFERS = ("PRON", "THERE", "HERE")   # a request's word that may name the thing said before it


def fragment_noted(sentence: str, lexicon: Lexicon, readings: list[Semspec]) -> list[Semspec]:
    """"the tray. go to the dining table.": a thing said alone before a request that does not refer to it
    (no "it", "there") is not part of what the readers read; their readings say it was dropped."""
    if not readings or not any(mark in sentence for mark in PUNCTUATION):
        return readings
    try:
        tokens = lexicon.read(sentence).tokens
    except SentenceError:
        return readings
    verb = next((k for k, t in enumerate(tokens) if t.category.startswith("VERB_")), None)
    end = max((k for k, t in enumerate(tokens[:verb]) if t.category == "AND"), default=None) if verb else None
    if not end or tokens[end].text not in PUNCTUATION or \
            any(t.category not in (*FRAGMENT, "AND") for t in tokens[:end]):
        return readings
    things = {t.text for t in tokens[:end] if t.category == "NAME" or
              (t.category == "NOUN" and isinstance(t.meaning, tuple) and t.meaning[0] is not None)}
    rest = tokens[end + 1:]
    if not things or any(t.category in REFERS for t in rest) or things & {t.text for t in rest}:
        return readings   # "first thing, ...", "... it ...", "the yellow cup, put the yellow cup ...": not dropped
    said = sentence[tokens[0].position:tokens[end].position].strip()
    if any(said in str(r.get("note") or "") for r in readings):
        return readings
    note = f"dropped {_quoted(said)}, a thing said alone before the request (say what to do with it)"
    return [_noted(r, [note]) for r in readings]


def _quoted(text: str) -> str:
    """Words as the notes quote them ('...', whatever they hold)."""
    return f"'{text}'"


def _named_before_it(s: _Sentence, found: list[Clause], error: SentenceError) -> None:
    """"I need a plate, bring it over": where the readers found a pronoun that refers to nothing and a
    clause before it names a thing the lexicon lacks ("a plate"), that thing is what the refusal names."""
    if "refers to nothing named before it" not in error.message or error.position is None:
        return
    for c in found:
        for i in _referents(s, c.body, c.hi)[1]:
            if s.words[i].position < error.position:
                w = s.words[i]
                raise SentenceError(s.lexicon.unknown_words([w], 0), s.sentence, w.position)


def _wished(s: _Sentence, found: list[Clause]) -> None:
    """"my neighbour wants the kettle, ...": a person's wish for a thing the lexicon lacks is refused naming
    that thing (what the scene lacks), not the words around it."""
    for c in found:
        if c.context or _subject(s, c.body, c.hi)[0] != PERSON or not _wishes(s, c.body, c.hi):
            continue
        unknown = _referents(s, c.body, c.hi)[1]
        if unknown:
            w = s.words[unknown[0]]
            raise SentenceError(s.lexicon.unknown_words([w], 0), s.sentence, w.position)


def _kept(s: _Sentence, found: list[Clause], drop: set[int]) -> list[Word]:
    """The words not dropped; a request's leading joining word ("so", "and") goes with the context
    before it, and a punctuation mark is kept only between two words kept."""
    words = s.words
    lead_of: set[int] = set()
    previous_context = False
    for c in found:
        if c.context:
            previous_context = True
            continue
        if previous_context:
            joiner = s.at(c.lo, s.data.joiners)
            if joiner is not None and c.lo + len(joiner) < c.hi:
                lead_of.update(range(c.lo, c.lo + len(joiner)))
        previous_context = False
    out: list[Word] = []
    for i, w in enumerate(words):
        if i in drop or i in lead_of:
            continue
        if w.text in PUNCTUATION and (not out or out[-1].text in PUNCTUATION):
            continue
        out.append(w)
    while out and out[-1].text in PUNCTUATION and out[-1].text == ",":
        out.pop()
    return out


DESCRIBED = ("it", "they", "this", "that", "these", "those")   # what a clause describing the request's thing begins with


def _description(s: _Sentence, c: Clause, found: list[Clause]) -> list[Word] | None:
    """"..., it is red", "..., it's the blue one", "..., they are the green ones": a clause after a
    request that only says how its thing looks (a pronoun, a copula, colours or adjectives of the
    lexicon's, "one" at most): those words, which say which thing the request means."""
    if not any(r.hi <= c.lo and not (r.context or _describes(s, r)) for r in found):
        return None   # after a request
    described = _describes(s, c)
    return described if described is not None else _choice(s, c)


def _choice(s: _Sentence, c: Clause) -> list[Word] | None:
    """"..., any cup", "..., any red one", "whichever you like", "it doesn't matter which": a clause after a
    request that only says which of its things will do: any of them (no words), or any that look so (its
    colours and adjectives). A noun in it is one the request named ("any plate" after "a cup" is not)."""
    d = s.data
    at = [i for i in range(c.body, c.hi) if s.text(i) not in PUNCTUATION]
    texts = {s.text(i) for i in at}
    if not at or len(at) > 8 or not (texts & d.choice_leads or ("which" in texts and texts & d.choice_verbs)):
        return None
    named = [s.entry(k)[2] for k in range(c.lo) if s.category(k) == "NOUN"]
    kinds: list[Word] = []
    for i in at:
        text, category = s.text(i), s.category(i)
        if category in ("COLOUR", "ADJ") and s.entry(i)[0] == 1:
            kinds.append(s.words[i])
        elif not (text in d.choice_leads or text in d.choice_words or category == "NUM" or text.isdigit() or
                  (category == "NOUN" and s.entry(i)[2] in named)):
            return None
    return kinds


def start_signal(sentence: str, lexicon: Lexicon) -> tuple[str, str] | None:
    """"Hey. Tray. Other table. Go.": a last segment of start words ("go", "now", "go ahead") after a chain
    of fragments that name a thing and hold no verb is the signal to start, not a step of its own: the
    text before it, and the note that says so. None where the sentence is not so."""
    words = words_of(sentence)
    if not words:
        return None
    end = len(words) - (words[-1].text in PUNCTUATION)
    mark = max((k for k in range(end) if words[k].text in PUNCTUATION), default=None)
    if mark is None or mark == 0:   # the word classes are read only where a segment ends before the last
        return None
    d = discourse_words()
    if not any(w.text in d.start_leads for w in words[-3:]) or \
            not all(w.text in d.start_leads or w.text in d.start_words for w in words[mark + 1:end]):
        return None
    s = _Sentence(sentence[:words[mark].position], lexicon, d)
    categories = [s.category(i) for i in range(len(s.words))]
    if any((c or "").startswith("VERB_") or c in ("WANT", "ENSURE") for c in categories) or \
            not any(c in ("NOUN", "NAME") for c in categories):
        return None
    said = sentence[words[mark + 1].position:words[end - 1].position + len(words[end - 1].typed)]
    return sentence[:words[mark].position], f"read {_quoted(said)} as the signal to start, not a step of its own"


def choice_said(sentence: str) -> bool:
    """Whether a word that may say which thing will do ("any", "whichever") follows a mark: where the
    readers would read "..., any cup" as a second thing, the discourse layer reads the sentence first."""
    words = words_of(sentence)
    mark = next((k for k, w in enumerate(words) if w.text in PUNCTUATION), None)
    if mark is None:   # the word classes (and lemminflect, for their plurals) are read only past a mark
        return False
    d = discourse_words()
    return any(w.text in d.choice_leads or w.text in d.choice_verbs for w in words[mark + 1:])


def _describes(s: _Sentence, c: Clause) -> list[Word] | None:
    """The colours and adjectives of a clause that only says how a thing looks ("it is red")."""
    j = c.body
    if s.text(j) not in DESCRIBED:
        return None
    k = j + 1 + (s.text(j + 1) in ("one", "ones"))   # "this one is red"
    if s.text(k) not in s.data.copulas:
        return None
    k += 1
    if s.category(k) == "DET" and s.entry(k)[0] == 1:
        k += 1
    start = k
    while k < c.hi and s.category(k) in ("COLOUR", "ADJ") and s.entry(k)[0] == 1:
        k += 1
    if k < c.hi and s.text(k) in ("one", "ones"):
        k += 1
    return list(s.words[start:k]) if k == c.hi and k > start and s.category(start) in ("COLOUR", "ADJ") else None


def _narrow(s: _Sentence, request: _Request, c: Clause, description: list[Word]) -> None:
    """The request's one thing that is moved (a noun phrase that is not furniture) said with the
    description's words ("put the cup on the tray, it is red": "put the red cup on the tray"); where
    the request names no such thing, or several, or one said with a word of the same kind, the clause
    stays context, as said."""
    words = request.words
    view = s.over(words)
    kinds = [w for w in description if s.lexicon.entries.get(w.text, ("",))[0] in ("COLOUR", "ADJ")]
    heads = []
    for k in range(len(words)):   # the things the request's verbs act on (not where they go, come from, or with what)
        n, category, meaning = view.entry(k)
        if category == "NOUN" and isinstance(meaning, tuple) and str(meaning[0]) not in s.lexicon.furniture:
            lead = k
            while lead > 0 and view.category(lead - 1) in ("COLOUR", "ADJ", "MOD", "NUM", "DET", "OF"):
                lead -= 1
            if lead == 0 or view.category(lead - 1) not in (*PLACE_WORDS, "FROM", "INSTR", "WITH"):
                heads.append(k)
    said = s.said(c.body, c.hi)
    if not description:
        request.notes.append(f"read {_quoted(said)} as saying which does not matter")
        return
    if len(heads) != 1:
        request.notes.append(f"took {_quoted(said)} as context")
        return
    head = heads[0]
    start = head
    while start > 0 and view.category(start - 1) in ("COLOUR", "ADJ", "MOD", "NUM"):
        start -= 1
    own = {view.category(k): view.text(k) for k in range(start, head)}
    for w in kinds:
        category = s.lexicon.entries.get(w.text, ("",))[0]
        if category in own and own[category] != w.text:   # "put the red cup ..., it is blue"
            raise SentenceError(f"{said!r} says the {own[category]} {words[head].text} is {w.text}: say which one",
                                s.sentence, w.position)
    kinds = [w for w in kinds if w.text not in own.values()]
    at = words[head].position
    request.words = words[:head] + [Word(w.text, w.text, at) for w in kinds] + words[head:]
    phrase = " ".join(w.text for w in request.words[start:head + len(kinds) + 1])
    request.notes.append(f"read {_quoted(said)} as saying which: {_quoted(phrase)}")


def _referred(s: _Sentence, request: _Request, referents: list[Referent], unknown: list[int]) -> None:
    """"we are out of napkins, so bring one over": a request that names its thing only by referring to one
    said before ("one", "it", "some") and names no thing of its own before that word refers to the
    context's; where the context named a thing the lexicon lacks, that is what the refusal names. "One"
    of the one kind of thing the context named is one of that kind ("we are low on cups, bring one")."""
    words = request.words
    view = s.over(words)
    at = next((i for i in range(len(words)) if _referring(view, i)), None)
    if at is None or any(view.category(k) in ("NOUN", "NAME") for k in range(at)):
        return
    if unknown and not any(not r.furniture for r in referents):   # no thing the scene has it may be
        w = s.words[min(unknown)]
        raise SentenceError(s.lexicon.unknown_words([w], 0), s.sentence, w.position)
    if words[at].text != "one":
        return
    kinds = list(dict.fromkeys(r.kind for r in referents if not r.furniture and r.kind))
    if len(kinds) == 1 and s.lexicon.entries.get(kinds[0], ("",))[0] == "NOUN":
        pos = words[at].position
        request.words = words[:at] + [Word("a", "a", pos), Word(kinds[0], kinds[0], pos)] + words[at + 1:]
        request.notes.append(f"read 'one' as {_quoted('a ' + kinds[0])}, of the kind named in the context")


def _unknown_noun(s: _Sentence, k: int) -> bool:
    """Whether word ``k`` may be a thing the lexicon lacks ("kettle: bring one over")."""
    text = s.text(k)
    d = s.data
    if text in d.person_pronouns or text in d.listener or text in d.expletives or text in d.possessives:
        return False
    return not s.known(k) and not s.person_word(text) and text not in s.data.time_nouns and \
        text not in s.data.time_words and set(_lemmas(text)) == {"NOUN"}


def _referring(s: _Sentence, i: int) -> bool:
    """Whether word ``i`` names a thing only as one said before: a referring word on its own ("bring one
    over"), not a count or a determiner of a noun ("one cup", "one of the cups", "the red one")."""
    if s.text(i) not in s.data.referring or (i > 0 and f"{s.text(i - 1)} {s.text(i)}" in PRONOUNS):
        return False   # "that one": a pronoun the readers resolve
    before = s.category(i - 1) if i > 0 else None
    after = s.category(i + 1)
    return before not in ("DET", "COLOUR", "ADJ", "MOD", "NUM") and \
        after not in ("NOUN", "NAME", "COLOUR", "ADJ", "MOD", "OF", "NUM") and s.text(i + 1) != "of" and \
        (i + 1 >= len(s.words) or s.known(i + 1))   # "some biscuits": a noun the lexicon lacks is its own


def _there(s: _Sentence, request: _Request, referents: list[Referent], unknown: list[int]) -> None:
    """"there" in a request that names no place before it is the place the context named ("I'll be at
    the dining table, put a cup there"), and so is "over" said with no place ("..., take it over")."""
    words = request.words
    for i, w in enumerate(words):
        after = _entry(s.lexicon, words, i + 1)[1] if i + 1 < len(words) else None
        if w.text == "over" and i > 0 and after not in (*PLACE_WORDS, "THERE", "HERE") and \
                _entry(s.lexicon, words, i)[0] == 1 and not _names_place(s.lexicon, words, i):
            chosen = _one([r for r in referents if r.place] or [r for r in referents if r.furniture])
            if chosen is not None and not unknown:   # "he sits at the dining table, take it over": over there
                request.words = words[:i + 1] + [Word("to", "to", w.position)] + \
                    [Word(x.text, x.text, w.position) for x in chosen.words] + words[i + 1:]
                request.notes.append(f"read 'over' as {_quoted('over to ' + chosen.text)}, named in the context")
            return
        if w.text != "there" or (i + 1 < len(words) and words[i + 1].text in s.data.copulas):
            continue
        preposition = i > 0 and _entry(s.lexicon, words, i - 1)[1] in PLACE_WORDS   # "in there", "on there"
        if _names_place(s.lexicon, words, i - preposition):
            return   # the request names its own place before: "there" is that one
        places = [r for r in referents if r.place] or [r for r in referents if r.furniture] or referents
        chosen = _one(places)
        if chosen is None or unknown:
            return
        start = i - 1 if i > 0 and words[i - 1].text == "right" else i   # "right there": to it
        to = [] if preposition and start == i else [Word("to", "to", w.position)]
        request.words = words[:start] + to + [Word(x.text, x.text, w.position) for x in chosen.words] + words[i + 1:]
        request.notes.append(f"read {_quoted(w.typed)} as {_quoted(chosen.text)}, named in the context")
        return


def _party(s: _Sentence, request: _Request, context: list[Clause]) -> None:
    """"set the table, there are four of us": how many people the context says there are is whom a table
    set with no count of its own is set for ("for 4")."""
    counts = [n for c in context for n in _people_counted(s, c.body, c.hi)]
    if len(set(counts)) != 1:
        return
    words = request.words
    view = s.over(words)
    verb = next((i for i in range(len(words)) if view.category(i) == "VERB_SET"), None)
    if verb is None or any(view.text(i) == "for" and view.category(i + 1) == "NUM" for i in range(len(words))):
        return
    end = verb + view.entry(verb)[0]
    while end < len(words) and view.category(end) in ("DET", "NAME", "NOUN", "COLOUR", "ADJ"):
        end += view.entry(end)[0]
    at = words[end - 1].position
    request.words = words[:end] + [Word("for", "for", at), Word(str(counts[0]), str(counts[0]), at)] + words[end:]
    request.notes.append(f"read the table as set for {counts[0]}, the people the context counts")


def _people_counted(s: _Sentence, lo: int, hi: int) -> list[int]:
    """The numbers of people the words count ("four of us", "three guests", "we are six")."""
    out: list[int] = []
    for i in range(lo, hi):
        n, category, meaning = s.entry(i, hi)
        if category != "NUM" or not isinstance(meaning, int):
            continue
        after = s.text(i + n)
        if (after == "of" and s.text(i + n + 1) in ("us", "them")) or s.person_word(after) or \
                (i > lo and s.text(i - 1) in s.data.copulas and s.text(lo) in ("we", "they") and i + n >= hi):
            out.append(meaning)
    return out


def _names_place(lexicon: Lexicon, words: list[Word], end: int) -> bool:
    """Whether the words before ``end`` say where to ("to the table"; the "to" of "need to be" is no place)."""
    k = 0
    while k < end:
        n, category, _ = _entry(lexicon, words, k, end)
        if category in PLACE_WORDS:
            return True
        k += max(n, 1)
    return False


def _place_pronoun(s: _Sentence, request: _Request, referents: list[Referent], unknown: list[int]) -> None:
    """"the tray is free now, put the cups on it": a pronoun as the place, where the request names before it
    only what its own verb moves, is the one thing the context named (what is moved is not its own place)."""
    words = request.words
    for i in range(1, len(words)):
        if words[i].text not in ("it", "them") or _entry(s.lexicon, words, i - 1)[1] not in PLACE_WORDS:
            continue
        verbs = [k for k in range(i) if (_entry(s.lexicon, words, k)[1] or "").startswith("VERB_")]
        named = _referents(s.over(words), 0, i)[0]
        if not verbs or any(r.place or words.index(r.words[0]) < verbs[-1] for r in named):
            return   # "take the tray to the table and put the cup on it": the readers' own
        chosen = _one([r for r in referents if r.plural == (words[i].text == "them")])
        if chosen is None or unknown:
            return
        request.words = words[:i] + [Word(x.text, x.text, words[i].position) for x in chosen.words] + words[i + 1:]
        request.notes.append(f"read {_quoted(words[i].typed)} as {_quoted(chosen.text)}, named in the context")
        return


def _one(referents: list[Referent]) -> Referent | None:
    """The one thing the referents name (the same words said twice are one), or None."""
    texts = list(dict.fromkeys(r.text for r in referents))
    return next(r for r in referents if r.text == texts[0]) if len(texts) == 1 else None


def _resolve(s: _Sentence, request: _Request, index: int, referents: list[Referent], unknown: list[int]) -> bool:
    """Put in place of the pronoun at ``index`` (which the readers found refers to nothing) the thing of
    the scene the context named, of its number and not furniture where it is what is moved; a
    ``SentenceError`` where the context named a thing the lexicon lacks or two things it may mean."""
    words = request.words
    pronoun = words[index].text
    if index + 1 < len(words) and f"{pronoun} {words[index + 1].text}" in PRONOUNS:
        pronoun, width = f"{pronoun} {words[index + 1].text}", 2
    else:
        width = 1
    if pronoun not in PRONOUNS:
        return False
    if unknown:   # "the spoon is on the tray, bring it here": it may be what semplan does not know
        w = s.words[unknown[0]]
        raise SentenceError(s.lexicon.unknown_words([w], 0), s.sentence, w.position)
    plural = PRONOUNS[pronoun]
    verb = next((_entry(s.lexicon, words, k)[1] for k in range(index - 1, -1, -1)
                 if (_entry(s.lexicon, words, k)[1] or "").startswith("VERB_")), None)
    furniture = verb in ("VERB_SET", "VERB_GO")   # "set it", "go to it": a table; what is moved is never one
    fits = [r for r in referents if r.plural == plural and r.furniture == furniture]
    ones = list({r.text: r for r in referents if not r.plural and not r.furniture}.values())
    if plural and not fits and len(ones) > 1:   # "the red cup and the blue cup are dirty, put them ...": both
        joined = [w for r in ones for w in (Word("and", "and", 0), *r.words)][1:]
        fits = [Referent(tuple(joined), True, False, False)]
    if not fits:
        return False
    chosen = _one(fits)
    if chosen is None:
        named = list(dict.fromkeys(r.text for r in fits))
        raise SentenceError(f"{pronoun!r} may mean {' or '.join(repr(n) for n in named)}, all named before the "
                            f"request: say which", s.sentence, words[index].position)
    at = words[index].position
    request.words = words[:index] + [Word(x.text, x.text, at) for x in chosen.words] + words[index + width:]
    said = words[index].typed if width == 1 else pronoun
    request.notes.append(f"read {_quoted(said)} as {_quoted(chosen.text)}, named in the context")
    return True


def _text(words: list[Word]) -> tuple[str, list[tuple[int, int]]]:
    """The words as a sentence (as typed where a word is as typed, so a name keeps its capital), and for
    each word where it starts there and in the sentence as typed."""
    parts: list[str] = []
    where: list[tuple[int, int]] = []
    pos = 0
    for w in words:
        part = w.typed if w.typed.lower() == w.text else w.text
        where.append((pos, w.position))
        parts.append(part)
        pos += len(part) + 1
    return " ".join(parts), where


def _index(where: list[tuple[int, int]], position: int | None) -> int | None:
    if position is None:
        return None
    return max((i for i, (at, _) in enumerate(where) if at <= position), default=None)


def _in_sentence(s: _Sentence, e: SentenceError, where: list[tuple[int, int]], error: SentenceError,
                 drop: set[int]) -> SentenceError:
    """The error to show: the request's, pointing into the sentence as typed, where the readers' own
    error was at a word taken as context; else theirs."""
    dropped = {s.words[i].position for i in drop}
    if error.position is not None and error.position not in dropped:
        return error
    index = _index(where, e.position)
    return SentenceError(e.message, s.sentence, where[index][1] if index is not None else None)


def _noted(semspec: Semspec, notes: list[str]) -> Semspec:
    """The semspec with the layer's notes before the readers' own."""
    before = semspec.get("note")
    return semspec.set("note", "; ".join([*notes, *([str(before)] if before else [])]))


__all__ = ["MAX_CLAUSES", "MAX_TRIES", "Clause", "DiscourseWords", "choice_said", "clauses", "discourse_readings",
           "discourse_words", "fragment_noted", "start_signal"]
