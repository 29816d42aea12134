"""The GUM ontology of semspec keys: concepts and relations with their sub-concept links.

Scope restrictions and antecedent keys match through it (``:thing*`` matches any path). The default
ontology is the project's own data file; ``load_owl`` reads a user's OWL file (subClassOf and
subPropertyOf links) with rdflib.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from semplan.errors import SemplanError
from semplan.inputs import InputError, load_yaml, read_input
from semplan.limits import DEFAULT_LIMITS
from semplan.lisp.types import Keyword

TOP = "thing"


def normalize(name: str) -> str:
    """A key's canonical name: case- and hyphen-insensitive (``Dispositive-Material-Action``)."""
    return re.sub(r"[-_\s]", "", name).lower()


def key(name: str) -> Keyword:
    """The canonical keyword for a GUM name."""
    return Keyword(normalize(name.lstrip(":")))


@dataclass
class Ontology:
    """Names (canonical) with their parents; ``is_sub(a, b)`` is reflexive and transitive."""

    parents: dict[str, tuple[str, ...]] = field(default_factory=dict)
    kinds: dict[str, str] = field(default_factory=dict)

    def add(self, name: str, parents: Iterable[str], kind: str = "concept") -> None:
        name = normalize(name)
        ps = tuple(dict.fromkeys(normalize(p) for p in parents if normalize(p) != name))
        old = self.parents.get(name, ())
        self.parents[name] = tuple(dict.fromkeys(old + ps))
        self.kinds.setdefault(name, kind)
        for p in ps:
            self.parents.setdefault(p, () if p == TOP else (TOP,))
            self.kinds.setdefault(p, kind)
        self._ancestors: dict[str, frozenset[str]] = {}

    def knows(self, name: str | Keyword) -> bool:
        return _name(name) in self.parents

    def ancestors(self, name: str | Keyword) -> frozenset[str]:
        """The name itself, everything above it, and ``thing``."""
        n = _name(name)
        cache = self.__dict__.setdefault("_ancestors", {})
        found = cache.get(n)
        if found is None:
            seen = {n, TOP}
            stack = [n]
            while stack:
                for p in self.parents.get(stack.pop(), ()):
                    if p not in seen:
                        seen.add(p)
                        stack.append(p)
            found = frozenset(seen)
            cache[n] = found
        return found

    def is_sub(self, sub: str | Keyword, sup: str | Keyword) -> bool:
        """True when ``sub`` is ``sup`` or below it; every key is below ``thing``."""
        return _name(sup) in self.ancestors(sub)


def _name(name: str | Keyword) -> str:
    return name.name if isinstance(name, Keyword) else normalize(name)


def from_yaml(text: str, source: str = "<ontology>") -> Ontology:
    """Read the ``concepts:`` / ``relations:`` / ``program:`` sections of an ontology YAML file."""
    data = load_yaml(text, source) or {}   # libyaml's parser, within the YAML bounds
    if not isinstance(data, dict):
        raise ValueError(f"{source}: expected sections concepts/relations/program")
    onto = Ontology()
    onto.add(TOP, [])
    for section, kind in (("concepts", "concept"), ("relations", "relation"), ("program", "program")):
        entries = data.get(section) or {}
        if not isinstance(entries, dict):
            raise ValueError(f"{source}: {section}: expected a mapping of name: [parents]")
        for name, parents in entries.items():
            if not isinstance(parents, list):
                raise ValueError(f"{source}: {section}.{name}: expected a list of parents")
            onto.add(str(name), [str(p) for p in parents] or ([] if normalize(str(name)) == TOP else [TOP]), kind)
    return onto


def default_ontology() -> Ontology:
    """The GUM / GUM-Space subset shipped with semplan."""
    text = (resources.files("semplan") / "data" / "ontology" / "gum.yaml").read_text(encoding="utf-8")
    return from_yaml(text, "gum.yaml")


def _line_column(text: str, at: int) -> tuple[int, int]:
    return text.count("\n", 0, at) + 1, at - (text.rfind("\n", 0, at) + 1) + 1


def _check_contexts(text: str, path: str) -> None:
    """A JSON-LD file whose ``@context`` (or ``@import``) names a document — a URL or a file — is refused
    before rdflib sees it: rdflib would fetch it (and wait while a server does not answer)."""
    try:
        data = json.loads(text)
    except ValueError as e:
        raise OntologyError(f"{path}: not valid JSON-LD: {e}") from None
    stack: list[Any] = [data]
    while stack:
        node = stack.pop()
        if isinstance(node, dict):
            for k, v in node.items():
                if k in ("@context", "@import"):
                    for ref in v if isinstance(v, list) else [v]:
                        if isinstance(ref, str):
                            line, column = _line_column(text, max(0, text.find(json.dumps(ref)[1:-1])))
                            raise OntologyError(f"{path}:{line}:{column}: the JSON-LD {k} {ref!r} names a document "
                                                f"to fetch; semplan fetches nothing: write the context inline")
                stack.append(v)
        elif isinstance(node, list):
            stack.extend(node)


class OntologyError(SemplanError, ValueError):
    """An OWL file semplan will not read (too large, not UTF-8, declaring XML entities)."""


def load_owl(path: str | Path, base: Ontology | None = None, max_bytes: int = DEFAULT_LIMITS.file_bytes) -> Ontology:
    """Add the classes and properties of an OWL file (rdfs:subClassOf, rdfs:subPropertyOf) to ``base``.

    The file is read here, within ``max_bytes``; XML entity declarations are refused (they can expand
    without bound or pull in other files), and nothing is fetched from the network."""
    import rdflib  # noqa: PLC0415 - rdflib is slow to load: only for --ontology files
    from rdflib.namespace import OWL, RDF, RDFS  # noqa: PLC0415 - as above

    try:
        text = read_input(path, max_bytes)
    except InputError as e:
        raise OntologyError(str(e)) from None
    entity = re.search(r"<!ENTITY|<!DOCTYPE[^>\[]*\b(SYSTEM|PUBLIC)\b", text, re.IGNORECASE)
    if entity is not None:
        line, column = _line_column(text, entity.start())
        raise OntologyError(f"{path}:{line}:{column}: XML entity declarations and external DTDs are not allowed "
                            f"in an OWL file (write the names out)")
    suffix = Path(path).suffix.lower()
    fmt = {".ttl": "turtle", ".n3": "n3", ".nt": "nt", ".jsonld": "json-ld", ".json": "json-ld"}.get(suffix, "xml")
    if fmt == "json-ld":
        _check_contexts(text, str(path))
    graph = rdflib.Graph()
    graph.parse(data=text, format=fmt, publicID=Path(path).resolve().as_uri())
    onto = Ontology(dict(base.parents), dict(base.kinds)) if base is not None else Ontology()
    onto.add(TOP, [])

    def local(node: rdflib.term.Node) -> str | None:
        if not isinstance(node, rdflib.URIRef):
            return None
        text = str(node)
        return re.split(r"[#/]", text)[-1] or None

    for cls in set(graph.subjects(RDF.type, OWL.Class)) | set(graph.subjects(RDFS.subClassOf, None)):
        name = local(cls)
        if name:
            parents = [p for p in (local(o) for o in graph.objects(cls, RDFS.subClassOf)) if p]
            onto.add(name, parents or [TOP], "concept")
    props = set(graph.subjects(RDF.type, OWL.ObjectProperty)) | set(graph.subjects(RDFS.subPropertyOf, None))
    for prop in props:
        name = local(prop)
        if name:
            parents = [p for p in (local(o) for o in graph.objects(prop, RDFS.subPropertyOf)) if p]
            onto.add(name, parents or [TOP], "relation")
    return onto
