"""The folder where what a world measures once (the arm's reach map, how each model rests) is kept
between processes, and how a file gets there whole."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def cache_folder() -> Path:
    """``$SEMPLAN_CACHE_DIR``, else ``$XDG_CACHE_HOME/semplan`` (i.e. ``~/.cache/semplan``)."""
    given = os.environ.get("SEMPLAN_CACHE_DIR")
    if given:
        return Path(given)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "semplan"


def read_small(path: Path, limit: int) -> bytes | None:
    """``path``'s bytes, or ``None`` if it is absent, unreadable or larger than ``limit`` bytes (what a
    cache holds is small; anything else there is not read into memory)."""
    try:
        if path.stat().st_size > limit:
            return None
        return path.read_bytes()
    except OSError:
        return None


def write_whole(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` whole or not at all (also when two processes write it at once); a
    folder that cannot be written is left alone (what was to be cached is measured again next time)."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=path.name, dir=path.parent)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except OSError:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
