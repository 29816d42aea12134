"""Contacts in a PyBullet client: a body's bounding box (all its links) and the first body it touches."""

from __future__ import annotations

from semplan.world.simulation.bullet import pb

Box = tuple[tuple[float, float, float], tuple[float, float, float]]


def aabb(bid: int, cid: dict, links: int | None = None) -> Box:
    """The axis-aligned box around every link of body ``bid``; ``links``: how many it has besides its
    base (asked of PyBullet when not given)."""
    lo, hi = pb.getAABB(bid, -1, **cid)
    for j in range(pb.getNumJoints(bid, **cid) if links is None else links):
        a, b = pb.getAABB(bid, j, **cid)
        lo = tuple(min(u, v) for u, v in zip(lo, a, strict=True))
        hi = tuple(max(u, v) for u, v in zip(hi, b, strict=True))
    return lo, hi  # type: ignore[return-value]


def first_contact(bid: int, cid: dict, ignore: frozenset[int] | set[int] = frozenset(),
                  margin: float = 0.0, links: int | None = None) -> int | None:
    """The first body ``bid`` (with ``links`` links besides its base) touches (within ``margin``), else
    ``None``: AABB prefilter, then exact."""
    lo, hi = aabb(bid, cid, links)
    for other in overlapping_bodies(lo, hi, cid):
        if other == bid or other in ignore:
            continue
        if pb.getClosestPoints(bid, other, margin, **cid):
            return other
    return None


def overlapping_bodies(lo: tuple[float, ...] | list[float], hi: tuple[float, ...] | list[float], cid: dict) -> list[int]:
    """The bodies whose boxes overlap the box from ``lo`` to ``hi``, each once, by id: Bullet lists them
    in the order of its broadphase tree, which the runs its client made before shaped, and the first
    one found decides what a check reports (so a run would depend on the runs before it)."""
    return sorted({other for other, _ in pb.getOverlappingObjects(lo, hi, **cid) or []})
