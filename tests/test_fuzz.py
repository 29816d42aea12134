"""The fuzz suite: the reader, semspec reader, rule loader, scene loader, lexicon loader and
sentence parser get arbitrary bytes and structured garbage. The property: a result or a located
error of the loader's own kind, within a time bound; never a Python exception of another kind.

``SEMPLAN_FUZZ_EXAMPLES`` sets the examples per target and input kind (default 5,000, so 10^4 per
target; ``SEMPLAN_FUZZ_EXAMPLES=50000`` gives 10^5). The seed is fixed, so CI runs the same cases.
"""

import os
import re
import time

import pytest
from hypothesis import HealthCheck, given, seed, settings
from hypothesis import strategies as st

from semplan.inputs import InputError, decode
from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon
from semplan.language.parser import parse
from semplan.lisp.errors import ReadError
from semplan.lisp.reader import read_all
from semplan.lisp.source import SourceMap
from semplan.rules.loader import load_rule_text
from semplan.semspec.reading import read_semspec
from semplan.world.scene import SceneError, load_scene, parse_scene

EXAMPLES = int(os.environ.get("SEMPLAN_FUZZ_EXAMPLES", "5000"))
BOUND_S = 2.0   # one example may take at most this long

pytestmark = pytest.mark.slow
fuzz = settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize=True,
                suppress_health_check=list(HealthCheck))

LISP_TOKENS = ["(", ")", "[", "]", "'", ",", "#'", "`", '"', "\\", ".", "...", ":", "?", ":?", ";", "\n", " ",
               "nil", "t", "1", "-2.5e3", "9" * 40, "a", ":key", "?x", ":?k", "defrule", "defun", "lambda", ":-",
               ":@", ":category", "execution", "(:fn . +)", "(:args . (1 2))", "[(:a . 1)]", "#", "|", "\ufeff"]
YAML_TOKENS = ["name: x\n", "room: {x: [0, 4], y: [0, 3]}\n", "furniture:\n", "  - name: t\n", "    model: table/table.urdf\n",
               "    pose: [1, 1, 0]\n", "objects:\n", "    on: t\n", "    region: [[0, 1], [0, 1]]\n", "repeat: cups\n",
               "parameters: {cups: 3}\n", "&a ", "*a ", "[", "]", "{", "}", ": ", "- ", "\n", "  ", "!!python/object ",
               "? ", "|\n", ">\n", "'", '"', "#", "1e999", "-1", "null", "~", "yes", "verbs: {put: [affectingspatialaction, put]}\n",
               "nouns: {cup: cup}\n", "numbers: {two: 2}\n", "colours: [red]\n", "ignored: [please]\n", "<<: *a\n"]


def _garbage(tokens):
    return st.lists(st.sampled_from(tokens) | st.text(max_size=3), max_size=40).map("".join)


def _bytes_then(load):
    """Arbitrary bytes: decoded as a user's file is (a located error if not UTF-8), then loaded."""
    def run(data: bytes):
        try:
            text = decode(data, "fuzz")
        except InputError as e:
            assert re.match(r"fuzz:\d+:\d+: ", str(e))
            return
        load(text)
    return run


def _bounded(load, allowed):
    def run(text: str):
        start = time.monotonic()
        try:
            load(text)
        except allowed as e:
            assert str(e)     # a message, not an empty error
        assert time.monotonic() - start < BOUND_S, text[:200]
    return run


def _read(text):
    read_all(text, "fuzz.lisp")


def _semspec(text):
    read_semspec(text, "fuzz.semspec")


def _rules(text):
    load_rule_text(text, "fuzz.rules", 0, SourceMap())


def _scene(text):
    parse_scene(text, "fuzz.yaml")


def _lexicon(text):
    Lexicon().add_yaml(text, "fuzz.yaml")


TARGETS = {
    "reader": (_read, ReadError, LISP_TOKENS),
    "semspec": (_semspec, ReadError, LISP_TOKENS),
    "rules": (_rules, ReadError, LISP_TOKENS),
    "scene": (_scene, SceneError, YAML_TOKENS),
    "lexicon": (_lexicon, SentenceError, YAML_TOKENS),
}


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_fuzz_structured_garbage(target):
    load, allowed, tokens = TARGETS[target]
    check = _bounded(load, allowed)

    @seed(11)
    @fuzz
    @given(_garbage(tokens))
    def run(text):
        check(text)
    run()


@pytest.mark.parametrize("target", sorted(TARGETS))
def test_fuzz_arbitrary_bytes(target):
    load, allowed, _ = TARGETS[target]
    check = _bytes_then(_bounded(load, allowed))

    @seed(12)
    @fuzz
    @given(st.binary(max_size=200))
    def run(data):
        check(data)
    run()


SCENE = load_scene("kitchen")
LEXICON = load_lexicon().for_scene(SCENE)
WORDS = sorted({w for w in LEXICON.entries if " " not in w}) + ["the", "cup", "zzz", "dining", "?", "!", ",",
                                                                 "then", "and", "please", "4", "two", "xyzzy"]


def test_fuzz_sentences():
    check = _bounded(lambda s: parse(s, LEXICON, scene=None), SentenceError)

    @seed(13)
    @settings(fuzz, max_examples=EXAMPLES)   # as many as each other target (a sentence no reader reads is read again by clauses)
    @given(st.lists(st.sampled_from(WORDS), max_size=25).map(" ".join) | st.text(max_size=60))
    def run(sentence):
        check(sentence)
    run()
