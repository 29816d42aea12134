"""The robust reader: where the strict grammar finds no reading, the sentence's words are rewritten by
frames that carry no action meaning (request frames, hedges, conditions of politeness, clefts, a
self-correction said after the phrase it takes back, texting digits) and read again by the same lexicon,
grammar and semantics, so a robust reading means what a strict one would. A content word the lexicon
does not know (a noun, verb, adjective or colour) is never skipped: it stays a refusal naming the word.
The words it may skip are data (``data/lexicon/robust.yaml``)."""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace
from importlib import resources

from semplan.inputs import load_yaml
from semplan.language.lexicon import Lexicon, Reading, SentenceError, Token, no_pointing
from semplan.language.normalise import PUNCTUATION, Word, expand, words_of
from semplan.semspec.semspec import Semspec

Phrase = tuple[str, ...]
CONTENT = ("NOUN", "NAME", "COLOUR", "ADJ", "MOD", "NUM", "PERSON", "PART")   # what a dropped frame never holds
MAX_REPAIRS = 12   # unknown words repaired (a lemma, a bare adverb) before the reader gives up
MAX_WORDS = 160    # words (and marks) of a sentence the robust reader rewrites: its passes stay cheap


@dataclass(frozen=True)
class RobustWords:
    """What the robust reader may skip or rewrite, as word tuples (longest phrases first)."""

    fillers: tuple[Phrase, ...]
    tails: tuple[Phrase, ...]
    function_words: frozenset[str]
    frame_verbs: frozenset[str]
    subordinators: tuple[Phrase, ...]
    auxiliaries: frozenset[str]
    particles: frozenset[str]
    synonyms: dict[str, str]
    digits: dict[str, str]
    corrections: tuple[Phrase, ...]
    clefts: tuple[Phrase, ...]
    modals: tuple[Phrase, ...]
    questions: dict[Phrase, str]
    closeness: tuple[Phrase, ...]
    openers: tuple[Phrase, ...]
    asides: frozenset[str]
    infinitives: tuple[Phrase, ...]
    repeats: tuple[Phrase, ...]
    reasons: tuple[Phrase, ...]
    sequels: tuple[Phrase, ...]
    markers: tuple[Phrase, ...]
    subjects: tuple[Phrase, ...]
    evaluations: dict[str, tuple[Phrase, ...]]
    listener: dict[str, tuple[Phrase, ...]]
    seemings: tuple[Phrase, ...]
    holding: dict[str, tuple[Phrase, ...]]
    summaries: dict[str, tuple[Phrase, ...]]
    negations: dict[str, tuple[Phrase, ...]]


def _phrases(items: Iterable[object]) -> tuple[Phrase, ...]:
    return tuple(sorted({tuple(str(p).lower().split()) for p in items}, key=lambda p: -len(p)))


@functools.lru_cache(maxsize=1)
def robust_words() -> RobustWords:
    """The shipped robust reader's words (``data/lexicon/robust.yaml``), read once."""
    text = (resources.files("semplan") / "data" / "lexicon" / "robust.yaml").read_text(encoding="utf-8")
    data = load_yaml(text, "robust.yaml") or {}
    return RobustWords(
        fillers=_phrases(data.get("fillers") or []), tails=_phrases(data.get("tails") or []),
        function_words=frozenset(str(w) for w in data.get("function-words") or []),
        frame_verbs=frozenset(str(w) for w in data.get("frame-verbs") or []),
        subordinators=_phrases(data.get("subordinators") or []),
        auxiliaries=frozenset(str(w) for w in data.get("auxiliaries") or []),
        particles=frozenset(str(w) for w in data.get("particles") or []),
        synonyms={str(k): str(v) for k, v in (data.get("synonyms") or {}).items()},
        digits={str(k): str(v) for k, v in (data.get("digits") or {}).items()},
        corrections=_phrases(data.get("corrections") or []), clefts=_phrases(data.get("clefts") or []),
        modals=_phrases(data.get("modals") or []),
        questions={tuple(str(k).split()): str(v) for k, v in (data.get("questions") or {}).items()},
        closeness=_phrases(data.get("closeness") or []),
        openers=_phrases(data.get("openers") or []),
        asides=frozenset(str(w) for w in data.get("asides") or []),
        infinitives=_phrases(data.get("infinitives") or []), repeats=_phrases(data.get("repeats") or []),
        reasons=_phrases(data.get("reasons") or []), sequels=_phrases(data.get("sequels") or []),
        markers=_phrases(data.get("markers") or []), subjects=_phrases(data.get("subjects") or []),
        evaluations={str(k): _phrases(v or []) for k, v in (data.get("evaluations") or {}).items()},
        listener={str(k): _phrases(v or []) for k, v in (data.get("listener") or {}).items()},
        seemings=_phrases(f"{m} {v} {a}" for m in (data.get("seemings") or {}).get("modals") or []
                          for v in (data.get("seemings") or {}).get("verbs") or []
                          for a in (data.get("seemings") or {}).get("adjectives") or []),
        holding={str(k): _phrases(v or []) for k, v in (data.get("holding") or {}).items()},
        summaries={str(k): _phrases(v or []) for k, v in (data.get("summaries") or {}).items()},
        negations={str(k): _phrases(v or []) for k, v in (data.get("negations") or {}).items()})


@dataclass
class Draft:
    """The sentence's words as the robust reader rewrites them, with what it did ("skipped 'I was hoping
    you could'")."""

    words: list[Word]
    notes: list[str]


def _at(words: list[Word], i: int, phrase: Phrase) -> bool:
    return tuple(w.text for w in words[i:i + len(phrase)]) == phrase


@functools.lru_cache(maxsize=256)
def _by_first_word(phrases: tuple[Phrase, ...]) -> tuple[dict[str, tuple[Phrase, ...]], tuple[Phrase, ...]]:
    """A phrase table indexed by its phrases' first words (each word's phrases in the table's order), and
    its empty phrases: a match at a word looks only at the phrases that begin with it."""
    index: dict[str, list[Phrase]] = {}
    for p in phrases:
        if p:
            index.setdefault(p[0], []).append(p)
    return {w: tuple(ps) for w, ps in index.items()}, tuple(p for p in phrases if not p)


def _match(words: list[Word], i: int, phrases: tuple[Phrase, ...]) -> Phrase | None:
    """The table's first phrase said at word ``i`` (None: none is)."""
    index, empty = _by_first_word(phrases)
    if empty or i < 0:   # an empty phrase matches anywhere (the table's order decides); a slice from the end
        return next((p for p in phrases if _at(words, i, p)), None)
    if i >= len(words):
        return None
    return next((p for p in index.get(words[i].text, ()) if _at(words, i, p)), None)


def _said(words: Sequence[Word]) -> str:
    return " ".join(w.typed for w in words)


def _entry(lexicon: Lexicon, words: list[Word], i: int) -> tuple[int, str | None]:
    """The longest lexicon phrase starting at word ``i``: its length and category (0, None: none)."""
    for n in range(min(lexicon.longest, len(words) - i), 0, -1):
        entry = lexicon.entries.get(" ".join(w.text for w in words[i:i + n]))
        if entry is not None:
            return n, entry[0]
    return 0, None


def _is_verb(lexicon: Lexicon, words: list[Word], i: int) -> bool:
    category = _entry(lexicon, words, i)[1]
    return category is not None and category.startswith("VERB_")


def _clause_starts(words: list[Word], lexicon: Lexicon) -> list[int]:
    """Where clauses begin: the sentence's start and after punctuation or a joining word."""
    starts = [0]
    for i, w in enumerate(words):
        if w.text in PUNCTUATION or lexicon.entries.get(w.text, ("",))[0] == "AND":
            starts.append(i + 1)
    return [s for s in dict.fromkeys(starts) if s < len(words)]


def rewrite(words: list[Word], lexicon: Lexicon, data: RobustWords) -> Draft:
    """The words with every frame that carries no action meaning taken out or rewritten, in order:
    synonyms and texting digits, clefts, corrections said after their phrase, fillers and tails,
    conditions of politeness, request frames before the action verb, auxiliaries and particles."""
    draft = Draft(list(words), [])
    for step in (_asides, _prefaces, _markers, _synonyms, _sequels, _reasons, _context, _evaluations, _remarks, _which_places, _questions, _closeness, _floating, _clefts, _corrections, _fillers, _contingencies, _negations, _colour_phrases, _it_all, _origins, _place_relatives, _each_of, _restarts, _holding, _summaries, _errands, _wished_havings, _seemings, _conditions,
                 _appositions, _frames, _listener_subjects, _passives, _modals, _infinitives, _commas, _pauses, _inner_words,
                 _auxiliaries, _repeats, _lone_place):
        step(draft, lexicon, data)
    return draft


def _markers(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"Step one, pick up the cup. Step two, ...", "Task: put ...", "1. pick up ... 2. put ...": a list's
    marker before a step only says where the step begins."""
    words = draft.words
    out: list[Word] = []
    i = 0
    while i < len(words):
        starts = not out or out[-1].text in PUNCTUATION
        marker = _match(words, i, data.markers) if starts else None
        after = i + len(marker) if marker else i + 1
        if marker and after < len(words) and words[after].text in (":", ",", "."):
            draft.notes.append(f"skipped {_said(words[i:after])!r}, a list's marker")
            i = after + 1
            continue
        if words[i].text.isdigit() and i + 2 < len(words) and words[i + 1].text in (".", ")") and \
                _is_verb(lexicon, words, i + 2):   # "1. pick up the cup 2. put it on the tray"
            if out and out[-1].text not in PUNCTUATION:
                out.append(Word(".", ".", words[i].position))
            draft.notes.append(f"skipped {words[i].typed + words[i + 1].typed!r}, a list's marker")
            i += 2
            continue
        out.append(words[i])
        i += 1
    draft.words = out


LONE_PLACE = 6   # words at most of a place said alone ("over to the other table please")


def _lone_place(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"to the dining table", "the other table!": a place said alone, with no verb and no thing to move (a
    place word or none, then furniture of the scene's; "please" aside) is where to go; the note says so."""
    words = draft.words
    at = [k for k, w in enumerate(words) if w.text not in PUNCTUATION and _entry(lexicon, words, k)[1] != "IGNORED"]
    if not at or len(at) > LONE_PLACE or at[-1] - at[0] + 1 != len(at):
        return
    first, last = at[0], at[-1]
    n, category = _entry(lexicon, words, first)
    lead = n if category == "PREP_DIR" else 0
    kinds = []
    k = first + lead
    while k <= last:
        n, category = _entry(lexicon, words, k)
        if not n or category not in ("DET", "OTHERS", "NOUN", "NAME", "COLOUR", "ADJ", "MOD"):
            return
        if category in ("NOUN", "NAME"):
            kinds.append(lexicon.entries[" ".join(w.text for w in words[k:k + n])][1])
        k += n
    if len(kinds) != 1 or not (isinstance(kinds[0], tuple) and kinds[0][0] in lexicon.furniture):
        return
    go = [Word("go", "go", words[first].position)] + ([] if lead else [Word("to", "to", words[first].position)])
    draft.words = words[:first] + go + words[first:]
    draft.notes.append(f"no verb: read {_said(words[first:last + 1])!r} as where to go")


def _to_clause_end(words: list[Word], i: int) -> int:
    return next((k for k in range(i, len(words)) if words[k].text in PUNCTUATION), len(words))


def _sequels(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"when you're done with that, put ...": a clause saying the step before is done is "then"."""
    words = draft.words
    for i in range(len(words)):
        sequel = _match(words, i, data.sequels)
        if sequel is None:
            continue
        end = i + len(sequel)
        while end < len(words) and words[end].text == ",":
            end += 1
        then = [Word("then", "then", words[i].position)] if i > 0 else []
        said = _said(words[i:i + len(sequel)])
        draft.notes.append(f"read {said!r} as 'then'" if then else f"skipped {said!r}")
        draft.words = words[:i] + then + words[end:]
        return


def _reasons(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"... so I can carry it later", "... because we are eating there": a reason or purpose said after
    the command, to its clause's end, asks for nothing more."""
    words = draft.words
    for i in range(1, len(words)):
        reason = _match(words, i, data.reasons)
        if reason is None or _entry(lexicon, words, i)[0] > len(reason) or \
                not any(_is_verb(lexicon, words, k) for k in range(i)):
            continue
        end = _reason_end(lexicon, words, i + len(reason))
        draft.notes.append(f"skipped {_said(words[i:end])!r}, the reason given")
        draft.words = words[:i] + words[end:]
        return


REQUEST_JOINERS = ("so", "and", "then", "but")   # "... for lunch so put the cup ...": the request goes on after


def _reason_end(lexicon: Lexicon, words: list[Word], i: int) -> int:
    """Where a reason begun before ``i`` ends: its clause's end, or a joining word before a verb of the
    robot's ("I'm laying the table for lunch so put the cup ...": the request after it is no reason)."""
    end = _to_clause_end(words, i)
    return next((k for k in range(i, end - 1) if words[k].text in REQUEST_JOINERS and _is_verb(lexicon, words, k + 1)),
                end)


def _context(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"We're having guests soon, so please bring the cups ...", "Dinner is almost ready. Could you set
    the table?": a clause before the command that states a context (a subject, no imperative verb, no
    thing of the scene) asks for nothing."""
    words = draft.words
    starts = _clause_starts(words, lexicon)
    for start in starts[:-1]:
        subject = _match(words, start, data.subjects)
        end = _to_clause_end(words, start)
        if subject is None or end >= len(words) or _is_verb(lexicon, words, start):
            continue
        inner = range(start, end)
        if any(lexicon.entries.get(words[k].text, ("",))[0] in ("NOUN", "NAME", "COLOUR", "WANT", "GOES", "HAS")
               for k in inner) or _is_verb(lexicon, words, start + len(subject)):
            continue
        if not any(_is_verb(lexicon, words, k) for k in range(end, len(words))):
            continue
        vocabulary = lexicon._vocabulary()
        if any(words[k].text.isalpha() and words[k].text not in vocabulary for k in inner) and \
                _needs_referent(lexicon, words, end):
            continue   # "we're out of napkins, so bring one over": "one" may be what semplan does not know (discourse's)
        draft.notes.append(f"skipped {_said(words[start:end])!r}, a context that asks for nothing")
        rest = end + 1
        if rest < len(words) and words[rest].text == "so":   # ", so please bring ...": the context's "so"
            rest += 1
        draft.words = words[:start] + words[rest:]
        return


REFERRING = ("one", "it", "them", "some", "any", "those", "these")   # what may name a thing said before


def _needs_referent(lexicon: Lexicon, words: list[Word], start: int) -> bool:
    """Whether the words from ``start`` name a thing only by referring to one said before ("bring one
    over", "fetch it"): a referring word before any noun or name of the lexicon."""
    for k in range(start, len(words)):
        if words[k].text in REFERRING:
            return True
        if lexicon.entries.get(words[k].text, ("",))[0] in ("NOUN", "NAME"):
            return False
    return False


ASKING = ("GOES", "WANT", "HAS", "ENSURE")   # words of a clause that asks for a thing to be done or to hold
EVALUATED = (None, "IGNORED", "ADJ", "MOD")   # what the word a remark says of a thing may be: not a thing, verb or place


def _evaluations(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"..., it looks so nice there", "..., it's not hard", "..., that would be lovely": a clause after
    the request that only says how a thing seems (a pronoun, a verb of being or seeming, degree words,
    one word of judgement) asks for nothing; it goes, and the note says so. It never holds a thing, colour, verb or place of the
    lexicon's, and another clause of the sentence has the verb that asks."""
    words = draft.words
    parts = data.evaluations
    for start in _clause_starts(words, lexicon)[1:]:   # after the request (a context before it is discourse's)
        subject = _match(words, start, parts.get("subjects", ()))
        k = start + len(subject) if subject is not None else _thing_said(lexicon, words, start)
        verb = _match(words, k, parts.get("verbs", ()) if subject is not None else parts.get("seeming", ()))
        if k == start or verb is None:
            continue   # "the table looks so bare": a thing only with a verb of seeming ("the cup is red" says which)
        k += len(verb)
        while (degree := _match(words, k, parts.get("degrees", ()))) is not None:
            k += len(degree)
        if k >= len(words) or words[k].text in PUNCTUATION or _entry(lexicon, words, k)[1] not in EVALUATED \
                or _entry(lexicon, words, k)[0] > 1:
            continue
        k += 1
        while (after := _match(words, k, parts.get("after", ()))) is not None:
            k += len(after)
        if k < len(words) and words[k].text not in PUNCTUATION:
            continue
        lo, hi = (start - 1, k) if start and words[start - 1].text in PUNCTUATION else (start, k + (k < len(words)))
        if not any(_is_verb(lexicon, words, j) or _entry(lexicon, words, j)[1] in ASKING
                   for j in (*range(0, lo), *range(hi, len(words)))):
            continue   # the rest of the sentence asks for something
        draft.notes.append(f"skipped {_said(words[start:k])!r}, a remark that asks for nothing")
        draft.words = words[:lo] + words[hi:]
        return


def _thing_said(lexicon: Lexicon, words: list[Word], start: int) -> int:
    """Where a noun phrase the lexicon reads ("the dining table", "the red cup") that begins at ``start``
    ends (``start`` where none does)."""
    k = start
    while k < len(words) and k - start < 6:
        n, category = _entry(lexicon, words, k)
        if category in ("NOUN", "NAME"):
            return k + n
        if category not in ("DET", "COLOUR", "ADJ", "MOD", "NUM") or (k == start and category not in ("DET", "NAME")):
            return start
        k += n
    return start


def _remarks(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"..., that would be great", "..., if that's ok with you": a last clause of frame words only."""
    words = draft.words
    end = len(words)
    while end and words[end - 1].text in PUNCTUATION:
        end -= 1
    comma = max((k for k in range(end) if words[k].text in PUNCTUATION), default=None)
    if comma is None or comma == 0:
        return
    tail = words[comma + 1:end]
    if tail and all(_frame_word(w.text, data, lexicon) for w in tail) and not any(_is_verb(lexicon, words, k)
                                                                        for k in range(comma + 1, end)):
        draft.notes.append(f"skipped {_said(tail)!r}")
        draft.words = words[:comma] + words[end:]


def _asides(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """Dashes and brackets set off an aside as commas do; "Right, so, take ...": words that only open
    the sentence, each set off by a comma."""
    out: list[Word] = []
    for w in draft.words:
        if w.text in data.asides:
            w = Word(",", ",", w.position)
        if w.text == "," and (not out or out[-1].text in PUNCTUATION):
            continue
        out.append(w)
    draft.words, skipped = _openers(out, data)
    if skipped:
        draft.notes.append(f"skipped {', '.join(repr(s) for s in skipped)}")


SENTENCE_ENDS = (".", "!", "?", ";", ":")


UNSET_OFF = ("the", "a", "an", "all", "my", "your", "every", "both", "each", "put", "take", "bring", "move", "carry")


def _openers(words: list[Word], data: RobustWords) -> tuple[list[Word], list[str]]:
    """"Right, so, take ...", "In the end, the cup should be on the tray": words that only open a
    sentence (the first, or one after a full stop), each set off by a comma, go; the note names them."""
    out: list[Word] = []
    skipped: list[str] = []
    i = 0
    while i < len(words):
        if not out or out[-1].text in SENTENCE_ENDS:
            opener = _match(words, i, data.openers)
            if opener is not None and i + len(opener) < len(words) - 1 and words[i + len(opener)].text == ",":
                skipped.append(_said(words[i:i + len(opener)]))
                i += len(opener) + 1
                continue
            if opener is not None and len(opener) > 1 and i + len(opener) < len(words) - 2 and \
                    words[i + len(opener)].text in UNSET_OFF:   # "at the end the cup should be on ...": no comma
                skipped.append(_said(words[i:i + len(opener)]))
                i += len(opener)
                continue
        out.append(words[i])
        i += 1
    return out, skipped


def _appositions(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"move the cup, the red one, to the table", "the red cup (the one on the kitchen table)": a
    phrase in apposition to a noun describes it (its adjectives before the noun, its place after it)."""
    words = draft.words
    for h in range(1, len(words) - 3):
        if lexicon.entries.get(words[h].text, ("",))[0] != "NOUN" or words[h + 1].text != "," or \
                lexicon.entries.get(words[h + 2].text, ("",))[0] != "DET":
            continue
        j = h + 3
        while j < len(words) and lexicon.entries.get(words[j].text, ("",))[0] in ("COLOUR", "ADJ", "MOD"):
            j += 1
        if j >= len(words) or words[j].text != "one":
            continue
        end = next((k for k in range(j + 1, len(words)) if words[k].text in PUNCTUATION), len(words))
        place = words[j + 1:end]
        if place and _entry(lexicon, words, j + 1)[1] not in ("PREP", "ON"):
            continue
        draft.notes.append(f"read {_said(words[h + 2:end])!r} as describing {words[h].typed!r}")
        draft.words = words[:h] + words[h + 3:j] + [words[h]] + place + words[end + 1:]
        return


def _pauses(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"Um, put, uh, the green cup on the, um, tray": a comma after a word that cannot end a phrase
    (a determiner, a preposition, a verb that needs its object) is a pause, not a clause's end."""
    open_ended = ("DET", "PREP", "PREP_DIR", "ON", "VERB_MOVE", "VERB_DMA", "VERB_SET", "COLOUR", "ADJ", "MOD",
                  "FROM", "INSTR")
    out: list[Word] = []
    paused: list[str] = []
    for w in draft.words:
        if w.text == ",":
            before = next((o for o in reversed(out) if lexicon.entries.get(o.text, ("",))[0] != "IGNORED"), None)
            if before is not None and lexicon.entries.get(before.text, ("",))[0] in open_ended:
                paused.append(before.typed)
                continue
        out.append(w)
    if paused:
        draft.notes.append(f"read the commas after {', '.join(repr(p) for p in dict.fromkeys(paused))} as pauses")
    draft.words = out


def _infinitives(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"I'd like the red cup to be on the tray": an infinitive between a thing and its place adds nothing."""
    words = draft.words
    for i in range(1, len(words)):
        phrase = _match(words, i, data.infinitives)
        if phrase and _entry(lexicon, [words[i - 1]], 0)[1] in ("NOUN", "NAME", "PRON") and \
                _entry(lexicon, words, i + len(phrase))[1] in PLACE_STARTS:
            draft.notes.append(f"skipped {_said(words[i:i + len(phrase)])!r}")
            draft.words = words[:i] + words[i + len(phrase):]
            return


PRO_VERBS = ("do", "did", "repeat", "redo")   # a verb that stands for the command before
PRO_OBJECTS = ("the", "same", "thing", "that", "it", "this", "so", "again", "too", "also", "now", "please", "exactly",
               "likewise", "then")
PRO_TO = ("with", "for", "to")


def _pro_verb(words: list[Word], m: int) -> Phrase | None:
    """"do that again for the yellow one", "now do exactly the same thing to the blue cup", "repeat it for
    ...": "do" (or "repeat") as the verb of the command before, by its shape (the pro-verb, words that
    refer back to that command, then the preposition of its new thing), not a list of phrases."""
    if words[m].text not in PRO_VERBS:
        return None
    k = m + 1
    while k < len(words) and k - m <= 5 and words[k].text in PRO_OBJECTS:
        k += 1
    if k == m + 1 or k >= len(words) or words[k].text not in PRO_TO:
        return None
    return tuple(w.text for w in words[m:k + 1])


def _repeats(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"move the red cup to the table and do the same with the blue cup": the command before, again,
    with the thing said after the repeat in place of its object."""
    words = draft.words
    for m in range(2, len(words)):
        marker = _match(words, m, data.repeats) or _pro_verb(words, m)
        if marker is None:
            continue
        lo = m + len(marker)
        hi = next((k for k in range(lo, len(words)) if words[k].text in PUNCTUATION), len(words))
        thing = words[lo:hi]
        end = m
        while end > 0 and (words[end - 1].text in PUNCTUATION or words[end - 1].text in ("now", "next", "then") or
                           lexicon.entries.get(words[end - 1].text, ("",))[0] == "AND"):
            end -= 1
        verb = next((k for k in range(end - 1, -1, -1) if _is_verb(lexicon, words, k)), None)
        if not thing or verb is None or lexicon.entries.get(thing[0].text, ("",))[0] not in ("DET", "NUM", "COLOUR"):
            continue
        obj = next((k for k in range(verb + 1, end) if lexicon.entries.get(words[k].text, ("",))[0] in ("DET", "PRON")), None)
        head = next((k for k in range(obj, end) if _noun(lexicon, words[k].text)
                     or lexicon.entries.get(words[k].text, ("",))[0] == "PRON"), None) if obj is not None else None
        if head is None:
            continue
        again = words[verb:obj] + thing + words[head + 1:end]
        draft.notes.append(f"read {_said(words[m:hi])!r} as {_said(again)!r}")
        draft.words = words[:end] + [Word("and", "and", words[m].position)] + again + words[hi:]
        return


def _synonyms(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    out: list[Word] = []
    for i, w in enumerate(draft.words):
        nxt = draft.words[i + 1].text if i + 1 < len(draft.words) else ""
        full = data.synonyms.get(w.text) if w.text not in lexicon.entries else None
        if full is None and w.text.endswith("n't") and len(w.text) > 4 and w.text not in lexicon.entries:
            full = f"{w.text[:-3]} not"   # "doesn't", "hasn't": the contractions the lexicon does not list
        if full is None and w.text in data.digits and out and _entry(lexicon, draft.words, i + 1)[1] in ("DET", "NAME"):
            full = data.digits[w.text]   # "move the cup 2 the table": no count stands before "the"
        if full is None:
            out.append(w)
            continue
        if w.text in ("whichever", "whatever") and i + 2 < len(draft.words) and \
                draft.words[i + 2].text in ("is", "are") and _noun(lexicon, nxt):
            draft.words[i + 2:i + 2] = [Word("that", "that", draft.words[i + 2].position)]   # "the cup that is red"
        draft.notes.append(f"read {w.typed!r} as {full!r}")
        out.extend(Word(part, part, w.position) for part in full.split())
    draft.words = out


WISHING = ("i", "we", "want", "need", "would", "like", "really")   # what of a cleft's frame says the wish


def _clefts(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"what I want is the cup on the tray" is "I want the cup on the tray"; "what I need you to do is
    take ..." is "take ..."."""
    words = draft.words
    for start in range(len(words)):
        cleft = _match(words, start, data.clefts)
        if cleft is None:
            continue
        wish = [w for w in words[start:start + len(cleft)] if w.text in WISHING]
        rest = start + len(cleft)
        if any(w.text == "do" for w in wish) or _is_verb(lexicon, words, rest):
            wish = []   # "what I need you to do is take ...": the command itself
        draft.notes.append(f"read {_said(words[start:rest])!r} as {_said(wish) or 'a request'!r}")
        draft.words = words[:start] + wish + words[rest:]
        return


GONE = (("go",), ("gone",), ("end", "up"), ("ended", "up"), ("get", "to"), ("got", "to"), ("disappear", "to"),
        ("disappeared", "to"), ("vanish", "to"), ("wander", "off", "to"), ("go", "to"), ("gone", "to"), ("disappear",),
        ("disappeared",), ("go", "off", "to"))   # "where did the cup go", "where has my mug gone"


def _which_places(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"which table is the red cup on?", "what is the tray sitting on?": a question asking what a thing is
    on or in asks where it is: a request to find the thing (noted)."""
    words = draft.words
    for start in _clause_starts(words, lexicon):
        if start >= len(words) or words[start].text not in ("which", "what"):
            continue
        j = _np_end(words, start + 1, lexicon)   # "which table", "what": the place asked for
        if j >= len(words) or words[j].text not in COPULAS:
            continue
        end = _np_end(words, j + 1, lexicon)
        while end < len(words) and words[end].text in ("sitting", "standing", "lying", "kept", "put", "left", "now"):
            end += 1
        if end == j + 1 or end >= len(words) or _entry(lexicon, words, end)[1] not in ("ON", "PREP") or \
                not (end + 1 == len(words) or words[end + 1].text in PUNCTUATION):
            continue
        thing = words[j + 1:end]
        while thing and thing[-1].text in ("sitting", "standing", "lying", "kept", "put", "left", "now"):
            thing = thing[:-1]
        find = Word("find", "find", words[start].position)
        draft.notes.append(f"read {_said(words[start:end + 1])!r} as {_said([find, *thing])!r}")
        draft.words = [*words[:start], find, *thing, *words[end + 1:]]
        return


def _questions(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"where is the blue cup?", "can you see the red cup?": a question asking for a thing is a request
    to find it."""
    words = draft.words
    asked = sorted(data.questions, key=lambda p: -len(p))
    for start in _clause_starts(words, lexicon):
        while start < len(words) and _match(words, start, tuple(asked)) is None:
            if _entry(lexicon, words, start)[1] == "IGNORED":   # "could you see if ...": after the request
                start += _entry(lexicon, words, start)[0]
            elif (filler := _match(words, start, data.fillers)) is not None and _entry(lexicon, words, start)[0] == 0:
                start += len(filler)   # "bro where's the mug": a filler the lexicon does not know
            else:
                break
        question = _match(words, start, tuple(asked))
        filler = _match(words, start, data.fillers)
        if question is None or (filler is not None and len(filler) > len(question)):
            continue   # "see if you can put ...": a frame, not a question
        said = data.questions[question].split()
        rest = words[start + len(question):]
        asked_if = question[-1] in ("where", "if", "whether", "that")
        if not asked_if and rest and rest[0].text in ("where", "if", "whether"):   # "could you see if ..."
            rest, asked_if = rest[1:], True
        if asked_if:   # "check where the cup is": the copula goes with it
            copula = next((i for i, w in enumerate(rest) if w.text in COPULAS or w.text in PUNCTUATION), None)
            if copula is not None and rest[copula].text in COPULAS:
                rest = rest[:copula] + rest[copula + 1:]
        if question[-1] in ("did", "has", "have"):   # "where did the cup go": the verb after the thing goes
            end = next((i for i, w in enumerate(rest) if w.text in PUNCTUATION), len(rest))
            gone = next((p for p in GONE if tuple(w.text for w in rest[max(0, end - len(p)):end]) == p), None)
            if gone is None:
                continue
            rest = rest[:end - len(gone)] + rest[end:]
        draft.notes.append(f"read {_said(words[start:start + len(question)])!r} as {' '.join(said)!r}")
        draft.words = words[:start] + [Word(w, w, words[start].position) for w in said] + rest
        return


def _closeness(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"the cup closest to you", "whichever cup is red": a side said after its noun is an adjective
    before it ("the closest cup"); a noun after "whichever" that "is" something is described by it."""
    words = draft.words
    for i in range(1, len(words) - 1):
        entry = lexicon.entries.get(words[i].text)
        if entry is None or entry[0] != "ADJ" or not _noun(lexicon, words[i - 1].text):
            continue
        near = _match(words, i + 1, data.closeness)
        if near is None:
            continue
        draft.notes.append(f"read {_said(words[i - 1:i + 1 + len(near)])!r} as {words[i].typed + ' ' + words[i - 1].typed!r}")
        draft.words = words[:i - 1] + [words[i], words[i - 1]] + words[i + 1 + len(near):]
        return


FLOATING = ("all", "both", "each")


def _floating(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"the cups all need to go on the table": a quantifier after its noun is said before it."""
    words = draft.words
    for i in range(2, len(words)):
        meaning = lexicon.entries.get(words[i - 1].text, ("", None))[1]
        plural = lexicon.entries.get(words[i - 1].text, ("",))[0] == "NOUN" and isinstance(meaning, tuple) and meaning[1]
        if words[i].text not in FLOATING or not plural or (i + 1 < len(words) and (
                _noun(lexicon, words[i + 1].text) or lexicon.entries.get(words[i + 1].text, ("",))[0] in ("DET", "OF"))):
            continue
        d = i - 2
        while d >= 0 and lexicon.entries.get(words[d].text, ("",))[0] in ("COLOUR", "ADJ", "MOD"):
            d -= 1
        if d < 0 or lexicon.entries.get(words[d].text, ("",))[0] != "DET":
            continue
        draft.notes.append(f"read {_said(words[d:i + 1])!r} as {words[i].typed + ' ' + _said(words[d:i])!r}")
        draft.words = words[:d] + [words[i]] + words[d:i] + words[i + 1:]
        return


HESITATIONS = ("uh", "um", "er", "erm", "uhm", "hmm", "uhh", "umm", "ah", "eh")


def _corrections(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"move the blue cup, sorry I mean the yellow cup, to the table", "take the red cup there.
    actually make that the blue cup": the phrase after a correction replaces the last phrase before it
    with the same head noun ("one" stands for any)."""
    words = draft.words
    for m in range(len(words)):
        marker = _match(words, m, data.corrections)
        if marker is None or m == 0:
            continue
        lo = m + len(marker)
        while lo < len(words) and words[lo].text in PUNCTUATION:
            lo += 1
        if lo >= len(words) or lexicon.entries.get(words[lo].text, ("",))[0] != "DET":
            continue
        hi = lo + 1
        while hi < len(words) and words[hi].text not in PUNCTUATION and lexicon.entries.get(
                words[hi].text, ("",))[0] in ("COLOUR", "ADJ", "MOD", "NUM"):
            hi += 1
        if hi >= len(words) or not _noun(lexicon, words[hi].text):
            continue
        head = words[hi]
        target = _replaced(words[:m], head.text, lexicon)
        if target is None:
            continue
        d, e = target
        said = words[lo:hi + 1]
        after = hi + 1
        while after < len(words) and words[after].text in PUNCTUATION and after + 1 < len(words):
            after += 1   # ", sorry I mean the yellow cup, to the table": the phrase's commas go with it
        before = m
        while before > e + 1 and words[before - 1].text in PUNCTUATION:
            before -= 1
        between = words[e + 1:before]
        if between and all(_entry(lexicon, between, k)[1] in ("PREP", "ON", "PREP_DIR", "DET", "IGNORED") or
                           between[k].text in HESITATIONS for k in range(len(between))):
            between = []   # "take the blue cup to the uh no the yellow cup to ...": the phrase begun is taken back too
        draft.notes.append(f"read {_said(words[d:e + 1])!r} as {_said(said)!r}, the correction said after it")
        draft.words = words[:d] + said + between + words[after:] if after > hi + 1 or \
            after == len(words) else words[:d] + said + between + words[hi + 1:]
        return


def _noun(lexicon: Lexicon, word: str) -> bool:
    return lexicon.entries.get(word, ("",))[0] == "NOUN" or word in ("one", "ones")


def _kind(lexicon: Lexicon, word: str) -> object:
    meaning = lexicon.entries.get(word, ("", None))[1]
    return meaning[0] if isinstance(meaning, tuple) else word


def _replaced(words: list[Word], head: str, lexicon: Lexicon) -> tuple[int, int] | None:
    """The last noun phrase of ``words`` (its determiner's and noun's indices) with the head ``head``."""
    for e in range(len(words) - 1, -1, -1):
        w = words[e].text
        if not _noun(lexicon, w) or not (head in ("one", "ones") or w in ("one", "ones")
                                          or _kind(lexicon, w) == _kind(lexicon, head)):
            continue
        d = e - 1
        while d >= 0 and lexicon.entries.get(words[d].text, ("",))[0] in ("COLOUR", "ADJ", "MOD", "NUM"):
            d -= 1
        if d >= 0 and lexicon.entries.get(words[d].text, ("",))[0] == "DET":
            return d, e
        return None
    return None


def _fillers(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """Hedges and politeness anywhere (unless the lexicon reads the same words as more: "look for"),
    and words that only end a command at a clause's end ("..., would you", "... then")."""
    words = draft.words
    out: list[Word] = []
    skipped: list[str] = []
    i = 0
    while i < len(words):
        filler = _match(words, i, data.fillers)
        if filler is None:
            tail = _match(words, i, data.tails)
            end = i + len(tail) if tail else 0
            if tail and out and (end == len(words) or all(w.text in PUNCTUATION for w in words[end:])
                                 or words[end].text in PUNCTUATION):
                filler = tail
        if filler is not None and _entry(lexicon, words, i)[0] <= len(filler) and \
                _entry(lexicon, words, i)[1] not in CONTENT:
            skipped.append(_said(words[i:i + len(filler)]))
            i += len(filler)
            continue
        if not (words[i].text in PUNCTUATION and out and out[-1].text in PUNCTUATION):   # ", doesn't matter which,"
            out.append(words[i])
        i += 1
    if skipped:
        draft.notes.append(f"skipped {', '.join(repr(s) for s in skipped)}")
    draft.words = out


def _conditions(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """A clause set off by commas that begins with "if" or "when" and holds only function words ("if
    you would be so kind", "when you are ready") is politeness, not a condition on the task."""
    words = draft.words
    for start in _clause_starts(words, lexicon):
        if _match(words, start, data.subordinators) is None:
            continue
        end = next((k for k in range(start, len(words)) if words[k].text in PUNCTUATION), len(words))
        if end < len(words) or start > 0:
            inner = words[start:end]
            polite = {"no", *(p[0] for p in data.negations.get("politeness", ()))}
            if all(_frame_word(w.text, data, lexicon) or w.text in polite for w in inner):   # "if it's no bother"
                draft.notes.append(f"skipped {_said(inner)!r}")
                draft.words = words[:start] + words[end + 1:]
                return


def _frame_word(word: str, data: RobustWords, lexicon: Lexicon) -> bool:
    return word in data.function_words or _lemma_in(word, data.frame_verbs, lexicon)


COPULAS = ("is", "are", "was", "were", "be")


def _frames(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"I was hoping you could find the cup", "I'd really appreciate it if the cup ended up on ...": the
    words before a clause's action verb (or before "if"/"that" and a statement) that are only pronouns,
    modals and verbs of wishing or asking are the request's frame."""
    words = draft.words
    for start in reversed(_clause_starts(words, lexicon)):
        k = start
        while k < len(words) and (not _is_verb(lexicon, words, k) or _going(words, k, data, lexicon)) and \
                (_frame_word(words[k].text, data, lexicon) or _adverb(lexicon, words[k].text)):
            k += 1
        if k == start or k >= len(words):
            continue
        frame = words[start:k]
        wishing = any(_lemma_in(w.text, data.frame_verbs, lexicon) or w.text in ("would", "could") for w in frame)
        if _is_verb(lexicon, words, k) or _unknown_verb(lexicon, words[k].text) or \
                (wishing and frame[-1].text in ("if", "that", "whether")):
            if not wishing and all(lexicon.entries.get(w.text) for w in frame):
                continue   # words the lexicon reads itself ("can you"): not the robust reader's to skip
            if not wishing and frame[0].text in ("i", "we") and frame[-1].text in ("am", "are", "was", "were") and \
                    words[k].text.endswith("ing"):
                continue   # "I'm laying the table for lunch, ...": what the speaker does, no request's frame
            draft.notes.append(f"skipped {_said(frame)!r}, the request's frame")
            rest = words[k:]
            if not _is_verb(lexicon, words, k):   # "... if the cup were on the tray": a wish, where it should be
                copula = next((i for i, w in enumerate(rest) if w.text in COPULAS or w.text in PUNCTUATION), None)
                if copula is not None and rest[copula].text in COPULAS:
                    rest = rest[:copula] + [Word("should", "should", rest[copula].position),
                                            Word("be", "be", rest[copula].position)] + rest[copula + 1:]
            words = words[:start] + rest
    draft.words = words


def _listener_subjects(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"you take a cup, you put it on the tray", "first you go to the table, then you'll grab ...": the
    listener named as the subject of an action verb, where a clause or a step begins, is the command
    itself (not "the cup you moved", "when you get there": there a noun or a subordinator is before it)."""
    words = draft.words
    out: list[Word] = []
    i = 0
    while i < len(words):
        w = words[i]
        before = out[-1] if out else None
        begins = before is None or before.text in PUNCTUATION or \
            lexicon.entries.get(before.text, ("",))[0] == "AND" or \
            any(len(p) <= len(out) and tuple(x.text for x in out[-len(p):]) == p for p in data.listener.get("after", ()))
        if w.text == "you" and _entry(lexicon, words, i)[0] <= 1:
            k = i + 1
            while k < len(words) and (frame := _match(words, k, data.listener.get("before", ()))):
                k += len(frame)
            # after a noun ("... the cup you put it on the tray"): a new command only where its verb, as
            # said, has its own object after it (not "the cup you moved", "the cup you put on the tray")
            run_on = not begins and k == i + 1 and k + 1 < len(words) and words[k].text in lexicon.base_verbs and \
                _entry(lexicon, words, k + _entry(lexicon, words, k)[0])[1] in ("DET", "PRON", "NUM", "COLOUR")
            if k < len(words) and _is_verb(lexicon, words, k) and (begins or run_on):
                draft.notes.append(f"read {_said(words[i:k + 1])!r} as the command {words[k].typed!r}")
                i = k
                continue
        out.append(w)
        i += 1
    draft.words = out


def _restarts(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """Speech repairs: words said twice in a row ("grab the grab the cup", "on the tray on the tray") are
    read once, and a command begun and begun again ("put it put the blue cup on ...": a verb, only a
    determiner or pronoun, then a verb again) is read as the second start."""
    words = draft.words
    i = 0
    out: list[Word] = []
    while i < len(words):
        for n in range(min(5, (len(words) - i) // 2), 0, -1):
            first = [w.text for w in words[i:i + n]]
            if first == [w.text for w in words[i + n:i + 2 * n]] and all(t.isalpha() for t in first) and \
                    (n > 1 or _entry(lexicon, words, i)[1] not in (None, "NUM", "IGNORED")):
                draft.notes.append(f"read {_said(words[i:i + n])!r}, said twice, once")
                i += n
                break
        else:
            restated = _restated(words, i, lexicon)
            if restated:   # "the red one the red mug": the thing said again, more fully
                draft.notes.append(f"read {_said(words[i:restated])!r} as {_said(words[restated:_np_end(words, restated, lexicon)])!r}, said again")
                i = restated
                continue
            if _is_verb(lexicon, words, i):
                j = i + 1
                while j < len(words) and j - i <= 2 and _entry(lexicon, words, j)[1] in ("DET", "PRON"):
                    j += 1
                if j > i + 1 and j < len(words) and _is_verb(lexicon, words, j) and \
                        _entry(lexicon, words, j + 1)[1] in ("DET", "PRON", "NUM", "COLOUR", "NOUN"):
                    draft.notes.append(f"skipped {_said(words[i:j])!r}, a command begun again")
                    i = j
                    continue
            out.append(words[i])
            i += 1
    draft.words = out


NP_WORDS = ("DET", "NUM", "COLOUR", "ADJ", "MOD", "NOUN", "NAME")


def _np_end(words: list[Word], i: int, lexicon: Lexicon) -> int:
    """Where a noun phrase's words from ``i`` end (determiners, numbers, colours, adjectives, nouns)."""
    start = i
    while i < len(words):
        n, category = _entry(lexicon, words, i)
        if (category not in NP_WORDS and words[i].text not in ("one", "ones")) or (category == "DET" and i > start):
            break
        i += max(n, 1)
    return i


def _restated(words: list[Word], i: int, lexicon: Lexicon) -> int:
    """Where a thing said as "the red one" and said again at once as a noun phrase with a noun ("the red
    one the red mug") begins again: 0 where the words from ``i`` are no such pair."""
    if _entry(lexicon, words, i)[1] != "DET":
        return 0
    end = _np_end(words, i, lexicon)
    if end >= len(words) or words[end - 1].text not in ("one", "ones") or _entry(lexicon, words, end)[1] != "DET":
        return 0
    second = _np_end(words, end, lexicon)
    said = {w.text for w in words[end:second]}
    colours = {words[k].text for k in range(i, end) if _entry(lexicon, words, k)[1] == "COLOUR"}
    has_noun = any(_entry(lexicon, words, k)[1] == "NOUN" for k in range(end, second))
    return end if has_noun and colours <= said else 0


def _wished_havings(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"I'd like the dining table to have the blue mug on it": a wish that a place have a thing on it is
    the statement "the dining table should have the blue mug on it" (a goal the lexicon reads)."""
    words = draft.words
    for i in range(2, len(words) - 2):
        if (words[i].text, words[i + 1].text) != ("to", "have") or _entry(lexicon, words, i - 1)[1] not in ("NOUN", "NAME") \
                and words[i - 1].text not in lexicon.entries:
            continue
        start = max((s for s in _clause_starts(words, lexicon) if s < i), default=0)
        n, category = _entry(lexicon, words, start)
        if category != "WANT" or _entry(lexicon, words, start + n)[1] not in ("DET", "NAME"):
            continue
        draft.notes.append(f"read {_said(words[start:i + 2])!r} as {_said(words[start + n:i]) + ' should have'!r}")
        draft.words = words[:start] + words[start + n:i] + [Word("should", "should", words[i].position),
                                                            Word("have", "have", words[i + 1].position)] + words[i + 2:]
        return


def _seemings(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"the green mug would look nice on the dining table": how a thing would seem at a place is a wish
    that it be there ("should be"); with no place after it, it is a remark (``_evaluations``)."""
    words = draft.words
    for i in range(1, len(words) - 1):
        seeming = _match(words, i, data.seemings)
        if seeming and _entry(lexicon, words, i + len(seeming))[1] in ("PREP", "ON", "PREP_DIR"):
            draft.notes.append(f"read {_said(words[i:i + len(seeming)])!r} as 'should be'")
            draft.words = words[:i] + [Word("should", "should", words[i].position),
                                       Word("be", "be", words[i].position)] + words[i + len(seeming):]
            return


def _holding(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"keep holding it", "keep the cup in your gripper", "the yellow mug in your hand": holding a thing is
    grasping it and keeping it (the plan's grasp ends holding it); "take it in your hand" is taking it."""
    words = draft.words
    i = 0
    out: list[Word] = []
    notes: list[str] = []
    while i < len(words):
        keep = _match(words, i, data.holding.get("keeps", ()))
        if keep and i + len(keep) < len(words) and words[i + len(keep)].text in ("holding", "hold", "gripping"):
            notes.append(f"read {_said(words[i:i + len(keep) + 1])!r} as 'hold'")
            out.append(Word("hold", "hold", words[i].position))
            i += len(keep) + 1
            continue
        hand = _match(words, i, data.holding.get("hands", ()))
        end = i + len(hand) if hand else i
        if hand and out and (end == len(words) or words[end].text in PUNCTUATION or _entry(lexicon, words, end)[1] == "AND"):
            start = max((k + 1 for k, w in enumerate(out) if w.text in PUNCTUATION), default=0)
            verb = next((k for k in reversed(range(start, len(out))) if _is_verb(lexicon, out, k) or (out[k].text,) in
                         data.holding.get("keeps", ())), None)
            if verb is None:   # "the yellow mug in your gripper": hold it
                out.insert(start, Word("hold", "hold", out[start].position if start < len(out) else words[i].position))
            elif (out[verb].text,) in data.holding.get("keeps", ()):   # "keep it in your hand"
                out[verb] = Word("hold", "hold", out[verb].position)
            notes.append(f"read {_said(words[i:end])!r} as holding it")
            i = end
            continue
        out.append(words[i])
        i += 1
    if notes:
        draft.notes.extend(notes)
        draft.words = out


COLOUR_WORDS = ("colour", "color", "shade", "hue", "colours", "colors")


def _colour_phrases(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"the mug with the yellow colour", "the cup of a red colour", "the mug that is yellow in colour": a
    colour said as a phrase after the noun is the colour of the noun's thing."""
    words = draft.words
    for i in range(1, len(words) - 1):
        k = i + (words[i].text in ("with", "of", "in"))
        k += k < len(words) and k > i and words[k].text in ("the", "a")
        if k > i and k + 1 < len(words) and _entry(lexicon, words, k)[1] == "COLOUR" and words[k + 1].text in COLOUR_WORDS \
                and _entry(lexicon, words, i - 1)[1] == "NOUN":
            draft.notes.append(f"read {_said(words[i - 1:k + 2])!r} as {words[k].text + ' ' + words[i - 1].text!r}")
            draft.words = words[:i - 1] + [words[k], words[i - 1]] + words[k + 2:]
            return
        if _entry(lexicon, words, i - 1)[1] == "COLOUR" and words[i].text == "in" and words[i + 1].text in COLOUR_WORDS:
            draft.notes.append(f"skipped {_said(words[i:i + 2])!r}")   # "yellow in colour"
            draft.words = words[:i] + words[i + 2:]
            return


def _it_all(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"pick up the cups and put it all on the tray", "clear it all off the table": "it all" is all of the
    things named before it (all of them) or, with none named, everything (noted)."""
    words = draft.words
    for i in range(len(words) - 1):
        if words[i].text != "it" or words[i + 1].text != "all" or \
                (i + 2 < len(words) and _entry(lexicon, words, i + 2)[1] in NP_WORDS):
            continue
        plural = any(entry[0] == "NOUN" and isinstance(entry[1], tuple) and entry[1][-1] is True
                     for entry in (lexicon.entries.get(w.text, ("", None)) for w in words[:i]))
        said = ["all", "of", "them"] if plural else ["all", "of", "it"]
        draft.notes.append(f"read 'it all' as {' '.join(said)!r}")
        draft.words = [*words[:i], *(Word(w, w, words[i].position) for w in said), *words[i + 2:]]
        return


def _origins(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"take the mug back where it came from, the kitchen table": where a thing was before is said by the
    place after it (read as going back to that place, noted); with no place said, semplan does not know
    where a thing was before this command, and the refusal says so."""
    words = draft.words
    for i in range(1, len(words)):
        origin = _match(words, i, data.negations.get("origins", ()))
        if origin is None or words[i - 1].text not in ("back", "to", "return", "returned"):
            continue
        end = i + len(origin)
        k = end + (end < len(words) and words[end].text in (",", ":"))
        preposition = k < len(words) and _entry(lexicon, words, k)[1] in ("ON", "PREP", "PREP_DIR")
        place = k + preposition
        stop = _np_end(words, place, lexicon)
        if k > end and stop > place and _entry(lexicon, words, stop - 1)[1] in ("NOUN", "NAME"):
            to = words[k] if preposition and _entry(lexicon, words, k)[1] == "PREP_DIR" else \
                Word("onto", "onto", words[i].position)   # "..., on the table": where it goes, not which one
            draft.notes.append(f"read {_said(words[i:stop])!r} as {_said([to, *words[place:stop]])!r}")
            draft.words = [*words[:i], *([] if words[i - 1].text == "to" else [to]), *words[place:]]
            return
        raise SentenceError(f"{' '.join(w.typed for w in words[i:end])!r}: semplan does not know where a thing was "
                            f"before this command; say where to (\"back on the kitchen table\")", _said(words),
                            words[i].position)


def _place_relatives(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"put the mug in the middle of the table, where everyone can reach it", "..., where it belongs": a
    clause of "where" after the place a command names, naming nothing of the scene, says why there: the
    place is said already (noted)."""
    words = draft.words
    for i in range(2, len(words) - 1):
        comma = words[i - 1].text == ","
        if words[i].text != "where" or not (comma or words[i + 1].text in ("it", "they") and i + 2 < len(words)
                                            and words[i + 2].text in ("belongs", "belong")):
            continue
        before = i - 1 if comma else i
        start = max((k + 1 for k in range(before) if words[k].text in PUNCTUATION), default=0)
        if _entry(lexicon, words, before - 1)[1] not in ("NOUN", "NAME") and words[before - 1].text != "table" or \
                not any(_entry(lexicon, words, k)[1] in ("PREP", "ON", "PREP_DIR") for k in range(start, before)):
            continue
        end = _to_clause_end(words, i)
        subject = _entry(lexicon, words, i + 1)[1] in ("PERSON", "PRON") or (words[i + 1].text,) in data.subjects
        vocabulary = lexicon._vocabulary()
        if any(_entry(lexicon, words, k)[1] in ("NOUN", "NAME", "COLOUR") or (_is_verb(lexicon, words, k) and not subject)
               or (words[k].text not in vocabulary and words[k].text not in data.function_words) for k in range(i + 1, end)):
            continue   # "..., where the tray is", "..., where you put the cup": more than a reason
        draft.notes.append(f"skipped {_said(words[i:end])!r}: the place is said before it")
        draft.words = words[:before] + words[end:]
        return


def _each_of(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"for each of the four guests": for four guests; "set all four places": four places."""
    words = draft.words
    for i in range(len(words) - 2):
        if words[i].text == "for" and [w.text for w in words[i + 1:i + 4]] == ["each", "of", "the"] and \
                i + 4 < len(words) and _entry(lexicon, words, i + 4)[1] == "NUM" and \
                any(_entry(lexicon, words, k)[1] == "VERB_SET" for k in range(i)):   # setting a table for them
            draft.notes.append(f"read {_said(words[i:i + 4])!r} as 'for'")
            draft.words = words[:i + 1] + words[i + 4:]
            return
        if words[i].text == "all" and i and _entry(lexicon, words, i - 1)[1] == "VERB_SET" and \
                _entry(lexicon, words, i + 1)[1] == "NUM" and words[i + 2].text in ("places", "settings", "seats", "spots"):
            draft.notes.append(f"skipped {words[i].typed!r} before the places")
            draft.words = words[:i] + words[i + 1:]
            return


def _contingencies(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"..., and if not, take it over", "look for the mug, otherwise bring the tray", "if you can't find it,
    ...": a step that hangs on how another turned out. semplan does each step it is asked; doing both steps
    or dropping the condition would not be what was asked, so it is refused, naming the condition. A
    condition of politeness ("if you don't mind") is not one."""
    words = draft.words
    said = data.negations.get("contingent", ())
    polite = {p[0] for p in data.negations.get("politeness", ())}
    negation = data.negations.get("words", ()) + data.negations.get("failing", ())
    for i in range(len(words)):
        found = _match(words, i, said)
        subordinator = _match(words, i, (("if",), ("in", "case")))   # not "when", "as long as": a time, a caution
        if found is None and subordinator is None:
            continue
        end = next((k for k in range(i, len(words)) if words[k].text in PUNCTUATION), len(words))
        if any(w.text in polite for w in words[i:end]):
            continue
        if found is None and subordinator is not None:
            k = i + len(subordinator)
            while k < min(end, i + 7) and _match(words, k, negation) is None and \
                    (words[k].text in data.function_words or not _is_verb(lexicon, words, k)):
                k += 1   # "if it is not there", "if you cannot find it", "if the cup is not on the tray"
            if k < end and _match(words, k, negation) is not None:
                found = tuple(w.text for w in words[i:k + len(_match(words, k, negation) or ())])
        if found is not None and subordinator is not None and _makes_it_so(words, i, end, lexicon, data):
            draft.notes.append(f"skipped {_said(words[i:end])!r}: the step leaves it so either way")
            draft.words = words[:i] + words[end + (end < len(words) and i == 0):]
            return
        if found is not None:
            quoted = " ".join(w.typed for w in words[i:i + len(found)])
            raise SentenceError(f"{quoted!r}: semplan does each step it is asked and cannot make a step hang on "
                                f"how another turned out; say the steps to take", _said(words), words[i].position)


def _makes_it_so(words: list[Word], i: int, end: int, lexicon: Lexicon, data: RobustWords) -> bool:
    """"put the cup on the tray if it's not already there": a condition that only asks whether the one
    step asked is done already; the step, done, leaves things so either way."""
    clause = [w.text for w in words[i:end]]
    rest = [w for k, w in enumerate(words) if not i <= k < end and w.text not in PUNCTUATION]
    steps = sum(_is_verb(lexicon, rest, k) for k in range(len(rest)))
    joined = any(w.text in ("and", "then", "otherwise") for w in rest)
    return steps == 1 and not joined and clause[-1] in ("there", "here", "yet", "already") and \
        all(w in data.function_words or w in COPULAS or w in ("already", "yet", "they", "them") for w in clause)


def _negations(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"don't put it down, just hold it", "do not leave the tray there, put it back on ...": a step not to
    take, said beside the steps to take, that only lets go of a thing (put down, leave, drop) goes: what is
    asked says what to do instead (noted). Any other step not to take, or one said alone, is refused: a plan
    does what it is asked, it cannot promise to leave a thing undone."""
    words = draft.words
    bounds = [k for k, w in enumerate(words) if w.text in PUNCTUATION or w.text in ("but", "and", "then")]
    starts = [0, *(k + 1 for k in bounds)]
    for start in starts:
        k = start
        while k < len(words) and words[k].text in ("just", "please", "and", "but", "then", "so", "also", "but"):
            k += 1
        negation = _match(words, k, data.negations.get("words", ()))
        while negation is None and k < min(len(words), start + 6) and words[k].text not in PUNCTUATION and \
                _frame_word(words[k].text, data, lexicon):   # "you should not put ...", "I'd rather you did not ..."
            k += 1
            negation = _match(words, k, data.negations.get("words", ()))
        if negation is None or k + len(negation) >= len(words):
            continue
        if k and words[k - 1].text in ("if", "or", "whether"):
            continue   # "and if not, take it over": a condition, not a step not to take
        verb = k + len(negation)
        if (words[verb].text,) in data.negations.get("not-steps", ()):
            continue   # "don't forget to ...", "never mind": no step not to take
        if not (_is_verb(lexicon, words, verb) or _unknown_verb(lexicon, words[verb].text)
                or _entry(lexicon, words, verb)[1] == "USE"):
            continue
        end = next((b for b in bounds if b > verb and words[b].text not in ("and",)), len(words))
        joined = start > 0 and words[start - 1].text in ("but", "and", "then")
        rest = words[:start - 1] + words[end:] if joined else words[:start] + words[end + 1:]
        named = [w for w in words[verb + 1:end] if w.text not in PUNCTUATION]
        thing = next((i for i, w in enumerate(named) if _entry(lexicon, named, i)[1] in ("PREP", "ON", "PREP_DIR", "HERE",
                                                                                     "THERE")), len(named))
        if thing and _entry(lexicon, named, 0)[1] in ("DET", "NAME", "COLOUR", "NUM"):
            # "don't leave the tray there, put it back ...": "it" is the thing named in the step not taken
            at = next((i for i in range(start if not joined else start - 1, len(rest)) if rest[i].text in ("it", "them")), None)
            if at is not None:
                rest = rest[:at] + named[:thing] + rest[at + 1:]
        asked = any(_is_verb(lexicon, rest, i) for i in range(len(rest)))
        letting_go = _match(words, verb, data.negations.get("letting-go", ())) is not None
        keeping = _match(words, verb, data.negations.get("keeping", ()))
        if asked and keeping and thing and not letting_go:   # "don't touch the tray": leave it as it is
            left = [Word("leave", "leave", words[verb].position), *named[:thing], Word("alone", "alone", words[end - 1].position)]
            draft.notes.append(f"read {_said(words[k:end])!r} as {_said(left)!r}")
            draft.words = [*words[:start], *left, *words[end:]]
            return
        if not (asked and letting_go):
            quoted = _said([*words[k:verb + 1], *named[:min(thing, 5)]])
            raise SentenceError(f"{quoted!r}: semplan does what it is asked and cannot promise to leave a thing "
                                f"undone; say only what to do", _said(words), words[k].position)
        draft.notes.append(f"skipped {_said(words[k:end])!r}: what is asked says what to do instead")
        draft.words = rest
        return


def _summaries(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"tidy up, all the mugs go back to the kitchen table", "clean up the dining table, the cups belong on
    ...": a chore said first and then the steps that are it (a later clause puts things at a place): the
    steps say what to do. "clear the cups off the table and take them ...": taking them off is the start."""
    words = draft.words
    start = 0
    while start < len(words):
        while start < len(words) and _entry(lexicon, words, start)[1] == "IGNORED":   # "can you tidy up"
            start += _entry(lexicon, words, start)[0]
        chore = _match(words, start, data.summaries.get("places", ()))
        end = next((k for k in range(start + 1, len(words)) if words[k].text in PUNCTUATION
                    or lexicon.entries.get(words[k].text, ("",))[0] == "AND"), len(words))
        if chore is not None and end < len(words) and _places_later(words, end, lexicon):
            said = words[start + len(chore):end]
            things = any(_entry(lexicon, said, k)[1] == "NOUN" and said[k].text not in ("table", "tables")
                         for k in range(len(said)))
            if things and _match(words, start, data.summaries.get("things", ())) == chore:
                draft.notes.append(f"read {_said(words[start:start + len(chore)])!r} as 'take'")
                words = words[:start] + [Word("take", "take", words[start].position)] + words[start + len(chore):]
            elif not things:
                draft.notes.append(f"skipped {_said(words[start:end])!r}: what follows says what to do")
                words = words[:start] + words[end + 1:]
                continue
        start = end + 1
    draft.words = words


def _places_later(words: list[Word], end: int, lexicon: Lexicon) -> bool:
    """Whether the words after ``end`` put things at a place (a verb of placing or a goal, then a place)."""
    placing = False
    for k in range(end, len(words)):
        category = _entry(lexicon, words, k)[1]
        said_of = k > 0 and _entry(lexicon, words, k - 1)[1] in ("NOUN", "COLOUR")   # "the mugs go back to ..."
        if category in ("VERB_MOVE", "GOES") or (category == "VERB_GO" and said_of):
            placing = True
        elif placing and category in ("PREP", "ON", "PREP_DIR"):
            return True
    return False


def _errands(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"go back for the red cup", "come over for the tray": going somewhere for a thing is getting it."""
    words = draft.words
    for i in range(len(words) - 2):
        n, category = _entry(lexicon, words, i)
        if category != "VERB_GO":
            continue
        k = i + n
        while k < len(words) and words[k].text in ("back", "over", "out", "again", "round", "around"):
            k += 1
        if k + 1 < len(words) and words[k].text == "for" and _entry(lexicon, words, k + 1)[1] in ("DET", "NUM", "COLOUR", "NOUN", "PRON") \
                and words[k + 1].text not in lexicon.person_pronouns and _entry(lexicon, words, k + 1)[0] <= 1:
            draft.notes.append(f"read {_said(words[i:k + 1])!r} as 'get'")
            draft.words = words[:i] + [Word("get", "get", words[i].position)] + words[k + 1:]
            return


def _prefaces(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"let me teach you how we do it here: you take ...", "next step is easy: just put ...": what a
    speaker says before a colon at a sentence's start, naming nothing the scene has and asking for no
    action of its own, only introduces the command after it."""
    words = draft.words
    start = 0
    while start < len(words):
        end = next((i for i in range(start, len(words)) if words[i].text in PUNCTUATION), len(words))
        vocabulary = lexicon._vocabulary()
        unknown = any(w.text.isalpha() and w.text not in vocabulary for w in words[start:end])
        if end < len(words) - 1 and end > start and words[end].text == ":" and _preface(words, start, end, lexicon, data) \
                and not (unknown and _needs_referent(lexicon, words, end + 1)):   # "kettle: bring one": discourse's
            draft.notes.append(f"skipped {_said(words[start:end])!r}, what opens the command")
            words = words[:start] + words[end + 1:]
            continue
        start = next((i + 1 for i in range(end, len(words)) if words[i].text in (".", "!", "?", ";")), len(words))
    draft.words = words


def _preface(words: list[Word], start: int, end: int, lexicon: Lexicon, data: RobustWords) -> bool:
    first = words[start].text
    opening = (first,) in data.listener.get("prefaces", ())
    for k in range(start, end):
        category = _entry(lexicon, words, k)[1]
        if category in ("NOUN", "NAME", "COLOUR", "ADJ", "MOD", "PART") or \
                (category == "PERSON" and words[k].text not in data.function_words) or \
                (_is_verb(lexicon, words, k) and not (k == start and opening)):
            return False
    # "wash up: ...": an action of its own, refused naming it
    return opening or first in data.function_words or _frame_word(first, data, lexicon) or \
        not ("VERB" in _lemmas(first) or first in lexicon.base_verbs)


def _going(words: list[Word], k: int, data: RobustWords, lexicon: Lexicon) -> bool:
    """"you are going to want to move ...": "going to" before more of the frame is part of it."""
    return words[k].text == "going" and k + 2 < len(words) and words[k + 1].text == "to" and \
        _frame_word(words[k + 2].text, data, lexicon)


def _adverb(lexicon: Lexicon, word: str) -> bool:
    """A word the lexicon does not know that is only an adverb ("nicely"): it carries no content."""
    return word.isalpha() and word not in lexicon.entries and word.endswith("ly") and set(_lemmas(word)) == {"ADV"}


def _unknown_verb(lexicon: Lexicon, word: str) -> bool:
    """Whether ``word`` is a verb the lexicon does not know ("wash"): the frame before it still goes,
    so that the refusal names the verb."""
    known = any(word in phrase.split() for phrase in lexicon.entries)
    return not known and word.isalpha() and "VERB" in _lemmas(word)


def _modals(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"the tray needs to end up on the table": a modal before a verb stating a goal adds nothing."""
    words = draft.words
    for i in range(1, len(words)):
        modal = _match(words, i, data.modals)
        if modal and _entry(lexicon, words, i + len(modal))[1] == "GOES" and _entry(lexicon, words, i)[1] != "GOES":
            draft.notes.append(f"skipped {_said(words[i:i + len(modal)])!r} before the goal")
            draft.words = words[:i] + words[i + len(modal):]
            return


PASSIVE_BEFORE = ("be", "been", "being", "get", "gets", "got", "needs", "need", "wants", "want")


def _passives(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"the cup should be moved to the table", "the cup needs moving to the table": a verb of placing
    said of the thing placed states where it should end up, as "the cup should go to the table" does."""
    words = draft.words
    for i in range(2, len(words)):
        n, category = _entry(lexicon, words, i)
        if category not in ("VERB_MOVE", "VERB_GO") or words[i - 1].text not in PASSIVE_BEFORE or not _inflected(words[i].text):
            continue
        start = i - 1
        while start > 0 and (words[start - 1].text in PASSIVE_BEFORE or _match(words, start - 1, data.modals)
                             or words[start - 1].text in data.function_words - {"it", "that", "if", "what"}):
            start -= 1
        if start == 0 or _entry(lexicon, words, start - 1)[1] not in ("NOUN", "NAME", "PRON", "COLOUR"):
            continue
        # "moved to": the rest of the verb's phrase, its direction, is the place's
        draft.notes.append(f"read {_said(words[start:i + 1])!r} as where the thing should end up")
        draft.words = words[:start] + [Word("should", "should", words[start].position), Word("go", "go", words[start].position)] + words[i + 1:]
        return


def _inflected(word: str) -> bool:
    return word.endswith(("ed", "ing", "en")) or word in ("put", "set", "brought", "taken", "held", "kept", "left")


PLACE_STARTS = ("PREP", "PREP_DIR", "ON")


def _commas(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"the red cup, onto the tray", "move the cup, to the table": a comma before a place said after
    its thing is a pause, not a new command."""
    words = draft.words
    out: list[Word] = []
    for i, w in enumerate(words):
        if w.text == "," and out and i + 1 < len(words) and _entry(lexicon, words, i + 1)[1] in PLACE_STARTS \
                and _entry(lexicon, [out[-1]], 0)[1] in ("NOUN", "NAME", "PRON", "COLOUR"):
            continue
        out.append(w)
    draft.words = out


INNER = ("over", "on", "back", "up", "down", "right", "along", "ahead", "straight", "just", "now", "all")


def _inner_words(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"make your way over to the table": a particle inside a phrase the lexicon knows without it."""
    words = draft.words
    longest = lexicon.longest
    for i in range(1, len(words) - 1):
        if words[i].text not in INNER:
            continue
        for j in range(max(0, i - longest + 1), i):
            for k in range(i + 2, min(len(words), j + longest + 1) + 1):
                phrase = " ".join(w.text for w in (*words[j:i], *words[i + 1:k]))
                if " " in phrase and phrase in lexicon.entries and _entry(lexicon, words, j)[0] < k - j:
                    draft.notes.append(f"skipped {words[i].typed!r} inside {phrase!r}")
                    draft.words = words[:i] + words[i + 1:]
                    return


def _auxiliaries(draft: Draft, lexicon: Lexicon, data: RobustWords) -> None:
    """"after you have picked it up": an auxiliary before an action verb; "go on over to the table": a
    particle between a verb of going and a place."""
    words = draft.words
    out: list[Word] = []
    for i, w in enumerate(words):
        if 0 < i < len(words) - 1 and w.text in data.auxiliaries and _is_verb(lexicon, words, i + 1) and \
                words[i - 1].text in data.function_words:   # "you have picked": a subject before it
            draft.notes.append(f"skipped {w.typed!r} before the verb")
            continue
        if 0 < i < len(words) - 1 and w.text in data.particles and \
                lexicon.entries.get(words[i - 1].text, ("",))[0] == "VERB_GO" and \
                _entry(lexicon, words, i + 1)[1] in ("PREP", "PREP_DIR", "ON", "HERE", "THERE") and \
                _entry(lexicon, words, i)[0] <= 1:
            draft.notes.append(f"skipped {w.typed!r} between {words[i - 1].typed!r} and the place")
            continue
        out.append(w)
    draft.words = out


@functools.lru_cache(maxsize=4096)
def _lemmas(word: str) -> dict[str, tuple[str, ...]]:
    """The word's lemmas by word class (lemminflect's tables; imported only when a word is not known)."""
    import lemminflect  # noqa: PLC0415 -- half a second to load: only when the robust reader needs it

    return dict(lemminflect.getAllLemmas(word))


def _lemma_in(word: str, lemmas: frozenset[str], lexicon: Lexicon) -> bool:
    """Whether ``word`` is a form of one of ``lemmas`` ("hoping" of "hope"), by regular endings (no
    library needed: frames are read on every robust pass)."""
    if word in lemmas:
        return True
    if not word.isalpha() or len(word) < 4:
        return False
    for ending in ("ing", "ed", "es", "s"):
        if word.endswith(ending):
            stem = word[:-len(ending)]
            if {stem, stem + "e", stem[:-1]} & lemmas:
                return True
            break
    return False   # irregular forms ("said") are listed with the frame verbs: no library load for a frame


INFLECTED = ("s", "ed", "ing", "ly")   # the endings of a form whose lemma may be known


def _repair(draft: Draft, index: int, lexicon: Lexicon) -> bool:
    """Repair the unknown word at ``index``: its lemma where the lexicon knows that ("ended up" is "end
    up"), or skip it where it is only an adverb ("gingerly"); never a noun, verb, adjective or colour."""
    word = draft.words[index]
    if not word.text.isalpha() or not word.text.endswith(INFLECTED):
        return False   # a bare word ("knife") is its own lemma and no adverb of ours: no library needed
    classes = _lemmas(word.text)
    vocabulary = lexicon._vocabulary()
    for kind in ("VERB", "NOUN"):
        for lemma in classes.get(kind, ()):
            if lemma != word.text and lemma in vocabulary:
                draft.notes.append(f"read {word.typed!r} as {lemma!r}")
                draft.words[index] = Word(lemma, lemma, word.position)
                return True
    if set(classes) == {"ADV"}:
        draft.notes.append(f"skipped {word.typed!r} (an adverb semplan has no meaning for)")
        del draft.words[index]
        return True
    return False


def _text(words: list[Word]) -> tuple[str, list[tuple[int, int]]]:
    """The words as a sentence, and for each word where it starts there and in the sentence as typed."""
    parts: list[str] = []
    where: list[tuple[int, int]] = []
    pos = 0
    for w in words:
        where.append((pos, w.position))
        parts.append(w.text)
        pos += len(w.text) + 1
    return " ".join(parts), where


def _typed_position(where: list[tuple[int, int]], position: int | None) -> tuple[int | None, int | None]:
    """A position in the rewritten text as the word index there and the position in the sentence as typed."""
    if position is None:
        return None, None
    index = max((i for i, (at, _) in enumerate(where) if at <= position), default=None)
    return index, (where[index][1] if index is not None else None)


def robust_readings(sentence: str, lexicon: Lexicon, readings: Callable[[Reading], list[Semspec]]) -> list[Semspec]:
    """The readings of ``sentence`` by the robust reader (``readings`` turns a sentence's tokens into
    semspecs, as for the strict reader), or a ``SentenceError`` naming the word it could not read (an
    unknown content word) or why its rewritten sentence has no reading. Nothing rewritten: no readings."""
    data = robust_words()
    words, _ = expand(words_of(sentence), lexicon.contractions)
    if len(words) > MAX_WORDS:
        return []   # the strict reader's refusal of a sentence this long stands
    no_pointing(words, sentence)   # "... and that one too": not the thing named before, whatever is skipped
    try:
        draft = rewrite(words, lexicon, data)
    except SentenceError as e:   # a step not to take: pointed into the sentence as typed
        raise SentenceError(e.message, sentence, e.position) from None
    changed = [w.text for w in draft.words] != [w.text for w in words]
    for _ in range(MAX_REPAIRS):
        text, where = _text(draft.words)
        try:
            reading = lexicon.read(text)
        except SentenceError as e:
            index, typed = _typed_position(where, e.position)
            if index is not None and _repair(draft, index, lexicon):
                changed = True
                continue
            raise SentenceError(e.message, sentence, typed) from None
        tokens = [replace(t, position=_typed_position(where, t.position)[1] or 0) for t in reading.tokens]
        if not changed:
            _no_lone_modifier(tokens, sentence)
            return []
        corrected = tuple((w, _typed_position(where, p)[1] or 0) for w, p in reading.corrected)
        found = Reading(tokens, tuple(dict.fromkeys((*draft.notes, *reading.notes))), corrected)
        try:   # its errors point into the sentence as typed: the tokens' positions do
            return readings(found)
        except SentenceError:
            _no_lone_modifier(tokens, sentence)
            if not corrected:
                raise
            # a misspelling's correction that leaves no reading was a guess: the word as typed is unknown
            word, position = corrected[0]
            raise SentenceError(lexicon.unknown_words([Word(word, word, position)], 0), sentence, position) from None
    raise SentenceError(f"too many unknown words to read (more than {MAX_REPAIRS})", sentence, 0)


NP_AFTER_MODIFIER = ("MOD", "NOUN", "COLOUR", "ADJ", "NAME")


def _no_lone_modifier(tokens: list[Token], sentence: str) -> None:
    """A word the lexicon knows only as a modifier of a noun ("coffee" of "coffee mug") said as a thing
    of its own ("fill the cup with coffee") names nothing the scene has: a refusal naming it."""
    for i, t in enumerate(tokens):
        if t.category == "MOD" and (i + 1 == len(tokens) or tokens[i + 1].category not in NP_AFTER_MODIFIER):
            raise SentenceError(f"nothing semplan knows is {t.text!r}: it is read only before a noun, as a kind "
                                f"of that thing (\"{t.text} mug\")", sentence, t.position)


GRAMMAR_ERRORS = ("unexpected ", "the instruction ends too early", "is understood only as part of")


def preferred_error(strict: SentenceError, robust: SentenceError) -> SentenceError:
    """What the user sees when neither reader reads a sentence: the robust reader's error (it read past
    the frames the strict one stopped at: what it names is a content word, a verb semplan cannot do or
    a scene's reason), unless it only says where the grammar stopped and the strict one says more."""
    def grammar(e: SentenceError) -> bool:
        return any(g in e.message for g in GRAMMAR_ERRORS) and "unknown word" not in e.message

    return strict if grammar(robust) and not grammar(strict) else robust


__all__ = ["RobustWords", "preferred_error", "robust_readings", "robust_words", "rewrite"]
