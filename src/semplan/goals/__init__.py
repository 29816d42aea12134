"""What must hold when a run ends: the scene's own goal (``scene``) and the goal an instruction states
(``request``, derived from its semspec)."""
