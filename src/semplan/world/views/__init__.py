"""Views of a run: pictures and top-down maps (matplotlib), and the live PyBullet window."""
