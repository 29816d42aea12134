"""The reader's cheap refusals: a category string the grammar's shapes refuse is one no Earley parse takes,
and a phrase table looked up by first word finds what a scan of it finds."""

from hypothesis import given, settings
from hypothesis import strategies as st
from lark.exceptions import UnexpectedInput

from semplan.language.normalise import Word
from semplan.language.parser import CATEGORIES, STARTS, _forest_parser, may_parse
from semplan.language.robust import _at, _match

COMMON = ("VERB_MOVE", "DET", "COLOUR", "NOUN", "ON", "AND", "PRON", "VERB_GO", "PREP", "MANNER")


def _parses(categories: list[str], rule: str) -> bool:
    try:
        _forest_parser().parse(" ".join(c.lower() for c in categories), rule)
    except UnexpectedInput:
        return False
    return True


@settings(max_examples=80, deadline=None)
@given(st.lists(st.sampled_from(COMMON + CATEGORIES), min_size=1, max_size=9), st.sampled_from(list(STARTS)))
def test_a_string_the_shapes_refuse_is_one_the_grammar_does_not_parse(categories: list[str], rule: str) -> None:
    if not may_parse(categories, rule):
        assert not _parses(categories, rule)


def test_the_shapes_refuse_out_of_place_words_and_keep_commands() -> None:
    command = ["VERB_MOVE", "DET", "COLOUR", "NOUN", "ON", "DET", "NOUN"]
    assert may_parse(command) and may_parse(command, "move_vp") and _parses(command, "start")
    assert not may_parse(["DET", "ON", "ON", "NOUN"])           # two place words side by side
    assert not may_parse(command + ["ON"])                       # a command cannot end on a place word
    assert not may_parse(command, "go_vp")                       # nor a going command begin with "put"
    assert may_parse([])                                         # nothing to judge: the parser says


WORDS = ("put", "it", "on", "the", "tray", "please", "could", "you", "kindly")


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(WORDS), max_size=7),
       st.lists(st.lists(st.sampled_from(WORDS), min_size=0, max_size=3).map(tuple), max_size=8),
       st.integers(-2, 8))
def test_a_phrase_looked_up_by_first_word_is_the_one_a_scan_finds(said: list[str], table: list[tuple[str, ...]],
                                                                  i: int) -> None:
    words = [Word(w, w, k) for k, w in enumerate(said)]
    phrases = tuple(table)
    assert _match(words, i, phrases) == next((p for p in phrases if _at(words, i, p)), None)
