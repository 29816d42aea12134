"""The sandbox: programs reach only registered builtins, never Python."""

import pytest

from conftest import run


@pytest.mark.parametrize("text", [
    '(__import__ "os")',
    '(open "/etc/passwd")',
    '(eval "1 + 1")',
    '(exec "import os")',
    "(__class__ 1)",
    "(getattr 1 \"__class__\")",
    '(funcall "__import__" "os")',
    "(funcall '__import__ \"os\")",
    '(apply \'open (list "/etc/passwd"))',
    "(system \"ls\")",
    "(x.__class__ 1)",
    "(compile \"1\")",
])
def test_escapes_fail_cleanly(text):
    result = run(text)
    assert result.failure is not None
    assert result.failure.type.name in ("unknown-function", "not-a-function")
    assert "__" in result.failure.describe() or "function" in result.failure.describe()


def test_unknown_function_message_names_it():
    result = run('(__import__ "os")')
    assert result.failure.type.name == "unknown-function"
    assert result.failure.message == "unknown function __import__"


def test_attribute_names_are_plain_unbound_symbols():
    result = run("x.__class__")
    assert result.failure.type.name == "unbound-variable"


def test_strings_of_python_are_only_strings():
    result = run('(list "__import__(\'os\').system(\'echo hacked\')")')
    assert result.failure is None and result.output == ""


def test_setf_of_a_builtin_name_stays_inside_the_run():
    result = run("(setf car 5) car")
    assert result.value == 5
    assert run("(car '(1))").value == 1
