"""Language speed and coverage: parse time per sentence over the test sentences and the instruction
table (tests/fixtures/instructions.yaml; target median <= 10 ms, the scene's words read once), the
whole --explain choice for "put the cup on the tray on the table": four readings, 5 seeds each
(target <= 3 s, scene loading included), and with --table the share of the table's instructions
whose chosen program does what they ask in each of 3 seeds, and of its impossible requests refused.
Run: .venv/bin/python benchmarks/bench_language.py [--json] [--table]
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent.parent / "tests"))

import yaml

from semplan.language import SentenceError, load_lexicon, parse
from semplan.pipeline import choose
from semplan.pipeline.single import run
from semplan.world import World, load_scene
from test_language import SINGLE

TABLE = yaml.safe_load((Path(__file__).parent.parent / "tests" / "fixtures" / "instructions.yaml").read_text())

AMBIGUOUS = ["put the cup on the tray on the table", "carry the cups to the table with the tray"]


def main() -> None:
    lexicon = load_lexicon()
    table = [e["say"] for e in TABLE["instructions"]]
    sentences = [s for s, _ in SINGLE] + AMBIGUOUS + table
    parse(sentences[0], lexicon, scene="kitchen")  # compile the grammar once
    times = []
    for s in sentences:
        for _ in range(5):
            start = time.perf_counter()
            parse(s, lexicon, scene="kitchen")   # the kitchen's words: its scene file is read once, not per call
            times.append(time.perf_counter() - start)
    start = time.perf_counter()
    choice = choose(AMBIGUOUS[0], seeds=5, lexicon=lexicon)
    explain = time.perf_counter() - start
    result = {"sentences": len(sentences), "parse_median_ms": statistics.median(times) * 1000,
              "parse_max_ms": max(times) * 1000, "explain_s": explain, "readings": len(choice.candidates),
              "chosen": choice.chosen.reading if choice.chosen else None}
    if "--table" in sys.argv:
        result.update(_table(lexicon))
    if "--json" in sys.argv:
        print(json.dumps(result, indent=2))
        return
    print(f"parse: {len(sentences)} sentences, median {result['parse_median_ms']:.2f} ms, "
          f"max {result['parse_max_ms']:.2f} ms (target median <= 10 ms)")
    print(f"--explain choice over {result['readings']} readings x 5 seeds: {explain:.2f} s (target <= 3 s)")
    if "--table" in sys.argv:
        print(f"instructions doing what they ask in 3 of 3 seeds: {result['done']}/{result['possible']}; "
              f"impossible requests refused: {result['refused']}/{result['impossible']}")


def _table(lexicon: object) -> dict:
    """How the instruction table fares: the chosen program's runs for seeds 0-2 with the instruction's
    own goal met and no failure escaped, and the refusals (exit 2 in the CLI) of impossible requests."""
    world = World(load_scene("kitchen"))
    done = refused = 0
    try:
        for e in TABLE["instructions"]:
            choice = choose(e["say"], world=world, lexicon=lexicon, seeds=3)
            if choice.chosen is None:
                continue
            runs = [run(None, world=world, prepared=choice.chosen.program, seed=k) for k in range(3)]
            done += all(r.success and r.instruction is not None and r.instruction.met for r in runs)
        for e in TABLE["refusals"]:
            try:
                choice = choose(e["say"], world=world, lexicon=lexicon, seeds=1)
            except SentenceError:
                refused += 1
                continue
            refused += choice.chosen is None and all(c.refused for c in choice.candidates)
    finally:
        world.close()
    return {"possible": len(TABLE["instructions"]), "done": done, "impossible": len(TABLE["refusals"]),
            "refused": refused}


if __name__ == "__main__":
    main()
