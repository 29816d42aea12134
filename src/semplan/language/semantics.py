"""From a parse tree to a semspec: verbs (by their class's sense) to GUM process types, noun phrases to
object designators, spatial prepositions to GUM-Space placements, manners, the client, declaratives
that state a goal, clauses of time and coordination.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from lark import Tree

from semplan.language.lexicon import SentenceError, Token
from semplan.language.scenewords import AdjectiveError, SceneFacts
from semplan.language.verbclasses import VerbSense
from semplan.lisp.types import Designator, Keyword, Symbol
from semplan.semspec.semspec import Semspec

K = Keyword
GRASPING = ("pick", "grasp")
MOVING = ("move", "bring", "carry", "take", "put", "place")
DIRECTIONAL = ("PREP_DIR", "THERE")   # what gives a "to"-verb its place ("to the table", "there")


@dataclass
class Meaning:
    """What a reading carries along: the sentence (for errors), the things named so far (for "it"),
    and what the scene lets words mean (adjectives, which types are furniture)."""

    sentence: str
    last_object: Any = None
    facts: SceneFacts | None = None
    furniture: frozenset[str] = frozenset()
    mentions: list[Any] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    destination: Any = None   # where the robot last went ("go to the table and put it down")
    last_person: str | None = None   # the person named last ("find Anna and give her the cup")
    salient: list[Any] = field(default_factory=list)   # what commands so far moved or went to, in order
    loads: list[tuple[Any, Any]] = field(default_factory=list)   # (thing, holder): "the tray with the cup on it"
    loading: bool = False   # reading what a command moves, or where: "with X on it" may be X to put on it
    places: list[Any] = field(default_factory=list)   # what was said as a place, in order ("there" is one of these)

    def attend(self, thing: Any) -> None:
        """A command's own thing: what it moves, or where it goes ("it" as a place is the last of these)."""
        if thing is not None:
            self.salient.append(thing)

    def mention(self, thing: Any) -> None:
        self.mentions.append(thing)


def _tok(leaf: Any, tokens: list[Token]) -> Token:
    """The token a parse-tree leaf stands for (a leaf is ``(category, token index)``)."""
    return tokens[leaf[1]]


def reading_semspec(tree: Tree, tokens: list[Token], meaning: Meaning, notes: tuple[str, ...] = ()) -> Semspec:
    """The semspec of one parse tree: its commands in the order they are to happen, joined by
    ``:conjunction and``; the reader's notes ("read 'fro' as 'from'") under ``:note``. A pronoun
    before anything is named is the first thing named after it ("once you have it, put the red cup on
    the tray")."""
    start = replace(meaning, mentions=list(meaning.mentions), notes=list(meaning.notes), places=list(meaning.places))
    try:
        return _reading_semspec(tree, tokens, meaning, notes)
    except _NothingBefore as e:
        ahead = _named_after(tree, e.position, tokens, replace(start, mentions=[], notes=[]))
        if ahead is None:
            raise SentenceError(e.message, e.sentence, e.position) from None
        return _reading_semspec(tree, tokens, replace(start, last_object=ahead), notes)


class _NothingBefore(SentenceError):
    """A pronoun that refers to nothing named before it."""


def _named_after(tree: Tree, position: int | None, tokens: list[Token], m: Meaning) -> Any:
    """The first thing a noun phrase after ``position`` names (not a place), if any."""
    places = {id(t) for p in tree.iter_subtrees() if p.data in ("place", "source", "np_mod") for t in p.iter_subtrees()}
    found = []
    for np in tree.iter_subtrees():
        leaves = [c for c in np.children if not isinstance(c, Tree)]
        if np.data != "np" or id(np) in places or not leaves or leaves[0][1] < 0:
            continue
        first = _tok(leaves[0], tokens)
        if position is not None and first.position > position and not any(c[0] == "PRON" for c in leaves):
            found.append((first.position, np))
    if not found:
        return None
    try:
        return _np(min(found, key=lambda f: f[0])[1], tokens, m, remember=False)
    except SentenceError:
        return None


def _reading_semspec(tree: Tree, tokens: list[Token], meaning: Meaning, notes: tuple[str, ...]) -> Semspec:
    steps: list[tuple[str | None, Semspec | None]] = []
    gone: Token | None = None   # the going verb of the clause before ("go to the table and the counter")
    for clause in (c for c in tree.children if isinstance(c, Tree)):
        went, gone = gone, _going_verb(clause, tokens)
        if clause.data == "topic" and went is not None:   # "go to the kitchen table and the dining table": there too
            said = clause.children[-1]
            for np in [said] if said.data == "np" else [c for c in said.children if isinstance(c, Tree)]:
                steps.append((None, _go(went, np, [], None, tokens, meaning)))
            gone = went
        elif clause.data == "timed":
            when = _tok(clause.children[0], tokens).meaning
            command = _command(clause.children[1], tokens, meaning)
            steps.extend((None, load) for load in _loading(meaning))
            steps.append((when, command))
        elif clause.data == "topic" and steps and steps[-1][1] is not None and steps[-1][1].get("actee") is not None:
            # "put the red cup on the tray, then the blue cup": the same again, for this thing
            before = steps[-1][1]
            thing = _nps(clause.children[-1], tokens, meaning)
            steps.append((None, Semspec([(k, thing if k is K("actee") else v) for k, v in before.items()])))
        elif clause.data in ("exist", "topic"):
            _exist(clause, tokens, meaning)
            steps.append((None, None))
        else:
            try:
                command = _command(clause, tokens, meaning)
                steps.extend((None, load) for load in _loading(meaning))
                steps.append((None, command))
            except _NoCommand:   # "the cup is on the kitchen table": it names the cup
                steps.append((None, None))
    ordered = [s for s in _in_time_order(steps) if s is not None]
    if not ordered:
        raise SentenceError("the sentence says where things are but asks for nothing to be done", meaning.sentence)
    ordered = _merged_transports(ordered)
    out = ordered[-1]
    for s in reversed(ordered[:-1]):
        out = Semspec([(K("conjunction"), Symbol("and")), (K("first"), s), (K("then"), out)])
    notes = (*notes, *meaning.notes)
    if notes:
        out = Semspec([*out.items(), (K("note"), "; ".join(dict.fromkeys(notes)))])
    return out


def _load_of(mod: Tree, tokens: list[Token]) -> Tree | None:
    """The thing of "with X on it" ("the tray with two cups on it", "..., with the red cup on it",
    "..., with the red, green and blue cups on it"): X's phrase (an ``nps`` for a list) without its "on
    it", where a with-phrase says so; else None."""
    if not mod.children or isinstance(mod.children[0], Tree) or mod.children[0][0] != "WITH":
        return None
    np = mod.children[-1]
    if not isinstance(np, Tree) or np.data != "np":
        return None
    inner = [c for c in np.children if isinstance(c, Tree)]
    if len(inner) != 1 or inner[0].data != "np_mod":
        return None
    where = inner[0].children
    target = where[-1]
    if _tok(where[0], tokens).meaning not in ("on", "in") or not isinstance(target, Tree) or len(target.children) != 1 \
            or isinstance(target.children[0], Tree) or target.children[0][0] != "PRON":
        return None
    last = Tree("np", [c for c in np.children if not isinstance(c, Tree)])
    if mod.data != "loaded":
        return last
    return Tree("nps", [*mod.children[1:-1], last])   # the list: "the red, green and blue cups"


def _load_thing(loaded: Tree, tokens: list[Token], m: Meaning) -> Any:
    """What "with X on it" puts on its holder: one designator, or a tuple of them for a list."""
    return _nps(loaded, tokens, m) if loaded.data == "nps" else _np(loaded, tokens, m, remember=False)


def _loading(m: Meaning) -> list[Semspec]:
    """The commands "with X on it" asks for before the one it was said in: X put on its holder."""
    out = [Semspec([(K("affectingspatialaction"), Symbol("put")), (K("actee"), thing),
                    (K("placement"), Designator("a", Symbol("location"), ((Symbol("on"), holder),)))])
           for thing, holder in m.loads]
    m.loads.clear()
    return out


def _going_verb(clause: Tree, tokens: list[Token]) -> Token | None:
    """The verb of a clause of going somewhere ("go to the table"), if it is one."""
    if clause.data != "go_vp":
        return None
    leaf = next((c for c in clause.children if not isinstance(c, Tree) and c[0] == "VERB_GO"), None)
    return _tok(leaf, tokens) if leaf is not None else None


def _in_time_order(steps: list[tuple[str | None, Semspec | None]]) -> list[Semspec | None]:
    """Clauses in the order they happen: "after you X, Y" and "Y after you X" are X then Y; "before you
    X, Y" and "Y before you X" are Y then X. A clause of time that only says the robot has what the
    command it joins moves ("bring it to the table once you have it") adds nothing and is dropped."""
    out: list[Semspec | None] = [s for _, s in steps]
    for i, (when, s) in enumerate(steps):
        if when is None or s is None:
            continue
        j = i + 1 if i + 1 < len(steps) and steps[i + 1][0] is None else i - 1
        if not 0 <= j < len(steps) or steps[j][1] is None:
            continue
        other = steps[j][1]
        assert other is not None
        if _verb(s) in GRASPING and _verb(other) in MOVING and s.get("actee") == other.get("actee"):
            out[i] = None
            continue
        first, then = (s, other) if when == "after" else (other, s)
        lo, hi = min(i, j), max(i, j)
        out[lo], out[hi] = first, then
    return out


def _verb(s: Semspec | None) -> str | None:
    if s is None:
        return None
    value = s.items()[0][1] if len(s) else None
    return value.name if isinstance(value, Symbol) else None


def _plural(actee: Any) -> bool:
    if type(actee) is tuple:
        return len(actee) > 1
    if not isinstance(actee, Designator):
        return False
    quantity = next((p[1] for p in actee.properties if p[0].name == "quantity"), None)
    return quantity == Symbol("all") or (isinstance(quantity, int) and quantity > 1)


def _merged_transports(steps: list[Semspec]) -> list[Semspec]:
    """"take the cups from the kitchen table and put them on the dining table": picking up several
    things and then moving them is one transport of them, one after another (the gripper holds one)."""
    out: list[Semspec] = []
    for s in steps:
        before = out[-1] if out else None
        if before is not None and _verb(before) in GRASPING and _verb(s) in MOVING and _plural(before.get("actee")) \
                and _uncounted(s.get("actee")) == _uncounted(before.get("actee")) and s.get("placement") is not None:
            pairs = [(k, v) for k, v in s.items()]
            source = before.get("source")
            if source is not None and s.get("source") is None:
                pairs.insert(2, (K("source"), source))
            out[-1] = Semspec(pairs)
            continue
        out.append(s)
    return out


def _uncounted(d: Any) -> Any:
    """A designator without its quantity ("one of them" is of the same things as "them")."""
    if not isinstance(d, Designator):
        return d
    return Designator(d.article, d.kind, tuple(p for p in d.properties if p[0].name != "quantity"))


def _exist(tree: Tree, tokens: list[Token], m: Meaning) -> None:
    """"there is a cup on the kitchen table", "the red cup, ...": names what later clauses call "it"."""
    _nps(tree.children[-1], tokens, m)


def _command(tree: Tree, tokens: list[Token], m: Meaning) -> Semspec:
    if tree.data == "declare":
        return _declare(tree, tokens, m)
    if tree.data == "say_vp":
        return _say(tree, tokens, m)
    if tree.data == "question":   # a question asked outright is told to the one who asks
        return Semspec([(K("saying"), Symbol("say")), (K("addressee"), _who_me()),
                        (K("verbiage"), _question(tree, tokens, m))])
    whom = next((c for c in tree.children if isinstance(c, Tree) and c.data == "who"), None)
    if whom is not None and tree.data in ("dma_vp", "go_vp"):
        return _to_someone(tree, whom, tokens, m)
    children = [c for c in tree.children if isinstance(c, Tree) or c[0] != "AND"]
    fronted = []   # "on the dining table, put the blue cup": the place before the verb
    while isinstance(children[0], Tree) and children[0].data == "place":
        fronted.append(children.pop(0))
    lead = children.pop(0) if isinstance(children[0], Tree) and children[0].data == "lead" else None
    verb = _tok(children[0], tokens)
    sense: VerbSense = verb.meaning
    if sense.refuse is not None:
        raise SentenceError(f"{verb.text!r}: {sense.refuse}", m.sentence, verb.position)
    pairs: list[tuple[Keyword, Any]] = [(K(sense.process), Symbol(sense.value))]
    rest = children[1:]
    if tree.data == "dma_vp" and rest and not isinstance(rest[0], Tree) and rest[0][0] == "PERSON":
        who = _tok(rest[0], tokens).meaning   # "find me": people are not things the robot's plans handle
        raise SentenceError(f"nobody in the scene to {verb.text} ({who!r}): semplan's robot handles things, "
                            f"not people", m.sentence, verb.position)
    mods = [c for c in rest if isinstance(c, Tree) and c.data == "mod"]
    early = fronted + [c for c in rest if isinstance(c, Tree) and c.data == "place"]   # the place before the object
    head = next((c for c in rest if isinstance(c, Tree) and c.data in ("np", "nps")), None)
    if head is None and tree.data == "go_vp":
        head = next((c for c in rest if isinstance(c, Tree) and c.data == "place"), None)
        early = []
    recipient = next((c for c in rest if isinstance(c, Tree) and c.data == "recipient"), None)
    if tree.data == "go_vp":
        part = next((c for c in rest if not isinstance(c, Tree) and c[0] == "PART"), None)
        return _go(verb, head, mods, lead, tokens, m, part)
    said = children[1] if tree.data != "set_vp" or children[1].data == "np" or len(children[1].children) > 1 \
        else children[1].children[0]   # "set the cups on the tray": the things set (one phrase or several)
    if tree.data == "set_vp" and (any(c.children[0].data == "place" for c in mods) or said.data != "np" or
                                  _plain_noun(said, tokens) is None and not _named_furniture(said, tokens, m)):
        pairs[0] = (K("affectingspatialaction"), Symbol("put"))   # "set the cup on the tray": put it there
        tree = Tree("move_vp", tree.children)
    if sense.object_is_destination and head is not None:   # "fill the tray with two cups": put two cups on it
        filled = head
        head, mods = _filled(verb, head, mods, tokens, m)
        things = _np(head, tokens, m) if head.data == "np" else _nps(head, tokens, m)
        pairs.append((K("actee"), _as_many_as_fit(verb, things, filled, tokens, m)))
        head = None
    m.loading = tree.data == "move_vp"
    if head is not None:
        if sense.object_is_source and not any(mod.children[0].data == "source" for mod in mods):
            pairs.extend(_everything_on(head, tokens, m))   # "clear the table": all that is on it
        elif sense.object_is_source:   # "clear the cups off the table": the object is what is taken
            pairs.append((K("actee"), _np(head, tokens, m) if head.data == "np" else _nps(head, tokens, m)))
        elif tree.data == "set_vp":
            pairs.append((K("actee"), _set_object(said, tokens, m)))
        elif head.data == "np":
            pairs.append((K("actee"), _np(head, tokens, m)))
        else:
            pairs.append((K("actee"), _nps(head, tokens, m)))
    if tree.data == "set_vp" and not isinstance(_actee(pairs), Symbol):   # "set the cup": set is for tables
        raise SentenceError(f"{verb.text!r} sets a table; say where to put other things (\"{verb.text} the cup "
                            f"on the tray\")", m.sentence, verb.position)
    if recipient is not None and tree.data == "dma_vp":   # "find me the cup": done for the speaker
        recipient = None
    if recipient is not None:   # "bring me the cup": the person it is for (GUM's recipient)
        pairs.append((K("recipient"), Symbol(_person_meant(_tok(recipient.children[0], tokens), m))))
    manners: list[Any] = [] if lead is None else [_manner(lead, tokens, m)]   # "gently move ..."
    on_manner = False
    benefactive = None
    for inner in [*early, *(mod.children[0] for mod in mods)]:
        if inner.data == "place" and tree.data == "dma_vp" and sense.value == "find" and len(inner.children) == 1 \
                and not isinstance(inner.children[0], Tree) and _tok(inner.children[0], tokens).category in ("THERE", "HERE"):
            m.notes.append(f"read {_tok(inner.children[0], tokens).text!r} as where to look")   # "see if it is there"
            continue
        if inner.data == "place" and tree.data == "dma_vp":
            raise SentenceError(f"{verb.text!r} takes no place to put things", m.sentence)
        if inner.data == "place" and _to_someone_in(inner, tokens):   # "... to the person in the kitchen"
            pairs.append((K("recipient"), _who(Tree("who", inner.children[1:]), tokens, m)))
        elif inner.data == "place" and _to_person(inner):
            pairs.append((K("recipient"), Symbol(_person(inner, tokens, m))))   # "... to me", "... here"
        elif inner.data == "place":
            if any(k is K("placement") for k, _ in pairs):
                raise SentenceError("two places for one action", m.sentence)
            if sense.directional and _tok(inner.children[0], tokens).category not in DIRECTIONAL:
                raise SentenceError(f"{verb.text!r} takes its place with 'to' (\"{verb.text} ... to the table\")",
                                    m.sentence)
            placement = _place(inner, tokens, m, _actee(pairs))
            pairs.append((K("placement"), placement))
            m.destination = placement.properties[0][1]   # where the robot is once it has put the thing there
        elif inner.data == "source":   # GUM-Space's source: where the thing is taken from
            said = [_tok(c, tokens) for c in inner.children[:2] if not isinstance(c, Tree)]
            # from X: it is on X; "from beside X": near it
            relation = Symbol(said[-1].meaning if said[-1].category in ("PREP", "ON") else said[0].meaning)
            where = _np(inner.children[-1], tokens, m, remember=False)
            m.places.append(where)   # "take the cup off the tray and put it back there"
            _described_part(inner, where, tokens, m)
            pairs.append((K("source"), Designator("a", Symbol("location"), ((relation, where),))))
            pairs = _taken_from(pairs, relation, where, m)
        elif inner.data == "client":
            count = next(t for t in (_tok(c, tokens) for c in inner.children) if t.category == "NUM")
            pairs.append((K("client"), Semspec([(K("quantity"), count.meaning)])))
        elif inner.data == "extent":
            pairs, n = _extent(inner, pairs, tokens, m)
            pairs.append((K("extent"), Semspec([(K("quantity"), n)])))
        elif inner.data == "benefactive":   # "... for me": the recipient, unless a place is said
            benefactive = Symbol(_tok(inner.children[1], tokens).meaning)
        elif inner.data == "sought":   # "search the kitchen table for the red cup": the cup on that table
            where = _actee(pairs)
            if sense.value != "find" or not isinstance(where, Designator):
                raise SentenceError(f"{verb.text!r} ... for: only what one looks for", m.sentence, verb.position)
            thing = _np(inner.children[1], tokens, m)
            located_thing = Designator(thing.article, thing.kind, (*thing.properties, (Symbol("on"), where)))
            m.last_object = located_thing
            pairs = [(k, located_thing if k is K("actee") else v) for k, v in pairs]
        else:
            loaded = _load_of(inner, tokens) if tree.data == "move_vp" else None
            if loaded is not None and isinstance(_actee(pairs), Designator):
                # "take the tray to the table, with the cups on it": the cups put on it first
                m.loads.append((_load_thing(loaded, tokens, m), _actee(pairs)))
                continue
            on_manner = on_manner or _tok(inner.children[0], tokens).category == "ON"
            if tree.data == "dma_vp" and on_manner:
                raise SentenceError(f"{verb.text!r} ... on: a place, not a manner", m.sentence)
            manners.append(_manner(inner, tokens, m))
    m.loading = False
    if manners:
        pairs.append((K("manner"), _composed(manners, m)))
    keys = [k for k, _ in pairs]
    if benefactive is not None and K("placement") not in keys and K("recipient") not in keys \
            and tree.data == "move_vp":
        pairs.append((K("recipient"), benefactive))
        keys.append(K("recipient"))
    back = _where_it_was(verb, _actee(pairs), m) if tree.data == "move_vp" and K("placement") not in keys \
        and K("recipient") not in keys and not on_manner and _actee(pairs) in m.salient \
        and (not sense.to_speaker or m.destination is not None) else None
    if back is not None:   # "take the mug to the table and bring it back": where it stood before
        m.notes.append(f"read {verb.text!r} with no place as on {_phrase(back)}, where it was")
        pairs.append((K("placement"), Designator("a", Symbol("location"), ((Symbol("on"), back),))))
        keys.append(K("placement"))
    if tree.data == "move_vp" and K("placement") not in keys and K("recipient") not in keys \
            and sense.alone is None and m.destination is not None and not on_manner \
            and not _part_of(m.destination, _actee(pairs)) \
            and not (head is not None and any(t.data == "np_mod" for t in head.iter_subtrees())):
        # "go to the table and put it down": no place said at all (not even one read as where the thing is)
        m.notes.append(f"read {verb.text!r} with no place as on {_phrase(m.destination)}, where the robot went")
        pairs.append((K("placement"), Designator("a", Symbol("location"), ((Symbol("on"), m.destination),))))
        keys.append(K("placement"))
    if len(set(keys)) != len(keys):
        raise SentenceError("a phrase of the same kind twice for one action", m.sentence)
    if tree.data == "move_vp" and K("placement") not in keys and K("recipient") not in keys and sense.to_speaker \
            and not on_manner:
        pairs.append((K("recipient"), Symbol("me")))   # "can you bring the cup?": to the one who asks
        keys.append(K("recipient"))
    if tree.data == "move_vp" and K("placement") not in keys and K("recipient") not in keys:
        if sense.alone is None:
            raise SentenceError(f"{verb.text!r} needs a place: say where to (\"{verb.text} ... on the tray\")",
                                m.sentence, verb.position)
        if on_manner:
            raise SentenceError(f"{verb.text!r} ... on: where the thing is, not a manner", m.sentence)
        pairs[0] = (K(sense.alone[0]), Symbol(sense.alone[1]))   # "take the cup": what the verb means with no place
    m.attend(_actee(pairs))
    return Semspec(_grasp_found(pairs))


def _filled(verb: Token, head: Tree, mods: list[Tree], tokens: list[Token], m: Meaning) -> tuple[Tree, list[Tree]]:
    """A filling verb's things (its "with" phrase) and its mods with the place filled in its stead
    ("fill the tray with two cups": the cups, on the tray)."""
    with_mod = next((mod for mod in mods if mod.children[0].data in ("manner", "loaded")
                     and _tok(mod.children[0].children[0], tokens).text == "with"), None)
    if head.data == "nps" and len(head.children) == 1:
        head = head.children[0]
    if with_mod is None or head.data != "np" or any(t.data == "np_mod" for t in head.iter_subtrees()):
        raise SentenceError(f"{verb.text!r} needs what to put there: say \"{verb.text} the tray with the cups\"",
                            m.sentence, verb.position)
    where: list[Any] = [("ON", -1), head]   # no word of its own: on it
    place: Tree = Tree("mod", [Tree("place", where)])
    said = with_mod.children[0]   # "fill the tray with the red, green and blue cups": the list
    things = said.children[1] if said.data == "manner" else Tree("nps", said.children[1:])
    return things, [place, *(mod for mod in mods if mod is not with_mod)]


def _where_it_was(verb: Token, thing: Any, m: Meaning) -> Any:
    """What the thing a verb of moving said with "back" ("bring it back", "put the cups back") stood on
    at the start (where it is described as standing, else the one support the scene puts every such
    thing on), or None: no "back", or the scene does not tell."""
    if not verb.text.endswith(" back") or m.facts is None or not isinstance(thing, Designator):
        return None
    said = _prop(thing, "on")
    if isinstance(said, Designator):
        return said
    name, kind, colour = _prop(thing, "name"), _prop(thing, "type"), _prop(thing, "color")
    things = [t for t in m.facts.things if not t.furniture and
              (t.name == name.name if isinstance(name, Symbol) else
               (not isinstance(kind, Symbol) or t.type == kind.name) and
               (not isinstance(colour, Symbol) or t.color == colour.name))]
    supports = {t.on for t in things}
    on = supports.pop() if len(supports) == 1 else None
    support = next((t for t in m.facts.things if t.name == on), None) if on is not None else None
    if on is None or support is None:
        return None
    return Designator("an", Symbol("object"), ((Symbol("type"), Symbol(support.type)), (Symbol("name"), Symbol(on))))


def _as_many_as_fit(verb: Token, things: Any, filled: Tree, tokens: list[Token], m: Meaning) -> Any:
    """Filling a thing with all of a kind ("fill the tray with cups") is as many as the scene says fit
    on it (its ``holds``), the rest left where they are; the reading's note says how many. A number
    said ("with two cups"), several things named, or a scene that says nothing of it: as read."""
    if m.facts is None or not isinstance(things, Designator) or _prop(things, "quantity") != Symbol("all"):
        return things
    kind, colour = _prop(things, "type"), _prop(things, "color")
    if not isinstance(kind, Symbol) or any(p[0].name not in ("type", "color", "quantity") for p in things.properties):
        return things
    if filled.data == "nps" and len(filled.children) == 1:
        filled = filled.children[0]
    target = _np(filled, tokens, replace(m, notes=[], mentions=[], salient=[])) if filled.data == "np" else None
    where = _prop(target, "type") if isinstance(target, Designator) else None
    holders = [t for t in m.facts.candidates(where.name, None) if not t.furniture] if isinstance(where, Symbol) else []
    most = {kind_: n for kind_, n in holders[0].holds}.get(kind.name) if len(holders) == 1 else None
    count = len(m.facts.candidates(kind.name, colour.name if isinstance(colour, Symbol) else None))
    if most is None or count <= most:
        return things
    m.notes.append(f"read {verb.text!r} as putting as many as fit: {most} of the {count} {kind.name}s "
                   f"(the {where.name} holds {most}; the rest stay where they are)")  # type: ignore[union-attr]
    props = tuple((Symbol("quantity"), most) if p[0].name == "quantity" else p for p in things.properties)
    return Designator(things.article, things.kind, props)


def _grasp_found(pairs: list[tuple[Keyword, Any]]) -> list[tuple[Keyword, Any]]:
    """A grasp of a thing described by where it is or by no type ("grab something from the table"), or
    said in several phrases, is picking it up: the plan finds the one thing meant in the scene first
    (several things meant: the gripper holds one at a time)."""
    if pairs[0] != (K("dispositivematerialaction"), Symbol("grasp")):
        return pairs
    actee = _actee(pairs)
    if isinstance(actee, tuple) and actee:   # "grab the green one, the green cup": the one thing they name
        return [(K("dispositivematerialaction"), Symbol("pick")), *pairs[1:]]
    if isinstance(actee, Designator) and (_prop(actee, "type") is None or
                                          any(p[0].name in ("on", "in", "with", "side", "near", "leftof", "rightof", "infront", "behind")
                                              for p in actee.properties)):
        return [(K("dispositivematerialaction"), Symbol("pick")), *pairs[1:]]
    return pairs


def _phrase(d: Any) -> str:
    name = _prop(d, "name")
    kind = _prop(d, "type")
    return str(name.name if isinstance(name, Symbol) else f"the {kind.name if isinstance(kind, Symbol) else 'place'}")


def _extent(tree: Tree, pairs: list[tuple[Keyword, Any]], tokens: list[Token],
            m: Meaning) -> tuple[list[tuple[Keyword, Any]], int]:
    """"two at a time"; "two cups at a time": all of them, two per trip (the count is the extent)."""
    first = _tok(tree.children[0], tokens)
    if first.category == "NUM":
        return pairs, first.meaning
    actee = _actee(pairs)
    n = _prop(actee, "quantity")
    if not isinstance(n, int):
        raise SentenceError("'at a time' needs a number: say how many (\"two at a time\")", m.sentence, first.position)
    props = tuple((Symbol("quantity"), Symbol("all")) if p[0].name == "quantity" else p for p in actee.properties)
    every = Designator(actee.article, actee.kind, props)
    m.last_object = every
    return [(k, every if k is K("actee") else v) for k, v in pairs], n


def _actee(pairs: list[tuple[Keyword, Any]]) -> Any:
    return next((v for k, v in pairs if k is K("actee")), None)


def _declare(tree: Tree, tokens: list[Token], m: Meaning) -> Semspec:
    """A declarative that states a goal: "the mug goes on the table", "I want the cup on the tray",
    "make sure the cup is on the tray" are put commands; "the cup is on the kitchen table" only says
    where a thing is (it names it for "it")."""
    leaves = [c for c in tree.children if not isinstance(c, Tree)]
    frame = [_tok(c, tokens) for c in leaves]
    head = next(c for c in tree.children if isinstance(c, Tree) and c.data in ("np", "nps"))
    place = next((c for c in tree.children if isinstance(c, Tree) and c.data == "place"), None)
    after_verb = [c for c in tree.children if isinstance(c, Tree) and c.data in ("np", "nps")][1:]
    if place is None and after_verb and any(_tok(c, tokens).category == "VERB_GO" for c in leaves):
        place = Tree("place", [("PREP_DIR", -1), after_verb[0]])   # "moved to" took the "to" along
    mods = [c for c in tree.children if isinstance(c, Tree) and c.data == "mod"]
    if any(t.category == "HAS" for t in frame):   # "the dining table needs the red cup": put it there
        where, wanted = [c for c in tree.children if isinstance(c, Tree) and c.data in ("np", "nps")]
        target = _np(where, tokens, m, remember=False, place=True)
        return Semspec([(K("affectingspatialaction"), Symbol("put")), (K("actee"), _nps(wanted, tokens, m)),
                        (K("placement"), Designator("a", Symbol("location"), ((Symbol("on"), target),)))])
    frame = [t for t in frame if not t.category.startswith("VERB_") or t.category == "VERB_GO"]
    opener = frame[0] if frame and frame[0].category in ("ENSURE", "WANT") else None
    copula = next((t for t in frame if t.category == "BE"), None)
    if opener is None and copula is not None:   # where a thing is: a fact, no command
        actee = _nps(head, tokens, m)
        if place is not None and isinstance(actee, Designator):
            relation, target = _place(place, tokens, m, actee).properties[0]
            m.last_object = Designator(actee.article, actee.kind, (*actee.properties, (relation, target)))
        raise _NoCommand()
    m.loading = True
    actee = _nps(head, tokens, m)
    pairs: list[tuple[Keyword, Any]] = [(K("affectingspatialaction"), Symbol("put")), (K("actee"), actee)]
    if opener is None and place is not None and \
            not any(t.category.startswith("VERB_") or t.category == "GOES" for t in (_tok(c, tokens) for c in leaves)):
        m.notes.append("no verb: read as 'put' (a thing and where it goes)")   # "red cup, dining table"
    if place is None:   # "I want the red cup": bring it to the speaker
        pairs.append((K("recipient"), Symbol("me")))
    elif _to_person(place):
        pairs.append((K("recipient"), Symbol(_person(place, tokens, m))))
    else:
        pairs.append((K("placement"), _place(place, tokens, m, actee)))
    for mod in mods:
        inner = mod.children[0]
        loaded = _load_of(inner, tokens) if inner.data in ("manner", "loaded") else None
        if loaded is not None and isinstance(actee, Designator):   # "..., with the red cup on it"
            m.loads.append((_load_thing(loaded, tokens, m), actee))
        elif inner.data == "manner":
            pairs.append((K("manner"), _manner(inner, tokens, m)))
        elif inner.data == "extent":
            pairs.append((K("extent"), Semspec([(K("quantity"), _tok(inner.children[0], tokens).meaning)])))
        else:
            raise SentenceError("a goal stated with more than one place", m.sentence)
    m.loading = False
    keys = [k for k, _ in pairs]
    if len(set(keys)) != len(keys):
        raise SentenceError("a phrase of the same kind twice for one action", m.sentence)
    return Semspec(pairs)


class _NoCommand(SentenceError):
    """A clause that states a fact and asks for nothing."""

    def __init__(self) -> None:
        super().__init__("the sentence says where things are but asks for nothing to be done")


def _go(verb: Token, head: Tree | None, mods: list[Tree], lead: Tree | None, tokens: list[Token],
        m: Meaning, part_leaf: Any = None) -> Semspec:
    """Going somewhere: the destination is near what is named (the base stands beside a table, never
    on it), by a part of it where one is said ("go to the end of the table", "move to the left of the
    table"); "come here" is going to the speaker."""
    sense: VerbSense = verb.meaning
    if sense.refuse is not None:
        raise SentenceError(f"{verb.text!r}: {sense.refuse}", m.sentence, verb.position)
    pairs: list[tuple[Keyword, Any]] = [(K(sense.process), Symbol(sense.value))]
    if head is None and sense.to_start and m.facts is not None:   # "come back": to where the robot started
        start = m.facts.start_furniture()
        if start is not None:
            m.notes.append(f"read {verb.text!r} as going back to {start.name}, the furniture nearest where "
                           f"the robot started")
            target = Designator("an", Symbol("object"), ((Symbol("type"), Symbol(start.type)),
                                                         (Symbol("name"), Symbol(start.name))))
            return Semspec([*pairs, (K("destination"), Designator("a", Symbol("location"), ((Symbol("near"), target),)))])
    if head is None:
        raise SentenceError(f"{verb.text!r} where? say where to go (\"go to the kitchen table\")", m.sentence,
                            verb.position)
    if head.data == "place" and _to_person(head):
        pairs.append((K("recipient"), Symbol(_person(head, tokens, m))))
        return Semspec(pairs)
    if head.data == "place" and len(head.children) < 2:   # "go over there": the place named last
        target = _pronoun(_tok(head.children[0], tokens), m, True, None)
    elif head.data == "place":
        target = _np(head.children[-1], tokens, m, remember=False, place=True)
        part_leaf = _part_leaf(head) or part_leaf
    else:
        target = _np(head, tokens, m, remember=False, place=True)
    m.mention(target)
    m.attend(target)
    m.places.append(target)
    m.destination = target
    where: tuple[tuple, ...] = ((Symbol("near"), target),)
    if isinstance(target, Designator) and target.kind == Symbol("room"):   # "go to the kitchen": into it
        where = ((Symbol("in"), target),)
    part = _part(part_leaf, target, tokens, m) if part_leaf is not None else None
    if part is None and head.data == "place":
        part = _side_part(_tok(head.children[0], tokens), target, m)
    if part is not None:
        where = (*where, (Symbol("part"), Symbol(part)))
    pairs.append((K("destination"), Designator("a", Symbol("location"), where)))
    manners = [] if lead is None else [_manner(lead, tokens, m)]
    for mod in mods:
        inner = mod.children[0]
        if inner.data == "manner" and _tok(inner.children[0], tokens).category == "MANNER":
            manners.append(_manner(inner, tokens, m))
        else:
            raise SentenceError(f"{verb.text!r} takes one place to go to", m.sentence)
    if manners:
        pairs.append((K("manner"), _composed(manners, m)))
    return Semspec(pairs)


def _everything_on(head: Tree, tokens: list[Token], m: Meaning) -> list[tuple[Keyword, Any]]:
    """"clear the kitchen table": the actee is everything on it, the source the place itself."""
    where = _np(head.children[0] if head.data == "nps" else head, tokens, m, remember=False, place=True)
    actee = Designator("an", Symbol("object"), ((Symbol("quantity"), Symbol("all")), (Symbol("on"), where)))
    m.last_object = actee
    m.mention(actee)
    return [(K("actee"), actee), (K("source"), Designator("a", Symbol("location"), ((Symbol("on"), where),)))]


def _to_someone_in(place: Tree, tokens: list[Token]) -> bool:
    """A place that is a person described by where they are ("to the person in the living room")."""
    return any(not isinstance(c, Tree) and c[0] == "WHO" for c in place.children)


def _to_person(place: Tree) -> bool:
    last = place.children[-1]
    return not isinstance(last, Tree) and last[0] in ("PERSON", "HERE")


def _person(place: Tree, tokens: list[Token], m: Meaning) -> str:
    return _person_meant(_tok(place.children[-1], tokens), m)


def _person_meant(t: Token, m: Meaning) -> str:
    """The person a PERSON word means: "him" or "her" is the person named last; a name or "me" itself
    (and the one "him" or "her" means from now on)."""
    if t.category != "PERSON":
        return str(t.meaning)
    if t.meaning in ("him", "her"):
        if m.last_person is None:
            raise SentenceError(f"{t.text!r} refers to nobody named before it", m.sentence, t.position)
        return m.last_person
    if t.meaning not in ("me", "us"):
        m.last_person = str(t.meaning)
    return str(t.meaning)


def _taken_from(pairs: list, relation: Symbol, where: Designator, m: Meaning) -> list:
    """The actee "from" a place is what is there: ``(on WHERE)`` joins each object designator."""
    def located(d: Any) -> Any:
        if isinstance(d, tuple):
            return tuple(located(x) for x in d)
        if not isinstance(d, Designator) or any(p[0].name in ("on", "in") for p in d.properties):
            return d
        return Designator(d.article, d.kind, (*d.properties, (relation, where)))

    out = [(k, located(v)) if k is K("actee") else (k, v) for k, v in pairs]
    actee = dict(out).get(K("actee"))
    if actee is not None:
        m.last_object = actee   # "take a mug from the table and put it ...": it is that mug
    return out


def _nps(tree: Tree, tokens: list[Token], m: Meaning) -> Any:
    """One noun phrase, or several ("both the red mug and the blue mug"): a list of designators."""
    phrases = [c for c in tree.children if isinstance(c, Tree)]
    if len(phrases) == 1:
        return _np(phrases[0], tokens, m)
    cut = next((i for i, c in enumerate(tree.children) if not isinstance(c, Tree) and c[0] == "EXCEPT"), None)
    if cut is not None and sum(isinstance(c, Tree) for c in tree.children[:cut]) > 1:
        return _listed_except(tree.children[:cut], tree.children[cut:], tokens, m)
    if cut is not None:
        buts = [_np(p, tokens, m, remember=False) for p in phrases[1:]]
        first = next((c for c in phrases[0].children if not isinstance(c, Tree)), None)
        indefinite = first is not None and _tok(first, tokens).category == "DET" and _tok(first, tokens).meaning == "indefinite"
        return _except(_whole(phrases[0], buts, tokens, m), buts, m, any_one=indefinite)
    designators = [_np(p, tokens, m) for p in phrases]
    kinds = [_prop(d, "type") for d in designators]
    shared = False
    for i, d in enumerate(designators):   # "the red and the blue cup": the red one is a cup too
        if kinds[i] is None and isinstance(d, Designator):
            kind = next((k for k in kinds[i + 1:] if k is not None), None)
            if kind is not None:
                designators[i] = Designator(d.article, d.kind, ((Symbol("type"), kind), *d.properties))
                shared = True
    if shared:   # "the red and the blue cups": one of each, the plural is the two together
        designators = [Designator(d.article, d.kind, tuple(p for p in d.properties if p != (Symbol("quantity"), Symbol("all"))))
                       if isinstance(d, Designator) else d for d in designators]
        for d in designators:   # what "it" after them may mean is named after these ("... on the tray and carry it")
            m.mention(d)
    out = tuple(designators)
    m.last_object = out
    return out


def _whole(phrase: Tree, buts: list[Any], tokens: list[Token], m: Meaning) -> Any:
    """What an exception is taken from: the phrase's things; "the ones" / "those" with nothing named
    before it but the exception ("put the ones that are not red on the tray") is every thing that can be
    moved (noted)."""
    said = [_tok(c, tokens) for c in phrase.scan_values(lambda v: isinstance(v, tuple) and len(v) == 2)]
    earlier = None if m.last_object in buts else m.last_object
    if not any(t.category == "PRON" for t in said) or any(t.category in ("NOUN", "NAME") for t in said) \
            or _several(earlier) or m.facts is None or not all(isinstance(b, Designator) for b in buts):
        return _np(phrase, tokens, m, remember=False)
    # "the ones" after one thing, or after nothing: things of its kind, or of the kind the exception names
    kinds = {_prop(earlier, "type")} if isinstance(earlier, Designator) and _prop(earlier, "type") is not None \
        else {Symbol(t.type) for b in buts for t in _described(b, m, None)}
    kind = next(iter(kinds)) if len(kinds) == 1 else None
    words = " ".join(t.text for t in said)
    m.notes.append(f"read {words!r} as every {kind.name if kind is not None else 'thing'}")
    return Designator("an", Symbol("object"), (*(((Symbol("type"), kind),) if kind is not None else ()),
                                                (Symbol("quantity"), Symbol("all"))))


def _prop(d: Any, key: str) -> Any:
    if not isinstance(d, Designator):
        return None
    return next((p[1] for p in d.properties if p[0].name == key), None)


def _listed_except(listed: list[Any], said: list[Any], tokens: list[Token], m: Meaning) -> Any:
    """"the red cup and the blue cup but not the green one": the things listed, less those the exception
    names; an exception that names none of them only says what is not moved (the note says so), and one
    that names nothing in the scene is refused, naming it."""
    things = _nps(Tree("nps", listed), tokens, m)
    buts = [_np(p, tokens, m, remember=False) for p in said if isinstance(p, Tree)]   # said[0]: "but not"
    if any(_prop(d, "quantity") is not None for d in things):   # "..., the other one": "the one cup except the
        _except(things[-1], buts, m)                            # green cup" is the kind's own (its refusal)
        raise SentenceError("an exception after a whole kind is that kind's, not the list's", m.sentence)
    if m.facts is None or not all(isinstance(b, Designator) for b in buts):
        raise SentenceError("'except' needs the scene's things to tell which are meant", m.sentence)
    left_out: set[str] = set()
    for but in buts:
        left_out |= {t.name for t in _described(but, m, _prop(things[0], "type"))}
    kept = tuple(d for d in things if not {t.name for t in _described(d, m, None)} <= left_out)
    if not kept:
        raise SentenceError("nothing is left once the exception is taken out", m.sentence)
    if len(kept) == len(things):
        m.notes.append(f"read {_said(said, tokens)!r} as saying what is left as it is: none of the things named")
    out = kept[0] if len(kept) == 1 else kept
    m.last_object = out
    return out


def _said(leaves: list[Any], tokens: list[Token]) -> str:
    """The words of a phrase's leaves and subtrees, as said."""
    out: list[str] = []
    for c in leaves:
        out.extend(_tok(x, tokens).text for x in (c.scan_values(lambda v: isinstance(v, tuple)) if isinstance(c, Tree) else [c]))
    return " ".join(out)


def _described(d: Designator, m: Meaning, kind: Any) -> list:
    """The scene's things designator ``d`` describes by type (else ``kind``), colour and name; none is
    refused, naming what the scene lacks ("all the cups except the purple one": no purple cup)."""
    own = _prop(d, "type")
    kind_name = own.name if isinstance(own, Symbol) else kind.name if isinstance(kind, Symbol) else None
    c = _prop(d, "color")
    name = _prop(d, "name")
    found = [t for t in m.facts.candidates(kind_name, c.name if isinstance(c, Symbol) else None)  # type: ignore[union-attr]
             if name is None or t.name == name.name]
    if not found:
        what = " ".join(x for x in (c.name if isinstance(c, Symbol) else None, kind_name or "thing") if x)
        raise SentenceError(f"the scene has no {what} to leave out", m.sentence)
    return found


def _except(whole: Any, buts: list[Any], m: Meaning, any_one: bool = False) -> Any:
    """"all the cups except the red one (and the blue one)": the scene's things the first phrase names
    that the others do not, by name (the scene says which they are); ``any_one``: "a cup but the red one",
    "another cup": one of them, any (the first in the scene's order)."""
    if m.facts is None or not isinstance(whole, Designator) or not all(isinstance(b, Designator) for b in buts):
        raise SentenceError("'except' needs the scene's things to tell which are meant", m.sentence)
    kind = _prop(whole, "type")
    kind_name = kind.name if isinstance(kind, Symbol) else None

    def matching(d: Designator, kind_name: str | None) -> list:
        c = _prop(d, "color")
        name = _prop(d, "name")
        return [t for t in m.facts.candidates(kind_name, c.name if isinstance(c, Symbol) else None)  # type: ignore[union-attr]
                if name is None or t.name == name.name]

    everything = matching(whole, kind_name)
    left_out = set()
    for but in buts:
        left_out |= {t.name for t in _described(but, m, kind)}
    kept = [t for t in everything if t.name not in left_out]
    if not kept:
        raise SentenceError("nothing is left once the exception is taken out", m.sentence)
    count = _prop(whole, "quantity")
    if any_one and count in (None, 1):   # "another cup", "a cup but the blue one": any of them
        kept = kept[:1]
    if count is None and len(kept) > 1:   # "the cup except the blue one": one cup, but which
        raise SentenceError(f"{len(kept)} {kind_name or 'thing'}s are left once the exception is taken out: "
                            f"name the one meant", m.sentence)
    if isinstance(count, int) and count != len(kept):   # "the other two" where three are left
        raise SentenceError(f"{len(kept)} {kind_name or 'thing'}s are left once the exception is taken out, "
                            f"not {count}: name the ones meant", m.sentence)
    named = tuple(Designator("an", Symbol("object"), ((Symbol("type"), Symbol(t.type)), (Symbol("name"), Symbol(t.name))))
                  for t in kept)
    out = named[0] if len(named) == 1 else named
    m.last_object = out
    return out


def _composed(manners: list[Any], m: Meaning) -> Any:
    """One manner, or an adverb with an instrument ("gently ... using the tray"): the list (ADVERB
    INSTRUMENT), which the shipped rules compose; two adverbs or two instruments are refused."""
    if len(manners) == 1:
        return manners[0]
    adverbs = [x for x in manners if isinstance(x, Symbol)]
    if len(manners) == 2 and len(adverbs) == 1:
        return (adverbs[0], next(x for x in manners if not isinstance(x, Symbol)))
    raise SentenceError("more than one manner for one action", m.sentence)


def _manner(tree: Tree, tokens: list[Token], m: Meaning) -> Any:
    first = _tok(tree.children[0], tokens)
    if tree.data == "loaded":   # "with the red and blue cups" not on what is moved: no one thing to use
        raise SentenceError(f"{first.text!r} and several things: only what the moved thing holds (\"with X and Y on it\")",
                            m.sentence)   # no word of its own: a reading's problem at a word says more
    if first.category == "MANNER":
        return Symbol(first.meaning)
    np = tree.children[1]
    thing = _plain_noun(np, tokens)
    actee = thing if thing is not None else _np(np, tokens, m, remember=False)
    return Semspec([(K("affectingspatialaction"), Symbol("use")), (K("actee"), actee)])


def _plain_noun(np: Tree, tokens: list[Token]) -> Symbol | None:
    """``the table`` / ``the tray`` as the paper writes them: just the noun's type."""
    leaves = [_tok(c, tokens) for c in np.children if not isinstance(c, Tree)]
    subtrees = [c for c in np.children if isinstance(c, Tree)]
    if subtrees or any(t.category not in ("DET", "NOUN", "MOD") for t in leaves):
        return None   # a modifier tells nothing apart: "the serving tray" is the tray
    leaves = [t for t in leaves if t.category != "MOD"]
    noun = leaves[-1]
    det = leaves[0].meaning if leaves[0].category == "DET" else None
    if noun.category != "NOUN" or noun.meaning[0] is None or noun.meaning[1] or det not in (None, "definite"):
        return None
    return Symbol(noun.meaning[0])


def _named_furniture(np: Tree, tokens: list[Token], m: Meaning) -> bool:
    """Whether a noun phrase names furniture ("the dining table"): what "set" sets."""
    leaves = [_tok(c, tokens) for c in np.children if not isinstance(c, Tree)]
    return any(t.category == "NAME" and t.meaning[0] in m.furniture for t in leaves)


def _set_object(np: Tree, tokens: list[Token], m: Meaning) -> Any:
    """What is set: a table, as the paper writes it (``table``), also when named ("the dining table")."""
    plain = _plain_noun(np, tokens)
    if plain is not None:
        return plain
    desig = _np(np, tokens, m)
    kind = _prop(desig, "type")
    if isinstance(kind, Symbol) and kind.name in m.furniture and len(desig.properties) <= 2:
        return kind
    return desig


def _np(tree: Tree, tokens: list[Token], m: Meaning, remember: bool = True, place: bool = False,
        actee: Any = None) -> Any:
    """A noun phrase as an object designator: type, colour, name, quantity, and where it is. ``it`` is
    the last object named, or (as a place, ``place``) the last thing named that is not the actee."""
    leaves = [c for c in tree.children if not isinstance(c, Tree)]
    if leaves and all(c[0] in ("DET", "COLOUR", "ADJ") for c in leaves) and leaves[-1][1] + 1 < len(tokens) \
            and tokens[leaves[-1][1] + 1].category in ("NOUN", "MOD"):
        raise SentenceError("an adjective's noun is the one said right after it", m.sentence)   # not "the red" + "cup"
    props: list[tuple] = []
    quantity: Any = None
    located = None
    adjectives: list[Token] = []
    partitive = False
    plural_number = None
    plural = False
    definite = False
    owner: Token | None = None
    future: list[Tree] = []
    for c in tree.children:
        if isinstance(c, Tree):  # np_mod: the cup on the tray
            prep = _tok(c.children[0], tokens)
            relation = "with" if prep.category == "WITH" else prep.meaning
            loaded = _load_of(c, tokens) if relation == "with" else None
            if loaded is not None and m.loading:   # "the tray with two cups on it": the cups are to be put on it
                future.append(loaded)
                continue
            if loaded is not None:   # "the table with the mugs on it": the table the mugs stand on
                located = (Symbol("with"), _uncounted(_np(loaded, tokens, m, remember=False)))
                continue
            if relation not in ("on", "in", "at", "with") and (place or _part_leaf(c) is not None):
                raise SentenceError(f"{prep.text!r} cannot tell which place is meant: say it by its name",
                                    m.sentence, prep.position)
            # "the cup next to the tray": which cup stands beside it is told once the robot looks (the plan
            # resolves it then); the scene says what stands on what before
            located = (Symbol("on" if relation == "at" else relation), _np(c.children[-1], tokens, m, remember=False))
            _described_part(c, located[1], tokens, m)
            continue
        t = _tok(c, tokens)
        if t.category == "PRON":
            them = _pronoun(t, m, place, actee)
            if quantity is None or not isinstance(them, Designator):
                return them
            # "one of them": that many of what was named
            props = [p for p in them.properties if p[0].name != "quantity"]
            return Designator(them.article, them.kind, (*props, (Symbol("quantity"), quantity)))
        if t.category == "DET" and isinstance(t.meaning, tuple) and t.meaning[0] == "possessive":
            definite, owner = True, t   # "my cup": the speaker's, where the scene says whose things are
        elif t.category == "DET":
            det = t.meaning
            definite = det == "definite"
            if isinstance(det, tuple) and det[0] == "plural":   # "some of the cups": a few, not all
                plural_number = det[1]
            elif isinstance(det, tuple):  # both: all of two
                quantity = det[1]
            elif det == "all":
                quantity = Symbol("all")
        elif t.category == "OF":
            partitive = True
        elif t.category == "NUM":
            quantity = t.meaning
        elif t.category == "COLOUR":
            props.append((Symbol("color"), Symbol(t.meaning)))
        elif t.category == "ADJ":
            adjectives.append(t)
        elif t.category == "MOD":
            noun = next((_tok(c, tokens) for c in tree.children if not isinstance(c, Tree) and c[0] == "NOUN"), None)
            if noun is not None and noun.meaning[0] in m.furniture:   # "the coffee table" is not a table of the scene's
                raise SentenceError(f"the scene has no {t.text} {noun.text} (its {noun.meaning[0]}s are not told "
                                    f"apart by {t.text!r})", m.sentence, t.position)
        elif t.category == "NOUN":
            kind, plural = t.meaning
            if kind is not None:
                props.insert(0, (Symbol("type"), Symbol(kind)))
            if plural and quantity is None:
                quantity = plural_number if plural_number is not None else Symbol("all")
        elif t.category == "NAME":
            kind, name = t.meaning
            props.insert(0, (Symbol("type"), Symbol(kind)))
            props.append((Symbol("name"), Symbol(name)))
    if plural_number is not None and quantity is None and partitive:
        quantity = plural_number
    if owner is not None:
        props = _owned(owner, props, m)
    if adjectives:
        props = _by_adjectives(adjectives, props, plural or quantity is not None, m, isinstance(quantity, int))
    if quantity is not None:
        props.append((Symbol("quantity"), quantity))
    if located is not None and located[0].name in ("nearest", "farthest") and quantity is None:
        props = _only_one(props, located, m)
        located = None if any(p[0].name == "name" for p in props) else located
    if located is not None:
        props.append(located)
    if props and props[0] == (Symbol("type"), Symbol("room")):   # "the kitchen": a room, where things are
        return Designator("a", Symbol("room"), tuple(p for p in props if p[0].name == "name"))
    earlier = m.last_object
    if definite and len(props) == 1 and props[0][0].name == "type" and isinstance(earlier, Designator) \
            and _prop(earlier, "type") == props[0][1] and _prop(earlier, "quantity") is None:
        return earlier   # "take the red cup, ... put the cup down": the cup named before
    desig = Designator("an", Symbol("object"), tuple(props))
    if remember:
        m.last_object = desig
    m.mention(desig)
    for loaded in future:   # as a place ("the table with the cups on it"), the cups go on what is moved there
        holder = actee if place and isinstance(actee, Designator) and _prop(actee, "type") is not None \
            and _prop(actee, "type").name not in m.furniture else desig
        m.loads.append((_np(loaded, tokens, m, remember=False), holder))
    return desig


def _pronoun(t: Token, m: Meaning, place: bool, actee: Any) -> Any:
    """What "it" / "them" / "that" refers to: as a place, the last thing named other than what is being
    moved ("go to the table and put the cup on it"); else the last object named, or for "it" after
    several things, the last one thing named since ("put the cups on the tray and carry it": the tray)."""
    if place and t.category in ("THERE", "HERE"):
        return _pointed_place(t, m, actee)
    if place:   # "take the tray to the table and put the cup on it": the thing moved before, not its place
        for thing in (*reversed(m.salient), *reversed(m.mentions)):
            if not _part_of(thing, actee):
                return thing
    if m.last_object is None:   # a thing may be named after it ("once you have it, ..."), a place not
        error = SentenceError if place else _NothingBefore
        raise error(f"{t.text!r} refers to nothing named before it", m.sentence, t.position)
    anchor = m.last_object[-1] if isinstance(m.last_object, list | tuple) and m.last_object else m.last_object
    if t.text == "it" and _several(m.last_object) and anchor in m.mentions:
        since = m.mentions[len(m.mentions) - m.mentions[::-1].index(anchor):]
        one = [thing for thing in since if isinstance(thing, Designator) and not _several(thing)
               and _prop(thing, "type") is not None and _prop(thing, "type").name not in m.furniture]
        if one:
            return one[-1]
    return m.last_object


def _pointed_place(t: Token, m: Meaning, actee: Any) -> Any:
    """What "there" / "over there" points at: the place said last before it ("go to the dining table and
    put the cup there"), else the last furniture or thing that holds others named before it ("pick up the
    tray, ... put the cup over there"); never what is being moved or a thing like it. Said with no place
    before, it is refused, asking which place (the context's place is put in before, by the discourse
    layer)."""
    for thing in reversed(m.places):
        if not _part_of(thing, actee) and not _like(thing, actee):
            return thing
    holders = {x.type for x in m.facts.things if x.furniture or x.holds} if m.facts is not None else set()
    for thing in reversed(m.mentions):
        kind = _prop(thing, "type") if isinstance(thing, Designator) else None
        if isinstance(kind, Symbol) and (kind.name in m.furniture or kind.name in holders) \
                and not _part_of(thing, actee) and not _like(thing, actee):
            return thing
    example = next((x.type for x in m.facts.things if x.furniture), None) if m.facts is not None else None
    hint = f", e.g. 'on the {example}'" if example else ""
    raise SentenceError(f"{t.text!r} refers to no place named before it: say which place{hint}", m.sentence,
                        t.position)


def _like(thing: Any, actee: Any) -> bool:
    """Whether ``thing`` is of the kind being moved ("put the red cup over there": not on a cup)."""
    members = actee if isinstance(actee, tuple | list) else (actee,)
    kinds = {_prop(a, "type") for a in members if isinstance(a, Designator)} - {None}
    return isinstance(thing, Designator) and _prop(thing, "type") in kinds and _prop(thing, "type") is not None


def _part_of(thing: Any, actee: Any) -> bool:
    """Whether ``thing`` is what is being moved or one of those things ("put the red and blue cups on it")."""
    if actee is None:
        return False
    members = actee if isinstance(actee, tuple) else (actee,)
    return thing == actee or thing in members or (isinstance(thing, tuple) and any(t in members for t in thing))


def _several(thing: Any) -> bool:
    """Whether a designator (or a list of them) is of more than one thing."""
    if isinstance(thing, list | tuple):
        return len(thing) > 1
    quantity = _prop(thing, "quantity") if isinstance(thing, Designator) else None
    return quantity is not None and (not isinstance(quantity, int) or quantity > 1)


def _owned(owner: Token, props: list[tuple], m: Meaning) -> list[tuple]:
    """A possessive resolved in the scene to the one thing it picks out (by name), or the properties
    as they are where the scene says nobody owns anything."""
    kind = next((p[1].name for p in props if p[0].name == "type"), None)
    colour = next((p[1].name for p in props if p[0].name == "color"), None)
    if any(p[0].name == "name" for p in props) or m.facts is None:
        return props
    try:
        things = m.facts.owned(owner.meaning[1], owner.text, kind, colour)
    except AdjectiveError as e:
        raise SentenceError(str(e), m.sentence, owner.position) from None
    if things is None:
        return props
    if len(things) > 1:
        raise SentenceError(f"{owner.text!r} leaves {len(things)} {(kind or 'thing')}s: name the one meant",
                            m.sentence, owner.position)
    rest = [p for p in props if p[0].name != "type"]
    return [(Symbol("type"), Symbol(things[0].type)), *rest, (Symbol("name"), Symbol(things[0].name))]


def _by_adjectives(adjectives: list[Token], props: list[tuple], plural: bool, m: Meaning,
                   counted: bool = False) -> list[tuple]:
    """Size and side adjectives, resolved in the scene to the things they pick out (by name); a side of
    things whose places are random until the robot looks ("the two cups nearest you") is resolved then."""
    kind = next((p[1].name for p in props if p[0].name == "type"), None)
    colour = next((p[1].name for p in props if p[0].name == "color"), None)
    if any(p[0].name == "name" for p in props) or m.facts is None:
        return props
    if kind is None and any(a.meaning[0] == "ordinal" for a in adjectives):
        kind = _ordinal_kind(adjectives, m)
    ordered = _ordered(adjectives, kind, colour, m)
    if ordered is not None:
        return [*props, *ordered]
    for adjective in adjectives:
        if adjective.meaning[0] == "side" and (counted or not plural) and len(m.facts.candidates(kind, colour)) > 1 and \
                any(t.position is None for t in m.facts.candidates(kind, colour)):
            # "the cup on the left": where each cup stands is told once the robot looks (the plan resolves it)
            return [*props, (Symbol("side"), Symbol(adjective.meaning[1]))]
        try:
            things = m.facts.pick(adjective.meaning, adjective.text, kind, colour, plural)
        except AdjectiveError as e:
            raise SentenceError(str(e), m.sentence, adjective.position) from None
        if len(things) == 1:
            kind = things[0].type
            rest = [p for p in props if p[0].name != "type"]
            return [(Symbol("type"), Symbol(kind)), *rest, (Symbol("name"), Symbol(things[0].name))]
    return props


LATER_POLES = ("edge", "middle")   # sides only the run measures: "the cup closest to the edge", "the middle one"


def _ordered(adjectives: list[Token], kind: str | None, colour: str | None, m: Meaning) -> list[tuple] | None:
    """"the second cup from the left", "the middle cup", "the cup closest to the edge": an order the
    robot sees only once it looks (``(side P)``, with ``(rank N)`` for the N-th in it), resolved by the
    plan then; refused where it cannot pick one thing (a rank past the things there are, the middle of
    an even number), and noted where there is one thing to pick from. None: no such adjective."""
    rank = next((a for a in adjectives if a.meaning[0] == "rank"), None)
    side = next((a for a in adjectives if a.meaning[0] == "side"), None)
    if rank is None and (side is None or side.meaning[1] not in LATER_POLES):
        return None
    assert m.facts is not None and side is not None
    things = m.facts.candidates(kind, colour)
    noun = kind or "thing"
    if rank is not None and rank.meaning[1] > len(things):
        raise SentenceError(f"{rank.text!r}: the scene has {len(things)} {noun}s, not {rank.meaning[1]}",
                            m.sentence, rank.position)
    if side.meaning[1] == "middle" and len(things) > 1 and len(things) % 2 == 0:
        raise SentenceError(f"{side.text!r}: of {len(things)} {noun}s none is in the middle; name the one meant",
                            m.sentence, side.position)
    if len(things) == 1:
        m.notes.append(f"read {side.text!r} as {things[0].name}: the scene has one {noun}")
        return [(Symbol("name"), Symbol(things[0].name))]
    return [(Symbol("side"), Symbol(side.meaning[1])), *([(Symbol("rank"), rank.meaning[1])] if rank is not None else [])]


def _only_one(props: list[tuple], located: tuple, m: Meaning) -> list[tuple]:
    """"the tray nearest the cup" where the scene has one tray: that one (a superlative among one thing
    picks nothing out; the note says so); else ``props`` as they are."""
    kind = next((p[1].name for p in props if p[0].name == "type"), None)
    colour = next((p[1].name for p in props if p[0].name == "color"), None)
    if m.facts is None or any(p[0].name == "name" for p in props) or kind is None:
        return props
    things = m.facts.candidates(kind, colour)
    if len(things) != 1:
        return props
    m.notes.append(f"read '{located[0].name}' as {things[0].name}: the scene has one {kind}")
    return [*props, (Symbol("name"), Symbol(things[0].name))]


def _ordinal_kind(adjectives: list[Token], m: Meaning) -> str | None:
    """"The fourth one" after "three of the four cups": an ordinal counts things of the kind named last
    (not every movable thing, the tray among them); the note says so."""
    earlier = m.last_object
    kind = _prop(earlier, "type") if isinstance(earlier, Designator) else None
    if not isinstance(kind, Symbol) or kind.name in m.furniture:
        return None
    word = next(a.text for a in adjectives if a.meaning[0] == "ordinal")
    m.notes.append(f"read 'the {word} one' as the {word} {kind.name} (the kind named before it)")
    return kind.name


def _place(tree: Tree, tokens: list[Token], m: Meaning, actee: Any = None) -> Designator:
    leaf: Any = tree.children[0]
    if leaf[0] == "THERE":   # "put it there": on the place named last
        target = _pronoun(_tok(leaf, tokens), m, True, actee)
        return Designator("a", Symbol("location"), ((Symbol("on"), target),))
    said = leaf[1] >= 0   # a place whose "to" a verb took along has none of its own
    relation = _tok(tree.children[0], tokens).meaning if said else "on"
    target = _np(tree.children[-1], tokens, m, remember=False, place=True, actee=actee)
    m.places.append(target)
    if relation in ("nearest", "farthest"):   # "the cup nearest the tray" says which thing, not where to
        raise SentenceError(f"{_tok(leaf, tokens).text!r} says which thing is meant, not where it goes",
                            m.sentence, _tok(leaf, tokens).position)
    modality = "on" if relation in ("to", "in", "at") else relation  # into a tray is onto it, here
    part_leaf = _part_leaf(tree)
    part = _part(part_leaf, target, tokens, m) if part_leaf is not None else None
    if part is None and said:
        part = _side_part(_tok(leaf, tokens), target, m)
    if part is not None:   # "on the end of the table": a region of its top
        if modality not in ("on", "near", "leftof", "rightof"):
            raise SentenceError(f"{_tok(part_leaf or leaf, tokens).text!r}: a part of a place is where things are "
                                f"put on it (\"on the end of the table\")", m.sentence, _tok(leaf, tokens).position)
        return Designator("a", Symbol("location"), ((Symbol("on"), target), (Symbol("part"), Symbol(part))))
    return Designator("a", Symbol("location"), ((Symbol(modality), target),))


def _part_leaf(tree: Tree) -> Any:
    """The PART word of a place or a where-phrase ("on the end of the table"), if it has one."""
    return next((c for c in tree.children if not isinstance(c, Tree) and c[0] == "PART"), None)


def _part(leaf: Any, target: Any, tokens: list[Token], m: Meaning) -> str | None:
    """The part a PART word names of ``target`` ("the end of the table": ``end``): only furniture has
    parts that are places (a refusal naming the word otherwise); "the head of" is read as either end."""
    word = _tok(leaf, tokens)
    part = str(word.meaning)
    kind = _prop(target, "type")
    if m.furniture and not (isinstance(kind, Symbol) and kind.name in m.furniture):
        what = f"the {kind.name}" if isinstance(kind, Symbol) else "that"
        raise SentenceError(f"{word.text!r}: {what} is not furniture; only furniture has parts that are places "
                            f"(\"the end of the table\")", m.sentence, word.position)
    name = word.text.split()[-2]
    if part == "end" and name in ("head", "foot"):
        m.notes.append(f"read {word.text!r} as either end of {_phrase(target)} (the scene does not say which is "
                       f"the {name})")
    elif name == "other" or word.text.split()[-3:-2] == ["other"]:
        m.notes.append(f"read {word.text!r} as the {part.replace('-', ' ')}, seen from where the robot starts")
    return part


def _side_part(prep: Token, target: Any, m: Meaning) -> str | None:
    """"put the cup on the right side of the table", "go to the left of the table": left or right of
    furniture is that side of its top, seen from where the robot starts (beside a thing on a table, it
    stays ``leftof`` / ``rightof`` that thing)."""
    side = {"leftof": "left", "rightof": "right"}.get(str(prep.meaning))
    kind = _prop(target, "type")
    if side is None or not (isinstance(kind, Symbol) and kind.name in m.furniture):
        return None
    return side


def _described_part(tree: Tree, where: Any, tokens: list[Token], m: Meaning) -> None:
    """"the cup at the end of the table": which thing is meant is told by the table it stands on (the
    scene says what stands on what, not where on it); a note says so."""
    leaf = _part_leaf(tree)
    if leaf is not None:
        _part(leaf, where, tokens, m)
        m.notes.append(f"read {_tok(leaf, tokens).text!r} in where a thing stands as all of {_phrase(where)}")


# -- the home: people, speech and questions ---------------------------------------------
def _who_me() -> Designator:
    return Designator("a", Symbol("person"), ((Symbol("name"), Symbol("me")),))


def _who(tree: Tree, tokens: list[Token], m: Meaning) -> Designator:
    """A person phrase as a person designator: ``(a person (name anna))`` ("Anna"; "me": the speaker,
    whom the scene names), ``(a person (in ROOM))`` ("a person in the bedroom"), ``(a person)``."""
    leaves = [c for c in tree.children if not isinstance(c, Tree)]
    first = _tok(leaves[0], tokens)
    if first.category == "PERSON":
        return Designator("a", Symbol("person"), ((Symbol("name"), Symbol(_person_meant(first, m))),))
    where = next((c for c in tree.children if isinstance(c, Tree)), None)
    if where is None:
        return Designator("a", Symbol("person"), ())
    prep = _tok(where.children[0], tokens)
    if prep.meaning not in ("in", "on", "at", "near"):
        raise SentenceError(f"{prep.text!r}: a person is found in a room (\"a person in the bedroom\")", m.sentence,
                            prep.position)
    room = _np(where.children[-1], tokens, m, remember=False)
    if not isinstance(room, Designator) or room.kind != Symbol("room"):
        raise SentenceError(f"{prep.text!r}: a person is looked for in a room (\"a person in the bedroom\"), "
                            f"not by {_phrase(room)}", m.sentence, prep.position)
    return Designator("a", Symbol("person"), ((Symbol("in"), room),))


def _to_someone(tree: Tree, whom: Tree, tokens: list[Token], m: Meaning) -> Semspec:
    """"find Anna", "look for a person in the bedroom": finding a person; "go to Bob": going near them."""
    verb = _tok(next(c for c in tree.children if not isinstance(c, Tree) and c[0].startswith("VERB_")), tokens)
    sense: VerbSense = verb.meaning
    if sense.refuse is not None:
        raise SentenceError(f"{verb.text!r}: {sense.refuse}", m.sentence, verb.position)
    person = _who(whom, tokens, m)
    if any(isinstance(c, Tree) and c.data == "mod" for c in tree.children):
        raise SentenceError(f"{verb.text!r} someone: semplan finds or goes to a person, without more",
                            m.sentence, verb.position)
    if tree.data == "go_vp":
        return Semspec([(K(sense.process), Symbol(sense.value)),
                        (K("destination"), Designator("a", Symbol("location"), ((Symbol("near"), person),)))])
    if sense.value != "find":
        raise SentenceError(f"{verb.text!r} someone: semplan can find a person, bring them things and speak "
                            f"to them", m.sentence, verb.position)
    return Semspec([(K(sense.process), Symbol(sense.value)), (K("actee"), person)])


def _say(tree: Tree, tokens: list[Token], m: Meaning) -> Semspec:
    """"say hello to Anna", "tell Bob good night", "tell me how many cups are on the table", "greet
    Anna": GUM's saying, with its addressee (the speaker when none is said) and its verbiage (what is
    said, or the question whose answer is said)."""
    children = list(tree.children)
    lead = children.pop(0) if isinstance(children[0], Tree) and children[0].data == "lead" else None
    verb = _tok(children[0], tokens)
    sense: VerbSense = verb.meaning
    whom = next((c for c in children if isinstance(c, Tree) and c.data == "who"), None)
    saying = next((_tok(c, tokens) for c in children if not isinstance(c, Tree) and c[0] == "SAYING"), None)
    asked = next((c for c in children if isinstance(c, Tree) and c.data == "question"), None)
    if any(isinstance(c, Tree) and c.data == "mod" for c in children):
        raise SentenceError(f"{verb.text!r}: say what to whom, without more (\"say hello to Anna\")", m.sentence,
                            verb.position)
    addressee = _who(whom, tokens, m) if whom is not None else _who_me()
    if asked is not None:
        verbiage: Any = _question(asked, tokens, m)
    elif saying is not None:
        verbiage = saying.text
    elif sense.value == "greet":
        verbiage = None
    else:
        raise SentenceError(f"{verb.text!r} what? say what to say (\"say hello to Anna\"); semplan says "
                            f"greetings and answers to questions", m.sentence, verb.position)
    pairs: list[tuple[Keyword, Any]] = [(K(sense.process), Symbol(sense.value)), (K("addressee"), addressee)]
    if verbiage is not None:
        pairs.append((K("verbiage"), verbiage))
    if lead is not None:
        pairs.append((K("manner"), _manner(lead, tokens, m)))
    return Semspec(pairs)


def _question(tree: Tree, tokens: list[Token], m: Meaning) -> Semspec:
    """"how many cups are on the dining table": ``[(:query . how-many) (:actee . (an object (type cup)
    (quantity all) (on ...)))]``; "what is on the tray": the things on it. The robot answers from what it
    sees there, so the phrase describes what to look at, not an answer."""
    query = _tok(tree.children[0], tokens)
    head = next((c for c in tree.children if isinstance(c, Tree) and c.data == "np"), None)
    place = next((c for c in tree.children if isinstance(c, Tree) and c.data == "place"), None)
    if head is not None:
        if query.meaning != "how-many":
            raise SentenceError(f"{query.text!r} ...: ask what is somewhere (\"what is on the tray\") or how "
                                f"many things are (\"how many cups are on the table\")", m.sentence, query.position)
        thing = _np(head, tokens, m, remember=False)
        thing = Designator(thing.article, thing.kind, tuple(p for p in thing.properties if p[0].name != "quantity"))
    else:
        if query.meaning != "what":
            raise SentenceError(f"{query.text!r} what? say of what (\"how many cups are on the table\")",
                                m.sentence, query.position)
        thing = Designator("an", Symbol("object"), ())
    if place is not None:
        relation, target = _place(place, tokens, m).properties[0]
        if isinstance(target, Designator) and target.kind == Symbol("room"):
            relation = Symbol("in")   # "in the bedroom": in the room, not on it
        if relation.name not in ("on", "in"):
            raise SentenceError("a question asks what is on or in a place (\"what is on the tray\")", m.sentence,
                                query.position)
        thing = Designator(thing.article, thing.kind, (*thing.properties, (relation, target)))
    if not any(p[0].name in ("on", "in") for p in thing.properties):
        raise SentenceError(f"{query.text!r} ... where? say where to look (\"on the dining table\")", m.sentence,
                            query.position)
    props = (*thing.properties, (Symbol("quantity"), Symbol("all")))
    return Semspec([(K("query"), Symbol(query.meaning)), (K("actee"), Designator("an", Symbol("object"), props))])
