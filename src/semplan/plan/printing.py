"""How plan code prints: the plan language's forms with bodies (sequencing, concurrency, failure
handling, retries) added to the lisp layer's layout."""

from __future__ import annotations

from types import MappingProxyType

from semplan.lisp.printer import LISP_LAYOUT, BodyForm, Layout

PLAN_LAYOUT: Layout = MappingProxyType({
    **LISP_LAYOUT,
    "seq": BodyForm(0), "par": BodyForm(0), "pursue": BodyForm(0), "try-in-order": BodyForm(0),
    "try-all": BodyForm(0), "with-failure-handling": BodyForm(1, clauses=True),
    "with-retry-counters": BodyForm(1), "do-retry": BodyForm(1),
})
