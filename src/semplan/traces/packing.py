"""A run's task tree packed compactly for the trace store: one small document per run instead of one
printed row per node.

The packed form is columnar: each column of the store's ``tasks`` rows as one list, every text
(names, statuses, each printed argument, each argument as JSON data, failure arguments) written once
in the run's table of texts ``v`` and referred to by its index, and the growing numbers (node ids,
task clocks) as differences. ``rows`` gives back exactly the rows ``tasks`` held before (the same
texts, character for character), so every query, export and ``show`` sees the same nodes.

On SQLite the document is compressed with zlib against a dictionary, the first packed tree of the
same exploration (runs of one exploration say much the same), which takes a tree from ~30 KB of rows
to ~1.5 KB. Databases that compress large values themselves (PostgreSQL's TOAST) get the rows as
plain JSON, which their own SQL can read (see ``traces.store``).
"""

from __future__ import annotations

import json
import zlib
from typing import Any

from semplan.errors import SemplanError
from semplan.limits import OUTPUT_CHARS, deep_stack, output_exhausted
from semplan.lisp.printer import to_string
from semplan.lisp.types import Designator
from semplan.plan.tasks import TaskNode, to_data

# the store's task columns, in the order of a packed tree's rows
COLUMNS = ("node", "parent", "name", "kind", "args", "status", "failure", "failure_args", "start", "end",
           "arg_values", "outcome", "steps")
TEXT_COLUMNS = ("name", "kind", "status", "failure", "failure_args", "outcome")   # one index into v each
LIST_COLUMNS = ("args", "arg_values")                                           # a list of indices into v
ZLIB = 1        # a data format: zlib-compressed packed JSON (with or without a dictionary)
JSON_ROWS = 2   # a data format: the rows as a JSON array of arrays (COLUMNS order), uncompressed
TEXTS = 3       # a data format: zlib-compressed, the packed JSON without its texts, a newline, then the
                # texts one after another (their lengths in the JSON's "n"): no text is decoded from JSON
LEVEL = 6


class PackError(SemplanError, ValueError):
    """A stored tree that cannot be unpacked (damaged, or written by a newer semplan)."""


class _Texts:
    """A run's table of texts: each distinct text once, by its index."""

    def __init__(self) -> None:
        self.v: list[str] = []
        self.index: dict[str, int] = {}

    def __call__(self, text: str | None) -> int | None:
        if text is None:
            return None
        found = self.index.get(text)
        if found is None:
            found = self.index[text] = len(self.v)
            self.v.append(text)
        return found


def pack_tree(root: TaskNode, limit: int = OUTPUT_CHARS) -> dict[str, Any]:
    """The packed form of ``root``'s tree (a JSON-able dict): the rows ``rows`` gives back, one per
    node depth first. Each list or designator the tree passes down many calls is printed once, and
    counted against ``limit`` in every row it is shown in (more is ``Exhausted``, the failure
    ``output-exhausted``: a run cannot store gigabytes of one shared list)."""
    texts = _Texts()
    printed: dict[int, int] = {}
    data: dict[int, int] = {}
    left = limit

    def once(value: Any, made: dict[int, int], make: Any) -> int:
        nonlocal left
        if type(value) is not tuple and type(value) is not Designator:
            found = texts(json.dumps(make(value)))
        else:
            key = id(value)   # lists and designators are immutable, and the tree keeps them alive
            if key not in made:
                made[key] = texts(json.dumps(make(value)))   # type: ignore[assignment]  # never None here
            found = made[key]
        assert found is not None
        left -= len(texts.v[found])
        if left < 0:
            raise output_exhausted(limit, "the task tree's arguments are")
        return found

    def show(value: Any) -> str:
        return to_string(value, limit=limit)

    def as_data(value: Any) -> Any:
        return to_data(value, limit)

    cols: dict[str, list[Any]] = {c: [] for c in COLUMNS}
    with deep_stack():   # values as deeply nested as the printer allows
        for node in root.walk():
            fail = node.failure.to_json() if node.failure is not None else None
            cols["node"].append(node.id)
            cols["parent"].append(node.parent.id if node.parent is not None else None)
            cols["name"].append(texts(node.name))
            cols["kind"].append(texts(str(node.kind)))
            cols["args"].append([once(a, printed, show) for a in node.args])
            cols["status"].append(texts(str(node.status)))
            cols["failure"].append(texts(fail["type"]) if fail else None)
            cols["failure_args"].append(texts(json.dumps(fail["args"])) if fail else None)
            cols["start"].append(node.start)
            cols["end"].append(node.end)
            cols["arg_values"].append([once(a, data, as_data) for a in node.args])
            cols["outcome"].append(texts(str(node.outcome)) if node.outcome is not None else None)
            cols["steps"].append(node.steps)
    return _deltas(texts.v, cols)


def pack_rows(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """The packed form of task rows as the store held them (``rows`` gives them back)."""
    texts = _Texts()
    cols: dict[str, list[Any]] = {c: [] for c in COLUMNS}
    for r in rows:
        for c in COLUMNS:
            value = r.get(c)
            if c in TEXT_COLUMNS:
                cols[c].append(texts(value))
            elif c in LIST_COLUMNS:
                cols[c].append(None if value is None else [texts(json.dumps(e)) for e in json.loads(value)])
            else:
                cols[c].append(value)
    return _deltas(texts.v, cols)


def _deltas(v: list[str], cols: dict[str, list[Any]]) -> dict[str, Any]:
    """Node ids and clocks as differences (small numbers, which compress well)."""
    nodes = cols["node"]
    packed: dict[str, Any] = {"v": v, **cols}
    packed["node"] = _diff(nodes)
    packed["parent"] = [None if p is None else n - p for n, p in zip(nodes, cols["parent"], strict=True)]
    packed["start"] = _diff(cols["start"])
    packed["end"] = [None if e is None or s is None else e - s for s, e in zip(cols["start"], cols["end"], strict=True)]
    return packed


def _diff(values: list[Any]) -> list[Any]:
    out: list[Any] = []
    last = 0
    for x in values:
        if x is None:
            out.append(None)
        else:
            out.append(x - last)
            last = x
    return out


def _sums(values: list[Any]) -> list[Any]:
    out: list[Any] = []
    last = 0
    for x in values:
        if x is None:
            out.append(None)
        else:
            last += x
            out.append(last)
    return out


def row_values(packed: dict[str, Any]) -> list[list[Any]]:
    """The rows of a packed tree as lists in ``COLUMNS`` order (the store's ``tasks`` rows)."""
    try:
        v = packed["v"]
        nodes = _sums(packed["node"])
        parents = [None if d is None else n - d for n, d in zip(nodes, packed["parent"], strict=True)]
        starts = _sums(packed["start"])
        ends = [None if d is None or s is None else s + d for s, d in zip(starts, packed["end"], strict=True)]
        columns: list[list[Any]] = []
        for c in COLUMNS:
            if c == "node":
                columns.append(nodes)
            elif c == "parent":
                columns.append(parents)
            elif c == "start":
                columns.append(starts)
            elif c == "end":
                columns.append(ends)
            elif c in TEXT_COLUMNS:
                columns.append([None if i is None else v[i] for i in packed[c]])
            elif c in LIST_COLUMNS:
                columns.append([None if ix is None else "[" + ", ".join(v[i] for i in ix) + "]" for ix in packed[c]])
            else:
                columns.append(packed[c])
        return [list(r) for r in zip(*columns, strict=True)]
    except (KeyError, IndexError, TypeError, ValueError) as e:
        raise PackError(f"a stored task tree cannot be unpacked: {e}") from None


def rows(packed: dict[str, Any]) -> list[dict[str, Any]]:
    """The rows of a packed tree as the ``tasks`` table held them (``run_id`` aside)."""
    return [dict(zip(COLUMNS, r, strict=True)) for r in row_values(packed)]


def handled(packed: dict[str, Any]) -> dict[str, int]:
    """How many failures the tree's handlers took, by type (a handler's first argument)."""
    v = packed["v"]
    out: dict[str, int] = {}
    for kind, values in zip(packed["kind"], packed["arg_values"], strict=True):
        if kind is not None and v[kind] == "handler":
            first = json.loads(v[values[0]]) if values else None
            out[str(first)] = out.get(str(first), 0) + 1
    return out


def handlers(packed: dict[str, Any]) -> dict[str, int]:
    """How many of the tree's nodes are handlers, by the handler's name (what ``tasks.name`` shows)."""
    v = packed["v"]
    out: dict[str, int] = {}
    for kind, name in zip(packed["kind"], packed["name"], strict=True):
        if kind is not None and v[kind] == "handler" and name is not None:
            out[v[name]] = out.get(v[name], 0) + 1
    return out


def node_count(packed: dict[str, Any]) -> int:
    return len(packed["node"])


def document(packed: dict[str, Any], fmt: int = ZLIB) -> bytes:
    """The packed tree as it is compressed (and serves as a dictionary): compact JSON (``ZLIB``), or
    (``TEXTS``) that JSON without the texts, a newline and the texts."""
    if fmt == TEXTS:
        v = packed["v"]
        head = {k: c for k, c in packed.items() if k != "v"}
        head["n"] = [len(t) for t in v]
        return json.dumps(head, separators=(",", ":")).encode() + b"\n" + "".join(v).encode("utf-8", "surrogatepass")
    return json.dumps(packed, separators=(",", ":")).encode()


def compress(packed: dict[str, Any], zdict: bytes | None = None, fmt: int = ZLIB) -> bytes:
    """The packed tree zlib-compressed in format ``fmt`` (``ZLIB`` or ``TEXTS``), against ``zdict``
    when given (the same one must unpack it)."""
    packer = zlib.compressobj(LEVEL, zdict=zdict) if zdict else zlib.compressobj(LEVEL)
    return packer.compress(document(packed, fmt)) + packer.flush()


def _loaded(text: bytes, fmt: int) -> Any:
    """A packed tree from its uncompressed document in format ``fmt``."""
    if fmt == ZLIB:
        return json.loads(text)
    cut = text.index(b"\n")   # JSON escapes every newline of its strings
    packed = json.loads(text[:cut])
    texts = text[cut + 1:].decode("utf-8", "surrogatepass")
    v, at = [], 0
    for n in packed.pop("n"):
        v.append(texts[at:at + n])
        at += n
    if at != len(texts):
        raise ValueError(f"{len(texts) - at} characters of texts are left over")
    packed["v"] = v
    return packed


def json_rows(packed: dict[str, Any]) -> bytes:
    """The rows as a JSON array of arrays in ``COLUMNS`` order (``JSON_ROWS``)."""
    return json.dumps(row_values(packed), separators=(",", ":")).encode()


def unpack_document(data: bytes, fmt: int, zdict: bytes | None = None) -> dict[str, Any]:
    """A stored tree's packed form (what ``pack_tree`` made) from its data in format ``fmt``: the
    columns as they are stored, for readers that take them whole (the columnar export)."""
    try:
        if fmt == JSON_ROWS:
            return pack_rows([dict(zip(COLUMNS, r, strict=True)) for r in unpack(data, fmt, zdict)])
        if fmt not in (ZLIB, TEXTS):
            raise PackError(f"a stored task tree in format {fmt}, which this semplan does not know "
                            f"(written by a newer one?)")
        unpacker = zlib.decompressobj(zdict=zdict) if zdict else zlib.decompressobj()
        loaded = _loaded(unpacker.decompress(bytes(data)) + unpacker.flush(), fmt)
        if not isinstance(loaded, dict):
            raise PackError("a stored task tree is not a packed document")
        return loaded
    except (zlib.error, ValueError, KeyError, TypeError, AttributeError) as e:
        if isinstance(e, PackError):
            raise
        raise PackError(f"a stored task tree cannot be unpacked: {e}") from None


def unpack(data: bytes, fmt: int, zdict: bytes | None = None) -> list[list[Any]]:
    """A stored tree's rows (lists in ``COLUMNS`` order) from its data in format ``fmt``."""
    try:
        if fmt == JSON_ROWS:
            loaded = json.loads(bytes(data))
            if not isinstance(loaded, list):
                raise PackError("a stored task tree is not a list of rows")
            return loaded
        if fmt not in (ZLIB, TEXTS):
            raise PackError(f"a stored task tree in format {fmt}, which this semplan does not know "
                            f"(written by a newer one?)")
        unpacker = zlib.decompressobj(zdict=zdict) if zdict else zlib.decompressobj()
        return row_values(_loaded(unpacker.decompress(bytes(data)) + unpacker.flush(), fmt))
    except (zlib.error, ValueError, KeyError, TypeError, AttributeError) as e:
        if isinstance(e, PackError):
            raise
        raise PackError(f"a stored task tree cannot be unpacked: {e}") from None
