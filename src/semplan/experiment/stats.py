"""Statistics over runs: the paper's Table 1 (distance by tray-load pattern) and the comparison of
parameter values (success rate, distance, Welch's t-test of the best value against each other)."""

from __future__ import annotations

import math
import statistics
from collections.abc import Mapping, Sequence
from typing import Any

# The paper's Table 1 (section 4.2, 340 runs): pattern -> (avg, stdev, min, max, count)
PAPER_TABLE_1 = {"3+1": (20.4, 1.3, 18.4, 23.7, 41), "2+2": (18.0, 1.5, 14.3, 21.3, 211),
                 "2+1+1": (20.9, 2.7, 14.9, 25.7, 88)}


def asked(row: dict[str, Any]) -> bool:
    """Whether a run did what was asked: the instruction's own goal where it has one (``request_met``),
    else (a program, a semspec with no goal semplan can check, an older store) the scene's goal."""
    met = row.get("request_met")
    return bool(row.get("goal_reached") if met is None else met)


def summary(distances: Sequence[float]) -> dict[str, Any]:
    """Count, mean, sample standard deviation, min and max (None where undefined)."""
    n = len(distances)
    return {
        "count": n,
        "mean": statistics.fmean(distances) if n else None,
        "stdev": statistics.stdev(distances) if n > 1 else None,
        "min": min(distances) if n else None,
        "max": max(distances) if n else None,
    }


def by_pattern(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Table 1: distance per tray-load pattern ("2+2"), over runs that did what was asked (``asked``);
    most runs first."""
    groups: dict[str, list[float]] = {}
    for r in rows:
        if asked(r) and r.get("distance") is not None:
            groups.setdefault(r.get("pattern") or "-", []).append(r["distance"])
    return pattern_table(groups)


def pattern_table(groups: Mapping[str, Sequence[float]]) -> list[dict[str, Any]]:
    """``by_pattern`` from the distances already grouped by pattern."""
    table = [{"pattern": p, **summary(d)} for p, d in groups.items()]
    return sorted(table, key=lambda t: (-t["count"], t["pattern"]))


def welch(a: Sequence[float], b: Sequence[float]) -> dict[str, float | None]:
    """Welch's t-test (unequal variances) of a against b: t and the two-sided p-value."""
    if len(a) < 2 or len(b) < 2:
        return {"t": None, "p": None}
    from scipy import stats  # noqa: PLC0415 - scipy takes half a second to load: only when a test is asked for

    t, p = stats.ttest_ind(a, b, equal_var=False)
    return {"t": None if math.isnan(t) else float(t), "p": None if math.isnan(p) else float(p)}


def by_param(rows: list[dict[str, Any]], param: str) -> tuple[list[dict[str, Any]], dict[str, Any] | None]:
    """One line per value of ``param``: runs, goal rate, distance summary, Welch's test against the best.

    The best value is the one with the lowest mean distance among those whose goal rate is within 5
    points of the highest goal rate (a value that often fails does not win by driving little).
    """
    values: dict[str, list[dict]] = {}
    for r in rows:
        if r.get("param") == param:
            values.setdefault(r["value"], []).append(r)
    return param_table(param, {v: (len(rs), [r["distance"] for r in rs if asked(r)]) for v, rs in values.items()})


def param_table(param: str, values: Mapping[str, tuple[int, Sequence[float]]]
                ) -> tuple[list[dict[str, Any]], dict[str, Any] | None]:
    """``by_param`` from each value's number of runs and the distances of those that did what was asked."""
    table = []
    for value, (n, ok) in values.items():
        table.append({"param": param, "value": _number(value), "runs": n, "succeeded": len(ok),
                      "success_rate": len(ok) / n if n else 0.0, **summary(ok), "_d": ok})
    if not table:
        return [], None
    top_rate = max(t["success_rate"] for t in table)
    eligible = [t for t in table if t["success_rate"] >= top_rate - 0.05 and t["mean"] is not None]
    best = min(eligible, key=lambda t: t["mean"]) if eligible else None
    for t in table:
        t["welch_vs_best"] = welch(best["_d"], t["_d"]) if best is not None and t is not best else None
    for t in table:
        del t["_d"]
    table.sort(key=lambda t: (isinstance(t["value"], str), t["value"] if not isinstance(t["value"], str) else 0,
                              str(t["value"])))
    return table, ({k: v for k, v in best.items() if k != "welch_vs_best"} if best else None)


def _number(text: str) -> Any:
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def contrast(rows: list[dict[str, Any]], a: str = "2+2", b: str = "3+1") -> dict[str, Any]:
    """The paper's comparison: distance of runs with tray pattern ``a`` against pattern ``b`` (runs that
    did what was asked): both summaries, the difference of means (b - a) and Welch's test."""
    da = [r["distance"] for r in rows if asked(r) and r.get("pattern") == a]
    db = [r["distance"] for r in rows if asked(r) and r.get("pattern") == b]
    return contrast_of(da, db, a, b)


def contrast_of(da: Sequence[float], db: Sequence[float], a: str = "2+2", b: str = "3+1") -> dict[str, Any]:
    """``contrast`` from the two patterns' distances."""
    sa, sb = summary(da), summary(db)
    diff = sb["mean"] - sa["mean"] if sa["mean"] is not None and sb["mean"] is not None else None
    return {"a": a, "b": b, "a_summary": sa, "b_summary": sb, "difference": diff, "welch": welch(da, db)}


def contrast_by_param(rows: list[dict[str, Any]], param: str, a: str = "2+2", b: str = "3+1") -> list[dict]:
    """``contrast`` for each value of ``param`` (how the paper's finding depends on it)."""
    values: dict[str, list[dict]] = {}
    for r in rows:
        if r.get("param") == param:
            values.setdefault(r["value"], []).append(r)
    return contrast_table({v: contrast(rs, a, b) for v, rs in values.items()})


def contrast_table(contrasts: dict[str, dict[str, Any]]) -> list[dict]:
    """``contrast_by_param`` from each value's ``contrast``."""
    table = [{"value": _number(v), **c} for v, c in contrasts.items()]
    return sorted(table, key=lambda t: (isinstance(t["value"], str), t["value"] if not isinstance(t["value"], str)
                                        else 0, str(t["value"])))


def compare(a: Sequence[float], b: Sequence[float], confidence: float = 0.95) -> dict[str, Any]:
    """``a`` against ``b``: both summaries, the difference of means (a - b) with its ``confidence``
    interval (Welch-Satterthwaite degrees of freedom), Welch's t and p, and the effect size as Hedges' g
    (Cohen's d with the small-sample correction); ``None`` where there are too few values."""
    sa, sb = summary(a), summary(b)
    out: dict[str, Any] = {"a": sa, "b": sb, "difference": None, "ci": None, "confidence": confidence,
                           "hedges_g": None, **welch(a, b)}
    if sa["mean"] is None or sb["mean"] is None:
        return out
    out["difference"] = sa["mean"] - sb["mean"]
    if len(a) < 2 or len(b) < 2:
        return out
    va, vb = sa["stdev"] ** 2 / len(a), sb["stdev"] ** 2 / len(b)
    pooled = math.sqrt(((len(a) - 1) * sa["stdev"] ** 2 + (len(b) - 1) * sb["stdev"] ** 2) / (len(a) + len(b) - 2))
    if pooled > 0:
        correction = 1 - 3 / (4 * (len(a) + len(b)) - 9)
        out["hedges_g"] = out["difference"] / pooled * correction
    if va + vb > 0:
        from scipy import stats  # noqa: PLC0415 - as in welch: only when a test is asked for

        df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
        half = float(stats.t.ppf(0.5 + confidence / 2, df)) * math.sqrt(va + vb)
        out["ci"] = [out["difference"] - half, out["difference"] + half]
    return out


def paper_closeness(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """How close runs of the table-setting sentence come to the paper's Table 1: per pattern and over all
    the runs that did what was asked, semplan's mean distance divided by the paper's (``ratio``); and the
    pattern frequencies against the paper's, with a chi-square test of homogeneity (the paper's 340 runs
    and these, over the patterns either has). The paper does not give its world's size, so the ratio
    is a scale, not an error."""
    table = {t["pattern"]: t for t in by_pattern(rows)}
    ratios = {p: table[p]["mean"] / paper[0] for p, paper in PAPER_TABLE_1.items() if p in table}
    paper_n = sum(v[4] for v in PAPER_TABLE_1.values())
    paper_mean = sum(v[0] * v[4] for v in PAPER_TABLE_1.values()) / paper_n
    done = [r["distance"] for r in rows if asked(r) and r.get("distance") is not None]
    mean = statistics.fmean(done) if done else None
    patterns = list(PAPER_TABLE_1) + sorted(p for p in table if p not in PAPER_TABLE_1)
    mine = [table[p]["count"] if p in table else 0 for p in patterns]
    theirs = [PAPER_TABLE_1[p][4] if p in PAPER_TABLE_1 else 0 for p in patterns]
    chi2 = p_value = None
    if sum(mine):
        from scipy import stats  # noqa: PLC0415 - as in welch: only when a test is asked for

        used = [i for i in range(len(patterns)) if mine[i] or theirs[i]]
        found = stats.chi2_contingency([[mine[i] for i in used], [theirs[i] for i in used]])
        chi2, p_value = float(found[0]), float(found[1])
    return {"ratios": ratios, "mean": mean, "paper_mean": paper_mean,
            "ratio": mean / paper_mean if mean is not None else None,
            "frequencies": [{"pattern": p, "count": m, "share": m / sum(mine) if sum(mine) else None,
                             "paper_count": t, "paper_share": t / paper_n} for p, m, t in zip(patterns, mine, theirs)],
            "chi2": chi2, "p": p_value}
