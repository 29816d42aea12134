"""English instructions to GUM semspecs: a Lark Earley grammar over the lexicon's categories, with
explicit ambiguity, so a sentence with several readings gives every one of them.

``parse("set the table for two using the tray")`` gives
``[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)])
(:manner . [(:affectingspatialaction . use) (:actee . tray)])]``.
"""

from __future__ import annotations

import copy
import functools
import itertools
import os
import re
from dataclasses import dataclass, field, fields, replace
from importlib import resources
from pathlib import Path
from typing import Any

from lark import Lark, Tree
from lark.exceptions import UnexpectedInput
from lark.parsers.earley_forest import ForestToParseTree, PackedNode, SymbolNode

from semplan.language.discourse import choice_said, discourse_readings, fragment_noted, start_signal
from semplan.language.lexicon import Lexicon, Reading, SentenceError, Token, load_lexicon
from semplan.language.normalise import Word
from semplan.language.robust import preferred_error, robust_readings
from semplan.language.roles import NotByRoles, is_grammar_stop, role_readings
from semplan.language.semantics import Meaning, reading_semspec
from semplan.limits import DEFAULT_LIMITS, deep_stack
from semplan.semspec.semspec import Semspec
from semplan.world.scene import Scene, load_scene

CATEGORIES = ("VERB_SET", "VERB_MOVE", "VERB_DMA", "VERB_GO", "NOUN", "NAME", "DET", "NUM", "COLOUR", "ADJ", "MOD",
              "PREP", "PREP_DIR", "ON", "INSTR", "WITH", "MANNER", "PRON", "FOR", "AND", "AT_A_TIME", "FROM", "OF",
              "PERSON", "HERE", "TIME", "GOES", "WANT", "ENSURE", "EXIST", "BE", "HAS", "EXCEPT", "THERE", "PART",
              "VERB_SAY", "SAYING", "WHO", "QUESTION")


# where a command may begin, by its first word: parsing from that rule alone predicts far less
STARTS = {"start": (), "set_vp": ("VERB_SET",), "move_vp": ("VERB_MOVE", "PREP", "ON", "PREP_DIR"),
          "dma_vp": ("VERB_DMA",), "go_vp": ("VERB_GO",), "timed": ("TIME",), "exist": ("EXIST",),
          "say_vp": ("VERB_SAY",), "question": ("QUESTION",),
          "declare": ("WANT", "ENSURE", "DET", "NUM", "NOUN", "NAME", "PRON", "COLOUR", "ADJ")}


def grammar_text() -> str:
    """The grammar file (``grammar.lark`` beside this module) with a terminal per token category."""
    rules = (resources.files("semplan.language") / "grammar.lark").read_text(encoding="utf-8")
    return rules + "\n".join(f'{c}: "{c.lower()}"' for c in CATEGORIES) + '\n%ignore " "\n'


@functools.lru_cache(maxsize=1)
def _grammar() -> Lark:
    """The grammar, compiled once (it is fixed; the lexicon is data passed per parse)."""
    return Lark(grammar_text(), parser="earley", lexer="basic", ambiguity="explicit", start=list(STARTS))


@functools.lru_cache(maxsize=1)
def _forest_parser() -> Any:
    """The grammar's Earley parser stopping at the shared forest (its trees are counted, then built from
    that same forest, so a sentence is parsed once): a copy of the compiled parser (compiling it is most
    of a ``semplan parse`` call)."""
    frontend = copy.copy(_grammar().parser)
    earley = copy.copy(frontend.parser)
    earley.Tree = None
    frontend.parser = earley
    return frontend


Shape = tuple[frozenset[str], frozenset[str], frozenset[tuple[str, str]]]


@functools.lru_cache(maxsize=1)
def _shapes() -> dict[str, Shape]:
    """What each start rule's commands look like at their edges: the categories one may begin with, end
    with, and the pairs of categories that may stand side by side in it (read from the grammar's rules;
    a category string outside these is one the rule cannot parse, whatever the rest of it)."""
    rules = _grammar().rules
    nullable: set[str] = set()
    first: dict[str, set[str]] = {}
    last: dict[str, set[str]] = {}

    def edge(symbol: Any, table: dict[str, set[str]]) -> set[str]:
        return {symbol.name} if symbol.is_term else table.setdefault(symbol.name, set())

    changed = True
    while changed:   # the fixpoint of what may be empty, begin and end each rule
        changed = False
        for r in rules:
            origin = r.origin.name
            before = (origin in nullable, len(first.get(origin, ())), len(last.get(origin, ())))
            if all(not x.is_term and x.name in nullable for x in r.expansion):
                nullable.add(origin)
            for table, order in ((first, r.expansion), (last, list(reversed(r.expansion)))):
                for x in order:
                    table.setdefault(origin, set()).update(edge(x, table))
                    if x.is_term or x.name not in nullable:
                        break
            if before != (origin in nullable, len(first.get(origin, ())), len(last.get(origin, ()))):
                changed = True
    out: dict[str, Shape] = {}
    for start in STARTS:
        reachable, todo = {start}, [start]
        while todo:
            name = todo.pop()
            for r in rules:
                if r.origin.name == name:
                    for x in r.expansion:
                        if not x.is_term and x.name not in reachable:
                            reachable.add(x.name)
                            todo.append(x.name)
        pairs: set[tuple[str, str]] = set()
        for r in rules:
            if r.origin.name in reachable:
                for i, x in enumerate(r.expansion):
                    for y in r.expansion[i + 1:]:
                        pairs.update((a, b) for a in edge(x, last) for b in edge(y, first))
                        if y.is_term or y.name not in nullable:
                            break
        out[start] = (frozenset(first.get(start, ())), frozenset(last.get(start, ())), frozenset(pairs))
    return out


def may_parse(categories: list[str], rule: str = "start") -> bool:
    """Whether the grammar's ``rule`` may parse the category string (False: it cannot, so the Earley
    parse is not run for nothing; True: only a parse says whether it does)."""
    if not categories:
        return True
    begins, ends, pairs = _shapes()[rule]
    return categories[0] in begins and categories[-1] in ends and \
        all(pair in pairs for pair in zip(categories, categories[1:]))


def count_trees(forest: Any) -> int:
    """How many parse trees a shared forest holds, counted without unfolding it (each node once)."""
    memo: dict[int, int] = {}

    def count(node: Any) -> int:
        if not isinstance(node, SymbolNode | PackedNode):
            return 1
        key = id(node)
        if key not in memo:
            if isinstance(node, SymbolNode):
                memo[key] = sum(count(packed) for packed in node.children)
            else:
                total = 1
                for child in node.children:
                    total *= count(child)
                memo[key] = total
        return memo[key]
    with deep_stack():
        return count(forest)


def _category_of(token: Token) -> str:
    if token.category == "INSTR" and token.meaning == "with":
        return "WITH"
    return token.category


MAX_WORDS = 80   # a longer instruction is refused before parsing


def parse_trees(tokens: list[Token], sentence: str, limit: int = 4 * DEFAULT_LIMITS.readings,
                whole: bool = False, memo: dict | None = None) -> list[Tree]:
    """The parse trees of the tokens, at most ``limit`` of them (the leaves' values index the tokens).
    A sentence of several commands is parsed command by command (each begins at its verb), which is
    much cheaper than one Earley parse of the whole; where that split does not parse, the whole is
    (``whole``: at once, from the grammar's start alone). ``memo`` keeps the parses of category strings
    for one utterance (its readers parse the same strings again)."""
    if len(tokens) > MAX_WORDS:
        raise SentenceError(f"the instruction has {len(tokens)} words; semplan reads at most {MAX_WORDS} "
                            f"(split it into several)", sentence, tokens[MAX_WORDS].position)
    if whole:
        return _trees(tokens, 0, len(tokens), sentence, limit, specific=False, memo=memo)
    pieces = clauses(tokens)
    if len(pieces) > 1:
        try:   # a command the grammar cannot parse is known without parsing the others before it
            if not all(_may_be_command(tokens[lo:hi]) for lo, hi in pieces):
                raise SentenceError("a command the grammar does not take", sentence)
            per_piece = [_trees(tokens, lo, hi, sentence, limit, memo=memo) for lo, hi in pieces]
        except SentenceError:
            per_piece = []
        if per_piece:
            out = []
            for combination in itertools.islice(itertools.product(*per_piece), limit):
                out.append(Tree("start", [c for t in combination for c in t.children]))
            return out
    return _trees(tokens, 0, len(tokens), sentence, limit, memo=memo)


NP_TOKENS = ("DET", "NUM", "OF", "COLOUR", "ADJ", "MOD", "NOUN", "NAME", "PRON")


def clauses(tokens: list[Token]) -> list[tuple[int, int]]:
    """Where the commands of a sentence begin and end (token index ranges, a joining "and" left out):
    a new command begins at a verb or a "when"-word that follows a command's words (not at the verb of
    a declarative, "the mugs go on the table", nor after a place said first, "on the table, put ...")."""
    out: list[tuple[int, int]] = []
    start = 0
    has_verb = False
    for i, t in enumerate(tokens):
        begins = t.category.startswith("VERB_") or t.category == "TIME"
        if begins and i > start and has_verb:
            end = i
            said = end
            while said > start and tokens[said - 1].category in (*NP_TOKENS, "EXCEPT", "AND") and \
                    tokens[said - 1].category != "AND":
                said -= 1
            if t.category == "VERB_GO" and said < end and said > start and tokens[said - 1].category == "AND":
                end = said   # "... . the others go to the dining table": a declarative's thing goes with its verb
            while end > start and tokens[end - 1].category == "AND":
                end -= 1
            lead = end > start and tokens[end - 1].category == "MANNER" and end - 1 > start and \
                tokens[end - 2].category == "AND"   # ", gently move ...": the manner leads the next command
            if lead:
                end -= 1
                while end > start and tokens[end - 1].category == "AND":
                    end -= 1
            out.append((start, end))
            start = end
            while tokens[start].category == "AND":
                start += 1
            has_verb = False
        if begins and t.category != "TIME":
            has_verb = True
    out.append((start, len(tokens)))
    return out


def _forest_trees(forest: Any, resolve: bool) -> Any:
    """The trees of a shared forest, as the explicit parser gives them (``_ambig`` nodes where several
    parses share a span), or the parser's preferred tree alone (``resolve``: a sentence too ambiguous to
    unfold). Built from the one forest, so a sentence is parsed once."""
    earley = _forest_parser().parser
    visitor = earley.forest_sum_visitor() if earley.forest_sum_visitor else None
    return ForestToParseTree(Tree, earley.callbacks, visitor, resolve, not resolve).transform(forest)


def _own_rule(categories: list[str]) -> str | None:
    """The start rule a command is parsed from first, by its first word (None: the whole grammar's)."""
    first = next((c for c in categories if c != "MANNER"), None)
    return next((r for r, firsts in STARTS.items() if first in firsts), None)


def _may_be_command(tokens: list[Token]) -> bool:
    """Whether ``_trees`` may find a parse of the tokens (False: neither its own rule nor the whole
    grammar's can parse them)."""
    cats = [_category_of(t) for t in tokens]
    rule = _own_rule(cats)
    return may_parse(cats, "start") or (rule is not None and may_parse(cats, rule))


def _earley(text: str, rule: str, limit: int, memo: dict | None) -> list:
    """The unfolded trees of a category string parsed from ``rule`` (at most ``limit``), or its
    ``UnexpectedInput`` raised; kept in ``memo`` where one is given."""
    key = (text, rule, limit)
    found = memo.get(key) if memo is not None else None
    if found is None:
        try:
            forest = _forest_parser().parse(text, rule)
            found = unfold(_forest_trees(forest, resolve=count_trees(forest) > limit), limit)
        except UnexpectedInput as e:
            found = e
        if memo is not None:
            memo[key] = found
    if isinstance(found, UnexpectedInput):
        raise found
    return found


def _trees(tokens: list[Token], lo: int, hi: int, sentence: str, limit: int, specific: bool = True,
           memo: dict | None = None) -> list[Tree]:
    """The parse trees of ``tokens[lo:hi]``, at most ``limit`` of them. The shared forest's trees are
    counted first: past ``limit`` the parser's preferred tree alone is taken, so a very ambiguous
    sentence never costs all its (exponentially many) trees."""
    cats = [_category_of(t) for t in tokens[lo:hi]]
    text = " ".join(c.lower() for c in cats)
    offsets = {}
    pos = 0
    for i, c in enumerate(cats):
        offsets[pos] = lo + i
        pos += len(c) + 1
    rule = _own_rule(cats)
    if rule is not None and specific and may_parse(cats, rule):   # one command: parsed from its own rule (else, or if that fails, the whole grammar)
        try:
            return _unique([Tree("start", [t]) for t in _earley(text, rule, limit, memo)], offsets)
        except UnexpectedInput:
            pass
    try:
        trees = _earley(text, "start", limit, memo)
    except UnexpectedInput as e:
        index = offsets.get(e.pos_in_stream, None) if e.pos_in_stream is not None else None
        if index is None:
            if hi < len(tokens):
                raise SentenceError(f"unexpected {tokens[hi].text!r} here: semplan does not understand the "
                                    f"sentence from this word on", sentence, tokens[hi].position) from None
            raise SentenceError("the instruction ends too early: expected more words", sentence,
                                len(sentence.rstrip(". "))) from None
        tok = tokens[index]
        raise SentenceError(f"unexpected {tok.text!r} here: semplan does not understand the sentence from "
                            f"this word on", sentence, tok.position) from None
    return _unique(trees, offsets)


def _unique(trees: list, offsets: dict[int, int]) -> list[Tree]:
    """Distinct trees, their leaves made (category, token index)."""
    unique, seen = [], set()
    for t in trees:
        key = t.pretty()
        if key not in seen:
            seen.add(key)
            unique.append(_index_leaves(t, offsets))
    return unique


def unfold(tree: Any, limit: int, memo: dict[int, list] | None = None) -> list:
    """At most ``limit`` unambiguous trees of a forest with ``_ambig`` nodes, in the parser's order."""
    memo = {} if memo is None else memo
    if not isinstance(tree, Tree):
        return [tree]
    found = memo.get(id(tree))
    if found is not None:
        return found
    out: list = []
    if tree.data == "_ambig":
        for alternative in tree.children:
            out.extend(unfold(alternative, limit - len(out), memo))
            if len(out) >= limit:
                break
    else:
        options = [unfold(c, limit, memo) for c in tree.children]
        for combination in itertools.islice(itertools.product(*options), limit):
            out.append(Tree(tree.data, list(combination)))
    memo[id(tree)] = out
    return out


def _index_leaves(tree: Tree, offsets: dict[int, int]) -> Tree:
    children: list[Any] = []
    for c in tree.children:
        if isinstance(c, Tree):
            children.append(_index_leaves(c, offsets))
        else:
            children.append((c.type, offsets[c.start_pos]))
    return Tree(tree.data, children)


def _stamp(scene: str | Path) -> tuple:
    """What says a scene file changed (its size and time), so a scene is read once and not per parse."""
    try:
        st = os.stat(scene)
    except OSError:
        return ()
    return (st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=8)
def _scene_words(scene: str, stamp: tuple) -> Scene:
    """A scene read for its words (names, aliases, types), kept while its file is unchanged."""
    return load_scene(scene)


def parse(sentence: str, lexicon: Lexicon | None = None, *, lexicon_file: str | Path | None = None,
          scene: Any = None, max_readings: int = DEFAULT_LIMITS.readings) -> list[Semspec]:
    """Every reading of ``sentence`` as a semspec (distinct readings only, in a stable order), with the
    words of ``scene`` (a Scene, a scene name or file; None, the default: the lexicon alone)."""
    lexicon = lexicon or load_lexicon(lexicon_file)
    if scene is not None:
        if isinstance(scene, str | Path):
            scene = _scene_words(str(scene), _stamp(scene))
        lexicon = lexicon.reading_scene(scene)
    lexicon = _Utterance.of(lexicon)
    people = bool(getattr(scene, "people", ()))
    if choice_said(sentence):   # "..., any cup": which thing will do, read before the readers take it as a second
        try:
            found = discourse_readings(sentence, lexicon, lambda text: _read(text, lexicon, max_readings),
                                       SentenceError("", sentence), people=people)
        except SentenceError:
            found = []
        if found:
            return found
    signal = start_signal(sentence, lexicon)
    if signal is not None:   # "Tray. Other table. Go.": the steps said before the signal to start
        try:
            return [r.set("note", "; ".join([signal[1], *([str(r.get("note"))] if r.get("note") else [])]))
                    for r in fragment_noted(signal[0], lexicon, _read(signal[0], lexicon, max_readings))]
        except SentenceError:
            pass
    try:
        return fragment_noted(sentence, lexicon, _read(sentence, lexicon, max_readings))
    except SentenceError as error:   # what is said around a request: the request read alone, last
        found = discourse_readings(sentence, lexicon, lambda text: _read(text, lexicon, max_readings), error,
                                   people=people)
        if found:
            return found
        raise


@dataclass
class _Utterance(Lexicon):
    """The lexicon while one utterance is parsed: each text it is asked to read (the sentence, a reader's
    rewriting of it, a request of the discourse layer's) is read once, whichever reader asks again
    (the strict one, the robust one, the refusals' reasons, the roles tier): a misspelling's corrections
    and an unknown word's suggestions are the costly part of a sentence no reader reads. Kept for the one
    call only, so a parse costs what it costs however often it is repeated."""

    _reads: dict[tuple[str, tuple[tuple[int, int], ...]], Reading | SentenceError] = \
        field(default_factory=dict, repr=False, compare=False)
    _forests: dict = field(default_factory=dict, repr=False, compare=False)   # parse_trees' memo
    _guesses: dict[tuple, Any] = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def of(cls, lexicon: Lexicon) -> _Utterance:
        """A view of ``lexicon`` (its entries shared, not copied, and its index built once, on it) for one
        utterance."""
        lexicon._index()
        return cls(**{f.name: getattr(lexicon, f.name) for f in fields(Lexicon)})

    def read(self, sentence: str, choice: dict[int, int] | None = None) -> Reading:
        key = (sentence, tuple(sorted(choice.items())) if choice else ())
        found = self._reads.get(key)
        if found is None:
            try:
                found = super().read(sentence, choice)
            except SentenceError as e:
                found = e
            self._reads[key] = found
        if isinstance(found, SentenceError):
            raise SentenceError(found.message, found.sentence, found.position)
        return replace(found, tokens=list(found.tokens))   # a reader may change its list, not the one kept

    def _corrections(self, word: str, after: str | None = None) -> tuple[str, ...]:
        """A word's corrections, worked out once per utterance (its readers read it again and again)."""
        key = ("corrections", word, after, len(self.entries))
        if key not in self._guesses:
            self._guesses[key] = super()._corrections(word, after)
        return self._guesses[key]

    def _unknown(self, word: str) -> str:
        """Why a word is not understood, worked out once per utterance."""
        key = ("unknown", word, len(self.entries))
        if key not in self._guesses:
            self._guesses[key] = super()._unknown(word)
        return self._guesses[key]


def _read(sentence: str, lexicon: Lexicon, max_readings: int) -> list[Semspec]:
    """The readings of the strict reader, else of the robust one, else by roles (the error of the
    reader that says most where none reads the sentence)."""
    try:
        return _strict(sentence, lexicon, max_readings)
    except SentenceError as strict:   # the robust reader takes over where the strict grammar fails
        rewritten: list[Reading] = []

        def robust(r: Reading) -> list[Semspec]:
            rewritten.append(r)
            return _readings(sentence, r, lexicon, max_readings)
        try:
            found = robust_readings(sentence, lexicon, robust)
            error = strict
        except SentenceError as e:
            found, error = [], preferred_error(strict, e)
        if found:
            return found
        if is_grammar_stop(error):   # both stopped at a word out of place: the reading by roles, last
            found = _by_roles(sentence, lexicon, max_readings, rewritten)
            if found:
                return found
        raise _refused_action(sentence, lexicon, rewritten, error) or _lacking_colour(sentence, lexicon, rewritten, error) \
            or error from None


def _refused_action(sentence: str, lexicon: Lexicon, rewritten: list[Reading],
                    error: SentenceError) -> SentenceError | None:
    """Where no reader reads a sentence that asks for an action no plan does ("stack the cups on top of
    each other", "wash up the mugs after dinner"), that action is the reason to give, not the word the
    grammar stopped at (an unknown word is named after it)."""
    if "unknown word" not in error.message and not is_grammar_stop(error) and \
            "only as part of" not in error.message:
        return None
    try:
        candidates = [lexicon.read(sentence), *rewritten]
    except SentenceError:
        candidates = list(rewritten)
    said = f" {' '.join(re.findall(r'[a-z]+', sentence.lower()))} "
    for reading in candidates:
        for k, t in enumerate(reading.tokens):
            why = getattr(t.meaning, "refuse", None)
            asked = t.text in lexicon.base_verbs and (k == 0 or reading.tokens[k - 1].category == "AND")
            # as said (not a misspelling's guess, "bowl"), and asked: a command's verb, not "my father drinks"
            if isinstance(why, str) and asked and f" {t.text} " in said:
                also = f"; {error.message.splitlines()[0]}" if "unknown word" in error.message else ""
                return SentenceError(f"{t.text!r}: {why}{also}", sentence, t.position)
    return None


def _lacking_colour(sentence: str, lexicon: Lexicon, rewritten: list[Reading],
                    error: SentenceError) -> SentenceError | None:
    """A sentence no reader reads that names a colour nothing in the scene has ("No! The orange mug, I
    said. Move the orange one."): that the scene lacks it is said with why the sentence was not read."""
    if lexicon.facts is None or "unknown word" in error.message:
        return None
    try:
        tokens = lexicon.read(sentence).tokens
    except SentenceError:
        tokens = [t for r in rewritten for t in r.tokens]
    said = f" {' '.join(re.findall(r'[a-z]+', sentence.lower()))} "
    for k, t in enumerate(tokens):
        if t.category == "COLOUR" and f" {t.text} " in said and not lexicon.facts.candidates(None, t.meaning):
            head = next((u for u in tokens[k + 1:] if u.category not in ("ADJ", "COLOUR")), None)
            lacking = f"no {t.meaning} {head.text}" if head is not None and head.category == "NOUN" \
                and head.text not in ("one", "ones") else f"nothing {t.meaning}"
            return SentenceError(f"the scene has {lacking}; and {error.message.splitlines()[0]}",
                                 sentence, t.position)
    return None


def _by_roles(sentence: str, lexicon: Lexicon, max_readings: int, rewritten: list[Reading]) -> list[Semspec]:
    """The reading by semantic roles of the robust reader's rewritten tokens, else of the sentence's
    own; none where the sentence is not of a shape it takes (a ``SentenceError`` where it refuses)."""
    candidates = list(rewritten)
    try:
        candidates.append(lexicon.read(sentence))
    except SentenceError:
        pass
    for reading in candidates:
        try:
            return role_readings(sentence, reading, lexicon, lambda r: _readings(sentence, r, lexicon, max_readings))
        except NotByRoles:
            continue
    return []


def _strict(sentence: str, lexicon: Lexicon, max_readings: int) -> list[Semspec]:
    """The readings of the strict grammar (the lexicon's reading, its other corrections of misspellings)."""
    reading = first = lexicon.read(sentence)
    reason: SentenceError | None = None   # why the likeliest correction leaves no reading
    for choice in [*_other_corrections(first), None]:
        try:
            return _readings(sentence, reading, lexicon, max_readings)
        except SentenceError as e:
            if not reading.corrected:
                raise
            reason = reason or e
        if choice is not None:
            reading = lexicon.read(sentence, choice)
    assert reason is not None
    blamed = _blamed_correction(reason, first)
    if blamed is None:   # it fails for a reason elsewhere: that reason, with the correction said
        notes = "; ".join(n for n in first.notes if n.startswith("read "))
        raise SentenceError(f"{reason.message} ({notes})" if notes else reason.message, sentence,
                            reason.position) from None
    # a correction that leaves no reading was a guess: the word as typed is what is not understood
    word, position = blamed
    raise SentenceError(lexicon.unknown_words([Word(word, word, position)], 0), sentence, position) from None


def _blamed_correction(error: SentenceError, reading: Reading) -> tuple[str, int] | None:
    """The corrected word (as typed, its position) a corrected sentence's failure is at: the one the
    error points at or names as read ("'put' ... for", "fro" read as "for"), else the first where the
    grammar stopped (a corrected word may be what does not fit). None where the error names another
    word or a scene fact ("'big' does not tell the tables apart"): that is the sentence's own."""
    def span(word: str, position: int) -> range:
        return range(position, position + max(len(word), 1))

    said = set(re.findall(r"[a-z]+", error.message.lower()))
    for word, position in reading.corrected:
        where = span(word, position)
        if error.position in where:
            return word, position
        read_as = [t.text.lower().split() for t in reading.tokens if t.position in where]
        if any(text and set(text) <= said for text in read_as):
            return word, position
    if is_grammar_stop(error) or error.position is None:
        return reading.corrected[0]
    return None


MAX_RETRIES = 4   # other corrections of a sentence's misspellings tried, when the likeliest leaves no reading


def _other_corrections(reading: Reading) -> list[dict[int, int]]:
    """The other ways to correct a reading's misspellings, one misspelling at a time ("fro" as "from"
    when "for" leaves no reading), at most ``MAX_RETRIES``."""
    return [{pos: n} for pos, count in reading.choices for n in range(1, count)][:MAX_RETRIES]


def _readings(sentence: str, reading: Reading, lexicon: Lexicon, max_readings: int) -> list[Semspec]:
    tokens = reading.tokens
    readings: list[Semspec] = []
    problems: list[SentenceError] = []
    for whole in (False, True):   # the fast way first; if its trees make no reading, the whole grammar's
        for tree in parse_trees(tokens, sentence, 4 * max_readings, whole=whole,
                                memo=getattr(lexicon, "_forests", None)):
            if len(readings) >= max_readings:
                break
            try:  # a tree the semantics rejects (two places for one action) is not a reading
                semspec = reading_semspec(tree, tokens, Meaning(sentence, facts=lexicon.facts,
                                                                furniture=lexicon.furniture), reading.notes)
            except SentenceError as e:
                problems.append(e)
                continue
            if semspec not in readings:
                readings.append(semspec)
        if readings or not problems:
            break
    if not readings and problems:   # the problem that points at a word says most
        raise next((p for p in problems if p.position is not None), problems[0])
    return readings


__all__ = ["CATEGORIES", "grammar_text", "parse", "parse_trees"]
