"""Plots of an exploration: the distance distributions per tray-load pattern and per parameter value."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from semplan.outputs import plot_format, replacing
from semplan.world.views.render import pyplot


def plot_exploration(rows: list[dict[str, Any]], param: str | None, path: str | Path, *, title: str = "",
                     natural: list[dict[str, Any]] | None = None) -> None:
    """Box plots of distance by pattern (over ``natural`` runs, default all, that reached the goal) and,
    with a parameter, by value."""
    ok = [r for r in rows if r.get("goal_reached") and r.get("distance") is not None]
    natural_ok = ok if natural is None else [r for r in natural if r.get("goal_reached") and r.get("distance") is not None]
    panels = 2 if param else 1
    plt = pyplot()
    fig, axes = plt.subplots(1, panels, figsize=(6 * panels, 4.5), dpi=100, squeeze=False)
    groups: dict[str, list[float]] = {}
    for r in natural_ok:
        groups.setdefault(r.get("pattern") or "-", []).append(r["distance"])
    names = sorted(groups, key=lambda g: -len(groups[g]))
    ax = axes[0][0]
    if names:
        ax.boxplot([groups[n] for n in names])
        ax.set_xticks(range(1, len(names) + 1), [f"{n}\n({len(groups[n])})" for n in names])
    ax.set_title("distance by cups per tray trip")
    ax.set_ylabel("base distance (m)")
    if param:
        by_value: dict[str, list[float]] = {}
        for r in ok:
            if r.get("param") == param:
                by_value.setdefault(r["value"], []).append(r["distance"])
        values = sorted(by_value, key=lambda v: (len(v), v))
        ax = axes[0][1]
        if values:
            ax.boxplot([by_value[v] for v in values])
            ax.set_xticks(range(1, len(values) + 1), [f"{v}\n({len(by_value[v])})" for v in values])
        ax.set_title(f"distance by {param}")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    try:
        with replacing(path) as temporary:   # whole, or not at all
            fig.savefig(str(temporary), format=plot_format(path) or "png")
    finally:
        plt.close(fig)
