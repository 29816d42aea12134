"""``semplan explore`` and ``semplan query``: many projected runs, stored and asked about."""

from __future__ import annotations

import json
import math
import time
from datetime import datetime
from decimal import Decimal
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table
from rich.text import Text

from semplan.cli.app import app, current_limits
from semplan.cli.common import MAX_SEED, bad_input, check_writable, err, out, print_json, read_text
from semplan.cli.rules import NoShippedRulesOption, RulesOption, load_rule_base
from semplan.experiment.explore import Exploration, ExploreError, check_workers, explore
from semplan.experiment.params import save_params
from semplan.experiment.worker import Spec
from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.lisp.errors import ReadError
from semplan.lisp.reader import read_all
from semplan.rules import shipped_rule_paths
from semplan.semspec import read_semspec
from semplan.traces.store import DEFAULT_URL, StoreError, TraceStore, name_taken

QUESTIONS = {
    "cups-on-tray": ("How many cups each run put on the tray, per trip and in all",
                     "SELECT seed, param, value, tray_loads, pattern, goal_satisfied, goal_total FROM runs "
                     "WHERE exploration = :exploration ORDER BY param, value, seed"),
    "failures": ("Failure types handled during the runs, by varied value and count",
                 "SELECT r.param, r.value, substr(t.name, 8) AS handled_failure, COUNT(*) AS handled, "
                 "COUNT(DISTINCT t.run_id) AS runs FROM tasks t JOIN runs r ON r.id = t.run_id "
                 "WHERE t.kind = 'handler' AND r.exploration = :exploration "
                 "GROUP BY r.param, r.value, handled_failure ORDER BY r.param, r.value, handled DESC"),
    "escaped": ("Failures that ended runs, by varied value and type",
                "SELECT param, value, failure_type, COUNT(*) AS runs FROM runs "
                "WHERE failure_type IS NOT NULL AND exploration = :exploration "
                "GROUP BY param, value, failure_type ORDER BY param, value, runs DESC"),
    "patterns": ("Distance by tray-load pattern over the natural runs that reached the goal (the paper's Table 1)",
                 "SELECT pattern, COUNT(*) AS count, AVG(distance) AS avg, MIN(distance) AS min, "
                 "MAX(distance) AS max FROM runs WHERE goal_reached AND exploration = :exploration "
                 "AND value = :natural GROUP BY pattern ORDER BY count DESC"),
}


def parse_vary(vary: str | None) -> tuple[str, tuple[str, ...]] | None:
    if vary is None:
        return None
    name, sep, values = vary.partition("=")
    parts = tuple(v.strip() for v in values.split(",") if v.strip())
    if not sep or not name.strip() or not parts:
        raise bad_input(f"--vary {vary!r}: expected NAME=V1,V2,...")
    return name.strip().strip("*"), parts


def spec_from_options(source: Path | None, program: Path | None, scene: str, scene_params: dict[str, Any],
                      rules: list[Path] | None, params: dict[str, Any], preferred: dict,
                      text: str | None = None) -> Spec:
    """What to explore, checked here (read errors exit 2 with the file's name) before workers start;
    ``text`` is the semspec's text when it was not read from ``source`` (an instruction's reading)."""
    if text is None:
        if (source is None) == (program is None):
            raise bad_input("give a semspec file (SENTENCE_FILE.semspec) or --program FILE.lisp")
        path = source if source is not None else program
        assert path is not None
        text = read_text(path)
        name = str(path)
    else:
        name = "<reading>"
    kind = "semspec" if program is None else "program"
    try:
        if kind == "semspec":
            read_semspec(text, name)
        else:
            read_all(text, name)
    except ReadError as e:
        raise bad_input(e.describe()) from None
    return Spec(text, kind, scene, tuple(sorted(scene_params.items())), tuple(str(r) for r in rules or ()),
                tuple(sorted(params.items())), tuple((k, tuple(tuple(p) for p in v)) for k, v in preferred.items()))


def _fmt(v: Any, digits: int = 2) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


def print_tables(summary: dict[str, Any], param: str | None) -> None:
    table = Table(title="Distance travelled by the robot base vs. cups per tray transfer (runs reaching the goal)")
    for col in ("pattern", "Avg", "Stdev", "Min", "Max", "Count"):
        table.add_column(col, justify="right")
    for row in summary["by_pattern"]:
        table.add_row(row["pattern"], _fmt(row["mean"], 1), _fmt(row["stdev"], 1), _fmt(row["min"], 1),
                      _fmt(row["max"], 1), str(row["count"]))
    out.print(table)
    if param and summary["by_param"]:
        table = Table(title=f"By {param} (* best)")
        for col in ("value", "runs", "goal", "rate", "mean", "stdev", "min", "max", "Welch t vs best", "p"):
            table.add_column(col, justify="right")
        best = summary["best"]
        for row in summary["by_param"]:
            w = row["welch_vs_best"] or {}
            mark = " *" if best and row["value"] == best["value"] else ""
            table.add_row(f"{row['value']}{mark}", str(row["runs"]), str(row["succeeded"]),
                          f"{row['success_rate']:.0%}", _fmt(row["mean"]), _fmt(row["stdev"]), _fmt(row["min"]),
                          _fmt(row["max"]), _fmt(w.get("t")), _fmt(w.get("p"), 4))
        out.print(table)
    contrasts = [c for c in summary.get("contrast_by_param") or [] if c["a_summary"]["count"] or c["b_summary"]["count"]]
    if param and contrasts:
        table = Table(title=f"2+2 against 3+1 by {param} (the paper: 18.0 vs 20.4 m)")
        for col in ("value", "2+2 mean", "n", "3+1 mean", "n", "3+1 - 2+2", "Welch t", "p"):
            table.add_column(col, justify="right")
        for c in contrasts:
            sa, sb, w = c["a_summary"], c["b_summary"], c["welch"]
            table.add_row(str(c["value"]), _fmt(sa["mean"]), str(sa["count"]), _fmt(sb["mean"]), str(sb["count"]),
                          _fmt(c["difference"]), _fmt(w["t"]), _fmt(w["p"], 4))
        out.print(table)
    out.print(f"{summary['runs']} runs, {summary['succeeded']} reached the goal, {summary['errors']} errors",
              markup=False)
    if summary.get("best"):
        b = summary["best"]
        out.print(f"best: {b['param']} = {b['value']} (mean distance {_fmt(b['mean'])} m over {b['succeeded']} runs)",
                  markup=False)


def run_exploration(spec: Spec, runs: int, seed: int, vary: Any, workers: int, executor: str,
                    ray_address: str | None, db: str, resume: str | None, quiet: bool, *, name: str | None = None,
                    overwrite: bool = False, force_workers: bool = False,
                    limits: Limits = DEFAULT_LIMITS) -> Exploration:
    """``explore`` with a progress bar (unless ``quiet``); a request that cannot start exits 2."""
    options = dict(workers=workers, executor=executor, ray_address=ray_address, db=db, resume=resume, name=name,
                   overwrite=overwrite, force_workers=force_workers, limits=limits)
    try:
        if quiet:
            return explore(spec, runs, seed, vary, **options)
        columns = (TextColumn("[progress.description]{task.description}"), BarColumn(), MofNCompleteColumn(),
                   TextColumn("{task.fields[rate]} runs/s"), TimeRemainingColumn())
        with Progress(*columns, console=err, transient=False) as bar:
            task = bar.add_task("runs", total=None, rate="-")
            start = time.perf_counter()

            def progress(done: int, total: int) -> None:
                elapsed = time.perf_counter() - start
                bar.update(task, completed=done, total=total, rate=f"{done / elapsed:.1f}" if elapsed > 0 else "-")

            return explore(spec, runs, seed, vary, progress=progress, **options)
    except (ExploreError, StoreError) as e:
        raise bad_input(e.describe()) from None


@app.command("explore")
def explore_command(
    ctx: typer.Context,
    source: Annotated[str | None, typer.Argument(help="A semspec file, or an English instruction.")] = None,
    program: Annotated[Path | None, typer.Option("--program", help="Explore a plan-language program instead.")] = None,
    runs: Annotated[int, typer.Option(min=1, max=1_000_000, help="Seeds per parameter value.")] = 20,
    seed: Annotated[int, typer.Option(min=0, max=MAX_SEED, help="Run i uses seed SEED+i.")] = 0,
    workers: Annotated[int, typer.Option(min=1, help="Worker processes (or Ray actors); at most the cores "
                                                     "unless --force-workers.")] = 1,
    force_workers: Annotated[bool, typer.Option("--force-workers", help="Allow more workers than cores.")] = False,
    executor: Annotated[str, typer.Option(help="local or ray.")] = "local",
    ray_address: Annotated[str | None, typer.Option(help="A Ray cluster's address (default: start a local one).")] = None,
    vary: Annotated[str | None, typer.Option(help="Run every seed for each value: NAME=V1,V2,...")] = None,
    db: Annotated[str, typer.Option(help="SQLAlchemy URL of the trace store.")] = DEFAULT_URL,
    name: Annotated[str | None, typer.Option(help="Name the new exploration (unique in the store).")] = None,
    resume: Annotated[str | None, typer.Option(
        "--resume", metavar="ID|NAME", help="Continue that exploration: run only its seeds missing from the store.")] = None,
    overwrite: Annotated[bool, typer.Option("--overwrite", help="Replace the exploration called --name.")] = False,
    scene: Annotated[str, typer.Option(help="A shipped scene or a scene .yaml file.")] = "kitchen",
    scene_param: Annotated[list[str] | None, typer.Option("--scene-param", help="cups=8 (repeatable).")] = None,
    param: Annotated[list[str] | None, typer.Option("--param", help="Fix a dynamic variable: NAME=VALUE.")] = None,
    params_file: Annotated[Path | None, typer.Option("--params", help="Parameters saved by --save-params.")] = None,
    save_params_file: Annotated[Path | None, typer.Option("--save-params", help="Write the best values here.")] = None,
    rules: RulesOption = None,
    no_shipped_rules: NoShippedRulesOption = False,
    plot: Annotated[Path | None, typer.Option(help="Draw the distance distributions to this PNG.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the summary as JSON.")] = False,
) -> None:
    """Project many seeded runs (and parameter values), store every trace, and summarize them."""
    from semplan.cli.run import parse_assignments, run_parameters
    from semplan.lisp.printer import to_string

    if executor not in ("local", "ray"):
        raise bad_input(f"--executor {executor}: expected local or ray")
    if seed + runs - 1 > MAX_SEED:
        raise bad_input(f"--seed {seed} --runs {runs}: the last seed would pass {MAX_SEED}")
    check_writable(plot, "--plot")
    check_writable(save_params_file, "--save-params")
    check_store(db, name, overwrite)
    try:
        check_workers(workers, executor, force_workers)
    except ExploreError as e:
        raise bad_input(e.describe()) from None
    vary_spec = parse_vary(vary)
    if rules or no_shipped_rules:   # read errors exit 2 and the checks' findings are shown before any run
        load_rule_base(rules, None, shipped=not no_shipped_rules)
        rules = ([] if no_shipped_rules else shipped_rule_paths()) + list(rules or [])
    fixed, preferred = run_parameters(params_file, param)
    fixed = {k: v if isinstance(v, str) else to_string(v) for k, v in fixed.items()}
    scene_params = parse_assignments(scene_param, "--scene-param")
    source_path, text = None, None
    if source is not None:
        path = Path(source)
        if path.exists() or path.suffix == ".semspec":
            source_path = path
        else:  # an instruction: its best reading (projected for a few seeds) is explored
            text = _sentence_semspec(source, scene, scene_params, rules)
    spec = spec_from_options(source_path, program, scene, scene_params, rules, fixed, preferred, text)
    _check_start(spec, vary_spec)
    exploration = run_exploration(spec, runs, seed, vary_spec, workers, executor, ray_address, db, resume, as_json,
                                  name=name, overwrite=overwrite, force_workers=force_workers,
                                  limits=current_limits(ctx))
    summary = exploration.summary()
    if save_params_file is not None:
        written = save_params(save_params_file, summary, exploration.rows)
        if not as_json:
            out.print(f"wrote {save_params_file}: params {written['params']}, "
                      f"{len(written['tray_poses'])} tray poses", markup=False)
    if plot is not None:
        from semplan.experiment.plot import plot_exploration

        plot_exploration(exploration.rows, vary_spec[0] if vary_spec else None, plot,
                         f"{summary['runs']} runs, {summary['succeeded']} reached the goal",
                         natural=exploration.natural_rows())
    if as_json:
        print_json(summary)
    else:
        print_tables(summary, vary_spec[0] if vary_spec else None)
        for e in exploration.errors[:5]:
            err.print(f"error: {e}", markup=False)
        if plot is not None:
            out.print(f"wrote {plot}", markup=False)
    if exploration.interrupted:
        err.print(f"interrupted: {exploration.ran} runs of this session saved in {db}; "
                  f"--resume {exploration.name or exploration.key} continues", markup=False)
        raise typer.Exit(130)


def _sentence_semspec(sentence: str, scene: str, scene_params: dict, rules: Any) -> str:
    """Choose the reading of ``sentence`` to explore; its semspec text."""
    from semplan.cli.language import choose_or_exit, rules_with_scores
    from semplan.cli.run import build_world
    from semplan.lisp.printer import to_string
    from semplan.rules import load_rules

    base = rules_with_scores(load_rules(rules) if rules else None, None)
    world = build_world(scene, scene_params)
    try:
        choice = choose_or_exit(sentence, None, world, base, 5)
    finally:
        world.close()
    if choice.chosen is None:
        raise bad_input(f"no reading of {sentence!r} works: " +
                        "; ".join(f"reading {c.reading}: {c.rejected}" for c in choice.candidates))
    return f"; {sentence}\n{to_string(choice.chosen.semspec)}\n"


def _check_start(spec: Spec, vary: Any) -> None:
    """Bad scenes, semspecs no rule finishes and unknown parameters exit 2 before any worker starts."""
    from semplan.experiment.single import ProgramError, parameter_bindings, prepare
    from semplan.rules import InterpretationError, load_rules
    from semplan.semspec import read_semspec
    from semplan.world import SceneError, load_scene

    try:
        scene = load_scene(spec.scene, dict(spec.scene_params))
        source: Any = read_semspec(spec.source) if spec.kind == "semspec" else None
        if source is None:
            from semplan.lisp.reader import read_all

            source = read_all(spec.source)
        base = load_rules([Path(p) for p in spec.rules]) if spec.rules else None
        prepared = prepare(source, scene, base)
        names = dict(spec.params)
        if vary and vary[0] in scene.parameters:   # a scene parameter: every value must give a scene
            for value in vary[1]:
                load_scene(spec.scene, {**dict(spec.scene_params), vary[0]: value})
        elif vary:
            names[vary[0]] = vary[1][0]
        parameter_bindings(names, prepared.parameters)
    except ReadError as e:
        raise bad_input(e.describe()) from None
    except (SceneError, ProgramError) as e:
        raise bad_input(str(e)) from None
    except InterpretationError as e:
        raise bad_input(e.describe()) from None


@app.command("query")
def query_command(
    sql: Annotated[str | None, typer.Argument(help="A SELECT over the tables runs, tasks, events, explorations; "
                                                   ":exploration stands for the chosen exploration's id.")] = None,
    db: Annotated[str, typer.Option(help="SQLAlchemy URL of the trace store.")] = DEFAULT_URL,
    question: Annotated[str | None, typer.Option(help=f"One of: {', '.join(QUESTIONS)}.")] = None,
    exploration: Annotated[str, typer.Option(help="The exploration (id, id prefix or name) that --question and "
                                                  ":exploration mean.")] = "latest",
    as_json: Annotated[bool, typer.Option("--json", help="Print rows as JSON.")] = False,
    limit: Annotated[int, typer.Option(min=1, help="At most this many rows (more are announced).")] = 1000,
    timeout: Annotated[float, typer.Option(min=0.001, help="Stop the statement after this many seconds.")] = 30.0,
) -> None:
    """Ask the trace store (opened read-only): SQL, or a named question about one exploration."""
    if (sql is None) == (question is None):
        raise bad_input("give a SELECT statement or --question NAME")
    if question is not None:
        if question not in QUESTIONS:
            raise bad_input(f"--question {question}: expected one of {', '.join(QUESTIONS)}")
        title, sql = QUESTIONS[question]
    else:
        title = sql
        if not sql.lstrip().lower().startswith(("select", "with")):
            raise bad_input("only SELECT (or WITH ... SELECT) queries are allowed")
    store = open_store_or_exit(db)
    try:
        params: dict[str, Any] = {}
        if ":exploration" in sql or ":natural" in sql:
            row = store.exploration_row(exploration)
            if row is None:
                raise bad_input(f"--exploration {exploration}: no such exploration in {db} (or several match)")
            params = {"exploration": row["key"], "natural": natural_value(row)}
            if question is not None:
                title = f"{title}: exploration {row['name'] or row['key']}"
        try:
            columns, rows = store.query(sql, limit + 1, params, seconds=timeout)
        except StoreError as e:
            raise bad_input(e.describe()) from None
        except Exception as e:  # the database's own message names the problem (a write is refused here)
            raise bad_input(f"query failed: {str(getattr(e, 'orig', e)).splitlines()[0]}") from None
    finally:
        store.close()
    if len(rows) > limit:
        rows = rows[:limit]
        err.print(f"showing the first {limit} rows; there are more (--limit N shows more, semplan export "
                  f"writes them all)", markup=False)
    if as_json:
        print_json([dict(zip(columns, [jsonable(v) for v in row])) for row in rows])
        return
    table = Table(title=Text(title))
    for c in columns:
        table.add_column(Text(str(c)))
    for row in rows:
        table.add_row(*[Text(_fmt(v)) for v in row])
    out.print(table)


def natural_value(row: dict[str, Any]) -> str:
    """The varied value an exploration's Table 1 is made of ("" when nothing was varied)."""
    vary = json.loads(row.get("vary") or "null")
    if not vary:
        return ""
    return "nil" if "nil" in vary[1] else vary[1][-1]


def check_store(db: str, name: str | None = None, overwrite: bool = False) -> None:
    """Exit 2 now, before any work, if the trace store at ``db`` cannot be opened for writing, or
    already holds an exploration called ``name`` (and it is not to be overwritten)."""
    try:
        store = TraceStore(db)
    except StoreError as e:
        raise bad_input(e.describe()) from None
    try:
        found = store.exploration_row(name) if name and not overwrite else None
    finally:
        store.close()
    if found is not None and found.get("name") == name:
        raise bad_input(name_taken(name, found["key"]).describe())


def open_store_or_exit(db: str) -> TraceStore:
    """The trace store at ``db``, read-only; exit 2 when there is none."""
    try:
        return TraceStore(db, readonly=True)
    except StoreError as e:
        raise bad_input(e.describe()) from None


def jsonable(v: Any) -> Any:
    """A database value as JSON: numbers stay numbers, dates become ISO text."""
    if isinstance(v, bool | int | str) or v is None:
        return v
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, Decimal):
        return float(v)
    if isinstance(v, datetime):
        return v.isoformat()
    if isinstance(v, bytes):
        return v.hex()
    return str(v)


@app.command("bench")
def bench_command(
    runs: Annotated[int, typer.Option(min=1, max=100_000, help="Runs of the 2-worker wall-time measurement.")] = 340,
    as_json: Annotated[bool, typer.Option("--json", help="Print the figures as JSON.")] = False,
) -> None:
    """Measure, against issue 12's targets: the per-run median beside the PyBullet floor of the same runs,
    interpretation, parsing, DB writes, the 16-cup run, 1 -> 2 workers and the 340-run wall time."""
    from semplan.experiment.bench import bench

    if runs < 1:
        raise bad_input("--runs must be at least 1")
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), console=err,
                  disable=as_json, transient=True) as bar:
        task = bar.add_task("starting", total=1)

        def stage(what: str, done: int, total: int) -> None:
            bar.update(task, description=what, completed=done, total=max(total, 1))

        figures = bench(runs, progress=stage)
    if as_json:
        print_json(figures)
        return
    table = Table(title="semplan bench (set the table for four using the tray, kitchen)")
    for col in ("figure", "value", "target", "met"):
        table.add_column(col, justify="right" if col == "value" else "left")
    targets = figures["targets"]

    def met(name: str) -> tuple[str, str]:
        t = targets.get(name)
        return (t["target"], "yes" if t["met"] else "NO") if t else ("", "")

    rows = [
        ("per-run median, one process (60 seeds)", f"{figures['run_median_ms']:.1f} ms", "", ""),
        ("the same, seeds 0-9", f"{figures['floor_run_median_ms']:.1f} ms", "", ""),
        ("PyBullet floor: their calls replayed", f"{figures['floor_ms']:.1f} ms", "", ""),
        ("run / floor", f"{figures['floor_ratio']:.2f}x", *met("floor_ratio")),
        ("load rules + interpret (semspec -> program)", f"{figures['interpret_ms']:.1f} ms", "once per exploration", ""),
        ("parse (English -> semspec)", f"{figures['parse_ms']:.1f} ms", *met("parse_ms")),
        ("database write per run", f"{figures['db_write_median_ms']:.1f} ms ({figures['db_write_share']:.0%})",
         *met("db_write_share")),
        ("16-cup kitchen, per run", f"{figures['run_16_cups_median_ms']:.0f} ms ({figures['ratio_16_to_4']:.2f}x)",
         *met("ratio_16_to_4")),
        ("runs/s, 1 worker", f"{figures['runs_per_s_1_worker']:.1f}", "", ""),
        ("runs/s, 2 workers", f"{figures['runs_per_s_2_workers']:.1f}", "", ""),
        ("speed-up 1 -> 2 workers", f"{figures['speedup_1_to_2']:.2f}x", *met("speedup_1_to_2")),
        ("semplan --help, a new process", f"{figures['cli_help_s']:.2f} s", *met("cli_help_s")),
        ("semplan parse SENTENCE, a new process", f"{figures['cli_parse_s']:.2f} s", *met("cli_parse_s")),
        ("340 runs, 2 workers, with start-up" + ("" if figures["runs"] == 340 else
                                                  f" (scaled from {figures['runs']})"),
         f"{figures['wall_s_340_runs_2_workers']:.1f} s", *met("wall_s_340_runs_2_workers")),
    ]
    for r in rows:
        table.add_row(*r)
    out.print(table)
    calls = list(figures["pybullet_calls_per_run"].items())[:6]
    out.print("PyBullet calls per run: " + ", ".join(f"{k} {v:g}" for k, v in calls), markup=False)
