"""The tasks of many runs as columns, straight from their packed trees: what the Parquet export
writes without making a row (a dict) per node.

A batch of runs' trees becomes one column per ``tasks`` column. Numbers stay lists of numbers; a text
column and a JSON column (arguments, failure arguments) become the batch's distinct values and, for
each row, the index of its value (``Interned``): each distinct text is decoded from JSON once and
converted to Arrow once, and the rows are taken from it by index. The values are the ones
``TraceStore.iter_tasks`` and ``export.iter_records`` give row by row, in the same order (runs by
id, nodes by id), so the file is the same.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator
from typing import Any

import numpy as np

from semplan.traces import packing

NUMBER_COLUMNS = ("node", "parent", "start", "end", "steps")
JSON_TEXT_COLUMNS = ("failure_args",)   # text columns whose texts are JSON, exported as the data they hold


class Values:
    """A column as the list of its values (one per row)."""

    def __init__(self, values: list[Any]) -> None:
        self.values = values

    def __len__(self) -> int:
        return len(self.values)

    def array(self, pa: Any, type: Any = None) -> Any:
        """``pa.array`` of the values (of ``type`` when given); Arrow's errors are raised."""
        return pa.array(self.values) if type is None else pa.array(self.values, type=type)

    def distinct(self) -> Iterable[Any]:
        """The values (each at least once), for questions about all of them."""
        return self.values

    def each(self, make: Callable[[Any], Any], text: Callable[[str], Any] | None = None) -> list[Any]:
        """``make`` of every row's value (the text export's cells and JSON fragments; ``text``: see
        ``Interned.each``)."""
        return [make(v) for v in self.values]

    def json_texts(self, pa: Any) -> Any:
        """The values as JSON text (null stays null), a value many rows share written once."""
        texts: dict[int, str] = {}   # all are alive here: ids are not reused
        return pa.array([None if v is None else texts.get(id(v)) or texts.setdefault(id(v), json.dumps(v))
                         for v in self.values], type=pa.string())


class Interned(Values):
    """A column as its distinct non-null values and each row's index into them (null: a null row).
    Arrow infers a type from the set of values it sees, so the distinct values give the type all
    rows would, and converting them once and taking the rows by index gives the same array.
    ``decode`` makes a value of each stored form when the values are first asked for; ``text`` gives
    a stored form's JSON text, which is the value's: a list column's row is ``[`` its elements' texts
    ``]``, each written by ``json.dumps`` when the tree was packed, so ``json.dumps`` of the decoded
    row gives the same text (a tree damaged so that an element is not JSON would be written as its
    text where the row-by-row export quotes it)."""

    def __init__(self, stored: list[Any], index: np.ndarray, decode: Callable[[Any], Any] | None = None,
                 text: Callable[[Any], str] | None = None) -> None:
        super().__init__(stored)
        self.index = index   # int64, -1 for null
        self._decode, self._text, self._decoded = decode, text, decode is None

    def __len__(self) -> int:
        return len(self.index)

    def _values(self) -> list[Any]:
        if not self._decoded:
            self.values = [self._decode(v) for v in self.values]   # type: ignore[misc]  # set with _decoded
            self._decoded = True
        return self.values

    def _take(self, pa: Any, array: Any) -> Any:
        return array.take(pa.array(self.index, mask=self.index < 0))

    def distinct(self) -> Iterable[Any]:
        return self._values()

    def array(self, pa: Any, type: Any = None) -> Any:
        values = self._values()
        if not values:
            return pa.nulls(len(self.index), type=type or pa.null())
        return self._take(pa, pa.array(values) if type is None else pa.array(values, type=type))

    def each(self, make: Callable[[Any], Any], text: Callable[[str], Any] | None = None) -> list[Any]:
        """``make`` of every row's value, made once for each distinct value (a null row: ``make(None)``);
        ``text``, when given and the values are not decoded, is made of the stored form's JSON text
        instead (what ``make`` gives of a list is made of the list's JSON text)."""
        if text is not None and self._text is not None and not self._decoded:
            made = [text(self._text(v)) for v in self.values]
        else:
            made = [make(v) for v in self._values()]
        made.append(make(None))   # index -1
        return [made[i] for i in self.index.tolist()]

    def json_texts(self, pa: Any) -> Any:
        if self._text is not None and not self._decoded:
            texts = [self._text(v) for v in self.values]
        else:
            texts = [json.dumps(v) for v in self._values()]
        return self._take(pa, pa.array(texts, type=pa.string()))


class _Decoded:
    """JSON texts decoded once (bounded: cleared when full); a text that is not JSON is itself, as
    the row-by-row export keeps it."""

    def __init__(self, size: int = 50_000) -> None:
        self.size = size
        self.found: dict[str, Any] = {}

    def strict(self, text: str) -> Any:
        """``text`` decoded (a ``ValueError`` when it is not JSON)."""
        try:
            return self.found[text]
        except KeyError:
            pass
        if len(self.found) >= self.size:
            self.found.clear()
        if _plain_string(text):
            value = self.found[text] = text[1:-1]
        else:
            value = self.found[text] = json.loads(text)
        return value

    def __call__(self, text: str) -> Any:
        try:
            return self.strict(text)
        except ValueError:
            return text

    def row(self, texts: list[str]) -> Any:
        """A list column's row: ``[`` its element texts ``]`` decoded (each element is one JSON text;
        when one is not, the row's whole text is decoded as the row-by-row export does)."""
        try:
            return [self.strict(t) for t in texts]
        except ValueError:
            return self("[" + ", ".join(texts) + "]")


def _plain_string(text: str) -> bool:
    """Is ``text`` a JSON string with nothing escaped in it (printable ASCII between its quotes, none
    of them a quote or a backslash)? Then it says what it holds between its quotes."""
    return (len(text) >= 2 and text[0] == '"' and text[-1] == '"' and text.isascii() and text.isprintable()
            and '"' not in text[1:-1] and "\\" not in text)


class _Batch:
    """The columns of a batch of runs' task rows, as they are gathered run by run."""

    def __init__(self) -> None:
        self.texts: dict[str, int] = {}                        # the batch's texts, by id
        self.numbers: dict[str, list[Any]] = {c: [] for c in ("run_id", *NUMBER_COLUMNS)}
        self.ids: dict[str, list[int]] = {c: [] for c in packing.TEXT_COLUMNS}   # a text id, or -1
        self.rows: dict[str, list[int]] = {c: [] for c in packing.LIST_COLUMNS}  # a row key's id, or -1
        self.keys: dict[str, dict[tuple[int, ...], int]] = {c: {} for c in packing.LIST_COLUMNS}
        self.count = 0

    def add(self, run_id: int, packed: dict[str, Any]) -> None:
        """One run's tree, its nodes in id order."""
        try:
            texts = self.texts
            ids = [texts.setdefault(t, len(texts)) for t in packed["v"]]
            nodes = packing._sums(packed["node"])
            columns = {"node": nodes,
                       "parent": [None if d is None else n - d for n, d in zip(nodes, packed["parent"], strict=True)],
                       "start": packing._sums(packed["start"]), "steps": list(packed["steps"])}
            columns["end"] = [None if d is None or s is None else s + d
                              for s, d in zip(columns["start"], packed["end"], strict=True)]
            count = len(nodes)
            order = None if nodes == sorted(nodes) else \
                sorted(range(count), key=nodes.__getitem__)   # stable, as iter_tasks sorts
            for c in NUMBER_COLUMNS:
                values = columns[c]
                if len(values) != count:
                    raise ValueError(f"column {c} has {len(values)} rows, not {count}")
                self.numbers[c].extend(values if order is None else [values[i] for i in order])
            self.numbers["run_id"].extend([run_id] * count)
            for c in packing.TEXT_COLUMNS:
                found = [-1 if i is None else ids[i] for i in packed[c]]
                if len(found) != count:
                    raise ValueError(f"column {c} has {len(found)} rows, not {count}")
                self.ids[c].extend(found if order is None else [found[i] for i in order])
            for c in packing.LIST_COLUMNS:
                keys = self.keys[c]
                local: dict[tuple[int, ...], int] = {}
                found = []
                for ix in packed[c]:
                    if ix is None:
                        found.append(-1)
                        continue
                    mine = tuple(ix)
                    at = local.get(mine)
                    if at is None:
                        at = local[mine] = keys.setdefault(tuple(ids[i] for i in mine), len(keys))
                    found.append(at)
                if len(found) != count:
                    raise ValueError(f"column {c} has {len(found)} rows, not {count}")
                self.rows[c].extend(found if order is None else [found[i] for i in order])
            self.count += count
        except (KeyError, IndexError, TypeError, ValueError) as e:
            raise packing.PackError(f"a stored task tree cannot be unpacked: {e}") from None

    def columns(self, decoded: _Decoded) -> tuple[list[str], list[Values]]:
        """The batch's columns in the order of the ``tasks`` rows (``run_id`` first)."""
        texts = list(self.texts)
        made: dict[str, Values] = {c: Values(v) for c, v in self.numbers.items()}
        for c, found in self.ids.items():
            index = np.asarray(found, dtype=np.int64)
            used, inverse = np.unique(index, return_inverse=True)
            if len(used) and used[0] < 0:   # -1, the nulls, sorts first
                used, inverse = used[1:], inverse - 1
            values = [texts[i] for i in used.tolist()]
            index = inverse.astype(np.int64).reshape(-1)
            made[c] = Interned(values, index, decoded) if c in JSON_TEXT_COLUMNS else Interned(values, index)
        for c, found in self.rows.items():
            rows = [[texts[i] for i in key] for key in self.keys[c]]
            made[c] = Interned(rows, np.asarray(found, dtype=np.int64), decoded.row, _list_text)
        names = ["run_id", *packing.COLUMNS]
        return names, [made[c] for c in names]


def _list_text(texts: list[str]) -> str:
    return "[" + ", ".join(texts) + "]"


def task_batches(documents: Iterable[tuple[int, dict[str, Any]]], size: int) -> Iterator[tuple[list[str], list[Values]]]:
    """The columns of runs' task rows (``documents``: run id and packed tree, in run order), a batch
    of whole runs at a time, each batch at least ``size`` rows but the last."""
    decoded = _Decoded()
    batch = _Batch()
    for run_id, packed in documents:
        batch.add(run_id, packed)
        if batch.count >= size:
            yield batch.columns(decoded)
            batch = _Batch()
    if batch.count:
        yield batch.columns(decoded)
