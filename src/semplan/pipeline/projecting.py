"""One projected run: a program, a scene, a seed → the program's result and the run's figures (the
projection's events, observed as ``Metrics``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from semplan.goals.request import Condition, Request, RequestCheck, check_request, condition_met
from semplan.goals.scene import goal_count
from semplan.goals.steps import StepEnds
from semplan.lisp.reader import read_all
from semplan.lisp.source import SourceMap
from semplan.lisp.types import Symbol, lisp_bool
from semplan.pipeline.metrics import Metrics
from semplan.pipeline.settings import RunSettings
from semplan.plan.context import PlanContext
from semplan.plan.program import EvalResult, plan_language, run_forms
from semplan.plan.tasks import Status
from semplan.world.simulation.projection import Projection
from semplan.world.simulation.world import World
from semplan.world.spatial.knowledge import ProjectedKnowledge
from semplan.world.spatial.paths import go_arounds
from semplan.world.views.live import LiveView
from semplan.world.views.render import color_objects, top_map
from semplan.world.views.render import view as picture


@dataclass
class RunResult:
    """A run's outcome: ``success`` means no failure escaped the plan; ``goal`` says how many of the
    scene's goal items hold at the end (a plan for two cups succeeds with 2 of 4)."""

    seed: int
    result: EvalResult
    metrics: Metrics
    goal: tuple[int, int]
    extra: dict[str, Any] = field(default_factory=dict)
    instruction: RequestCheck | None = None   # what the instruction asked, checked at the end

    @property
    def instruction_rate(self) -> float | None:
        """The share of the instruction's own goal met (a run whose plan failed: what held anyway)."""
        return self.instruction.rate if self.instruction is not None else None

    @property
    def success(self) -> bool:
        return self.result.failure is None

    @property
    def goal_reached(self) -> bool:
        return self.goal[0] == self.goal[1]

    @property
    def failure(self) -> Any:
        return self.result.failure

    def to_json(self) -> dict[str, Any]:
        m = self.metrics
        return {
            **self.extra,
            "success": self.success,
            "failure": self.result.failure.to_json() if self.result.failure is not None else None,
            "distance": round(m.distance, 4),
            "navigations": m.navigations,
            "picks": m.picks,
            "places": m.places,
            "tray_loads": list(m.tray_loads),
            "go_arounds": dict(m.go_arounds),
            "path": [[round(x, 3), round(y, 3)] for x, y in m.path],
            "grasps": [{"object": o, "strength": s} for o, s in m.grasps],
            "perceived": sorted({name for name, _ in m.perceptions}),
            "said": [{"text": t, "heard_by": list(h)} for t, h in m.speech],
            "handed": [{"object": o, "person": p} for o, p in m.handovers],
            "broken": [{"object": o, "force": f} for o, f in m.breakages],
            "dropped": [{"object": o, "force": f} for o, f in m.drops],
            "goal": {"satisfied": self.goal[0], "total": self.goal[1]},
            "instruction_goal": self.instruction.to_json() if self.instruction is not None else None,
            "seed": self.seed,
            "output": self.result.output,
            "tasks": self.result.tasks.root.to_json(),
        }


def project_forms(forms: list, world: World, settings: RunSettings, *, params: dict | None = None,
                  language: Any = None, prelude: list | None = None, sources: SourceMap | None = None,
                  view: LiveView | None = None, request: Request | None = None) -> tuple[RunResult, Projection]:
    """Run program ``forms`` in ``world`` restored for ``settings.seed`` (with its rejections, preferred
    poses, limits and pictures: see ``RunSettings``); ``params`` bind dynamic variables (their names
    with the stars); ``sources`` say where the code was written (for located messages); ``view`` shows
    the run in the GUI as it goes; ``request`` is what the instruction asked, checked at the end."""
    seed, render = settings.seed, settings.render
    metrics = Metrics()
    projection = Projection(world, seed, max_rejections=settings.max_rejections, preferred=settings.preferred,
                            view=view, observers=(metrics,))
    if render:
        color_objects(world)
        picture(world, f"{render}-start.png")
    ctx = PlanContext(language or plan_language(), robot=projection, sources=sources, limits=settings.limits,
                      knowledge=ProjectedKnowledge(projection.resolution))
    ctx.tasks.clock = lambda: world.steps
    if view is not None:
        ctx.tasks.on_open = lambda node: view.task(node.name)
    if prelude:
        head = run_forms(prelude, ctx)
        if head.failure is not None:
            return RunResult(seed, head, metrics, goal_count(world, projection.state)), projection
        ctx.tasks.root.status = Status.RUNNING
    for name, value in world.scene.settings.items():  # the scene's settings, after the prelude's defvars
        ctx.dynamic[Symbol(f"*{name}*")] = (lisp_bool(value) if isinstance(value, bool) else
                                            Symbol(value) if isinstance(value, str) else value)
    for name, value in (params or {}).items():  # --param wins over both
        ctx.dynamic[Symbol(name)] = value
    steps = None
    if request is not None and request.steps > 1:   # a chain: each step's conditions when it ends

        def measure(c: Condition) -> int:
            return condition_met(c, world, projection.state, {name for name, _ in metrics.perceptions},
                                 metrics.tray_loads, said=metrics.speech, handed=metrics.handovers)
        steps = StepEnds(request, measure)
        ctx.tasks.on_close = steps.closed
    result = run_forms(forms, ctx)
    metrics.go_arounds = {b.name: go_arounds(metrics.path, world.footprint(b.id))
                          for b in world.bodies.values() if not b.movable}
    checked = None if request is None else check_request(
        request, world, projection.state, perceived={name for name, _ in metrics.perceptions},
        loads=metrics.tray_loads, ended=steps.met if steps is not None else None, said=metrics.speech,
        handed=metrics.handovers)
    run = RunResult(seed, result, metrics, goal_count(world, projection.state), instruction=checked)
    if render:
        picture(world, f"{render}-end.png")
        top_map(world, metrics.path, f"{render}-top.png",
                f"seed {seed}: {metrics.distance:.1f} m, goal {run.goal[0]}/{run.goal[1]}")
    return run, projection


def project_program(text: str, world: World, seed: int = 0, file: str = "<program>") -> RunResult:
    """Read and run a plan-language program in ``world`` (``ReadError`` propagates)."""
    return project_forms(read_all(text, file), world, RunSettings(seed=seed))[0]
