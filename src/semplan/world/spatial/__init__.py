"""Spatial reasoning: resolving object and location designators, base-pose costmaps, navigation
distance, the arm's reach."""
