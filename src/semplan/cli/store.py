"""The trace store from the command line: open it for writing or reading (exit 2 when it cannot be),
and its values as JSON."""

from __future__ import annotations

import math
from datetime import datetime
from decimal import Decimal
from typing import Any

from semplan.traces.store import TraceStore, check_name, name_taken


def check_store(db: str, name: str | None = None, overwrite: bool = False) -> None:
    """Exit 2 now, before any work, if the trace store at ``db`` cannot be opened for writing, or
    already holds an exploration called ``name`` (and it is not to be overwritten)."""
    if name is not None:
        check_name(name)
    store = TraceStore(db)
    try:
        found = store.exploration_row(name) if name and not overwrite else None
    finally:
        store.close()
    if name is not None and found is not None and found.get("name") == name:
        raise name_taken(name, found["key"])


def open_store_or_exit(db: str, wait: float = 60.0) -> TraceStore:
    """The trace store at ``db``, read-only (a ``StoreError`` when there is none: the app exits 2);
    ``wait``: how long to wait for another process's lock on it."""
    return TraceStore(db, readonly=True, wait=wait)


def jsonable(v: Any) -> Any:
    """A database value as JSON: numbers stay numbers, dates become ISO text."""
    if isinstance(v, bool | int | str) or v is None:
        return v
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, Decimal):
        return float(v)
    if isinstance(v, datetime):
        return v.isoformat()
    if isinstance(v, bytes):
        return v.hex()
    return str(v)
