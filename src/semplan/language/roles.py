"""The reading by semantic roles: where neither the strict grammar nor the robust reader reads a
sentence and the grammar stopped at a word it did not expect there, the sentence's tokens are taken as
chunks (an action verb, noun phrases, prepositional phrases, adverbs), each clause's chunks are given
their roles (the verb, its objects, its places, sources and instruments by their prepositions) and the
clause is written as the canonical command the strict grammar reads ("from the kitchen table take the
red cup to the tray" is "take the red cup to the tray from the kitchen table"), which the strict grammar
and semantics then read: its semspec, rules and request goals are those of a plain command.

Nothing is guessed: every content word is placed in a role or the reading refuses naming it; two
candidates for one role (two objects with nothing joining them) are refused as ambiguous; the only
words left out are function words (a quantifier said again after its noun phrase, "right" before a
preposition, "and" between where from and where to, a comma setting a phrase off), and the reading's
note names them (the commas aside)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from semplan.errors import SemplanError
from semplan.language.lexicon import PUNCTUATION, Lexicon, Reading, SentenceError, Token
from semplan.semspec.semspec import Semspec

VERBS = ("VERB_SET", "VERB_MOVE", "VERB_DMA", "VERB_GO")   # the action verbs a clause is built on
NP_WORDS = ("DET", "NUM", "OF", "COLOUR", "ADJ", "MOD", "NOUN", "NAME", "PRON", "PERSON", "WHO")
HEADS = ("NOUN", "NAME", "PRON", "PERSON", "WHO")          # a noun phrase ends at its head
PREPOSITIONS = {"PREP": "place", "ON": "place", "PREP_DIR": "goal", "FROM": "source", "INSTR": "instrument",
                "WITH": "instrument", "FOR": "purpose"}   # a prepositional phrase's role, by its preposition
ADVERBS = ("MANNER", "HERE", "THERE", "AT_A_TIME")
JOINERS = ("AND", "TIME")                                  # where one verb's clause ends and the next begins
INTENSIFIERS = frozenset({"right"})   # before a preposition, a degree and no side: "right on top of the tray"
ALL = ("all", ("all", 2))             # a quantifier said again after a plural object: "the cups ... all"
MAX_TOKENS = 80                       # the strict reader's own bound on an instruction


class NotByRoles(SemplanError):
    """The sentence has a shape the reading by roles does not take (a declarative, a question, a
    saying): the earlier readers' error stands (``parser.parse`` raises that one; this never reaches
    the user)."""


@dataclass
class Chunk:
    """A run of tokens with one role-bearing meaning: ``kind`` is verb, np, pp, adverb or joiner."""

    kind: str
    tokens: list[Token]
    role: str = ""

    @property
    def said(self) -> str:
        return " ".join(t.text for t in self.tokens)


@dataclass
class Clause:
    """One action verb's chunks (in the order said) and what joins it to the clause before."""

    joiner: list[Token] = field(default_factory=list)
    chunks: list[Chunk] = field(default_factory=list)


def role_readings(sentence: str, reading: Reading, lexicon: Lexicon,
                  readings: Callable[[Reading], list[Semspec]]) -> list[Semspec]:
    """The readings of ``sentence`` by roles, from its tokens as ``reading`` gives them (``readings``
    reads a token list with the strict grammar and semantics). Raises ``NotByRoles`` where the
    sentence's shape is not one of verbs, noun and prepositional phrases (the earlier error stands), and
    a ``SentenceError`` naming the word where a content word has no role or a role two candidates."""
    tokens = reading.tokens
    if not tokens or len(tokens) > MAX_TOKENS:
        raise NotByRoles("no words to read by roles")
    skipped: list[Token] = []
    moved: list[str] = []   # what was read in another place than said ("cup red"; a table as the goal)
    chunks = _chunks(tokens, skipped, moved, sentence)
    clauses = _clauses(chunks)
    canonical: list[Token] = []
    for clause in clauses:
        canonical.extend(clause.joiner)
        canonical.extend(_canonical(clause, skipped, moved, sentence, lexicon))
    if [id(t) for t in canonical] == [id(t) for t in tokens]:
        raise NotByRoles("the roles are in the grammar's own order")
    said = _rendered(canonical)
    notes = [f"read by roles as {said!r}"]
    notes.extend(moved)
    if skipped:
        notes.append("skipped " + ", ".join(repr(t.text) for t in sorted(skipped, key=lambda t: t.position)))
    try:
        return readings(Reading(canonical, (*reading.notes, *notes), reading.corrected))
    except SentenceError as e:
        if is_grammar_stop(e):
            raise NotByRoles(e.message) from None
        raise SentenceError(f"{e.message} (read by roles as {said!r})", sentence, e.position) from None


GRAMMAR_STOPS = ("unexpected ", "the instruction ends too early")


def is_grammar_stop(error: SentenceError) -> bool:
    """An error saying only where the grammar stopped (an unexpected or misplaced word), not an unknown
    content word, a verb semplan cannot do or a scene's reason: where the reading by roles may try."""
    return any(s in error.message for s in GRAMMAR_STOPS) and "unknown word" not in error.message


def _chunks(tokens: list[Token], skipped: list[Token], moved: list[str], sentence: str) -> list[Chunk]:
    """The tokens as chunks, left to right, each token once: a verb, a noun phrase (to its head), a
    preposition with its noun phrase, an adverb, a joiner. A determiner that begins no chunk is
    read by ``_floating``; a content word that begins none is refused by name. A colour or adjective
    right after a noun, with no noun of its own, is that noun's ("cup red": the red cup; ``moved``)."""
    out: list[Chunk] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        c = t.category
        if c in VERBS:
            out.append(Chunk("verb", [t]))
            i += 1
        elif c in JOINERS:
            out.append(Chunk("joiner", [t]))
            i += 1
        elif c in ADVERBS:
            out.append(Chunk("adverb", [t]))
            i += 1
        elif c == "NUM" and i + 1 < len(tokens) and tokens[i + 1].category == "AT_A_TIME":
            out.append(Chunk("adverb", tokens[i:i + 2]))   # "two at a time"
            i += 2
        elif c in PREPOSITIONS:
            j = i + 1
            if j < len(tokens) and tokens[j].category == "PART":
                j += 1
            end = _np_end(tokens, j)
            if end == j:
                raise NotByRoles(f"{t.text!r} with no noun phrase after it")
            out.append(Chunk("pp", tokens[i:end], PREPOSITIONS[c]))
            i = end
        elif c == "ADJ" and t.text in INTENSIFIERS and i + 1 < len(tokens) and tokens[i + 1].category in PREPOSITIONS:
            skipped.append(t)   # "right on top of the tray"
            i += 1
        elif c in ("COLOUR", "ADJ") and _said_after(out, tokens, i):   # "cup red": a telegraphic red cup
            k = i
            while k < len(tokens) and tokens[k].category in ("COLOUR", "ADJ"):
                k += 1
            head = out[-1].tokens.pop()
            out[-1].tokens.extend([*tokens[i:k], head])
            moved.append(f"read {' '.join(x.text for x in tokens[i:k])!r} as said of {head.text!r}")
            i = k
        elif c in NP_WORDS:
            end = _np_end(tokens, i)
            if end == i:   # a determiner or "of" before nothing a noun phrase holds
                _floating(t, out, skipped, sentence)
                i += 1
                continue
            out.append(Chunk("np", tokens[i:end], "object"))
            i = end
        else:
            raise NotByRoles(f"{t.text!r} ({c}) takes no role here")
    return out


def _said_after(chunks: list[Chunk], tokens: list[Token], i: int) -> bool:
    """Whether the colours or adjectives from ``i`` are said after the noun before them, as in a note
    ("cup red, dining table"): the noun has no determiner, and no noun of their own follows them."""
    if not chunks or chunks[-1].kind != "np" or chunks[-1].tokens[-1].category != "NOUN" or \
            any(t.category == "DET" for t in chunks[-1].tokens):
        return False
    k = i
    while k < len(tokens) and tokens[k].category in ("COLOUR", "ADJ"):
        k += 1
    return k == len(tokens) or tokens[k].category != "NOUN"


def _np_end(tokens: list[Token], i: int) -> int:
    """Where the noun phrase beginning at ``i`` ends: after its head (a noun, name, pronoun or person),
    or, headless ("the red ..."), after its adjectives; ``i`` when none begins there."""
    j = i
    while j < len(tokens) and tokens[j].category in ("DET", "NUM", "OF"):
        j += 1
    while j < len(tokens) and tokens[j].category in ("COLOUR", "ADJ", "MOD"):
        j += 1
    if j < len(tokens) and tokens[j].category in HEADS:
        return j + 1
    if j > i and tokens[j - 1].category in ("COLOUR", "ADJ"):
        return j   # "the red one", "the red" before a noun said later: the grammar's headless phrase
    if j > i and tokens[j - 1].category == "NUM":
        return j   # "two", "for two": a number alone
    return i


def _floating(t: Token, chunks: list[Chunk], skipped: list[Token], sentence: str) -> None:
    """A determiner with no noun of its own: a quantifier after a plural or joined object says it again
    ("the red cup and the blue cup both") and is skipped; one as a verb's object, after several things
    were named, is them ("pick up the red cup and the blue cup and put both on the tray"); an article
    or "of" begins a phrase cut short (the earlier error stands); any other quantifier is refused, as
    is a content word that begins no noun phrase ("coffee" with no noun after it)."""
    if t.category not in ("DET", "OF"):
        raise SentenceError(f"{t.text!r} has no role here: it is read only before a noun (\"the {t.text} cup\")",
                            sentence, t.position)
    if t.category == "OF" or t.meaning in ("definite", "indefinite"):
        raise NotByRoles(f"{t.text!r} begins a noun phrase that is not there")   # "set the table the": cut short
    last = next((c for c in reversed(chunks) if c.kind in ("np", "verb", "pp")), None)
    if t.meaning in ALL and last is not None and last.kind == "np" and _plural(last, chunks):
        skipped.append(t)
        return
    named = next((c for c in reversed(chunks) if c.kind == "np"), None)
    if t.meaning in ALL and last is not None and last.kind == "verb" and named is not None and _plural(named, chunks):
        chunks.append(Chunk("np", [Token("PRON", t.text, "them", t.position)], "object"))   # "put both on it"
        return
    raise SentenceError(f"{t.text!r} says how many, but of no noun phrase here: say it before the noun "
                        f"(\"{t.text} the cups\")", sentence, t.position)


def _plural(np: Chunk, chunks: list[Chunk]) -> bool:
    """Whether a noun phrase names several things: a plural noun, or it is joined to another by "and"."""
    head = np.tokens[-1]
    if head.category == "NOUN" and isinstance(head.meaning, tuple) and head.meaning[1]:
        return True
    k = chunks.index(np)
    return k >= 2 and chunks[k - 1].kind == "joiner" and chunks[k - 1].tokens[0].text not in PUNCTUATION \
        and chunks[k - 2].kind == "np"


def _clauses(chunks: list[Chunk]) -> list[Clause]:
    """The chunks by verb: a clause per action verb. Between two verbs the next clause begins after the
    last joiner ("and", "then", a comma, "after you"), or at the verb itself where none is; what comes
    before the first verb is that verb's. A joiner between two noun phrases joins them, not clauses,
    unless the next verb has no noun phrase after it (then the second phrase is that verb's object)."""
    verbs = [k for k, c in enumerate(chunks) if c.kind == "verb"]
    if not verbs:   # "green cup, other table": a thing and its place, said as a note says them
        if any(c.kind == "joiner" and c.tokens[0].category == "TIME" for c in chunks):
            raise NotByRoles("a time clause with no verb")
        return [Clause([], chunks)]
    starts = [0]
    for a, b in zip(verbs, verbs[1:], strict=False):
        takes_after = any(c.kind == "np" for c in _until_joiner(chunks, b + 1))
        joins = [k for k in range(a + 1, b) if chunks[k].kind == "joiner"
                 and not (takes_after and _joins_nps(chunks, k))]   # "go to the table, the cup pick up"
        start = joins[-1] if joins else b
        while joins and chunks[start - 1].kind == "joiner":
            start -= 1   # "and after you ...": the joiners before the next clause, together
        starts.append(start)
    out: list[Clause] = []
    for n, start in enumerate(starts):
        end = starts[n + 1] if n + 1 < len(starts) else len(chunks)
        clause = Clause()
        part = chunks[start:end]
        while n and part and part[0].kind == "joiner" and part[0].tokens[0].category == "AND":
            clause.joiner.extend(part[0].tokens)   # "and", "then", ",": kept between the two commands
            part = part[1:]
        clause.chunks = part
        out.append(clause)
    return out


def _until_joiner(chunks: list[Chunk], k: int) -> list[Chunk]:
    """The chunks from ``k`` to the next joiner or verb."""
    out = []
    while k < len(chunks) and chunks[k].kind not in ("joiner", "verb"):
        out.append(chunks[k])
        k += 1
    return out


def _joins_nps(chunks: list[Chunk], k: int) -> bool:
    """Whether the joiner at ``k`` joins two noun phrases ("the red cup and the blue cup"); a comma
    before a pronoun does not ("the red cup, it ...": the pronoun says the thing again)."""
    t = chunks[k].tokens[0]
    if not (t.category == "AND" and 0 < k < len(chunks) - 1 and chunks[k - 1].kind == "np" and chunks[k + 1].kind == "np"):
        return False
    return not (t.text in PUNCTUATION and _pronoun([chunks[k + 1]]))   # "the cup, it ...": the same thing again


def _split_verb(verb: Chunk, lexicon: Lexicon) -> tuple[Token, Token] | None:
    """A verb of going said with its direction ("move to") as the verb of moving and the direction,
    where the lexicon has both ("move" moves things, "to" says where to)."""
    t = verb.tokens[0]
    words = t.text.split()
    if t.category != "VERB_GO" or len(words) < 2:
        return None
    head, last = lexicon.entries.get(" ".join(words[:-1])), lexicon.entries.get(words[-1])
    if head is None or head[0] != "VERB_MOVE" or last is None or last[0] != "PREP_DIR":
        return None
    return (Token(head[0], " ".join(words[:-1]), head[1], t.position),
            Token(last[0], words[-1], last[1], t.position + len(" ".join(words[:-1])) + 1))


def _canonical(clause: Clause, skipped: list[Token], moved: list[str], sentence: str,
               lexicon: Lexicon) -> list[Token]:
    """The clause in the strict grammar's order: a time word, the verb, whom it is for, its objects
    (joined as said), the places, sources and instruments said after the objects, then those said
    before them, then its adverbs."""
    time = [t for c in clause.chunks if c.kind == "joiner" and c.tokens[0].category == "TIME" for t in c.tokens]
    if time and any(c.kind == "joiner" and c.tokens[0].text in PUNCTUATION for c in clause.chunks):
        raise NotByRoles("a time clause with no verb of its own")   # "once at the table, pick up ..."
    verb = next((c for c in clause.chunks if c.kind == "verb"), None)
    groups = _object_groups(clause.chunks, skipped)
    places = [c for c in clause.chunks if c.kind == "pp" and c.role in ("place", "goal")]
    if len(groups) == 2 and not places and (verb is None or verb.tokens[0].category == "VERB_MOVE"):
        place = _goal_by_type(groups, lexicon)
        if place is not None:   # "the red cup the dining table": furniture is not moved, it is where things go
            chunks = list(clause.chunks)
            at = next(k for k, c in enumerate(chunks) if c is place[0])
            to = Token("PREP_DIR", "to", "on", place[0].tokens[0].position)
            chunks[at:at + len(place)] = [Chunk("pp", [to, *(t for c in place for t in c.tokens)], "goal")]
            moved.append(f"read {' '.join(c.said for c in place)!r} as where it goes (furniture is not moved; "
                         f"no preposition said)")
            return _canonical(Clause(clause.joiner, chunks), skipped, moved, sentence, lexicon)
    if verb is None:
        return _verbless(clause, groups, places, sentence)
    recipient: list[Token] = []
    people = [g for g in groups if _is_person(g)]
    if len(groups) == 2 and len(people) == 1 and verb.tokens[0].category in ("VERB_MOVE", "VERB_DMA"):
        groups.remove(people[0])   # "me the red cup", "the red cup ... bring me": for whom, then what
        recipient = [t for c in people[0] for t in c.tokens]
    split = _split_verb(verb, lexicon) if len(groups) > 1 and not recipient else None
    if split is not None:   # "move to the table the red cup": "move to" goes only where nothing is moved
        mover, direction = split
        at = clause.chunks.index(verb)
        after_verb = clause.chunks[at + 1] if at + 1 < len(clause.chunks) else None
        target = next((g for g in groups if g[0] is after_verb), None)
        if target is None:   # "move to" with no noun phrase right after it: it has no goal to split off
            raise NotByRoles("'move to' with nothing after it")
        to_target = Chunk("pp", [direction, *(t for c in target for t in c.tokens)], "goal")
        chunks = [c for c in clause.chunks if not any(c is f for f in target)]
        at = next(k for k, c in enumerate(chunks) if c is verb)
        chunks[at:at + 1] = [Chunk("verb", [mover]), to_target]
        return _canonical(Clause(clause.joiner, chunks), skipped, moved, sentence, lexicon)
    if len(groups) == 2 and _pronoun(groups[1]) and not _pronoun(groups[0]) and \
            clause.chunks.index(groups[0][-1]) < clause.chunks.index(verb):
        # "the red cup, gently, onto the tray, put it": the thing named first, as the grammar's topic
        topic = groups.pop(0)
        rest = [c for c in clause.chunks if not any(c is t for t in topic)]
        comma = Token("AND", ",", None, topic[-1].tokens[-1].position)
        return [*(t for c in topic for t in c.tokens), comma,
                *_canonical(Clause([], rest), skipped, moved, sentence, lexicon)]
    if len(groups) > 1:
        one, other = (" ".join(c.said for c in g) for g in groups[:2])
        raise SentenceError(f"ambiguous: both {one!r} and {other!r} could be what {verb.said!r} acts on, and "
                            f"nothing joins them (say \"... and ...\", or give the place a preposition)",
                            sentence, groups[1][0].tokens[0].position)
    objects = groups[0] if groups else []
    first_object = clause.chunks.index(objects[0]) if objects else len(clause.chunks)
    after = [c for c in clause.chunks[first_object:] if c.kind == "pp"]
    before = [c for c in clause.chunks[:first_object] if c.kind == "pp"]
    adverbs = [c for c in clause.chunks if c.kind == "adverb"]
    out = [*time, *verb.tokens, *recipient]
    for c in (*objects, *after, *before, *adverbs):
        out.extend(c.tokens)
    return out


def _goal_by_type(groups: list[list[Chunk]], lexicon: Lexicon) -> list[Chunk] | None:
    """Of two noun phrase groups with no preposition, the one naming furniture where the other names
    things that can be moved: furniture is where things go, never what is moved. None where both or
    neither name furniture (the reading stays ambiguous)."""
    kinds = [_kinds(g) for g in groups]
    furniture = [bool(k) and k <= lexicon.furniture for k in kinds]
    movable = [bool(k) and not k & lexicon.furniture or _pronoun(g) for k, g in zip(kinds, groups, strict=True)]
    if furniture == [True, False] and movable[1]:
        return groups[0]
    if furniture == [False, True] and movable[0]:
        return groups[1]
    return None


def _kinds(group: list[Chunk]) -> set[str]:
    """The types a group's noun phrases name by their heads (a noun's type, a name's type)."""
    out: set[str] = set()
    for c in group:
        head = c.tokens[-1]
        if c.kind != "np" or head.category not in ("NOUN", "NAME") or not isinstance(head.meaning, tuple) \
                or head.meaning[0] is None:
            return set()
        out.add(str(head.meaning[0]))
    return out


def _pronoun(group: list[Chunk]) -> bool:
    return len(group) == 1 and [t.category for t in group[0].tokens] == ["PRON"]


def _verbless(clause: Clause, groups: list[list[Chunk]], places: list[Chunk], sentence: str) -> list[Token]:
    """A clause with no verb as the grammar's own declarative: the things, then where they go ("the red
    cup to the dining table"); only with one group of things and one place, and nothing else."""
    others = [c for c in clause.chunks if c.kind == "pp" and c not in places]
    if len(groups) != 1 or len(places) != 1 or others:   # a declarative's goal has one place, no source
        raise NotByRoles("a clause with no verb, not a thing and its place")
    adverbs = [c for c in clause.chunks if c.kind == "adverb"]
    return [t for c in (*groups[0], places[0], *adverbs) for t in c.tokens]


def _source_and_goal(chunks: list[Chunk], k: int) -> bool:
    """Whether the joiner at ``k`` stands between where a thing comes from and where it goes."""
    roles = {chunks[k - 1].role, chunks[k + 1].role} if 0 < k < len(chunks) - 1 and \
        chunks[k - 1].kind == chunks[k + 1].kind == "pp" else set()
    return "source" in roles and bool(roles & {"goal", "place"})


def _object_groups(chunks: list[Chunk], skipped: list[Token]) -> list[list[Chunk]]:
    """The clause's noun phrases outside its prepositional phrases, as groups: phrases joined by "and"
    (or a comma) are one group, the joiners kept in it; a comma elsewhere in a clause only sets a
    phrase off (it is left out), as does "and" between a source and a goal (skipped); any other joiner
    there joins nothing the reading takes."""
    groups: list[list[Chunk]] = []
    previous: Chunk | None = None
    for k, c in enumerate(chunks):
        if c.kind == "np":
            if previous is not None and previous.kind == "joiner" and groups and _joins_nps(chunks, k - 1) \
                    and groups[-1][-1] is chunks[k - 2]:
                groups[-1].extend([previous, c])
            else:
                groups.append([c])
        elif c.kind == "joiner" and c.tokens[0].category == "AND" and not _joins_nps(chunks, k):
            if _source_and_goal(chunks, k):
                skipped.append(c.tokens[0])   # "off the table and onto the tray": one motion, from and to
            elif c.tokens[0].text not in PUNCTUATION:
                raise NotByRoles(f"{c.tokens[0].text!r} joins no two commands or things here")
        previous = c
    return groups


def _is_person(group: list[Chunk]) -> bool:
    return len(group) == 1 and [t.category for t in group[0].tokens] == ["PERSON"]


def _rendered(tokens: list[Token]) -> str:
    """The canonical command as words ("move the red cup to the dining table")."""
    out = ""
    for t in tokens:
        if t.category == "AND" and t.text in PUNCTUATION:
            out += t.text
        else:
            out += (" " if out else "") + t.text
    return out


__all__ = ["NotByRoles", "is_grammar_stop", "role_readings"]
