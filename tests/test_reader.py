"""The reader: the paper's notation, and every kind of read error with its position."""

import pytest
from hypothesis import given

from semplan.lisp import (
    ELLIPSIS,
    NIL,
    Bracket,
    DottedList,
    Keyword,
    KeywordVariable,
    ReadError,
    Symbol,
    T,
    Unquote,
    Variable,
    read,
    read_all,
    to_string,
)

from strategies import values


def test_atoms():
    assert read("42") == 42
    assert read("-7") == -7
    assert read("3.5") == 3.5
    assert read("1e3") == 1000.0
    assert read("cup") is Symbol("cup")
    assert read("Go-To") is Symbol("go-to")
    assert read(":actee") is Keyword("actee")
    assert read("?x") is Variable("x")
    assert read(":?p") is KeywordVariable("p")
    assert read("...") is ELLIPSIS
    assert read("nil") == NIL
    assert read("t") is T
    assert read("1+") is Symbol("1+")
    assert read("*grasp-strength*") is Symbol("*grasp-strength*")


def test_strings_with_escapes():
    assert read(r'"a \"b\" \\ \n\t"') == 'a "b" \\ \n\t'


def test_lists_pairs_semspecs():
    assert read("(a (b c) ())") == (Symbol("a"), (Symbol("b"), Symbol("c")), ())
    assert read("(:actee . table)") == DottedList((Keyword("actee"),), Symbol("table"))
    assert read("(a . (b c))") == (Symbol("a"), Symbol("b"), Symbol("c"))
    spec = read("[(:dispositivematerialaction . set) (:actee . table) ...]")
    assert isinstance(spec, Bracket) and len(spec.items) == 3 and spec.items[2] is ELLIPSIS


def test_quote_unquote_comments():
    assert read("'x") == (Symbol("quote"), Symbol("x"))
    assert read(",(get-obj tableset ?n)") == Unquote((Symbol("get-obj"), Symbol("tableset"), Variable("n")))
    assert read_all("; a comment\n(a) ; another\n b") == [(Symbol("a"),), Symbol("b")]
    assert read("#'car") == (Symbol("function"), Symbol("car"))


def test_paper_semspec_reads():
    text = """[(:dispositivematerialaction . set) (:actee . table)
               (:client . [(:quantity . 2)])
               (:manner . [(:affectingspatialaction . use)
                           (:actee . tray)])]"""
    spec = read(text)
    assert to_string(spec) == ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)]) "
                               "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


@pytest.mark.parametrize("text, line, column, words", [
    ("(a b", 1, 1, "unclosed '('"),
    ("(a\n  (b c)\n", 1, 1, "unclosed '('"),
    ("a)", 1, 2, "unexpected ')'"),
    ("(a ]", 1, 4, "expected ')'"),
    ("[a)", 1, 3, "expected ']'"),
    ('(print "abc)', 1, 8, "unterminated string"),
    ('"a\\qb"', 1, 3, "unknown escape"),
    ("(. a)", 1, 2, "needs an expression before"),
    ("(a . )", 1, 6, "expected an expression after '.'"),
    ("(a . b c)", 1, 8, "after the expression following '.'"),
    ("'", 1, 1, "must be followed by an expression"),
    ("(a ,)", 1, 4, "must be followed by an expression"),
    ("\n\n  (: actee . x)", 3, 4, "expected a keyword name"),
    ("?", 1, 1, "expected a name after '?'"),
    ("`(a)", 1, 1, "backquote is not supported"),
    ("(a #b)", 1, 4, "unexpected '#'"),
    ("foo|bar", 1, 1, "unexpected character '|'"),
    ("[a . b]", 1, 4, "not allowed directly inside"),
    ("..", 1, 1, "unexpected '..'"),
])
def test_read_errors_are_located(text, line, column, words):
    with pytest.raises(ReadError) as info:
        read_all(text, "prog.lisp")
    e = info.value
    assert (e.file, e.line, e.column) == ("prog.lisp", line, column)
    assert words in e.message
    described = e.describe()
    assert described.startswith(f"prog.lisp:{line}:{column}: ")
    caret_line = described.splitlines()[-1]
    assert caret_line.index("^") == column + 1  # two spaces of indent, then column-1 spaces


def test_trailing_text_after_single_read():
    with pytest.raises(ReadError, match="unexpected text after"):
        read("(a) b")


def test_empty_input():
    assert read_all("  ; nothing\n") == []
    with pytest.raises(ReadError, match="unexpected end of input"):
        read("")


@given(values)
def test_print_read_round_trip(value):
    assert read(to_string(value)) == value


@given(values)
def test_located_reading_reads_the_same_and_points_at_each_list(value):
    from semplan.lisp.reader import read_located
    from semplan.lisp.source import SourceMap

    text = "; a comment\n  " + to_string(value)
    sources = SourceMap()
    (form,) = read_located(text, "v.lisp", sources)
    assert form == value
    lines = text.split("\n")
    stack = [form]
    while stack:
        x = stack.pop()
        items = x.items if type(x) in (Bracket, DottedList) else x if type(x) is tuple else None
        if items is None:
            continue
        where = sources.where(x)
        if where is not None:   # lists read from text (not those quote or #' built) know where they start
            _, line, col = where.rsplit(":", 2)
            assert lines[int(line) - 1][int(col) - 1] in "(['#"
        stack.extend(items)
