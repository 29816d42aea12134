"""Hypothesis strategies for plan-language data."""

from hypothesis import strategies as st

from semplan.lisp import (
    ELLIPSIS,
    NIL,
    Bracket,
    DottedList,
    Keyword,
    KeywordVariable,
    Symbol,
    T,
    Unquote,
    Variable,
)

names = st.from_regex(r"[a-z][a-z0-9\-*+/<>=!%&]{0,8}", fullmatch=True).filter(lambda n: n not in ("nil", "t"))
operators = st.sampled_from(["+", "-", "*", "/", "1+", "<=", "*grasp-strength*", "&key"])

atoms = st.one_of(
    st.integers(-10**12, 10**12),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(st.characters(blacklist_categories=("Cs",)), max_size=12),
    names.map(Symbol), operators.map(Symbol),
    names.map(Keyword), names.map(Variable), names.map(KeywordVariable),
    st.just(ELLIPSIS), st.just(T), st.just(NIL),
)


def _compound(children):
    non_list_tail = st.one_of(st.integers(), names.map(Symbol), names.map(Keyword), st.text(max_size=5))
    return st.one_of(
        st.lists(children, max_size=5).map(tuple),
        st.builds(lambda items, tail: DottedList(tuple(items), tail), st.lists(children, min_size=1, max_size=4),
                  non_list_tail),
        st.lists(children, max_size=4).map(lambda xs: Bracket(tuple(xs))),
        children.map(Unquote),
        children.map(lambda x: (Symbol("quote"), x)),
    )


values = st.recursive(atoms, _compound, max_leaves=25)
