"""Streaming export: Parquet written a batch at a time has the columns a whole-table conversion gives,
CSV and JSON lines are streamed, progress is told, and a failed export leaves no file behind."""

import json
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from semplan.traces import export

values = st.one_of(st.none(), st.integers(-5, 5), st.floats(-3, 3, allow_nan=False), st.booleans(),
                   st.text(max_size=3), st.lists(st.text(max_size=2), max_size=2),
                   st.lists(st.integers(0, 3), max_size=2), st.dictionaries(st.text(max_size=2), st.integers(), max_size=1))


def whole_table(records: list[dict]) -> pa.Table:
    """The columns as converting each one at once gives them (how export wrote Parquet before it streamed)."""
    columns = list(records[0])
    arrays = {}
    for c in columns:
        column = [r[c] for r in records]
        try:
            arrays[c] = pa.array(column)
        except (pa.ArrowInvalid, pa.ArrowTypeError, OverflowError):
            arrays[c] = pa.array([None if v is None else json.dumps(v) for v in column], type=pa.string())
        if pa.types.is_struct(arrays[c].type):
            arrays[c] = pa.array([None if v is None else json.dumps(v) for v in column], type=pa.string())
    return pa.table(arrays)


@settings(max_examples=80, deadline=None)
@given(cells=st.lists(st.tuples(st.sampled_from([0, 1, 2]), values), min_size=1, max_size=14),
       batch=st.integers(1, 4))
def test_batched_parquet_has_the_whole_tables_columns(cells, batch, tmp_path_factory):
    records = [{"a": v, "b": k, "c": v if k else None} for k, v in cells]
    path = tmp_path_factory.mktemp("pq") / "t.parquet"
    old = export.BATCH
    export.BATCH = batch
    try:
        assert export.write_export(records, "parquet", path) == len(records)
    finally:
        export.BATCH = old
    assert pq.read_table(path).equals(whole_table(records))


def test_text_exports_stream_and_tell_their_progress(tmp_path):
    def rows():
        for i in range(2500):
            yield {"i": i, "args": ["x", str(i)], "none": None}
    seen = []
    target = tmp_path / "r.jsonl"
    assert export.write_export(rows(), "jsonl", target, seen.append) == 2500
    assert seen == [1000, 2000, 2500] and len(target.read_text().splitlines()) == 2500
    seen.clear()
    assert export.write_export(rows, "csv", tmp_path / "r.csv", seen.append) == 2500
    lines = (tmp_path / "r.csv").read_text().splitlines()
    assert lines[0] == "i,args,none" and lines[2] == '1,"[""x"", ""1""]",' and seen[-1] == 2500


def test_a_failed_export_leaves_no_file(tmp_path):
    target = tmp_path / "t.parquet"
    target.write_text("the old file")

    def broken():
        yield {"a": 1}
        raise OSError("the disk went away")
    for fmt, out in (("parquet", target), ("csv", target)):
        with pytest.raises(OSError, match="disk went away"):
            export.write_export(broken, fmt, out)
        assert target.read_text() == "the old file"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.parquet"]   # no temporary file is left


def test_an_empty_export_is_written(tmp_path):
    assert export.write_export([], "parquet", tmp_path / "e.parquet") == 0
    assert pq.read_table(tmp_path / "e.parquet").num_rows == 0
    assert export.write_export([], "csv", Path(tmp_path / "e.csv")) == 0
