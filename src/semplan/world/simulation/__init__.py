"""The simulation: a scene loaded into PyBullet, the robot's body, carrying, and the projection backend
of the robot interface."""
