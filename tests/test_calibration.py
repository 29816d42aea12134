"""How each model rests (``semplan.world.simulation.calibration``): measured once, cached under a key that
changes with what the measurement depends on, read back the same, measured again when the cache is
damaged."""

import json
import shutil
from pathlib import Path

import pybullet_data
import pytest

from semplan.world import World, load_scene, parse_scene
from semplan.world.simulation.bullet import connect, pb
from semplan.world.simulation.calibration import measure, rest_key, rests


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("rest-cache")


@pytest.fixture(scope="module")
def world(cache):
    w = World(load_scene("kitchen"), reach_cache=cache, visuals=False)
    yield w
    w.close()


def test_each_movable_model_is_measured_once_and_cached(world, cache):
    files = sorted(cache.glob("rest-*.json"))
    models = {b.model for b in world.bodies.values() if b.movable}
    assert len(files) == len(models) == 2          # the mug and the tray, whatever the number of cups
    assert {f.name for f in files} == {f"rest-{rest_key(b.id, 1.0, world.cid)}.json"
                                       for b in world.bodies.values() if b.movable}
    for f in files:
        data = json.loads(f.read_text())
        assert f.name == f"rest-{data['key']}.json" and len(data["sole"]) == 9


def test_a_second_world_reads_what_the_first_measured(world, cache):
    again = World(load_scene("kitchen"), reach_cache=cache, visuals=False)
    try:
        assert again.rest_offset == world.rest_offset and again.soles == world.soles
    finally:
        again.close()
    paths = {(b.model, 1.0): world.scene.model_path(b.model) for b in world.bodies.values() if b.movable}
    fresh = measure(paths)
    for b in world.bodies.values():   # what is read is exactly what is measured
        if b.movable:
            rest = fresh[(b.model, 1.0)]
            assert rest.offset == world.rest_offset[b.name] and list(rest.sole) == world.soles[b.name]
    assert 0.0 < world.rest_offset["cup-1"] < 0.01


def test_the_same_model_at_another_scale_rests_as_it_does(world, cache, tmp_path):
    """Each body rests as its model at its own scale does (a mug half again as large has a sole half
    again as wide), not as the last-measured scale of its model."""
    kitchen = (Path(__file__).parent.parent / "src" / "semplan" / "data" / "scenes" / "kitchen.yaml").read_text()
    text = kitchen.replace("    model: objects/mug.urdf\n", "    model: objects/mug.urdf\n    scale: 1.0\n", 1)
    text = text.replace("robot:\n", """  - name: big-cup
    type: cup
    model: objects/mug.urdf
    scale: 1.5
    on: destination-table
    region: [[-0.1, 0.1], [-0.05, 0.05]]
robot:
""", 1)
    for f in cache.glob("reach-*"):
        shutil.copy(f, tmp_path / f.name)   # (the arm's map is not solved again)
    w = World(parse_scene(text, "two-mugs.yaml"), reach_cache=tmp_path, visuals=False)
    try:
        width = {n: max(x for x, _ in w.soles[n]) - min(x for x, _ in w.soles[n]) for n in ("cup-1", "big-cup")}
        assert width["big-cup"] == pytest.approx(1.5 * width["cup-1"], rel=0.15)
        assert w.rest_offset["big-cup"] != w.rest_offset["cup-1"]
        assert len(list(tmp_path.glob("rest-*.json"))) == 3   # the tray, the mug, the mug at 1.5
    finally:
        w.close()


@pytest.mark.parametrize("damage", ["{not json", '{"key": "another"}', '{"offset": 1}', "[1, 2]", "too large",
                                    "not a number"])
def test_a_damaged_cache_file_is_measured_again(world, cache, tmp_path, damage):
    used = [cache / f"rest-{rest_key(b.id, 1.0, world.cid)}.json" for b in world.bodies.values() if b.movable]
    for f in used:
        # too large: the right content after more spaces than a cache file may hold (it is not read)
        text = f.read_text()
        text = {"too large": " " * (1 << 20) + text,
                "not a number": text.replace('"offset": ', '"offset": NaN, "was": ')}.get(damage, damage)
        (tmp_path / f.name).write_text(text)
    for f in cache.glob("reach-*"):
        shutil.copy(f, tmp_path / f.name)   # (the arm's map is not solved again)
    w = World(load_scene("kitchen"), reach_cache=tmp_path, visuals=False)
    try:
        assert w.rest_offset == world.rest_offset and w.soles == world.soles
        for f in used:
            assert (tmp_path / f.name).read_text() == f.read_text()   # and written whole
    finally:
        w.close()


def test_the_key_changes_with_the_mesh_the_scale_and_the_dynamics(tmp_path):
    source = pybullet_data.getDataPath() + "/objects"
    for name in ("mug.urdf", "mug.obj", "mug_col.obj"):
        shutil.copy(f"{source}/{name}", tmp_path / name)
    client = connect()
    cid = {"physicsClientId": client}
    try:
        def key(scale=1.0):
            body = pb.loadURDF(str(tmp_path / "mug.urdf"), globalScaling=scale, **cid)
            return rest_key(body, scale, cid), body

        first, body = key()
        assert key()[0] == first                      # the same model: the same key
        assert key(1.5)[0] != first                   # another scale
        pb.changeDynamics(body, -1, lateralFriction=0.3, **cid)
        assert rest_key(body, 1.0, cid) != first      # other dynamics
        with open(tmp_path / "mug_col.obj", "a") as f:
            f.write("v 0 0 0.2\n")                    # the collision mesh changed on disk
        assert key()[0] != first
    finally:
        pb.disconnect(client)


def test_a_folder_that_cannot_be_written_only_costs_measuring_again(world, tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("")
    paths = {(b.model, 1.0): (world.scene.model_path(b.model), b.id) for b in world.bodies.values() if b.movable}
    found = rests(paths, world.cid, blocked / "cache")
    assert all(found[(b.model, 1.0)].offset == world.rest_offset[b.name] for b in world.bodies.values() if b.movable)
