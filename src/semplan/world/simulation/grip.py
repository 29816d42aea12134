"""Grip: whether a grasp holds what it carries and spares what is fragile (the consequences of a manner).

A grasp's force is the manner's ``grasp-strength`` (1.0 by default; *gently* halves it) times a spread
drawn per grasp (a gripper never closes twice alike). It holds ``HOLD_PER_FORCE`` kg per unit of force:
a heavier load (what it holds and what stands on that) slips while carried (``object-dropped``). An
object of fragility ``f`` (0: unbreakable .. 1) breaks under a force above ``BREAK_SCALE * (1 - f)``
(``object-broken``). With the defaults, a default grasp never breaks a cup (0.6) nor drops the tray
with three cups (1.35 kg); a gentle one spares a glass (0.8) but may drop a bottle (0.9 kg).
"""

from __future__ import annotations

import random

HOLD_PER_FORCE = 2.0   # kg a grasp of force 1 holds
BREAK_SCALE = 3.0      # the force that breaks an object of fragility 0.x is 3 * (1 - 0.x)
SPREAD = 0.2           # a grasp's force is its strength times 1 +- this (uniform)


def grip_force(strength: float, rng: random.Random) -> float:
    """The force of one grasp of ``strength`` (a draw of ``rng``)."""
    return strength * (1.0 + SPREAD * (2.0 * rng.random() - 1.0))


def breaks(force: float, fragility: float) -> bool:
    """Does a grasp of ``force`` break an object of ``fragility``?"""
    return fragility > 0.0 and force > BREAK_SCALE * (1.0 - fragility)


def slips(force: float, mass: float) -> bool:
    """Does a grasp of ``force`` let a load of ``mass`` kg slip while it is carried?"""
    return mass > HOLD_PER_FORCE * force
