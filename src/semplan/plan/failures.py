"""The failure-type hierarchy, defined in one place (CRAM's failure classes, plus the language's own).

A ``FailureTypes`` value maps each type to its parent; a handler for a type catches its subtypes.
Programs add types with ``(define-failure NAME PARENT)``.
"""

from __future__ import annotations

from semplan.lisp.types import Symbol

# (type, parent) in definition order; "failure" is the root.
DEFAULT_HIERARCHY: tuple[tuple[str, str | None], ...] = (
    ("failure", None),
    ("plan-failure", "failure"),
    ("high-level-failure", "plan-failure"),
    ("composite-failure", "high-level-failure"),
    ("retry-limit-exceeded", "high-level-failure"),
    ("low-level-failure", "plan-failure"),
    ("designator-error", "low-level-failure"),
    ("desig-not-resolved", "designator-error"),
    ("navigation-failure", "low-level-failure"),
    ("navigation-pose-unreachable", "navigation-failure"),
    ("manipulation-failure", "low-level-failure"),
    ("manipulation-pose-unreachable", "manipulation-failure"),
    ("gripping-failed", "manipulation-failure"),
    ("object-unstable", "manipulation-failure"),
    ("object-dropped", "manipulation-failure"),    # a grasp too weak for the mass slipped while carried
    ("object-broken", "manipulation-failure"),     # a grasp too strong for a fragile object broke it
    ("perception-failure", "low-level-failure"),
    ("perception-object-not-found", "perception-failure"),
    ("person-not-found", "perception-failure"),    # nobody of that name seen where the robot looked
    ("no-world", "low-level-failure"),
    # errors of the program itself (not of the robot)
    ("lisp-error", "failure"),
    ("arithmetic-error", "lisp-error"),
    ("zero-division-error", "arithmetic-error"),
    ("type-error", "lisp-error"),
    ("index-error", "lisp-error"),
    ("format-error", "lisp-error"),
    ("syntax-error", "lisp-error"),
    ("unknown-function", "lisp-error"),
    ("not-a-function", "lisp-error"),
    ("unbound-variable", "lisp-error"),
    ("unbound-pattern-variable", "lisp-error"),
    ("wrong-number-of-arguments", "lisp-error"),
    ("unknown-keyword-argument", "lisp-error"),
    ("unknown-failure-type", "lisp-error"),
    ("control-error", "lisp-error"),
    ("stack-exhausted", "lisp-error"),
    # a bound of semplan.limits reached (evaluation steps, wall time, data sizes)
    ("resource-exhausted", "failure"),
    ("output-exhausted", "resource-exhausted"),
    ("memory-exhausted", "resource-exhausted"),
)


class FailureTypes:
    """A failure-type hierarchy: ``is_a(sub, sup)`` and ``define(name, parent)``."""

    def __init__(self, pairs: tuple[tuple[str, str | None], ...] = DEFAULT_HIERARCHY) -> None:
        self.parent: dict[Symbol, Symbol | None] = {}
        for name, parent in pairs:
            self.parent[Symbol(name)] = Symbol(parent) if parent else None

    def copy(self) -> FailureTypes:
        new = FailureTypes(())
        new.parent = dict(self.parent)
        return new

    def known(self, name: Symbol) -> bool:
        return name in self.parent

    def define(self, name: Symbol, parent: Symbol) -> None:
        """Declare ``name`` as a subtype of the known type ``parent``; raises ``KeyError`` otherwise."""
        if parent not in self.parent:
            raise KeyError(parent.name)
        if self.is_a(parent, name) and name in self.parent:
            raise ValueError(f"{name.name} would become its own ancestor")
        self.parent[name] = parent

    def is_a(self, sub: Symbol, sup: Symbol) -> bool:
        node: Symbol | None = sub
        while node is not None:
            if node is sup:
                return True
            node = self.parent.get(node)
        return False
