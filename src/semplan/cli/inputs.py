"""The command line's input adapters: a user's ``NAME=VALUE`` pairs, parameter files and scenes, as
values, or exit 2 with a message that names what was wrong."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from semplan.cli.common import bad_input
from semplan.experiment.params import ParamsError, load_params
from semplan.limits import DEFAULT_LIMITS, Limits
from semplan.lisp.errors import ReadError
from semplan.lisp.reader import read
from semplan.world import SceneError, World, load_scene
from semplan.world.simulation.display import DisplayError


def parse_assignments(items: list[str] | None, what: str) -> dict[str, Any]:
    """``NAME=VALUE`` pairs; values read as plan-language data (numbers, symbols, strings, lists)."""
    out_: dict[str, Any] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise bad_input(f"{what} {item!r}: expected NAME=VALUE")
        try:
            out_[name.strip()] = read(value, f"{what} {name}")
        except ReadError as e:
            raise bad_input(e.describe()) from None
    return out_


def run_parameters(params_file: Path | None, param: list[str] | None) -> tuple[dict[str, Any], dict]:
    """The parameters (a --params file, then --param NAME=VALUE) and the preferred on-tray poses."""
    params: dict[str, Any] = {}
    preferred: dict = {}
    if params_file is not None:
        try:
            params, preferred = load_params(params_file)
        except ParamsError as e:
            raise bad_input(str(e)) from None
    params.update(parse_assignments(param, "--param"))
    return params, preferred


def build_world(scene: str, scene_params: dict[str, Any], gui: bool = False,
                limits: Limits = DEFAULT_LIMITS, pictured: bool = False) -> World:
    """The scene loaded into a new world (with the PyBullet window if ``gui``; with the models' looks
    only if it is shown or ``pictured``), or exit 2 saying why."""
    try:
        return World(load_scene(scene, scene_params, limits), gui=gui, visuals=gui or pictured)
    except SceneError as e:
        raise bad_input(str(e)) from None
    except DisplayError as e:
        raise bad_input(str(e)) from None
