"""Semspec and designator data: construction, equality, printing, reading."""

import pytest

from semplan.lisp import Designator, Function, Keyword, ReadError, Symbol, read, to_string
from semplan.semspec import DATA, Semspec, SemspecError, read_semspec, to_semspec

PAPER = """[(:dispositivematerialaction . set) (:actee . table)
 (:client . [(:quantity . 2)])
 (:manner . [(:affectingspatialaction . use)
 (:actee . tray)])]"""


def test_paper_semspec_reads_and_prints_in_written_order():
    s = read_semspec(PAPER)
    assert s.keys() == (Keyword("dispositivematerialaction"), Keyword("actee"), Keyword("client"), Keyword("manner"))
    assert s["client"]["quantity"] == 2
    assert s["manner"]["actee"] is Symbol("tray")
    assert to_string(s) == ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)]) "
                            "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")
    assert read_semspec(to_string(s)) == s


def test_equality_ignores_order_and_key_spelling():
    a = read_semspec("[(:dispositive-material-action . set) (:actee . table)]")
    b = read_semspec("[(:actee . table) (:DispositiveMaterialAction . set)]")
    assert a == b and hash(a) == hash(b)
    assert to_string(a).startswith("[(:dispositivematerialaction . set)")


def test_immutable_updates():
    s = read_semspec("[(:a . 1) (:b . 2)]")
    t = s.set("a", 5).set(":c", 3).without("b")
    assert to_string(t) == "[(:a . 5) (:c . 3)]"
    assert to_string(s) == "[(:a . 1) (:b . 2)]"


def test_unique_keys():
    with pytest.raises(SemspecError, match="appears twice"):
        Semspec([(Keyword("a"), 1), (Keyword("A"), 2)])


@pytest.mark.parametrize("text, value", [
    ("[(:k . (a b))]", "(a b)"),
    ("[(:k (x))]", "(x)"),
    ("[(:k . 1.5)]", "1.5"),
    ('[(:k . "s")]', '"s"'),
    ("[(:k . (:j . 2))]", "[(:j . 2)]"),
    ("[(:k . ((:j . 2) (:i . 3)))]", "[(:j . 2) (:i . 3)]"),
])
def test_value_forms(text, value):
    s = read_semspec(text)
    assert to_string(s["k"]) == value
    assert read_semspec(to_string(s)) == s


def test_nil_values_are_absent_in_data():
    assert len(read_semspec("[(:a . 1) (:b nil) (:c . nil)]")) == 1


def test_designators_inside_semspecs():
    s = read_semspec("[(:actee . (an object (type cup) (color red))) "
                     "(:placement . (a location (near (an object (type cup)))))]")
    d = s["actee"]
    assert isinstance(d, Designator) and d.kind is Symbol("object") and d.get("color") is Symbol("red")
    near = s["placement"].get("near")
    assert isinstance(near, Designator)
    assert to_string(s["placement"]) == "(a location (near (an object (type cup))))"
    motion = read_semspec("[(:x . (a motion (type going) (target (a location (near (an object (type cup)))))))]")
    assert to_string(motion["x"]) == "(a motion (type going) (target (a location (near (an object (type cup))))))"


def test_no_semspec_inside_a_designator():
    with pytest.raises(ReadError, match="no value in a designator is a semspec"):
        read_semspec("[(:actee . (an object (type [(:a . b)])))]")


def test_function_objects_as_values_print_as_defun():
    s = read_semspec("[(:a . (defun op (a b &key (f +)) (f a b)))]")
    assert isinstance(s["a"], Function)
    assert to_string(s) == "[(:a . (defun op (a b &key (f +)) (f a b)))]"


@pytest.mark.parametrize("text, line, column, words", [
    ("[(:a . 1)", 1, 1, "unclosed '['"),
    ("[(:a . 1)] [(:b . 2)]", 1, 12, "more than one"),
    ("", 1, 1, "found nothing"),
    ("\n[(a . 1)]", 2, 1, "expected a pair"),
    ("[(:a . 1) ...]", 1, 1, "'...' belongs in rule patterns"),
    ("(:a . 1)", 1, 1, "expected a semspec"),
])
def test_semspec_read_errors(text, line, column, words):
    with pytest.raises(ReadError) as info:
        read_semspec(text, "x.semspec")
    e = info.value
    assert (e.file, e.line, e.column) == ("x.semspec", line, column)
    assert words in e.message


def test_pair_list_and_bracket_are_the_same_semspec():
    a = to_semspec(read("((:precede . 1) (:follow . 2))"), DATA)
    b = to_semspec(read("[(:precede . 1) (:follow . 2)]"), DATA)
    assert a == b
