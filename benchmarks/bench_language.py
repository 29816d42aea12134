"""Language speed: parse time per sentence over the test sentences (target median <= 10 ms), and the
whole --explain choice for "put the cup on the tray on the table": four readings, 5 seeds each
(target <= 3 s, scene loading included).
Run: .venv/bin/python benchmarks/bench_language.py [--json]
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent.parent / "tests"))

from semplan.language import choose, load_lexicon, parse  # noqa: E402
from test_language import SINGLE  # noqa: E402

AMBIGUOUS = ["put the cup on the tray on the table", "carry the cups to the table with the tray"]


def main() -> None:
    lexicon = load_lexicon()
    sentences = [s for s, _ in SINGLE] + AMBIGUOUS
    parse(sentences[0], lexicon)  # compile the grammar once
    times = []
    for s in sentences:
        for _ in range(5):
            start = time.perf_counter()
            parse(s, lexicon)
            times.append(time.perf_counter() - start)
    start = time.perf_counter()
    choice = choose(AMBIGUOUS[0], seeds=5, lexicon=lexicon)
    explain = time.perf_counter() - start
    result = {"sentences": len(sentences), "parse_median_ms": statistics.median(times) * 1000,
              "parse_max_ms": max(times) * 1000, "explain_s": explain, "readings": len(choice.candidates),
              "chosen": choice.chosen.reading if choice.chosen else None}
    if "--json" in sys.argv:
        print(json.dumps(result, indent=2))
        return
    print(f"parse: {len(sentences)} sentences, median {result['parse_median_ms']:.2f} ms, "
          f"max {result['parse_max_ms']:.2f} ms (target median <= 10 ms)")
    print(f"--explain choice over {result['readings']} readings x 5 seeds: {explain:.2f} s (target <= 3 s)")


if __name__ == "__main__":
    main()
