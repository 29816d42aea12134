"""Parameter search: find the parameter values under which a plan does better (the paper's conclusion:
"one might use the simulator to find parameter combinations that perform better for the global task").

A study searches a space of declared parameters (the program's dynamic variables, the scene's
parameters) with Optuna: TPE by default, CMA-ES when every dimension is a range. Each trial projects
the same seeds through the exploration machinery (its runs stored as an exploration) and scores them
by what was asked: the share of runs that did it first, then the mean of a metric (distance) over
those runs; a trial worse than the median of earlier ones at the same number of seeds is pruned.
The study lives in Optuna's RDB storage in the trace store's database, so several processes can
share it and ``resume`` continues it. The best values are then confirmed on fresh seeds against the
natural runs (the program's own defaults): Welch's t, Hedges' g and a confidence interval.
"""

from __future__ import annotations

import math
import re
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import optuna
import yaml

from semplan.errors import SemplanError
from semplan.experiment import stats
from semplan.experiment.exploration import Executor, Exploration, check_workers, explore
from semplan.experiment.worker import Spec, prepare_spec
from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.outputs import write_text
from semplan.pipeline.single import parameter_bindings
from semplan.traces.store import DEFAULT_URL, MAX_NAME, check_name
from semplan.world import load_scene

# what a run that did not do what was asked costs: more than any mean of the metric, so the share of
# runs that did it decides first
MISSED = 1e6
METRICS = ("distance", "navigations", "picks", "places", "duration_ms")
SAMPLERS = ("auto", "tpe", "cmaes", "random")
# the declared parameters and the ranges searched when no --space is given (each only where the
# program reads it or the scene has it): the tray's load cap, how the base chooses where to stand,
# the manner's grasp, the tray's size
DECLARED = ("max-tray-load=1,2,3,nil", "base-candidates=1..30:int", "drive-weight=0..4", "target-weight=0..4",
            "grasp-strength=0.5..1.5", "tray-scale=0.8..1.3")
Progress = Callable[[int, int, dict[str, Any] | None], None]   # (finished trials, asked, best so far)


class OptimizeError(SemplanError, ValueError):
    """A search that cannot start as asked: a bad ``--space``, an unknown parameter or metric, a study
    name taken or missing."""


@dataclass(frozen=True)
class Dimension:
    """One searched parameter: a range ``low..high`` (``kind`` float, int or log: a float range searched
    on a log scale) or ``choices`` (the values as the program reads them: ``2``, ``nil``)."""

    name: str
    kind: str
    low: float = 0.0
    high: float = 0.0
    choices: tuple[str, ...] = ()

    def suggest(self, trial: optuna.Trial) -> Any:
        """This dimension's value for ``trial``."""
        if self.kind == "choice":
            return trial.suggest_categorical(self.name, list(self.choices))
        if self.kind == "int":
            return trial.suggest_int(self.name, int(self.low), int(self.high))
        return trial.suggest_float(self.name, self.low, self.high, log=self.kind == "log")

    @property
    def text(self) -> str:
        """As ``--space`` says it."""
        if self.kind == "choice":
            return f"{self.name}={','.join(self.choices)}"
        suffix = "" if self.kind == "float" else f":{self.kind}"
        return f"{self.name}={_number(self.low)}..{_number(self.high)}{suffix}"


_RANGE = re.compile(r"^\s*(-?[0-9.eE+-]+)\s*\.\.\s*(-?[0-9.eE+-]+)\s*(?::\s*(\w+))?\s*$")


def parse_space(text: str) -> Dimension:
    """``NAME=LOW..HIGH`` (a float range), ``NAME=LOW..HIGH:int``, ``NAME=LOW..HIGH:log`` or
    ``NAME=V1,V2,...`` (choices); ``OptimizeError`` names the option and what was expected."""
    expected = "expected NAME=LOW..HIGH, NAME=LOW..HIGH:int, NAME=LOW..HIGH:log or NAME=V1,V2,..."
    name, sep, rest = text.partition("=")
    name = name.strip().strip("*")
    if not sep or not re.fullmatch(r"[A-Za-z][\w-]*", name) or not rest.strip():
        raise OptimizeError(f"--space {text!r}: {expected}")
    if ".." not in rest:
        choices = tuple(v.strip() for v in rest.split(","))
        if any(not v or re.search(r"[\s()\[\]\"';]", v) for v in choices) or len(set(choices)) != len(choices):
            raise OptimizeError(f"--space {text!r}: {expected} (distinct words or numbers)")
        return Dimension(name, "choice", choices=choices)
    found = _RANGE.match(rest)
    if found is None:
        raise OptimizeError(f"--space {text!r}: {expected}")
    kind = found.group(3) or "float"
    if kind not in ("int", "float", "log"):
        raise OptimizeError(f"--space {text!r}: unknown kind {kind!r}: expected :int, :float or :log")
    try:
        low, high = float(found.group(1)), float(found.group(2))
    except ValueError:
        raise OptimizeError(f"--space {text!r}: {expected} (LOW and HIGH numbers)") from None
    if not (math.isfinite(low) and math.isfinite(high)) or low >= high:
        raise OptimizeError(f"--space {text!r}: LOW must be below HIGH, both finite numbers")
    if kind == "int" and (low != int(low) or high != int(high)):
        raise OptimizeError(f"--space {text!r}: an :int range takes whole numbers")
    if kind == "log" and low <= 0:
        raise OptimizeError(f"--space {text!r}: a :log range must be above 0")
    return Dimension(name, kind, low, high)


def declared_space(spec: Spec) -> list[Dimension]:
    """The declared parameters ``spec``'s program reads or its scene has, with their default ranges."""
    scene = load_scene(spec.scene, dict(spec.scene_params))
    reads = prepare_spec(spec, scene).parameters
    fixed = {k for k, _ in spec.params} | {k for k, _ in spec.scene_params}
    space = [parse_space(t) for t in DECLARED]
    return [d for d in space if (d.name in reads or d.name in scene.parameters) and d.name not in fixed]


def with_values(spec: Spec, values: dict[str, Any], scene_names: set[str]) -> Spec:
    """``spec`` with ``values`` set: the scene's parameters in its scene, the others as the program's."""
    scene = {**dict(spec.scene_params), **{k: v for k, v in values.items() if k in scene_names}}
    params = {**dict(spec.params), **{k: _text(v) for k, v in values.items() if k not in scene_names}}
    return replace(spec, scene_params=tuple(sorted(scene.items())), params=tuple(sorted(params.items())))


def score(rows: list[dict[str, Any]], metric: str = "distance") -> dict[str, Any]:
    """What a trial's runs show: the share that did what was asked (``rate``), the metric's mean over
    those (``mean``), and the value minimized (``value``: ``MISSED`` per share not done, plus the mean)."""
    done = [r[metric] for r in rows if stats.asked(r) and r.get(metric) is not None]
    rate = len(done) / len(rows) if rows else 0.0
    mean = stats.summary(done)["mean"]
    return {"rate": rate, "mean": mean, "runs": len(rows), "value": (1 - rate) * MISSED + (mean or 0.0)}


@dataclass(frozen=True)
class OptimizeOptions:
    """How a study runs: ``trials`` finished trials in all (a resumed or shared study counts every
    process's), each of ``seeds`` seeds from ``seed`` (checked for pruning after each of ``batches``
    parts), the best confirmed on ``confirm`` fresh seeds; ``metric`` is what is minimized among the
    runs that did what was asked; where the runs go and are kept as in ``ExploreOptions``. A new study's
    first trial is the natural plan (the program's own values) unless ``natural_first`` is off, so a
    study's best is never worse on its seeds than leaving the program as it is."""

    trials: int = 20
    seeds: int = 10
    seed: int = 0
    confirm: int = 20
    metric: str = "distance"
    sampler: str = "auto"
    batches: int = 3
    workers: int = 1
    executor: Executor = Executor.LOCAL
    ray_address: str | None = None
    db: str = DEFAULT_URL
    force_workers: bool = False
    limits: Limits = DEFAULT_LIMITS
    natural_first: bool = True


@dataclass
class Optimization:
    """A study's outcome: the best values and what they scored, every trial, the parameter
    importances, the confirmation on fresh seeds (``None`` without a finished trial or with
    ``confirm`` 0, or when the best trial is the natural plan: nothing to set), and where the best
    values were written."""

    name: str
    spec: Spec
    space: list[Dimension]
    metric: str
    trials: int
    history: list[dict[str, Any]]
    best: dict[str, Any] | None = None
    best_number: int | None = None
    best_score: dict[str, Any] | None = None
    importances: dict[str, float] = field(default_factory=dict)
    confirmation: dict[str, Any] | None = None
    ran: int = 0
    interrupted: bool = False
    best_natural: bool = False

    def summary(self) -> dict[str, Any]:
        """The ``--json`` output: ``best`` (parameter name → value), ``confirmation`` (with ``p``),
        ``trials`` (the study's finished trials, resumed ones included)."""
        return {"study": self.name, "space": [d.text for d in self.space], "metric": self.metric,
                "trials": self.trials, "ran": self.ran, "best": self.best, "best_trial": self.best_number,
                "best_is_natural": self.best_natural, "best_score": self.best_score,
                "importances": self.importances, "confirmation": self.confirmation, "history": self.history,
                "interrupted": self.interrupted}


def optimize(spec: Spec | None, space: list[Dimension] | None, options: OptimizeOptions, *, name: str,
             resume: bool = False, progress: Progress | None = None) -> Optimization:
    """Run the study ``name`` (new, or ``resume``: the stored one, whose spec and space it keeps) up to
    ``options.trials`` finished trials, then confirm its best values on fresh seeds."""
    check_workers(options.workers, options.executor, options.force_workers)
    if options.metric not in METRICS:
        raise OptimizeError(f"--metric {options.metric}: expected one of {', '.join(METRICS)}")
    if options.sampler not in SAMPLERS:
        raise OptimizeError(f"--sampler {options.sampler}: expected one of {', '.join(SAMPLERS)}")
    if options.trials < 1 or options.seeds < 1 or options.confirm < 0 or options.batches < 1:
        raise OptimizeError("trials and seeds must be at least 1, confirm at least 0, batches at least 1")
    check_name(name)   # the study's name heads its explorations' names (NAME#3, NAME#best)
    if len(name) > MAX_NAME - 16:
        raise OptimizeError(f"--name: {len(name)} characters; a study's name is at most {MAX_NAME - 16}")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = _storage(options.db)
    if resume:
        study, spec, space, options = _load(storage, name, spec, options)
    else:
        if spec is None:
            raise OptimizeError("optimize: give a sentence, -f FILE or --program FILE (or --resume NAME)")
        space = space if space else declared_space(spec)
        if not space:
            raise OptimizeError("nothing to search: the program reads none of the declared parameters; "
                                "give --space NAME=LOW..HIGH")
        _check_names(spec, space)
        study = _create(storage, name, spec, space, options)
    scene_names = set(load_scene(spec.scene, dict(spec.scene_params)).parameters)
    found = Optimization(name, spec, space, options.metric, 0, [])
    stop = optuna.study.MaxTrialsCallback(options.trials, states=(optuna.trial.TrialState.COMPLETE,
                                                                  optuna.trial.TrialState.PRUNED))

    def objective(trial: optuna.Trial) -> float:
        # the enqueued natural trial sets nothing: the program runs with its own values
        values = {} if trial.user_attrs.get("natural") else {d.name: d.suggest(trial) for d in space}
        trial_spec = with_values(spec, values, scene_names)
        key = None
        for step, upto in enumerate(_batches(options.seeds, options.batches)):
            exploration = _explore(trial_spec, upto, options.seed, options, name=None if key else
                                   f"{name}#{trial.number}", resume=key)
            key = exploration.key
            if exploration.interrupted:
                raise KeyboardInterrupt
            scored = score(exploration.rows, options.metric)
            for k in ("rate", "mean", "runs"):
                trial.set_user_attr(k, scored[k])
            trial.set_user_attr("exploration", key)
            trial.report(scored["value"], step)
            if upto < options.seeds and trial.should_prune():
                raise optuna.TrialPruned()
        return scored["value"]

    def finished(study: optuna.Study, trial: optuna.trial.FrozenTrial) -> None:
        found.ran += 1
        if progress is not None:
            progress(_finished(study), options.trials, _best(study))

    if progress is not None:
        progress(_finished(study), options.trials, _best(study))
    left = options.trials - _finished(study)
    with _one_ray(options):
        try:
            if left > 0:
                study.optimize(objective, n_trials=left, callbacks=[stop, finished], catch=())
        except KeyboardInterrupt:
            found.interrupted = True
        found.trials = _finished(study)
        found.history = history(study)
        best = _best(study)
        if best is not None:
            found.best, found.best_score, found.best_number = best["params"], best["score"], best["number"]
            found.best_natural = best["natural"]
            found.importances = importances(study)
            if options.confirm and not found.interrupted and not found.best_natural:
                found.confirmation = confirm(spec, found.best, scene_names, options, name)
    return found


@contextmanager
def _one_ray(options: OptimizeOptions) -> Iterator[None]:
    """With the Ray executor, one Ray connection for the whole study (each exploration would otherwise
    start and stop its own, some seconds every trial); the explorations find it started."""
    if options.executor != Executor.RAY:
        yield
        return
    try:
        import ray  # noqa: PLC0415 - an optional dependency (semplan[ray]), as in the explorations
    except ImportError:
        raise OptimizeError("the ray executor needs Ray: pip install 'semplan[ray]'") from None
    if ray.is_initialized():
        yield
        return
    if options.ray_address:
        ray.init(address=options.ray_address, log_to_driver=False)
    else:
        ray.init(num_cpus=max(1, options.workers), include_dashboard=False, log_to_driver=False)
    try:
        yield
    finally:
        ray.shutdown()


def confirm(spec: Spec, best: dict[str, Any], scene_names: set[str], options: OptimizeOptions,
            name: str) -> dict[str, Any]:
    """The best values against the natural runs on ``options.confirm`` fresh seeds (after the seeds the
    trials used): both scores, the metric compared (best - natural: Welch's t, Hedges' g, the
    confidence interval) over the runs that did what was asked, and the two explorations' ids."""
    fresh = options.seed + options.seeds
    best_runs = _explore(with_values(spec, best, scene_names), options.confirm, fresh, options, name=f"{name}#best",
                         overwrite=True)
    natural = _explore(spec, options.confirm, fresh, options, name=f"{name}#natural", overwrite=True)
    a = [r[options.metric] for r in best_runs.rows if stats.asked(r) and r.get(options.metric) is not None]
    b = [r[options.metric] for r in natural.rows if stats.asked(r) and r.get(options.metric) is not None]
    compared = stats.compare(a, b)
    return {"seeds": [fresh, fresh + options.confirm - 1], "metric": options.metric,
            "best": score(best_runs.rows, options.metric), "natural": score(natural.rows, options.metric),
            "difference": compared["difference"], "ci": compared["ci"], "t": compared["t"], "p": compared["p"],
            "hedges_g": compared["hedges_g"], "explorations": {"best": best_runs.key, "natural": natural.key}}


def history(study: optuna.Study) -> list[dict[str, Any]]:
    """Every trial: its number, state, values (none for the natural plan's trial), value minimized and what
    its runs scored."""
    return [{"number": t.number, "state": t.state.name.lower(), "params": dict(t.params),
             "natural": bool(t.user_attrs.get("natural")), "value": t.value
             if t.state == optuna.trial.TrialState.COMPLETE else _last(t), "rate": t.user_attrs.get("rate"),
             "mean": t.user_attrs.get("mean"), "runs": t.user_attrs.get("runs"),
             "exploration": t.user_attrs.get("exploration")} for t in study.get_trials(deepcopy=False)]


def importances(study: optuna.Study) -> dict[str, float]:
    """How much each parameter's value explains of the value minimized, over the finished trials
    (Optuna's default evaluator); empty with too few trials to tell."""
    try:
        with warnings.catch_warnings():   # "importances will be equal" when the trials cannot tell: so they are
            warnings.simplefilter("ignore", UserWarning)
            return {k: float(v) for k, v in optuna.importance.get_param_importances(study).items()}
    except (RuntimeError, ValueError):   # fewer than two finished trials, or no parameter varied
        return {}


def study_names(db: str) -> list[str]:
    """The studies kept in the store at ``db`` (none when it has no study tables)."""
    try:
        return [s.study_name for s in optuna.get_all_study_summaries(_storage(db), include_best_trial=False)]
    except Exception:   # not a study storage (yet): nothing to list
        return []


def study_data(db: str, name: str) -> dict[str, Any]:
    """A stored study's space, history and importances (for the report)."""
    study = optuna.load_study(study_name=name, storage=_storage(db))
    attrs = study.user_attrs.get("semplan", {})
    best = _best(study)
    return {"study": name, "space": attrs.get("space", []), "metric": attrs.get("metric"),
            "trials": _finished(study), "history": history(study), "importances": importances(study),
            "best": best["params"] if best else None, "best_natural": bool(best and best["natural"]),
            "best_exploration": best["exploration"] if best else None}


def write_best(path: str | Path, found: Optimization, scene_names: set[str] | None = None) -> dict[str, Any]:
    """Write the best values as a parameter file ``run``, ``explore`` and ``demo`` read with ``--params``
    (the scene's parameters under ``scene_params``); returns what was written."""
    best = found.best or {}
    scene_names = scene_names or set()
    data = {"params": {k: _plain(v) for k, v in best.items() if k not in scene_names},
            "scene_params": {k: _plain(v) for k, v in best.items() if k in scene_names},
            "tray_poses": [], "from_study": {"study": found.name, "metric": found.metric,
                                             "score": found.best_score, "trials": found.trials}}
    write_text(path, yaml.safe_dump(data, sort_keys=False))
    return data


# -- the study's storage ------------------------------------------------------------------------------

def _storage(db: str) -> optuna.storages.RDBStorage:
    """Optuna's tables in the trace store's database (SQLite waits for another process, as the store)."""
    kwargs = {"connect_args": {"timeout": 60}} if db.startswith("sqlite") else {}
    try:
        return optuna.storages.RDBStorage(db, engine_kwargs=kwargs)
    except Exception as e:   # the URL, the driver or the database: its first line says which
        raise OptimizeError(f"{db}: cannot keep a study there: {str(e).splitlines()[0]}") from None


def _sampler(kind: str, space: list[Dimension], seed: int) -> optuna.samplers.BaseSampler:
    """TPE; CMA-ES (asked, or ``auto`` with two or more dimensions, all ranges); random search."""
    continuous = len(space) >= 2 and all(d.kind != "choice" for d in space)
    if kind == "cmaes" or (kind == "auto" and continuous):
        return optuna.samplers.CmaEsSampler(seed=seed, warn_independent_sampling=False)
    if kind == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    return optuna.samplers.TPESampler(seed=seed)


def _pruner() -> optuna.pruners.BasePruner:
    return optuna.pruners.MedianPruner(n_startup_trials=3, n_warmup_steps=0)


def _create(storage: optuna.storages.RDBStorage, name: str, spec: Spec, space: list[Dimension],
            options: OptimizeOptions) -> optuna.Study:
    try:
        study = optuna.create_study(study_name=name, storage=storage, direction="minimize",
                                    sampler=_sampler(options.sampler, space, options.seed), pruner=_pruner())
    except optuna.exceptions.DuplicatedStudyError:
        raise OptimizeError(f"a study named {name!r} exists in {options.db}: --resume {name} continues it") from None
    study.set_user_attr("semplan", {"spec": asdict(spec), "space": [d.text for d in space], "seeds": options.seeds,
                                    "seed": options.seed, "metric": options.metric, "sampler": options.sampler,
                                    "batches": options.batches})
    if options.natural_first:   # the first trial: the program as it is, to beat
        study.enqueue_trial({}, user_attrs={"natural": True})
    return study


def _load(storage: optuna.storages.RDBStorage, name: str, spec: Spec | None,
          options: OptimizeOptions) -> tuple[optuna.Study, Spec, list[Dimension], OptimizeOptions]:
    """The stored study ``name`` with its spec, space and seeds (a ``spec`` given must be the same)."""
    try:
        study = optuna.load_study(study_name=name, storage=storage)
    except KeyError:
        raise OptimizeError(f"--resume {name}: no study with this name in {options.db}") from None
    attrs = study.user_attrs.get("semplan")
    if not attrs:
        raise OptimizeError(f"--resume {name}: that study was not made by semplan optimize")
    stored = Spec(**_tuples(attrs["spec"]))
    if spec is not None and asdict(spec) != asdict(stored):
        raise OptimizeError(f"--resume {name}: that study searches another source, scene or parameters; "
                            f"resume it with --resume {name} alone")
    space = [parse_space(t) for t in attrs["space"]]
    options = replace(options, seeds=attrs["seeds"], seed=attrs["seed"], metric=attrs["metric"],
                      sampler=attrs["sampler"], batches=attrs.get("batches", options.batches))
    study = optuna.load_study(study_name=name, storage=storage,
                              sampler=_sampler(options.sampler, space, options.seed + _finished(study)),
                              pruner=_pruner())
    return study, stored, space, options


def _check_names(spec: Spec, space: list[Dimension]) -> None:
    """Every searched name is a scene parameter or a variable the program reads (else exit 2 now)."""
    scene = load_scene(spec.scene, dict(spec.scene_params))
    prepared = prepare_spec(spec, scene)
    for d in space:
        if d.name not in scene.parameters and d.name not in prepared.parameters:
            known = ", ".join(sorted(prepared.parameters | set(scene.parameters))) or "none"
            raise OptimizeError(f"--space {d.name}: neither the program reads *{d.name}* nor has the scene such a "
                                f"parameter (known: {known})")
    program = {d.name: d.choices[0] if d.kind == "choice" else _text(d.low) for d in space
               if d.name not in scene.parameters}
    parameter_bindings(program, prepared.parameters)
    for d in space:
        if d.name in scene.parameters:
            for value in (d.choices or (d.low, d.high)):
                load_scene(spec.scene, {**dict(spec.scene_params), d.name: value})


def _explore(spec: Spec, runs: int, seed: int, options: OptimizeOptions, *, name: str | None = None,
             resume: str | None = None, overwrite: bool = False) -> Exploration:
    return explore(spec, runs, seed=seed, workers=options.workers, executor=options.executor,
                   ray_address=options.ray_address, db=options.db, name=name, resume=resume, overwrite=overwrite,
                   limits=options.limits, force_workers=options.force_workers)


# -- small helpers ------------------------------------------------------------------------------------

def _batches(seeds: int, parts: int) -> list[int]:
    """How many seeds have run after each part: ``[4, 7, 10]`` for 10 seeds in 3 parts."""
    parts = max(1, min(parts, seeds))
    return sorted({math.ceil(seeds * (i + 1) / parts) for i in range(parts)})


def _finished(study: optuna.Study) -> int:
    states = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)
    return len(study.get_trials(deepcopy=False, states=states))


def _best(study: optuna.Study) -> dict[str, Any] | None:
    complete = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    if not complete:
        return None
    t = min(complete, key=lambda t: (t.value, t.number))
    return {"number": t.number, "params": dict(t.params), "value": t.value,
            "natural": bool(t.user_attrs.get("natural")), "exploration": t.user_attrs.get("exploration"),
            "score": {"rate": t.user_attrs.get("rate"), "mean": t.user_attrs.get("mean"),
                      "runs": t.user_attrs.get("runs")}}


def _last(t: optuna.trial.FrozenTrial) -> float | None:
    return t.intermediate_values[max(t.intermediate_values)] if t.intermediate_values else None


def _text(v: Any) -> str:
    return repr(float(v)) if isinstance(v, float) else str(v)


def _plain(v: Any) -> Any:
    """A value as the parameter file keeps it (a number, or a word)."""
    if isinstance(v, str):
        for kind in (int, float):   # "2" → 2; "nil" stays a word
            try:
                return kind(v)
            except ValueError:
                pass
    return v


def _number(v: float) -> str:
    return str(int(v)) if v == int(v) else repr(v)


def _tuples(data: Any) -> Any:
    """JSON lists back to the tuples a ``Spec`` holds."""
    if isinstance(data, dict):
        return {k: _tuples(v) for k, v in data.items()}
    if isinstance(data, list):
        return tuple(_tuples(v) for v in data)
    return data


__all__ = ["DECLARED", "Dimension", "OptimizeError", "OptimizeOptions", "Optimization", "confirm",
           "declared_space", "history", "importances", "optimize", "parse_space", "score", "study_data",
           "study_names", "with_values", "write_best"]
