"""Pictures of a run: 3-D views of the scene (like the paper's Figure 3) and a top-down map with the
path the base drove. matplotlib is loaded when a picture is drawn, not when a run starts.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from semplan.outputs import plot_format, replacing
from semplan.world.simulation.bullet import pb
from semplan.world.simulation.world import World
from semplan.world.views.live import COLORS, color_objects

__all__ = ["color_objects", "pyplot", "top_map", "view"]


def pyplot() -> Any:
    """matplotlib's pyplot, drawing to files (it takes a third of a second to load: runs that draw
    nothing never load it)."""
    import matplotlib  # noqa: PLC0415 - heavy, and only for pictures

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415 - as above

    return plt


def view(world: World, path: str | Path, width: int = 640, height: int = 480) -> None:
    """A 3-D picture of the scene from above one corner of the room."""
    if not world.visuals:
        raise ValueError("a world loaded without its visuals (World(..., visuals=False)) cannot be pictured")
    (x0, x1), (y0, y1) = world.scene.room
    target = ((x0 + x1) / 2, (y0 + y1) / 2, 0.5)
    view_m = pb.computeViewMatrixFromYawPitchRoll(target, max(x1 - x0, y1 - y0) * 0.55, 20, -40, 0, 2, **world.cid)
    proj = pb.computeProjectionMatrixFOV(60, width / height, 0.1, 30, **world.cid)
    _, _, rgba, _, _ = pb.getCameraImage(width, height, view_m, proj, renderer=pb.ER_TINY_RENDERER, **world.cid)
    image = np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[:, :, :3]
    pyplot().imsave(str(path), image)


def top_map(world: World, base_path: list[tuple[float, float]], path: str | Path, title: str = "") -> None:
    """A top-down map: furniture, objects, named places and the base's path."""
    plt = pyplot()
    from matplotlib.patches import Polygon, Rectangle  # noqa: PLC0415 - loaded with pyplot

    fig, ax = plt.subplots(figsize=(8, 6), dpi=100)
    (x0, x1), (y0, y1) = world.scene.room
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="black"))
    for body in world.bodies.values():
        r = world.footprint(body.id)
        if not body.movable:
            turned = world.turned(body.name)
            if turned is not None:   # drawn as it stands, in its own frame
                ax.add_patch(Polygon(turned.corners(0.0), closed=True, facecolor="#d9c7a7", edgecolor="#8b7355"))
            else:
                ax.add_patch(Rectangle((r.x0, r.y0), r.x1 - r.x0, r.y1 - r.y0, facecolor="#d9c7a7",
                                       edgecolor="#8b7355"))
            ax.text((r.x0 + r.x1) / 2, r.y1 + 0.05, body.name, ha="center", fontsize=8)
    for w in world.walls:
        ax.add_patch(Rectangle((w.x0, w.y0), w.x1 - w.x0, w.y1 - w.y0, facecolor="#555555", edgecolor="#555555"))
    for room in world.scene.rooms:
        ax.text((room.x[0] + room.x[1]) / 2, room.y[0] + 0.15, room.name, ha="center", fontsize=9, color="#777777")
    for name in world.people:
        px, py, pyaw = world.person_body_pose(name)
        ax.plot(px, py, marker="^", color="tab:purple", markersize=9)
        ax.text(px, py + 0.2, name, ha="center", fontsize=8, color="tab:purple")
    for loc in world.locations.values():
        ax.plot(loc.pose[0], loc.pose[1], marker="x", color="gray")
    for body in world.bodies.values():
        if body.movable:
            (x, y, _), _ = world.pose(body.id)
            rgba = COLORS.get(body.color or "", (0.4, 0.4, 0.4, 1))
            if body.type == "tray":
                r = world.footprint(body.id)
                ax.add_patch(Rectangle((r.x0, r.y0), r.x1 - r.x0, r.y1 - r.y0, fill=False, edgecolor="black"))
            else:
                ax.plot(x, y, marker="o", color=rgba[:3], markersize=6)
    if base_path:
        xs, ys = zip(*base_path)
        ax.plot(xs, ys, color="tab:blue", linewidth=1.2, alpha=0.8)
        ax.plot(xs[0], ys[0], marker="s", color="tab:blue")
    x, y, yaw = world.robot.pose
    ax.arrow(x, y, 0.3 * math.cos(yaw), 0.3 * math.sin(yaw), width=0.03, color="tab:blue")
    ax.set_aspect("equal")
    ax.set_xlim(x0 - 0.2, x1 + 0.2)
    ax.set_ylim(y0 - 0.2, y1 + 0.2)
    ax.set_title(title)
    fig.tight_layout()
    try:
        with replacing(path) as temporary:   # whole, or not at all
            fig.savefig(str(temporary), format=plot_format(path) or "png")
    finally:
        plt.close(fig)
