"""How the paper's finding (2+2 drives less than 3+1) depends on the choices the paper leaves open:
how many valid base poses are ranked, what a metre driven costs, the tray's size. Explores the tray
semspec for seeds 0..N-1 per value and prints a Markdown table (the figures of benchmarks/RESULTS.md).
Run: .venv/bin/python benchmarks/sensitivity.py [--runs N] [--workers K]
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from semplan.bench.arguments import options
from semplan.experiment.exploration import explore
from semplan.experiment.worker import SourceKind, Spec

SEMSPEC = Path(__file__).parent.parent / "examples" / "set-table-for-four-tray.semspec"
VARIED = {"base-candidates": ("1", "3", "10", "30"), "drive-weight": ("0", "1", "4"),
          "tray-scale": ("0.9", "1.0", "1.1", "1.2")}


def _cell(summary: dict) -> str:
    return f"{summary['mean']:.1f} ({summary['count']})" if summary["count"] else "- (0)"


def main() -> None:
    args = options(__doc__, runs=(200, "seeds 0..N-1 for each value"), workers=(2, "worker processes")).parse_args()
    spec = Spec(SEMSPEC.read_text(encoding="utf-8"), SourceKind.SEMSPEC)
    print("| varied | value | runs reaching the goal | mean (m) | 2+2 (n) | 3+1 (n) | 3+1 − 2+2 | Welch p |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for name, values in VARIED.items():
            found = explore(spec, args.runs, workers=args.workers, vary=(name, values),
                            db=f"sqlite:///{folder}/{name}.sqlite").summary()
            contrasts = {str(c["value"]): c for c in found["contrast_by_param"]}
            for i, row in enumerate(found["by_param"]):
                c = contrasts[str(row["value"])]
                diff = f"{c['difference']:+.1f}" if c["difference"] is not None else "-"
                p = c["welch"]["p"]
                print(f"| {'`' + name + '`' if i == 0 else ''} | {row['value']} | {row['succeeded']}/{row['runs']} | "
                      f"{row['mean']:.1f} | {_cell(c['a_summary'])} | {_cell(c['b_summary'])} | {diff} | "
                      f"{'-' if p is None else f'{p:.2g}'} |")


if __name__ == "__main__":
    main()
