"""The store benchmark computes its figures from one call (small counts; no time is asserted)."""

import subprocess
import sys
from pathlib import Path

from semplan.bench.store import TARGETS, bench_store, flatness, profile
from semplan.traces.questions import QUESTIONS

BENCHMARKS = Path(__file__).parent.parent / "benchmarks"


def test_the_store_figures_are_of_one_exploration(tmp_path):
    figures = bench_store(3, tmp_path, workers=1)
    assert figures["runs"] == figures["asked_runs"] == 3 and not figures["interrupted"] and figures["explore_s"] > 0
    assert figures["bytes_per_run"] == figures["store_bytes"] / 3
    assert figures["export_rows"] == figures["task_rows"] > 100
    assert figures["export_share"] == figures["export_s"] / figures["explore_s"]
    assert figures["report_share"] == figures["report_s"] / figures["explore_s"] and figures["report_bytes"] > 10_000
    assert set(figures["questions_s"]) == set(QUESTIONS) and figures["questions_timed_out"] == []
    assert figures["failures_share"] == figures["failures_s"] / figures["explore_s"]
    assert figures["slowest_other_question"] != "failures" and figures["question_max_s"] == max(figures["questions_s"].values())
    assert set(figures["targets"]) == set(TARGETS) and all(isinstance(t["met"], bool)
                                                           for t in figures["targets"].values())


def test_flatness_compares_the_peaks_of_the_two_halves():
    samples = [{"done": d, "rss": kb} for d, kb in ((1, 100), (2, 120), (3, 110), (4, 130), (5, 125), (6, 126))]
    assert flatness(samples, "rss") == {"first_half_kb": 120, "second_half_kb": 130,
                                        "ratio": 130 / 120}
    assert flatness(samples[:2], "rss")["ratio"] is None


def test_profile_keeps_each_tenths_peak_and_the_end_apart():
    samples = [{"done": d, "rss": kb} for d, kb in ((0, 90), (1, 100), (5, 120), (9, 110), (10, 300), (10, 310))]
    assert profile(samples, "rss", 10) == [90, 100, None, None, None, 120, None, None, None, 110, 310]
    assert profile([{"done": 3, "rss": None}], "rss", 10) == [None] * 11


def test_the_store_benchmark_refuses_a_bad_count():
    done = subprocess.run([sys.executable, str(BENCHMARKS / "bench_store.py"), "--runs", "0"], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 2 and "at least 1" in done.stderr
