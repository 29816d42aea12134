"""The trace store: runs, task trees and events in a database (SQLAlchemy), and questions about them."""

from semplan.traces.store import DEFAULT_URL, TraceStore, task_rows

__all__ = ["DEFAULT_URL", "TraceStore", "task_rows"]
