"""Navigation distance: the shortest collision-free path of the base between two poses.

The robot teleports, but the distance it would have driven is the length of the shortest path for its
footprint around the furniture: obstacles are the furniture's floor rectangles grown by half the
footprint's width, and the shortest path among such rectangles runs through their corners (a
visibility graph searched with Dijkstra). A furniture turned by a yaw that is not a quarter turn is a
``Turned`` rectangle (its own frame's box), which answers the same questions.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable
from dataclasses import dataclass

Point = tuple[float, float]
EPS = 1e-6


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle on the floor."""

    x0: float
    y0: float
    x1: float
    y1: float

    def grown(self, r: float) -> Rect:
        return Rect(self.x0 - r, self.y0 - r, self.x1 + r, self.y1 + r)

    def contains(self, p: Point, eps: float = EPS) -> bool:
        """Strictly inside (points on the boundary are outside)."""
        return self.x0 + eps < p[0] < self.x1 - eps and self.y0 + eps < p[1] < self.y1 - eps

    def corners(self, out: float = 1e-4) -> list[Point]:
        return [(self.x0 - out, self.y0 - out), (self.x1 + out, self.y0 - out),
                (self.x1 + out, self.y1 + out), (self.x0 - out, self.y1 + out)]

    def crosses(self, a: Point, b: Point) -> bool:
        """Does segment a-b pass through the rectangle's interior? (Liang-Barsky clipping)"""
        x0, y0, x1, y1 = self.x0 + EPS, self.y0 + EPS, self.x1 - EPS, self.y1 - EPS
        if max(a[0], b[0]) <= x0 or min(a[0], b[0]) >= x1 or max(a[1], b[1]) <= y0 or min(a[1], b[1]) >= y1:
            return False  # the segment's box misses the rectangle
        dx, dy = b[0] - a[0], b[1] - a[1]
        t0, t1 = 0.0, 1.0
        # max and min written out: this runs for every segment a path or a distance tests
        for p, q in ((-dx, a[0] - x0), (dx, x1 - a[0]), (-dy, a[1] - y0), (dy, y1 - a[1])):
            if -1e-12 < p < 1e-12:
                if q < 0:
                    return False
            elif p < 0:
                t = q / p
                if t > t0:
                    t0 = t
                if t0 > t1:
                    return False
            else:
                t = q / p
                if t < t1:
                    t1 = t
                if t0 > t1:
                    return False
        return t1 - t0 > 1e-9


class Turned:
    """A rectangle turned by ``yaw`` about its centre (cx, cy), half sides ``hu`` (along yaw) and ``hv``;
    ``x0``..``y1`` are its world box (the cheap test that rejects most segments first)."""

    __slots__ = ("cx", "cy", "yaw", "hu", "hv", "_c", "_s", "x0", "y0", "x1", "y1")

    def __init__(self, cx: float, cy: float, yaw: float, hu: float, hv: float) -> None:
        self.cx, self.cy, self.yaw, self.hu, self.hv = cx, cy, yaw, hu, hv
        self._c, self._s = math.cos(yaw), math.sin(yaw)
        ex = abs(self._c) * hu + abs(self._s) * hv
        ey = abs(self._s) * hu + abs(self._c) * hv
        self.x0, self.y0, self.x1, self.y1 = cx - ex, cy - ey, cx + ex, cy + ey

    def __repr__(self) -> str:
        return f"Turned({self.cx:.3f}, {self.cy:.3f}, yaw={self.yaw:.3f}, {self.hu:.3f} x {self.hv:.3f})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Turned) and (self.cx, self.cy, self.yaw, self.hu, self.hv) == \
            (other.cx, other.cy, other.yaw, other.hu, other.hv)

    def __hash__(self) -> int:
        return hash((self.cx, self.cy, self.yaw, self.hu, self.hv))

    def local(self, p: Point) -> Point:
        dx, dy = p[0] - self.cx, p[1] - self.cy
        return (self._c * dx + self._s * dy, -self._s * dx + self._c * dy)

    def world(self, u: float, v: float) -> Point:
        return (self.cx + self._c * u - self._s * v, self.cy + self._s * u + self._c * v)

    def grown(self, r: float) -> Turned:
        return Turned(self.cx, self.cy, self.yaw, self.hu + r, self.hv + r)

    def contains(self, p: Point, eps: float = EPS) -> bool:
        u, v = self.local(p)
        return -self.hu + eps < u < self.hu - eps and -self.hv + eps < v < self.hv - eps

    def corners(self, out: float = 1e-4) -> list[Point]:
        u, v = self.hu + out, self.hv + out
        return [self.world(-u, -v), self.world(u, -v), self.world(u, v), self.world(-u, v)]

    def crosses(self, a: Point, b: Point) -> bool:
        """Does segment a-b pass through the interior? (the box test in the rectangle's own frame)"""
        return Rect(-self.hu, -self.hv, self.hu, self.hv).crosses(self.local(a), self.local(b))

    def exit(self, x: float, y: float, dx: float, dy: float) -> float:
        """How far from (x, y) along the unit direction (dx, dy) a ray leaves it (0 if outside)."""
        if not self.contains((x, y), eps=0.0):
            return 0.0
        u, v = self.local((x, y))
        du, dv = self._c * dx + self._s * dy, -self._s * dx + self._c * dy
        ts = [(self.hu - u) / du if du > 1e-9 else (-self.hu - u) / du if du < -1e-9 else math.inf,
              (self.hv - v) / dv if dv > 1e-9 else (-self.hv - v) / dv if dv < -1e-9 else math.inf]
        t = min(ts)
        return t + 0.01 if math.isfinite(t) else 0.0


Obstacle = Rect | Turned


def _free(a: Point, b: Point, obstacles: list[Obstacle]) -> bool:
    """Does segment a-b miss every obstacle's interior? (The segment's box is tested here, inline:
    most obstacles are rejected by it, and this runs for every candidate pose's distance.)"""
    ax, ay = a
    bx, by = b
    lox, hix = (ax, bx) if ax < bx else (bx, ax)
    loy, hiy = (ay, by) if ay < by else (by, ay)
    for r in obstacles:
        if hix <= r.x0 + EPS or lox >= r.x1 - EPS or hiy <= r.y0 + EPS or loy >= r.y1 - EPS:
            continue
        if r.crosses(a, b):
            return False
    return True


@dataclass(frozen=True)
class CornerGraph:
    """The obstacles' usable corners and which pairs of them see each other: the part of the visibility
    graph that does not depend on where a path starts and ends (computed once per set of obstacles)."""

    corners: tuple[Point, ...]
    sees: tuple[tuple[bool, ...], ...]
    edges: tuple[tuple[tuple[int, float], ...], ...]   # per corner: (corner it sees, distance), by index


def corner_graph(obstacles: list[Obstacle], bounds: Rect | None = None) -> CornerGraph:
    """The corners a path may turn at (outside every obstacle, inside ``bounds``) and their visibility."""
    corners = []
    for r in obstacles:
        for c in r.corners():
            if any(o.contains(c) for o in obstacles):
                continue
            if bounds is not None and not (bounds.x0 <= c[0] <= bounds.x1 and bounds.y0 <= c[1] <= bounds.y1):
                continue
            corners.append(c)
    sees = tuple(tuple(i != j and _free(a, b, obstacles) for j, b in enumerate(corners))
                 for i, a in enumerate(corners))
    edges = tuple(tuple((j, math.dist(a, corners[j])) for j, seen in enumerate(row) if seen)
                  for a, row in zip(corners, sees, strict=True))
    return CornerGraph(tuple(corners), sees, edges)


def shortest_path(start: Point, goal: Point, obstacles: list[Obstacle],
                  bounds: Rect | None = None, graph: CornerGraph | None = None, *,
                  tree_of: Callable[[Point], DistanceTree | None] | None = None) -> list[Point] | None:
    """The shortest path from ``start`` to ``goal`` avoiding the rectangles' interiors, or ``None``;
    ``graph`` (``corner_graph`` of the same obstacles and bounds) saves recomputing the corners' edges,
    ``tree_of`` (``distance_tree`` of a start in that graph, kept) their distances from the start."""
    if any(r.contains(start) or r.contains(goal) for r in obstacles):
        return None
    if _free(start, goal, obstacles):
        return [start, goal]
    if tree_of is not None:
        tree = tree_of(start)
    else:
        tree = distance_tree(start, obstacles, graph if graph is not None else corner_graph(obstacles, bounds))
    return None if tree is None else tree_path(tree, goal, obstacles)


@dataclass(frozen=True)
class DistanceTree:
    """Shortest distances from one start to every corner of a ``CornerGraph`` (Dijkstra run once), so
    that the driving distance to many goals from the same start costs a visibility test per corner."""

    start: Point
    corners: tuple[Point, ...]
    dist: tuple[float, ...]      # per corner; inf where no path reaches it
    prev: tuple[int, ...]        # per corner: the corner before it on its path (-1: the start)
    order: tuple[int, ...]       # the corners nearest the start first (Dijkstra's order: ties by index)


def distance_tree(start: Point, obstacles: list[Obstacle], graph: CornerGraph) -> DistanceTree | None:
    """The distances from ``start`` to the corners of ``graph``, or ``None`` if ``start`` is inside an
    obstacle."""
    if any(r.contains(start) for r in obstacles):
        return None
    corners = graph.corners
    dist = [math.inf] * len(corners)
    prev = [-1] * len(corners)
    heap: list[tuple[float, int]] = []
    for j, c in enumerate(corners):
        if _free(start, c, obstacles):
            dist[j] = 0.0 + math.dist(start, c)
            heapq.heappush(heap, (dist[j], j))
    done = [False] * len(corners)
    edges = graph.edges
    while heap:
        d, i = heapq.heappop(heap)
        if done[i]:
            continue
        done[i] = True
        for j, length in edges[i]:
            if not done[j]:
                nd = d + length
                if nd < dist[j]:
                    dist[j] = nd
                    prev[j] = i
                    heapq.heappush(heap, (nd, j))
    order = tuple(sorted(range(len(corners)), key=lambda k: (dist[k], k)))
    return DistanceTree(start, corners, tuple(dist), tuple(prev), order)


def _last_corner(tree: DistanceTree, goal: Point, obstacles: list[Obstacle]) -> tuple[int, float]:
    """The corner a shortest path to ``goal`` turns at last (-1: none reaches it) and the path's length;
    of equally short paths, the one through the corner nearest the start (as Dijkstra would find it)."""
    best, last = math.inf, -1
    for k in tree.order:
        d = tree.dist[k]
        if d >= best:
            break
        c = tree.corners[k]
        if _free(c, goal, obstacles):
            length = d + math.dist(c, goal)
            if length < best:
                best, last = length, k
    return last, best


def tree_distance(tree: DistanceTree, goal: Point, obstacles: list[Obstacle]) -> float | None:
    """The length of the shortest path from the tree's start to ``goal``, or ``None`` (summed as
    ``path_length`` sums it)."""
    if any(r.contains(goal) for r in obstacles):
        return None
    if _free(tree.start, goal, obstacles):
        return 0.0 + math.dist(tree.start, goal)
    last, length = _last_corner(tree, goal, obstacles)
    return None if last < 0 else length


def tree_path(tree: DistanceTree, goal: Point, obstacles: list[Obstacle]) -> list[Point] | None:
    """The shortest path from the tree's start to ``goal`` (start, the corners it turns at, goal)."""
    if any(r.contains(goal) for r in obstacles):
        return None
    if _free(tree.start, goal, obstacles):
        return [tree.start, goal]
    k, _ = _last_corner(tree, goal, obstacles)
    if k < 0:
        return None
    path = [goal]
    while k >= 0:
        path.append(tree.corners[k])
        k = tree.prev[k]
    path.append(tree.start)
    return path[::-1]


def path_length(path: list[Point]) -> float:
    return sum(math.dist(a, b) for a, b in zip(path, path[1:]))
