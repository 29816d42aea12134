"""One run, end to end: a semspec (interpreted by the rules) or a program, projected in a scene.

``prepare`` does everything that does not depend on the seed (interpretation included), so many
seeds reuse one prepared program; ``project`` projects a prepared program in a world with a run's
``RunSettings``; ``run`` is the Python API behind ``semplan run`` (keyword-only settings).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from semplan.errors import SemplanError
from semplan.goals.request import request_for
from semplan.inputs import InputError, read_input
from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.lisp.errors import ReadError
from semplan.lisp.evaluator import Language
from semplan.lisp.functions import Function
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read, read_located
from semplan.lisp.source import SourceMap
from semplan.lisp.types import Symbol
from semplan.pipeline.projecting import RunResult, project_forms
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.worlds import opened_world
from semplan.plan.program import plan_language
from semplan.rules.interpreter import Interpretation, interpret, knowledge_context
from semplan.rules.listing import as_expression, reachable_functions
from semplan.rules.rulebase import RuleBase, rules_or_shipped
from semplan.rules.rulebase import (
    shipped_rule_paths as shipped_rule_paths,  # re-exported: the shipped rules, beside run
)
from semplan.semspec.reading import read_semspec
from semplan.semspec.semspec import Semspec
from semplan.world.scene import Scene
from semplan.world.simulation.world import World
from semplan.world.spatial.knowledge import SceneKnowledge
from semplan.world.views.live import LiveView, color_objects


class ProgramError(SemplanError, ValueError):
    """A run that cannot start: an unknown parameter, a source that is neither semspec nor program."""


@dataclass
class Prepared:
    """A program ready to project: its forms, the knowledge to load first, and what it may be given."""

    forms: list
    prelude: list = field(default_factory=list)
    language: Language | None = None
    interpretation: Interpretation | None = None
    parameters: set[str] = field(default_factory=set)
    sources: SourceMap | None = None   # where the program's and rules' code was written
    semspec: Semspec | None = None      # what was interpreted (the instruction's own goal comes from it)

    @property
    def program(self) -> Semspec | None:
        return self.interpretation.program if self.interpretation is not None else None

    @cached_property
    def program_text(self) -> str | None:
        """The interpreted program, printed (once: every run of it records the same text)."""
        return to_string(self.program) if self.program is not None else None


def prepare(source: Semspec | str | Path | list, scene: Scene, rules: RuleBase | None = None) -> Prepared:
    """Interpret a semspec (or read a program) for ``scene``; ``rules`` default to the shipped ones.

    ``source``: a ``Semspec``, a path to a ``.semspec`` or ``.lisp`` file, semspec text, program text,
    or read forms."""
    if isinstance(source, str) and source.endswith((".semspec", ".lisp")) and Path(source).is_file():
        source = Path(source)
    sources = SourceMap()
    if isinstance(source, Path):
        try:
            text = read_input(source)
        except InputError as e:
            raise ReadError.from_input(e) from None
        source = (read_semspec(text, str(source)) if source.suffix == ".semspec"
                  else read_located(text, str(source), sources))
    elif isinstance(source, str):
        source = read_semspec(source) if source.lstrip().startswith("[") else read_located(source, "<program>", sources)
    if isinstance(source, list):
        return Prepared(source, parameters=_dynamic_names(source), sources=sources)
    if not isinstance(source, Semspec):
        raise ProgramError(f"run: expected a semspec or a program, got {type(source).__name__}")
    base = rules_or_shipped(rules)
    ctx = knowledge_context(base, knowledge=SceneKnowledge(scene))
    return prepared_from(interpret(source, base, ctx=ctx), base, semspec=source)


def prepared_from(interpretation: Interpretation, rules: RuleBase, language: Language | None = None,
                  semspec: Semspec | None = None) -> Prepared:
    """An interpreted program ready to project: the call of its ``:fn`` on its ``:args``, after the
    rules' knowledge, with the dynamic variables it reads."""
    program = interpretation.program
    fn, args = program["fn"], program.get("args", ())
    call = (fn, *(as_expression(a) for a in (args if type(args) is tuple else (args,))))
    names = _dynamic_names(list(rules.knowledge) + [f.body for f in reachable_functions(fn)])
    return Prepared([call], list(rules.knowledge), language or plan_language(rules.aux_builtins()),
                    interpretation, names, rules.sources, semspec)


def _dynamic_names(forms: Any) -> set[str]:
    """The ``*name*`` variables a program mentions."""
    found: set[str] = set()
    stack = [forms]
    while stack:
        x = stack.pop()
        if type(x) is Symbol and x.is_dynamic:
            found.add(x.name[1:-1])
        elif type(x) in (tuple, list):
            stack.extend(x)
        elif type(x) is Function:
            stack.append(x.body)
    return found


def parameter_bindings(params: dict[str, Any], allowed: set[str]) -> dict[str, Any]:
    """``{"max-tray-load": 2}`` → ``{"*max-tray-load*": 2}``; a name the program never reads is an error."""
    out = {}
    for name, value in params.items():
        bare = name.strip("*")
        if bare not in allowed:
            known = ", ".join(sorted(allowed)) or "none"
            raise ProgramError(f"--param {bare}: the program reads no *{bare}* (it reads: {known})")
        out[f"*{bare}*"] = read(value) if isinstance(value, str) else value
    return out


def project(prepared: Prepared, world: World, settings: RunSettings) -> RunResult:
    """Project ``prepared`` in ``world`` with ``settings``: the core of every run (``run``, the choice
    among readings and the explorations' workers come here).

    A semspec's own goal (what it asks for) is checked at the end (``RunResult.instruction``); a
    request the scene cannot give raises ``RequestError`` before the run; a parameter the program
    never reads, or a GUI or pictures the world was not opened for, raise ``ProgramError``."""
    if settings.gui and not world.gui:
        raise ProgramError("run: gui=True needs a world opened with World(scene, gui=True)")
    if settings.render and not world.visuals:
        raise ProgramError("run: render needs a world with its visuals (opened without visuals=False)")
    bindings = parameter_bindings(settings.params, prepared.parameters)
    view = None
    if settings.gui:
        color_objects(world)   # the scene's colours, as in pictures (the looks only)
        view = LiveView(world, settings.speed)
    request = request_for(prepared.semspec, world) if prepared.semspec is not None else None
    result, _ = project_forms(prepared.forms, world, settings, params=bindings, language=prepared.language,
                              prelude=prepared.prelude, sources=prepared.sources, view=view, request=request)
    if view is not None and settings.hold:
        view.hold(settings.hold)
    if prepared.program_text is not None:
        result.extra["program"] = prepared.program_text
    return result


def run(source: Semspec | str | Path | list, *, scene: str | Scene = "kitchen", seed: int = 0,
        params: dict[str, Any] | None = None, rules: RuleBase | None = None, world: World | None = None,
        render: str | None = None, max_rejections: int = 30, preferred: dict | None = None,
        gui: bool = False, speed: float = 1.0, hold: float = 0.0, limits: Limits = DEFAULT_LIMITS) -> RunResult:
    """Interpret (if a semspec) and project ``source`` in ``scene`` for ``seed``: the Python API behind
    ``semplan run`` (``prepare`` then ``project``, with the settings as keywords).

    ``source``: a ``Semspec``, a path to a ``.semspec`` or ``.lisp`` file, semspec text, program text,
    or read forms. Pass ``world`` to reuse a loaded scene (it is not closed); else ``scene`` is opened
    for this run. The other keywords are ``RunSettings``' fields. To project one prepared program for
    many seeds, call ``prepare`` once and ``project`` per seed.
    """
    settings = RunSettings(seed=seed, params=dict(params or {}), preferred=preferred,
                           max_rejections=max_rejections, limits=limits, render=render, gui=gui, speed=speed,
                           hold=hold)

    def ready(loaded: Scene) -> Prepared:
        return prepare(source, loaded, rules)

    if world is not None:
        return project(ready(world.scene), world, settings)
    with opened_world(scene, gui=gui, visuals=render is not None) as own:
        return project(ready(own.scene), own, settings)
