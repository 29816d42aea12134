"""The parameter store: the best parameter values an exploration found, and the on-tray poses of its
best run (section 4.2: "use the cup-on-tray locations found in one of the simulation runs"), written
to a YAML file that later runs and explorations read with ``--params``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import yaml

from semplan.errors import SemplanError
from semplan.experiment.stats import asked
from semplan.inputs import InputError, load_yaml, read_input
from semplan.outputs import write_text


class ParamsError(SemplanError, ValueError):
    """A parameter file that cannot be used (the message names the file and field)."""


def best_tray_poses(rows: list[dict[str, Any]], value: Any = None) -> tuple[dict[str, Any] | None, list]:
    """The run (of ``value``, if given) that carried the most cups in one trip, the shortest of those,
    and the poses (x, y, yaw on the tray) of that trip's cups."""
    best, best_key, poses = None, None, []
    for r in rows:
        if not asked(r) or (value is not None and str(r.get("value")) != str(value)):
            continue
        trips = json.loads(r.get("tray_poses") or "[]")
        if not trips:
            continue
        trip = max(trips, key=len)
        key = (-len(trip), r["distance"], r["seed"])
        if best_key is None or key < best_key:
            best, best_key, poses = r, key, [pose for _, pose in trip]
    return best, poses


def save_params(path: str | Path, summary: dict[str, Any], rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Write the best values and tray poses; returns what was written."""
    best = summary.get("best")
    params = {best["param"]: best["value"]} if best else {}
    run, poses = best_tray_poses(rows, best["value"] if best else None)
    data = {
        "params": params,
        "tray_poses": [[float(v) for v in p] for p in poses],
        "from_run": {"seed": run["seed"], "value": run["value"], "distance": run["distance"],
                     "tray_loads": json.loads(run["tray_loads"])} if run else None,
    }
    write_text(path, yaml.safe_dump(data, sort_keys=False))
    return data


def load_scene_params(path: str | Path) -> dict[str, Any]:
    """The scene parameters of a file (``scene_params``, as ``semplan optimize`` writes them)."""
    p = Path(path)
    try:
        data = load_yaml(read_input(p), str(p)) or {}
    except InputError as e:
        raise ParamsError(str(e)) from None
    found = data.get("scene_params") or {} if isinstance(data, dict) else {}
    if not isinstance(found, dict):
        raise ParamsError(f"{p}: scene_params: expected a mapping NAME: VALUE")
    for k, v in found.items():
        if not isinstance(v, str | int | float | bool) or v is None:
            raise ParamsError(f"{p}: scene_params: {k}: expected a number, a word or true/false, got {v!r}")
    return {str(k): v for k, v in found.items()}


def load_params(path: str | Path) -> tuple[dict[str, Any], dict[str, list[tuple[float, float, float]]]]:
    """The parameters and the preferred placements (``{"tray": [(dx, dy, dyaw), ...]}``) of a file."""
    p = Path(path)
    try:
        data = load_yaml(read_input(p), str(p)) or {}
    except InputError as e:
        raise ParamsError(str(e)) from None
    if not isinstance(data, dict):
        raise ParamsError(f"{p}: expected a mapping with params and tray_poses")
    params = data.get("params") or {}
    if not isinstance(params, dict):
        raise ParamsError(f"{p}: params: expected a mapping NAME: VALUE")
    poses = data.get("tray_poses") or []
    if not isinstance(poses, list) or not all(isinstance(q, list) and len(q) == 3 for q in poses):
        raise ParamsError(f"{p}: tray_poses: expected a list of [x, y, yaw]")
    for i, q in enumerate(poses):
        if not all(isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in q):
            raise ParamsError(f"{p}: tray_poses[{i}]: expected three finite numbers [x, y, yaw], got {q}")
    for k, v in params.items():
        if not isinstance(v, str | int | float | bool) or v is None:
            raise ParamsError(f"{p}: params: {k}: expected a number, a word or true/false, got {v!r}")
    out_params = {str(k): (str(v) if not isinstance(v, str) else v) for k, v in params.items()}
    return out_params, ({"tray": [(float(q[0]), float(q[1]), float(q[2])) for q in poses]} if poses else {})
