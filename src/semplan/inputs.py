"""Reading a user's files within bounds: at most so many bytes, UTF-8 (a byte-order mark dropped),
and YAML whose aliases cannot expand into more than so many nodes or refer to themselves.

Every problem is an ``InputError`` naming the file, and the line and column where they are known.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

try:
    from yaml.cyaml import CParser
except ImportError:   # PyYAML built without libyaml: its own parser is used
    CParser = object

from semplan.errors import SemplanError
from semplan.limits import DEFAULT_LIMITS


class InputError(SemplanError, ValueError):
    """A file that cannot be read as asked, located at ``file[:line:column]``."""

    def __init__(self, message: str, file: str = "", line: int = 0, column: int = 0) -> None:
        self.message, self.file, self.line, self.column = message, file, line, column
        where = ":".join(str(x) for x in (file, line, column) if x) if line else file
        super().__init__(f"{where}: {message}" if where else message)

    def describe(self) -> str:
        return str(self)


def read_input(path: str | Path, max_bytes: int = DEFAULT_LIMITS.file_bytes) -> str:
    """The text of the file at ``path``: unreadable, larger than ``max_bytes`` or not UTF-8 is an
    ``InputError``."""
    path = Path(path)
    try:
        with path.open("rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as e:
        raise InputError(f"cannot read: {e.strerror or e}", str(path)) from None
    if len(data) > max_bytes:
        raise InputError(f"larger than {max_bytes} bytes (--limit file_bytes=N raises it)", str(path))
    return decode(data, str(path))


def decode(data: bytes, name: str) -> str:
    """UTF-8 text (a byte-order mark dropped); an ``InputError`` at ``name:line:column`` otherwise."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        before = data[:e.start]
        line = before.count(b"\n") + 1
        column = len(before) - (before.rfind(b"\n") + 1) + 1
        raise InputError(f"not UTF-8 text (byte 0x{data[e.start]:02x}); save the file as UTF-8",
                         name, line, column) from None


def compose_yaml(text: str, source: str, max_nodes: int = DEFAULT_LIMITS.yaml_nodes) -> yaml.Node | None:
    """The YAML node graph of ``text``; invalid YAML, an alias inside its own anchor, or more than
    ``max_nodes`` nodes once aliases are expanded is an ``InputError``."""
    try:
        yaml.reader.Reader(text)   # checks the characters (and says where the first bad one is)
    except yaml.reader.ReaderError as e:
        before = text[:e.position]
        char = f"U+{e.character:04X}" if isinstance(e.character, int) else repr(e.character)
        raise InputError(f"not valid YAML: the control character {char} is not allowed", source,
                         before.count("\n") + 1, e.position - (before.rfind("\n") + 1) + 1) from None
    loader = _CountingLoader(text, source, max_nodes)
    try:
        root = loader.get_single_node()
    except RecursionError:
        raise InputError("nested too deeply to read", source) from None
    except yaml.YAMLError as e:
        raise _yaml_error(e, source, "not valid YAML: ") from None
    finally:
        loader.dispose()
    if root is not None:
        _check_expansion(root, source, max_nodes)
    return root


def load_yaml(text: str, source: str, max_nodes: int = DEFAULT_LIMITS.yaml_nodes) -> Any:
    """``yaml.safe_load`` within the bounds of ``compose_yaml``."""
    root = compose_yaml(text, source, max_nodes)
    if root is None:
        return None
    loader = yaml.SafeLoader("")
    try:
        return loader.construct_document(root)
    except yaml.YAMLError as e:
        raise _yaml_error(e, source, "") from None
    finally:
        loader.dispose()


class _FastLoader(yaml.composer.Composer, CParser, yaml.constructor.SafeConstructor,  # type: ignore[misc]
                  yaml.resolver.Resolver):
    """libyaml's parser (several times faster than PyYAML's: a scene and a lexicon are read by most
    commands) under PyYAML's own composer, so that nodes can be counted as they are composed."""

    def __init__(self, text: str) -> None:
        CParser.__init__(self, text)
        yaml.composer.Composer.__init__(self)
        yaml.constructor.SafeConstructor.__init__(self)
        yaml.resolver.Resolver.__init__(self)


class _CountingLoader(_FastLoader if yaml.__with_libyaml__ else yaml.SafeLoader):  # type: ignore[misc]
    """A safe loader that stops composing after ``max_nodes`` nodes (before the rest is even parsed)."""

    def __init__(self, text: str, source: str, max_nodes: int) -> None:
        super().__init__(text)
        self.source, self.max_nodes, self.nodes = source, max_nodes, 0

    def compose_node(self, parent: yaml.Node | None, index: object) -> yaml.Node | None:
        self.nodes += 1
        if self.nodes > self.max_nodes:
            mark = self.peek_event().start_mark
            raise InputError(f"more than {self.max_nodes} values (--limit yaml_nodes=N raises it)", self.source,
                             mark.line + 1, mark.column + 1)
        return super().compose_node(parent, index)  # type: ignore[no-any-return]


def _yaml_error(e: yaml.YAMLError, source: str, prefix: str) -> InputError:
    mark = getattr(e, "problem_mark", None)
    message = f"{prefix}{getattr(e, 'problem', None) or e}"
    return InputError(message, source, mark.line + 1, mark.column + 1) if mark else InputError(message, source)


def _at(node: yaml.Node, source: str, message: str) -> InputError:
    return InputError(message, source, node.start_mark.line + 1, node.start_mark.column + 1)


def _check_expansion(root: yaml.Node, source: str, max_nodes: int) -> None:
    """Count the nodes the graph expands to (each shared node once per use), without expanding it."""
    sizes: dict[int, int] = {}
    active: set[int] = set()
    # an explicit stack: (node, children done?) so a deep file cannot exhaust Python's stack
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        children = _children(node)
        if done:
            active.discard(key)
            total = 1 + sum(sizes[id(c)] for c in children)
            if total > max_nodes:
                raise _at(node, source, f"this value expands to more than {max_nodes} values through its aliases "
                                        f"(--limit yaml_nodes=N raises it)")
            sizes[key] = total
            continue
        if key in sizes:
            continue
        if key in active:
            raise _at(node, source, "an alias refers to the value that contains it (a recursive YAML alias)")
        active.add(key)
        stack.append((node, True))
        for child in children:
            if id(child) in active:
                raise _at(child, source, "an alias refers to the value that contains it (a recursive YAML alias)")
            if id(child) not in sizes:
                stack.append((child, False))


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []
