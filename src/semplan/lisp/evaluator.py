"""The evaluator: a Lisp-1 that compiles each form once into Python closures ``code(ctx, env)``.

Compiled code does not hold a ``Context``: the same function object (say, one built by an
interpretation rule) runs in whichever context calls it. Special forms come from a ``Language``
(core forms here; the plan layer adds failure handling, control forms and designators).
"""

from __future__ import annotations

import difflib
import io
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, NoReturn, TextIO

from semplan.limits import DEFAULT_LIMITS, Exhausted, Limits
from semplan.lisp.errors import Failure, LispSignal, failure
from semplan.lisp.functions import MISSING, Builtin, Env, Function, LambdaList, frames, is_function, lookup
from semplan.lisp.printer import to_string
from semplan.lisp.scoping import CODE_ONLY, Scoping
from semplan.lisp.source import SourceMap
from semplan.lisp.types import (
    FUNCTION,
    NIL,
    QUOTE,
    Bracket,
    Designator,
    Keyword,
    KeywordVariable,
    Symbol,
    T,
    Unquote,
    Variable,
)

Code = Callable[["Context", Env | None], Any]
FormCompiler = Callable[["Compiler", tuple], Code | None]   # None: not this form after all (an ordinary call)


@dataclass(frozen=True)
class SpecialForm:
    """A special form: its compiler, and how it reads its sub-forms (what the rule checker walks by)."""

    compile: FormCompiler
    scoping: Scoping = CODE_ONLY


def declare_forms(declared: dict[str, tuple[FormCompiler, Scoping]]) -> Mapping[Symbol, SpecialForm]:
    """A module's special forms, name -> (compiler, scoping), as the read-only table a ``Language`` takes."""
    return MappingProxyType({Symbol(name): SpecialForm(fn, scoping) for name, (fn, scoping) in declared.items()})


@dataclass(eq=False)
class Language:
    """The special forms and builtins a program can reach: nothing else is reachable (the sandbox)."""

    special_forms: Mapping[Symbol, SpecialForm] = field(default_factory=dict)
    builtins: dict[Symbol, Any] = field(default_factory=dict)
    _compiler: Compiler | None = field(default=None, init=False, repr=False)

    @property
    def compiler(self) -> Compiler:
        """The language's compiler, shared by every context that runs it (compiled code holds no
        context, so a program run for many seeds is compiled once)."""
        if self._compiler is None:
            self._compiler = Compiler(self)
        return self._compiler

    def extend(self, special_forms: Mapping[Symbol, SpecialForm] | None = None,
               builtins: dict[Symbol, Any] | None = None) -> Language:
        """A new language with more forms and builtins (the receiver is unchanged)."""
        return Language({**self.special_forms, **(special_forms or {})},
                        {**self.builtins, **(builtins or {})})


PYTHON_FRAMES_PER_CALL = 16   # Python frames one plan-language call level takes, at most (measured: 9-12)
CHECK_EVERY = 1024            # steps between looks at the clock
KEPT_FORMS = 256              # programs' top-level forms a language keeps compiled


class Context:
    """One evaluation: globals, dynamic bindings, the output stream, and limits.

    Every call is a step; past ``limits.steps`` steps or ``limits.seconds`` of wall time the
    evaluation signals ``resource-exhausted`` (a handler may catch it; a tenth more and it ends the
    evaluation whatever the handlers do), and past ``limits.depth`` nested calls ``stack-exhausted``
    at the call. The plan layer's context adds the failure-handler stack and the task tree by
    overriding ``signal`` and ``call_function``.
    """

    def __init__(self, language: Language, output: TextIO | None = None, limits: Limits = DEFAULT_LIMITS,
                 sources: SourceMap | None = None) -> None:
        self.language = language
        self.sources = sources  # where the running code was written, for located messages
        self.globals: dict[Symbol, Any] = dict(language.builtins)
        self.dynamic: dict[Symbol, Any] = {}
        self.output: TextIO = output if output is not None else io.StringIO()
        self.limits = limits
        self.printed = 0   # characters written to ``output``
        self.steps = 0
        self.depth = 0
        self._next_check = min(CHECK_EVERY, limits.steps)
        self._deadline = time.monotonic() + limits.seconds
        self._exhausted: str | None = None
        self._compiler = language.compiler

    # -- limits ------------------------------------------------------------------
    def _check_budget(self) -> None:
        """Called every ``CHECK_EVERY`` steps (and every step once a limit is reached)."""
        limits = self.limits
        now = time.monotonic()
        if self._exhausted is None:
            if self.steps > limits.steps:
                self._exhausted = f"more than {limits.steps} evaluation steps (--limit steps=N raises it)"
            elif now > self._deadline:
                self._exhausted = f"more than {limits.seconds:g} s (--limit seconds=S raises it)"
            else:
                self._next_check = min(self.steps + CHECK_EVERY, limits.steps + 1)
                return
            self._hard_steps = self.steps + limits.steps // 10 + 1000
            self._hard_deadline = now + limits.seconds / 10 + 0.5
        self._next_check = self.steps + 1
        f = failure("resource-exhausted", message=self._exhausted)
        if self.steps > self._hard_steps or now > self._hard_deadline:
            f.signalled = True   # past the margin handlers had: the evaluation ends here
            f.detail = "the handlers did not stop"
            raise f
        self.signal(f)

    # -- hooks the plan layer overrides ----------------------------------------
    def signal(self, f: Failure) -> NoReturn:
        """Signal a failure: offer it to handlers, then unwind."""
        f.signalled = True
        raise f

    def call_function(self, fn: Function, args: list) -> Any:
        entry = fn.compiled.get(self.language)
        if entry is None:
            try:
                entry = self._compiler.compile_function(fn)
            except Failure as f:
                if not f.signalled:
                    self.signal(f)
                raise
            fn.compiled[self.language] = entry
        if self.depth >= self.limits.depth:
            self.signal(failure("stack-exhausted", message=f"more than {self.limits.depth} nested calls "
                                                          f"(--limit depth=N raises it)"))
        self.depth += 1
        try:
            return entry(self, args, fn.closure)
        finally:
            self.depth -= 1

    def call_builtin(self, fn: Builtin, args: list) -> Any:
        try:
            if fn.needs_context:
                return fn.fn(self, *args)
            return fn.fn(*args)
        except Failure as f:
            if f.signalled:
                raise
            self.signal(f)
        except LispSignal:
            raise
        except RecursionError:
            raise
        except Exception as e:
            if fn.simulator and e.__traceback__ is not None and e.__traceback__.tb_next is not None:
                raise   # raised inside the robot or the world: a bug in semplan, not the program's failure
            self.signal(_as_failure(fn, e))   # the program's: bad arguments, or a builtin it misused

    # -- the public interface -----------------------------------------------
    def apply(self, fn: Any, args: list) -> Any:
        """Call a function value (function object, builtin, or a symbol naming a global function)."""
        self.steps += 1
        if self.steps >= self._next_check:
            self._check_budget()
        t = type(fn)
        if t is Function:
            return self.call_function(fn, args)
        if t is Builtin:
            return self.call_builtin(fn, args)
        if t is Symbol:
            target = self.globals.get(fn, MISSING)
            if target is MISSING:
                self.signal(unknown_function(self, fn, None, None))
            return self.apply(target, args)
        self.signal(failure("not-a-function", fn, message=f"{to_string(fn)} is not a function"))

    def compile(self, form: Any) -> Code:
        return self._compiler.compile(form)

    def eval(self, form: Any, env: Env | None = None, *, keep: bool = False) -> Any:
        """Evaluate one form (a form nested too deeply to compile is the failure ``stack-exhausted``);
        ``keep``: the form is a program's, run again in other contexts, so its compiled code is kept."""
        return self.guarded(lambda: self._compiler.compile_toplevel(form, self, keep=keep)(self, env))

    def guarded(self, thunk: Callable[[], Any]) -> Any:
        """Run ``thunk`` (evaluation) with a Python stack deep enough for ``limits.depth`` calls; should
        Python's stack still run out, that is the failure ``stack-exhausted``, never a ``RecursionError``."""
        old = sys.getrecursionlimit()
        needed = self.limits.depth * PYTHON_FRAMES_PER_CALL + 4 * self.limits.nesting + 2000
        if old < needed:
            sys.setrecursionlimit(needed)
        try:
            return thunk()
        except RecursionError:
            self.signal(failure("stack-exhausted", message="recursion too deep for Python's stack"))
        except MemoryError:
            self.signal(failure("memory-exhausted", message="out of memory (--limit memory=N bounds a run)"))
        except Exhausted as e:
            self.signal(failure(e.kind, message=e.message))
        finally:
            sys.setrecursionlimit(old)


def unknown_function(ctx: Context, sym: Symbol, form: Any, env: Env | None) -> Failure:
    """The failure for calling ``sym``, which names no function: where the call was written (the
    form's own position, else every call of that name the sources know) and the nearest names."""
    where = None
    if ctx.sources is not None:
        where = ctx.sources.where(form) if form is not None else None
        if where is None:
            sites = ctx.sources.calls(sym.name)
            where = ", ".join(sites[:3]) + (f" and {len(sites) - 3} more" if len(sites) > 3 else "") or None
    names = {k.name for k, v in ctx.globals.items() if isinstance(k, Symbol) and is_function(v)}
    for e in frames(env):
        names.update(k.name for k, v in e.vars.items() if isinstance(k, Symbol) and is_function(v))
    names.discard(sym.name)
    near = difflib.get_close_matches(sym.name, sorted(names), n=3, cutoff=0.75)
    detail = [f"called at {where}"] if where else []
    if near:
        detail.append(f"did you mean {' or '.join(near)}?")
    return failure("unknown-function", sym, message=f"unknown function {sym.name}", detail="; ".join(detail))


def _clean(e: Exception) -> str:
    return str(e).replace("<lambda>()", "function")


# -- the compiler ----------------------------------------------------------------


class Compiler:
    """Turns forms into closures; ``language.special_forms`` decides which heads are special."""

    def __init__(self, language: Language) -> None:
        self.language = language
        self._kept: dict[int, tuple[Any, Code]] = {}   # id(form) -> (form, its code): programs' forms

    def compile_toplevel(self, form: Any, ctx: Context, *, keep: bool = False) -> Code:
        """``form`` compiled (``keep``: and kept for the next context that runs the same form object;
        the last ``KEPT_FORMS`` such forms are kept)."""
        kept = self._kept.get(id(form)) if keep else None
        if kept is not None and kept[0] is form:
            return kept[1]
        try:
            code = self.compile(form)
        except Failure as f:  # a malformed form is a failure of the program, located at its form
            if not f.signalled:
                ctx.signal(f)
            raise
        if keep:
            if len(self._kept) >= KEPT_FORMS:   # the oldest goes: programs run many times come back soon
                del self._kept[next(iter(self._kept))]
            self._kept[id(form)] = (form, code)
        return code

    def compile(self, form: Any) -> Code:
        t = type(form)
        if t is tuple:
            if not form:
                return _const(NIL)
            return self.compile_call(form)
        if t is Symbol:
            return self.compile_symbol(form)
        if t is Keyword or t is str or t is int or t is float or t is Designator:
            return _const(form)
        if t is Variable or t is KeywordVariable:
            raise failure("unbound-pattern-variable", form,
                          message=f"pattern variable {to_string(form)} outside a rule")
        if t is Unquote:
            raise failure("syntax-error", message=f"{to_string(form)}: ',' is only allowed in consequents")
        if t is Bracket:
            return _const(form)
        return _const(form)  # already a value (a semspec, a function object)

    def compile_symbol(self, sym: Symbol) -> Code:
        if sym is T:
            return _const(T)
        if sym.is_dynamic:
            def dynamic_ref(ctx: Context, env: Env | None) -> Any:
                value = ctx.dynamic.get(sym, MISSING)
                if value is MISSING:
                    value = ctx.globals.get(sym, MISSING)
                    if value is MISSING:
                        ctx.signal(failure("unbound-variable", sym, message=f"unbound variable {sym.name}"))
                return value
            return dynamic_ref

        def ref(ctx: Context, env: Env | None) -> Any:
            value = lookup(env, sym)
            if value is MISSING:
                value = ctx.globals.get(sym, MISSING)
                if value is MISSING:
                    ctx.signal(failure("unbound-variable", sym, message=f"unbound variable {sym.name}"))
            return value
        return ref

    def compile_head(self, sym: Symbol, form: Any = None) -> Code:
        """Like a symbol reference, but an unknown name is an unknown *function* (called in ``form``)."""
        def ref(ctx: Context, env: Env | None) -> Any:
            value = lookup(env, sym)
            if value is MISSING:
                value = ctx.globals.get(sym, MISSING)
                if value is MISSING:
                    if sym.is_dynamic and sym in ctx.dynamic:
                        return ctx.dynamic[sym]
                    ctx.signal(unknown_function(ctx, sym, form, env))
            return value
        return ref

    def compile_call(self, form: tuple) -> Code:
        head = form[0]
        if type(head) is Symbol:
            special = self.language.special_forms.get(head)
            if special is not None:
                code = special.compile(self, form)
                if code is not None:
                    return code
            fcode = self.compile_head(head, form)
        else:
            fcode = self.compile(head)
        argcodes = tuple(self.compile(a) for a in form[1:])
        n = len(argcodes)
        if n == 0:
            return lambda ctx, env: ctx.apply(fcode(ctx, env), [])
        if n == 1:
            a0 = argcodes[0]
            return lambda ctx, env: ctx.apply(fcode(ctx, env), [a0(ctx, env)])
        if n == 2:
            a0, a1 = argcodes
            return lambda ctx, env: ctx.apply(fcode(ctx, env), [a0(ctx, env), a1(ctx, env)])
        return lambda ctx, env: ctx.apply(fcode(ctx, env), [a(ctx, env) for a in argcodes])

    def compile_body(self, forms: tuple) -> Code:
        codes = tuple(self.compile(f) for f in forms)
        if not codes:
            return _const(NIL)
        if len(codes) == 1:
            return codes[0]

        def body(ctx: Context, env: Env | None) -> Any:
            value = NIL
            for c in codes:
                value = c(ctx, env)
            return value
        return body

    def compile_function(self, fn: Function) -> Entry:
        """The entry point of a function object: bind the arguments, run the body."""
        return make_entry(self, fn.params, fn.body, fn.label)


Entry = Callable[[Context, list, Env | None], Any]


def make_entry(compiler: Compiler, params: LambdaList, body: tuple, label: str) -> Entry:
    """Compile ``body`` under ``params``; the entry binds a call's arguments in ``closure`` and runs it."""
    body_code = compiler.compile_body(body)
    required = params.required
    nreq = len(required)
    opt = tuple((n, compiler.compile(d)) for n, d in params.optional)
    keys = tuple((Keyword(n.name), n, compiler.compile(d)) for n, d in params.keys)
    rest = params.rest
    dynamic = [n for n in params.names if n.is_dynamic]
    simple = not opt and not keys and rest is None and not dynamic

    if simple:
        def entry_simple(ctx: Context, args: list, closure: Env | None) -> Any:
            if len(args) != nreq:
                ctx.signal(failure("wrong-number-of-arguments", Symbol(label), len(args),
                                   message=f"{label} expects {nreq} argument(s), got {len(args)}"))
            return body_code(ctx, Env(dict(zip(required, args)), closure))
        return entry_simple

    def entry(ctx: Context, args: list, closure: Env | None) -> Any:
        if len(args) < nreq:
            ctx.signal(failure("wrong-number-of-arguments", Symbol(label), len(args),
                               message=f"{label} expects at least {nreq} argument(s), got {len(args)}"))
        env = Env(dict(zip(required, args)), closure)
        i = nreq
        for name, default in opt:
            if i < len(args):
                env.vars[name] = args[i]
                i += 1
            else:
                env.vars[name] = default(ctx, env)
        remaining = args[i:]
        if rest is not None:
            env.vars[rest] = tuple(remaining)
        if keys:
            given: dict[Keyword, Any] = {}
            if len(remaining) % 2:
                ctx.signal(failure("wrong-number-of-arguments", Symbol(label),
                                   message=f"{label}: odd number of keyword arguments"))
            for k in range(0, len(remaining), 2):
                key = remaining[k]
                if type(key) is not Keyword or all(key is not kw for kw, _, _ in keys):
                    known = " ".join(":" + n.name for _, n, _ in keys)
                    ctx.signal(failure("unknown-keyword-argument", key,
                                       message=f"{label}: unknown keyword {to_string(key)} (known: {known})"))
                given.setdefault(key, remaining[k + 1])
            for kw, name, default in keys:
                value = given.get(kw, MISSING)
                env.vars[name] = default(ctx, env) if value is MISSING else value
        elif remaining and rest is None:
            ctx.signal(failure("wrong-number-of-arguments", Symbol(label), len(args),
                               message=f"{label} expects at most {nreq + len(opt)} argument(s), got {len(args)}"))
        if not dynamic:
            return body_code(ctx, env)
        saved = [(n, ctx.dynamic.get(n, MISSING)) for n in dynamic]
        for n in dynamic:
            ctx.dynamic[n] = env.vars.pop(n)
        try:
            return body_code(ctx, env)
        finally:
            restore_dynamic(ctx, saved)
    return entry


def restore_dynamic(ctx: Context, saved: list[tuple[Symbol, Any]]) -> None:
    for sym, old in reversed(saved):
        if old is MISSING:
            ctx.dynamic.pop(sym, None)
        else:
            ctx.dynamic[sym] = old


def _const(value: Any) -> Code:
    return lambda ctx, env: value


def syntax_error(form: Any, expected: str) -> Failure:
    """A malformed special form, reported with the form and what was expected."""
    return failure("syntax-error", message=f"{to_string(form)}: expected {expected}")


__all__ = ["Code", "Compiler", "Entry", "Context", "FormCompiler", "Language", "SpecialForm", "make_entry",
           "restore_dynamic", "declare_forms", "syntax_error", "QUOTE", "FUNCTION"]


def _as_failure(fn: Builtin, e: Exception) -> Failure:
    """A Python error inside a builtin (or in calling it) as the plan language's typed failure."""
    if isinstance(e, ZeroDivisionError):
        return failure("zero-division-error", message=f"{fn.name}: division by zero")
    if isinstance(e, Exhausted):
        return failure(e.kind, message=f"{fn.name}: {e.message}")
    if isinstance(e, MemoryError):
        return failure("memory-exhausted", message=f"{fn.name}: out of memory (--limit memory=N bounds a run)")
    if isinstance(e, TypeError):
        return failure("type-error", message=f"{fn.name}: {_clean(e)}")
    return failure("lisp-error", message=f"{fn.name}: {type(e).__name__}: {_clean(e)}")
