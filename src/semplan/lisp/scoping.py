"""How a special form reads its sub-forms: which are code, which only name something, and which bind
names for the sub-forms after them (where the body starts).

Each special form declares its ``Scoping`` beside its compiler (``SpecialForm``); whatever walks code
without running it (the rule checker) reads the declaration, so a form declared once is walked as it
compiles.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from enum import Enum
from typing import Any


class Part(Enum):
    """The role of one sub-form of a special form.

    ``CODE`` is evaluated where it stands; ``DATA`` is not evaluated (quote's argument). Names a form
    defines and never reads: ``FUNCTION_NAME`` (defun's), ``VARIABLE_NAME`` (defvar's, setf's),
    ``FAILURE_NAME`` (define-failure's). ``FAILURE_TYPE`` names a failure type that must exist (fail's);
    ``FUNCTION`` names a function (``#'name``) or is a form evaluated. Parts that bind names in the
    sub-forms after them (the body): ``PARAMS``, a lambda list whose defaults are code outside it;
    ``BINDINGS``, ``((name value) ...)`` with every value outside the new names; ``SEQUENTIAL_BINDINGS``,
    the same with each value seeing the names before it; ``LOOP``, ``(var list [result])`` with the
    list outside and var bound in the result too. ``HANDLERS`` is ``((TYPE (PARAMS) BODY...) ...)``:
    per handler a failure type and a lambda list binding its body. ``CLAUSE`` is ``(test body...)``,
    every element code; ``PROPERTY`` a designator's ``(name value...)``, where a bare symbol value
    stands for itself and a list headed by a symbol is a call.
    """

    CODE = "code"
    DATA = "data"
    FUNCTION_NAME = "function-name"
    VARIABLE_NAME = "variable-name"
    FAILURE_NAME = "failure-name"
    FAILURE_TYPE = "failure-type"
    FUNCTION = "function"
    PARAMS = "params"
    BINDINGS = "bindings"
    SEQUENTIAL_BINDINGS = "sequential-bindings"
    LOOP = "loop"
    HANDLERS = "handlers"
    CLAUSE = "clause"
    PROPERTY = "property"


def _always(form: tuple) -> bool:
    return True


@dataclass(frozen=True)
class Scoping:
    """A special form's sub-forms by role: ``parts`` for the first ones (after the head), then
    ``rest`` repeated for the others (``(Part.CODE,)``: a body). ``applies`` says whether a form is
    this special form at all (``(a KIND (PROP V))`` is a designator, any other ``(a ...)`` an ordinary
    call)."""

    parts: tuple[Part, ...] = ()
    rest: tuple[Part, ...] = (Part.CODE,)
    applies: Callable[[tuple], bool] = _always


CODE_ONLY = Scoping()
"""Every sub-form is code: ``if``, ``progn``, ``and``, ``seq``, ``retry``, ..."""


def sub_forms(scoping: Scoping, form: tuple) -> Iterator[tuple[Part, Any]]:
    """Each sub-form of ``form`` (after its head) with its role, in written order."""
    args = form[1:]
    lead = scoping.parts
    for i, sub in enumerate(args):
        if i < len(lead):
            yield lead[i], sub
        elif scoping.rest:
            yield scoping.rest[(i - len(lead)) % len(scoping.rest)], sub
        else:
            yield Part.DATA, sub


__all__ = ["CODE_ONLY", "Part", "Scoping", "sub_forms"]
