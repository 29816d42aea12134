"""Unification (section 3.1): patterns against semspecs, and subsumption between patterns."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from semplan.lisp import Keyword, Symbol, read, to_string
from semplan.semspec import ANTECEDENT, DATA, default_ontology, match, subsumes, to_semspec

ONTO = default_ontology()


def pat(text):
    return to_semspec(read(text), ANTECEDENT)


def data(text):
    return to_semspec(read(text), DATA)


def bindings(p, d, onto=ONTO):
    m = match(pat(p), data(d), onto)
    return None if m is None else {v.name: to_string(x) for v, x in m.vars.items()}


@pytest.mark.parametrize("p, d, expected", [
    ("[(:a . x)]", "[(:a . x)]", {}),
    ("[(:a . x)]", "[(:a . y)]", None),
    ("[(:a . ?v)]", "[(:a . (1 2))]", {"v": "(1 2)"}),
    ("[(:a . ?v) (:b . ?v)]", "[(:a . 1) (:b . 1)]", {"v": "1"}),
    ("[(:a . ?v) (:b . ?v)]", "[(:a . 1) (:b . 2)]", None),
    ("[(:a . x)]", "[(:a . x) (:b . y)]", None),                       # exact keys without ...
    ("[(:a . x) ...]", "[(:a . x) (:b . y)]", {}),
    ("[(:a . x) (:b . ?y)]", "[(:a . x)]", None),
    ("[(:a . x) (:b nil) ...]", "[(:a . x) (:c . 1)]", {}),            # b absent
    ("[(:a . x) (:b . nil) ...]", "[(:a . x) (:b . 1)]", None),
    ("[(:a . [(:q . ?n)])]", "[(:a . [(:q . 4)])]", {"n": "4"}),      # nested
    ("[(:a . [(:q . ?n)])]", "[(:a . [(:q . 4) (:r . 1)])]", None),
    ("[(:a . [(:q . ?n) ...])]", "[(:a . [(:q . 4) (:r . 1)])]", {"n": "4"}),
    ("[(:a . (?x b ?y))]", "[(:a . (1 b 2))]", {"x": "1", "y": "2"}),   # lists
    ("[(:a . (?x b))]", "[(:a . (1 b 2))]", None),
    ("[(:a . (an object (type ?t)))]", "[(:a . (an object (type cup)))]", {"t": "cup"}),  # designators
    ("[(:a . (an object (type ?t)))]", "[(:a . (a location (type cup)))]", None),
    ("[(:a . (an object (type ?t)))]", "[(:a . (an object (type cup) (color red)))]", None),
    ("[(:a . ?d)]", "[(:a . (an object (type cup)))]", {"d": "(an object (type cup))"}),
    ("[(:client . (:quantity . ?n)) ...]", "[(:client . [(:quantity . 2)]) (:x . 1)]", {"n": "2"}),
])
def test_matching(p, d, expected):
    assert bindings(p, d) == expected


@pytest.mark.parametrize("p, expected", [
    ("[(:a . (defun op (?a ?b &key ?f) ...))]", {"a": "a", "b": "b", "f": "f"}),
    ("[(:a . (defun ?name (a b &key f) ...))]", {"name": "op"}),
    ("[(:a . (defun op (a ?b &key ?f) ...))]", {"b": "b", "f": "f"}),
    ("[(:a . (defun op (x ?b &key ?f) ...))]", None),       # a parameter name differs
    ("[(:a . (defun div (?a ?b &key ?f) ...))]", None),     # the name differs
    ("[(:a . (defun op (?a &key ?f) ...))]", None),         # one required parameter too few
    ("[(:a . (defun op (?a ?b) ...))]", None),              # keyword count differs
    ("[(:a . (defun op (?a ?b &key ?f ?g) ...))]", None),
    ("[(:a . (defun op (?x ?x &key ?f) ...))]", None),      # ?x cannot be both a and b
])
def test_function_patterns_unify_on_name_and_signature(p, expected):
    assert bindings(p, "[(:a . (defun op (a b &key (f +)) (f a b)))]") == expected


def test_function_pattern_never_matches_a_symbol():
    assert bindings("[(:a . (defun op (?a) ...))]", "[(:a . op)]") is None


def test_matched_functions_are_recorded_by_name():
    m = match(pat("[(:a . (defun op (?a ?b &key ?f) ...))]"), data("[(:a . (defun op (a b &key f) (f a b)))]"))
    assert list(m.functions) == [Symbol("op")]


def test_rest_is_recorded_per_path():
    m = match(pat("[(:a . 1) (:m . [(:q . 2) ...]) ...]"), data("[(:a . 1) (:m . [(:q . 2) (:r . 3)]) (:z . 9)]"))
    assert [k.name for k, _ in m.rests[()]] == ["z"]
    assert [k.name for k, _ in m.rests[(Keyword("m"),)]] == ["r"]


def test_keys_match_through_the_ontology():
    # :affectingspatialaction is a sub-concept of :dispositivematerialaction
    assert bindings("[(:dispositivematerialaction . use) (:actee . ?x)]",
                    "[(:affectingspatialaction . use) (:actee . tray)]") == {"x": "tray"}
    assert bindings("[(:affectingspatialaction . use) (:actee . ?x)]",
                    "[(:dispositivematerialaction . use) (:actee . tray)]") is None
    assert bindings("[(:beneficiary . ?c) ...]", "[(:client . 2) (:a . 1)]") == {"c": "2"}
    assert bindings("[(:dispositivematerialaction . use) (:actee . ?x)]",
                    "[(:affectingspatialaction . use) (:actee . tray)]", onto=None) is None


def test_unknown_keys_match_only_themselves_and_thing():
    assert bindings("[(:thing . ?v)]", "[(:a . 1)]") == {"v": "1"}
    assert bindings("[(:b . ?v)]", "[(:a . 1)]") is None


@pytest.mark.parametrize("general, specific, expected", [
    ("[(:a . ?x) ...]", "[(:a . 1) ...]", True),
    ("[(:a . 1) ...]", "[(:a . ?x) ...]", False),
    ("[(:a . ?x) ...]", "[(:a . ?x) (:b . 2) ...]", True),
    ("[(:a . ?x) (:b . 2) ...]", "[(:a . ?x) ...]", False),
    ("[(:a . ?x)]", "[(:a . 1)]", True),
    ("[(:a . ?x)]", "[(:a . 1) ...]", False),             # a closed pattern does not cover an open one
    ("[(:a . ?x) ...]", "[(:a . ?x)]", True),
    ("[(:a . ?x) ...]", "[(:a . ?x) (:m nil) ...]", True),
    ("[(:a . ?x) (:m nil) ...]", "[(:a . ?x) ...]", False),
    ("[(:a . ?x) (:m nil)]", "[(:a . 1)]", True),
    ("[(:f . (defun ?n (?a) ...))]", "[(:f . (defun op (x) ...))]", True),
    ("[(:f . (defun op (x) ...))]", "[(:f . (defun ?n (?a) ...))]", False),
    ("[(:dispositivematerialaction . ?x) ...]", "[(:affectingspatialaction . use) ...]", True),
    ("[(:affectingspatialaction . ?x) ...]", "[(:dispositivematerialaction . use) ...]", False),
])
def test_subsumption(general, specific, expected):
    assert subsumes(pat(general), pat(specific), ONTO) is expected


# -- properties ----------------------------------------------------------------------------

ground = st.recursive(
    st.one_of(st.integers(-50, 50), st.sampled_from(["cup", "tray", "table", "set"]).map(Symbol)),
    lambda inner: st.lists(inner, min_size=1, max_size=3).map(tuple), max_leaves=6)  # nil would mean absent
var_names = st.sampled_from(["x", "y", "z", "w"])
keys = st.sampled_from(["actee", "placement", "manner", "client", "a", "b"])


@st.composite
def pattern_and_substitution(draw):
    """A closed or open antecedent with variables, and ground values for them."""
    names = draw(st.lists(keys, min_size=1, max_size=4, unique=True))
    pairs = []
    for k in names:
        if draw(st.booleans()):
            pairs.append(f"(:{k} . ?{draw(var_names)})")
        else:
            pairs.append(f"(:{k} . {to_string(draw(ground))})")
    open_ = draw(st.booleans())
    text = "[" + " ".join(pairs) + (" ..." if open_ else "") + "]"
    values = {v: draw(ground) for v in ["x", "y", "z", "w"]}
    return text, values, open_


def _instantiate(text, values):
    for v, x in values.items():
        # a one-element list value is written (:k (x)): (:k . (x)) would read as (:k x)
        tail = to_string(x) if type(x) is tuple and len(x) == 1 else ". " + to_string(x)
        text = text.replace(f". ?{v})", f"{tail})")
    return text.replace(" ...", "")


@given(pattern_and_substitution())
def test_instantiating_then_matching_recovers_the_bindings(case):
    text, values, _ = case
    p = pat(text)
    m = match(p, data(_instantiate(text, values)), ONTO)
    assert m is not None
    used = {v.name for v in m.vars}
    assert {n: values[n] for n in used} == {v.name: x for v, x in m.vars.items()}
    assert used == {v for v in values if f"?{v})" in text}


@given(pattern_and_substitution())
def test_subsumption_is_reflexive(case):
    p = pat(case[0])
    assert subsumes(p, p, ONTO)


@given(pattern_and_substitution(), pattern_and_substitution(), pattern_and_substitution())
def test_subsumption_is_transitive(a, b, c):
    pa, pb, pc = pat(a[0]), pat(b[0]), pat(c[0])
    if subsumes(pa, pb, ONTO) and subsumes(pb, pc, ONTO):
        assert subsumes(pa, pc, ONTO)


@given(pattern_and_substitution())
def test_a_pattern_subsumes_its_instances(case):
    text, values, _ = case
    instance = pat(_instantiate(text, values))
    assert subsumes(pat(text), instance, ONTO)


def test_a_key_tries_each_of_its_sub_keys_until_the_rest_matches():
    # :beneficiary has two sub-relations here, :client and :recipient; the first (:client) does not
    # match the pattern's value, the second does: the search goes on to it
    assert bindings("[(:beneficiary . [(:quantity . ?n)]) ...]",
                    "[(:client . me) (:recipient . [(:quantity . 2)])]") == {"n": "2"}
    # and when the first sub-key is taken by a later key's choice, the second is still available
    assert bindings("[(:beneficiary . ?b) (:client . me) ...]",
                    "[(:client . me) (:recipient . you)]") == {"b": "you"}
    assert subsumes(pat("[(:beneficiary . [(:quantity . ?n)]) ...]"),
                    pat("[(:client . me) (:recipient . [(:quantity . 2)]) ...]"), ONTO)
