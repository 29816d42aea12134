"""What the base's path shows: how often the robot went around a table (section 4.2's "extra action of
going around the destination table"), counted from the poses it drove through."""

from __future__ import annotations

from collections.abc import Sequence

from semplan.world.spatial.navigation import Rect

Point = tuple[float, float]


def side_of(rect: Rect, p: Point, near: float = 0.8) -> str | None:
    """Which long side of ``rect`` the point stands at ("-" or "+"), "end" beyond its ends or corners,
    or ``None`` when it is farther than ``near`` from the table."""
    dx = max(rect.x0 - p[0], 0.0, p[0] - rect.x1)
    dy = max(rect.y0 - p[1], 0.0, p[1] - rect.y1)
    if (dx * dx + dy * dy) ** 0.5 > near:
        return None
    along_x = rect.x1 - rect.x0 >= rect.y1 - rect.y0   # the long sides face +-y
    if along_x:
        if dx > 0:
            return "end"
        return "+" if p[1] > (rect.y0 + rect.y1) / 2 else "-"
    if dy > 0:
        return "end"
    return "+" if p[0] > (rect.x0 + rect.x1) / 2 else "-"


def go_arounds(path: Sequence[Point], rect: Rect, near: float = 0.8) -> int:
    """How many times the path goes from one long side of the table to the other without leaving it."""
    count, last = 0, None
    for p in path:
        side = side_of(rect, p, near)
        if side is None:
            last = None
        elif side != "end":
            if last is not None and side != last:
                count += 1
            last = side
    return count
