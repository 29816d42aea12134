"""The plan context: a lisp ``Context`` plus CRAM's failure handling and the task tree.

Failures are offered to handlers *at the point of failure*, innermost first (CRAM / Common Lisp
``handler-bind`` semantics): a handler runs before anything unwinds, with the handlers inside it
disabled, and leaves by ``(retry)``, ``(return v)``, a new failure, or by falling off its end (then the
next handler outward is tried, and finally the failure unwinds).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NoReturn, TextIO, cast

from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.lisp.errors import Failure, LispSignal, Retry, Return, failure
from semplan.lisp.evaluator import Code, Context, Entry, Language
from semplan.lisp.functions import Builtin, Env, Function
from semplan.lisp.source import SourceMap
from semplan.lisp.types import NIL, Symbol
from semplan.plan.failures import FailureTypes
from semplan.plan.robot import Robot, WorldKnowledge
from semplan.plan.tasks import Kind, Outcome, Status, TaskNode, TaskTree

# The hidden lexical variable through which (retry) and (return) find their handler frame.
FRAME = Symbol("%handler-frame")


class HandlerClause:
    """One ``(TYPE (PARAMS) BODY...)`` of a ``with-failure-handling`` form, compiled."""

    __slots__ = ("type", "entry", "nparams", "only_required")

    def __init__(self, type_: Symbol, entry: Entry, nparams: int, only_required: bool) -> None:
        self.type = type_
        self.entry = entry
        self.nparams = nparams
        self.only_required = only_required


class HandlerFrame:
    """A running ``with-failure-handling`` form: its clauses, lexical environment and task node."""

    __slots__ = ("clauses", "env", "node")

    def __init__(self, clauses: tuple[HandlerClause, ...], env: Env | None, node: TaskNode) -> None:
        self.clauses = clauses
        self.env = env
        self.node = node

    def match(self, f: Failure, types: FailureTypes) -> HandlerClause | None:
        for clause in self.clauses:
            if types.is_a(f.type, clause.type):
                return clause
        return None


class Barrier:
    """Stops the handler search: a form that catches every failure itself (try-in-order, try-all)."""

    __slots__ = ()


BARRIER = Barrier()


class PlanContext(Context):
    """Everything one program run needs: language, failure types, handler stack, task tree, the robot
    its plans act with and the knowledge of the world its rules ask (``plan.robot``)."""

    def __init__(self, language: Language, output: TextIO | None = None,
                 failure_types: FailureTypes | None = None, max_retries: int = 100,
                 robot: Robot | None = None, sources: SourceMap | None = None, limits: Limits = DEFAULT_LIMITS,
                 knowledge: WorldKnowledge | None = None) -> None:
        super().__init__(language, output, limits=limits, sources=sources)
        self.failure_types = (failure_types or FailureTypes()).copy()
        self.handlers: list[HandlerFrame | Barrier] = []
        self.tasks = TaskTree()
        self.max_retries = max_retries
        self.robot = robot
        self.knowledge = knowledge
        self.task_count = 0

    def signal(self, f: Failure) -> NoReturn:
        if not f.signalled:
            f.signalled = True
            node = self.tasks.current
            if node.failure is None:
                node.failure = f
            f.task_path = node.path()
            handlers = self.handlers
            for i in range(len(handlers) - 1, -1, -1):
                frame = handlers[i]
                if frame is BARRIER:
                    break
                clause = frame.match(f, self.failure_types)  # type: ignore[union-attr]
                if clause is None:
                    continue
                self.handlers = handlers[:i]
                try:
                    self._run_handler(frame, clause, f)  # type: ignore[arg-type]
                finally:
                    self.handlers = handlers
        raise f

    def _run_handler(self, frame: HandlerFrame, clause: HandlerClause, f: Failure) -> None:
        args = list(f.args_)
        if clause.only_required:
            args = (args + [NIL] * clause.nparams)[:clause.nparams]
        env = Env({FRAME: frame}, frame.env)
        self.run_task(f"handle {f.type.name}", (f.type, *f.args_), Kind.HANDLER,
                      lambda: clause.entry(self, args, env), parent=frame.node)

    def run_task(self, name: str, args: tuple, kind: Kind, thunk: Callable[[], Any],
                 parent: TaskNode | None = None) -> Any:
        """Run ``thunk`` as a task-tree node; its status follows how it ends."""
        tree = self.tasks
        self.task_count += 1
        if self.task_count > self.limits.tasks:
            self.task_count -= 1
            self.signal(failure("resource-exhausted", message=f"more than {self.limits.tasks} tasks in one run "
                                                             f"(--limit tasks=N raises it)"))
        resume = tree.current
        node = tree.open(name, args, kind, parent)
        try:
            result = thunk()
        except Failure as f:
            tree.close(node, Status.FAILED, fail=f, resume=resume)
            raise
        except LispSignal as signal:
            # (retry)/(return) unwinding: a handler ends that way normally; other tasks are cut short
            status = (Status.FAILED if node.failure is not None
                      else Status.SUCCEEDED if kind == Kind.HANDLER else Status.EVAPORATED)
            if kind == Kind.HANDLER:
                node.outcome = (Outcome.RETRY if isinstance(signal, Retry)
                                else Outcome.RETURN if isinstance(signal, Return) else None)
            tree.close(node, status, resume=resume)
            raise
        except BaseException:
            tree.close(node, Status.FAILED, resume=resume)
            raise
        if kind == Kind.HANDLER:
            node.outcome = Outcome.FALL_THROUGH   # the handler ended: the failure goes on to the handlers outside
        tree.close(node, Status.SUCCEEDED, result, resume=resume)
        return result

    def call_function(self, fn: Function, args: list) -> Any:
        if fn.name is None:
            return super().call_function(fn, args)
        return self.run_task(fn.name.name, tuple(args), Kind.CALL, lambda: Context.call_function(self, fn, args))

    def call_builtin(self, fn: Builtin, args: list) -> Any:
        if not fn.task:
            return super().call_builtin(fn, args)
        return self.run_task(fn.name, tuple(args), Kind.PLAN, lambda: Context.call_builtin(self, fn, args))


def plan_code(run: Callable[[PlanContext, Env | None], Any]) -> Code:
    """A plan form's compiled code: it runs only in a ``PlanContext`` (the plan language's), so it may
    use the task tree and the failure handlers the plain evaluator does not have."""
    return cast(Code, run)
