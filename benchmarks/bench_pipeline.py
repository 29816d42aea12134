"""Pipeline speed: "set the table for four using the tray" as a semspec → the shipped rules → a
program → 100 projected seeds, against the hand-written program (examples/set-table-tray.lisp) on
the same seeds, one process. The program is interpreted once and reused across seeds.
Target: the pipeline at most 1.2x the hand-written program's total time.
Run: .venv/bin/python benchmarks/bench_pipeline.py [--json] [--runs N]
"""

from __future__ import annotations

import json
import time
from pathlib import Path

from semplan.bench.arguments import options
from semplan.bench.targets import at_most, judge, verdict
from semplan.lisp import read_all
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import prepare, project
from semplan.semspec import read_semspec_file
from semplan.world import World, load_scene

EXAMPLES = Path(__file__).parent.parent / "examples"
TARGET = at_most("ratio", 1.2, "<= 1.2x the hand-written program")


def main() -> None:
    args = options("The interpreted tray plan against the hand-written one.",
                   runs=(100, "seeds 0..N-1 for each")).parse_args()   # a bad count: usage, exit status 2
    runs = args.runs
    world = World(load_scene("kitchen"))
    start = time.perf_counter()
    hand = prepare(read_all((EXAMPLES / "set-table-tray.lisp").read_text()), world.scene)
    hand_ok = sum(project(hand, world, RunSettings(seed=s)).goal_reached for s in range(runs))
    t_hand = time.perf_counter() - start
    start = time.perf_counter()
    t0 = time.perf_counter()
    pipeline = prepare(read_semspec_file(EXAMPLES / "set-table-for-four-tray.semspec"), world.scene)
    t_interpret = time.perf_counter() - t0
    pipe_ok = sum(project(pipeline, world, RunSettings(seed=s)).goal_reached for s in range(runs))
    t_pipe = time.perf_counter() - start
    world.close()
    result = {"runs": runs, "hand_written_s": t_hand, "hand_written_goal": hand_ok, "pipeline_s": t_pipe,
              "pipeline_goal": pipe_ok, "interpret_ms": t_interpret * 1000, "ratio": t_pipe / t_hand}
    result["targets"] = judge(result, {"ratio": TARGET})
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"hand-written program: {runs} runs in {t_hand:.2f} s ({hand_ok} reached the goal)")
    print(f"semspec -> rules -> program: {runs} runs in {t_pipe:.2f} s ({pipe_ok} reached the goal), "
          f"interpretation {t_interpret * 1000:.1f} ms once")
    print(f"ratio {result['ratio']:.2f}x (target {TARGET.text}: {verdict(result['targets']['ratio']['met'])})")


if __name__ == "__main__":
    main()
