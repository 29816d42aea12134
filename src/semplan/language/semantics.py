"""From a parse tree to a semspec: verbs to GUM process types, noun phrases to object designators,
spatial prepositions to GUM-Space placements, manners, the client and coordination.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from lark import Tree

from semplan.language.lexicon import SentenceError, Token
from semplan.lisp.types import Designator, Keyword, Symbol
from semplan.semspec.semspec import Semspec

K = Keyword


@dataclass
class Meaning:
    """What a reading carries along: the sentence (for errors) and the last object named (for "it")."""

    sentence: str
    last_object: Any = None


def _tok(leaf: Any, tokens: list[Token]) -> Token:
    """The token a parse-tree leaf stands for (a leaf is ``(category, token index)``)."""
    return tokens[leaf[1]]


def reading_semspec(tree: Tree, tokens: list[Token], meaning: Meaning) -> Semspec:
    commands = [c for c in tree.children if isinstance(c, Tree)]
    semspecs = [_command(c, tokens, meaning) for c in commands]
    out = semspecs[-1]
    for s in reversed(semspecs[:-1]):
        out = Semspec([(K("conjunction"), Symbol("and")), (K("first"), s), (K("then"), out)])
    return out


def _command(tree: Tree, tokens: list[Token], m: Meaning) -> Semspec:
    children = list(tree.children)
    lead = children.pop(0) if isinstance(children[0], Tree) and children[0].data == "lead" else None
    verb = _tok(children[0], tokens)
    process, value = verb.meaning[:2]
    pairs: list[tuple[Keyword, Any]] = [(K(process), Symbol(value))]
    rest = children[1:]
    mods = [c for c in rest if isinstance(c, Tree) and c.data == "mod"]
    head = next((c for c in rest if isinstance(c, Tree) and c.data in ("np", "nps", "place")), None)
    recipient = next((c for c in rest if isinstance(c, Tree) and c.data == "recipient"), None)
    if tree.data == "go_vp":
        if head is not None and head.data == "place":
            pairs.append((K("destination"), _place(head, tokens, m)))
        elif head is not None:
            target = _np(head, tokens, m)
            pairs.append((K("destination"), Designator("a", Symbol("location"), ((Symbol("near"), target),))))
    elif head is not None:
        if tree.data == "set_vp":
            pairs.append((K("actee"), _set_object(head, tokens, m)))
        else:
            pairs.append((K("actee"), _nps(head, tokens, m)))
    if recipient is not None:   # "bring me the cup": the person it is for (GUM's recipient)
        pairs.append((K("recipient"), Symbol(_tok(recipient.children[0], tokens).meaning)))
    manners: list[Any] = [] if lead is None else [_manner(lead, tokens, m)]   # "gently move ..."
    for mod in mods:
        inner = mod.children[0]
        if inner.data == "place" and tree.data == "dma_vp":
            raise SentenceError(f"{verb.text!r} takes no place to put things", m.sentence)
        if inner.data == "place" and _to_person(inner):
            pairs.append((K("recipient"), Symbol(_tok(inner.children[-1], tokens).meaning)))   # "... to me"
        elif inner.data == "place":
            if any(k is K("placement") for k, _ in pairs):
                raise SentenceError("two places for one action", m.sentence)
            pairs.append((K("placement"), _place(inner, tokens, m)))
        elif inner.data == "source":   # GUM-Space's source: where the thing is taken from
            relation = Symbol(_tok(inner.children[0], tokens).meaning)   # from X: it is on X
            where = _np(inner.children[1], tokens, m, remember=False)
            pairs.append((K("source"), Designator("a", Symbol("location"), ((relation, where),))))
            pairs = _taken_from(pairs, relation, where, m)
        elif inner.data == "client":
            pairs.append((K("client"), Semspec([(K("quantity"), _tok(inner.children[1], tokens).meaning)])))
        elif inner.data == "extent":
            pairs.append((K("extent"), Semspec([(K("quantity"), _tok(inner.children[0], tokens).meaning)])))
        else:
            if tree.data == "dma_vp" and _tok(inner.children[0], tokens).category == "ON":
                raise SentenceError(f"{verb.text!r} ... on: a place, not a manner", m.sentence)
            manners.append(_manner(inner, tokens, m))
    if len(manners) > 1:
        raise SentenceError("more than one manner for one action", m.sentence)
    if manners:
        pairs.append((K("manner"), manners[0]))
    keys = [k for k, _ in pairs]
    if len(set(keys)) != len(keys):
        raise SentenceError("a phrase of the same kind twice for one action", m.sentence)
    if tree.data == "move_vp" and K("placement") not in keys and K("recipient") not in keys:
        alone = verb.meaning[2] if len(verb.meaning) > 2 else None
        if alone is None:
            raise SentenceError(f"{verb.text!r} needs a place: say where to (\"{verb.text} ... on the tray\")",
                                m.sentence, verb.position)
        pairs[0] = (K(alone[0]), Symbol(alone[1]))   # "take the cup": what the verb means with no place
    return Semspec(pairs)


def _to_person(place: Tree) -> bool:
    last = place.children[-1]
    return not isinstance(last, Tree) and last[0] == "PERSON"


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
    out = tuple(_np(p, tokens, m) for p in phrases)
    m.last_object = out
    return out


def _manner(tree: Tree, tokens: list[Token], m: Meaning) -> Any:
    first = _tok(tree.children[0], tokens)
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
    if subtrees or any(t.category not in ("DET", "NOUN") for t in leaves):
        return None
    noun = leaves[-1]
    det = leaves[0].meaning if leaves[0].category == "DET" else None
    if noun.category != "NOUN" or noun.meaning[1] or det not in (None, "definite"):
        return None
    return Symbol(noun.meaning[0])


def _set_object(np: Tree, tokens: list[Token], m: Meaning) -> Any:
    plain = _plain_noun(np, tokens)
    return plain if plain is not None else _np(np, tokens, m)


def _np(tree: Tree, tokens: list[Token], m: Meaning, remember: bool = True) -> Designator:
    """A noun phrase as an object designator: type, colour, name, quantity, and where it is."""
    props: list[tuple] = []
    quantity: Any = None
    located = None
    for c in tree.children:
        if isinstance(c, Tree):  # np_mod: the cup on the tray
            prep = _tok(c.children[0], tokens)
            relation = "with" if prep.category == "WITH" else prep.meaning
            located = (Symbol(relation), _np(c.children[1], tokens, m, remember=False))
            continue
        t = _tok(c, tokens)
        if t.category == "PRON":
            if m.last_object is None:
                raise SentenceError(f"{t.text!r} refers to nothing named before it", m.sentence, t.position)
            return m.last_object
        if t.category == "DET":
            det = t.meaning
            if isinstance(det, tuple):  # both: all of two
                quantity = det[1]
            elif det == "all":
                quantity = Symbol("all")
        elif t.category == "NUM":
            quantity = t.meaning
        elif t.category == "COLOUR":
            props.append((Symbol("color"), Symbol(t.meaning)))
        elif t.category == "NOUN":
            kind, plural = t.meaning
            props.insert(0, (Symbol("type"), Symbol(kind)))
            if plural and quantity is None:
                quantity = Symbol("all")
        elif t.category == "NAME":
            kind, name = t.meaning
            props.insert(0, (Symbol("type"), Symbol(kind)))
            props.append((Symbol("name"), Symbol(name)))
    if quantity is not None:
        props.append((Symbol("quantity"), quantity))
    if located is not None:
        props.append(located)
    desig = Designator("an", Symbol("object"), tuple(props))
    if remember:
        m.last_object = desig
    return desig


def _place(tree: Tree, tokens: list[Token], m: Meaning) -> Designator:
    prep = _tok(tree.children[0], tokens)
    target = _np(tree.children[1], tokens, m, remember=False)
    modality = "on" if prep.meaning in ("to", "in") else prep.meaning  # into a tray is onto it, here
    return Designator("a", Symbol("location"), ((Symbol(modality), target),))
