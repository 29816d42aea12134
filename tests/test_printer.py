"""The printer: readable output and the pretty-printing mode for programs."""

from hypothesis import given

from semplan.lisp import pretty, read, to_string

from strategies import values

TRANSPORT = """(defun transport* (obj loc)
  (use-tray :actee obj :placement loc
            :action (lambda (ob lc) (transport ob lc :precede find-pick :follow place-objects))))"""


def test_one_line_forms():
    assert to_string(read("(a 'b \"c\" 1.5 :k ?v :?kv ...)")) == "(a 'b \"c\" 1.5 :k ?v :?kv ...)"
    assert to_string(2.0) == "2.0"
    assert to_string("x\ny", readably=False) == "x\ny"


def test_pretty_indents_like_lisp():
    text = pretty(read(TRANSPORT), width=60)
    lines = text.splitlines()
    assert lines[0] == "(defun transport* (obj loc)"
    assert lines[1].startswith("  (use-tray ")
    assert all(len(line) <= 60 for line in lines)
    assert read(text) == read(TRANSPORT)


def test_pretty_semspec_one_pair_per_line():
    spec = read("[(:affectingspatialaction . transport) (:actee . (a b c d e f g)) (:placement . (x y z w v u))]")
    lines = pretty(spec, width=40).splitlines()
    assert lines[0].startswith("[(:affectingspatialaction")
    assert lines[1].startswith(" (:actee")
    assert read(pretty(spec, width=40)) == spec


def test_short_forms_stay_on_one_line():
    assert pretty(read("(f a b)")) == "(f a b)"


@given(values)
def test_pretty_reads_back(value):
    assert read(pretty(value, width=30)) == value
