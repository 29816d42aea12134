"""The plan language's core: reader, printer, data types and a sandboxed Lisp-1 evaluator."""

from semplan.lisp.builtins import core_builtins
from semplan.lisp.errors import Failure, ReadError, Retry, Return, failure
from semplan.lisp.evaluator import Compiler, Context, Language
from semplan.lisp.forms import CORE_FORMS
from semplan.lisp.functions import Builtin, Env, Function, LambdaList, parse_lambda_list
from semplan.lisp.printer import pretty, to_string
from semplan.lisp.reader import iter_read, read, read_all, read_file
from semplan.lisp.types import (
    ELLIPSIS,
    NIL,
    Bracket,
    Designator,
    DottedList,
    Keyword,
    KeywordVariable,
    Symbol,
    T,
    Unquote,
    Variable,
    equal,
    is_true,
)


def core_language() -> Language:
    """The core special forms and builtins, without the plan layer."""
    return Language(dict(CORE_FORMS), core_builtins())


__all__ = [
    "ELLIPSIS", "NIL", "T", "Bracket", "Builtin", "Compiler", "Context", "Designator", "DottedList", "Env",
    "Failure", "Function", "Keyword", "KeywordVariable", "LambdaList", "Language", "ReadError", "Retry",
    "Return", "Symbol", "Unquote", "Variable", "core_builtins", "core_language", "equal", "failure",
    "is_true", "iter_read", "parse_lambda_list", "pretty", "read", "read_all", "read_file", "to_string",
]
