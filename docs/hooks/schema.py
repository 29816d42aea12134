"""MkDocs hook: the trace store's schema, generated from its SQLAlchemy tables.

The store's page holds a marker where the tables go; this hook replaces it with one table per
database table, read from ``semplan.traces.store.metadata`` when the site is built, so the page
cannot list a column the code does not have (``tests/test_docs.py`` checks the page keeps the marker).
"""

from __future__ import annotations

from typing import Any

from sqlalchemy import Column, MetaData, Table, UniqueConstraint

from semplan.traces.store import metadata as store_metadata

MARKER = "<!-- store-schema -->"


def column_notes(column: Column[Any]) -> str:
    """What the schema says about a column beside its type: key, reference, uniqueness, index."""
    notes = []
    if column.primary_key:
        notes.append("primary key")
    notes += [f"references `{fk.target_fullname}`" for fk in sorted(column.foreign_keys, key=str)]
    if column.unique:
        notes.append("unique")
    if column.index:
        notes.append("indexed")
    if not column.nullable and not column.primary_key:
        notes.append("not null")
    return ", ".join(notes)


def table_markdown(table: Table) -> str:
    """One table's columns, in the order the code declares them, as a Markdown table."""
    lines = [f"### `{table.name}`", "", "| column | type | notes |", "|---|---|---|"]
    lines += [f"| `{c.name}` | {c.type} | {column_notes(c)} |" for c in table.columns]
    for constraint in sorted(table.constraints, key=lambda c: str(c.name)):
        if isinstance(constraint, UniqueConstraint) and len(constraint.columns) > 1:
            names = ", ".join(f"`{c.name}`" for c in constraint.columns)
            lines += ["", f"One row per ({names}): the constraint `{constraint.name}`."]
    return "\n".join(lines)


def schema_markdown(metadata: MetaData = store_metadata) -> str:
    """Every table of the store, parents before the tables that reference them."""
    return "\n\n".join(table_markdown(t) for t in metadata.sorted_tables)


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    """MkDocs calls this for every page: the marker becomes the generated schema."""
    return markdown.replace(MARKER, schema_markdown()) if MARKER in markdown else markdown
