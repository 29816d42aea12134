"""Every example in the README and docs/ runs and prints what the page says it prints.

How a page's examples are read:

- A fenced ```console block holds commands and what they print. A line starting with ``$ `` is a
  command; a command line ending in ``\\`` goes on on the next line. The lines after a command, up to
  the next command or the end of the block, are what it prints: standard output and standard error
  together, as a terminal shows them.
- A line that is exactly ``...`` stands for any number of lines (none too): that is how a page leaves
  out what it does not need to show (a long listing, a progress bar's speed). Inside a line, ``...``
  stands for any text on that line (an exploration's id, new with every run). Blanks at the ends of
  lines and blank lines at the end of an output are ignored.
- The commands run through bash with the installed ``semplan`` first on ``PATH``, in a scratch
  directory that holds the repository's ``examples/`` (as ``./examples``), with a terminal 120 columns
  wide. A page's commands run in order in one scratch directory, so a page may ask about the
  exploration an earlier command of the page stored. A command may exit non-zero (a refusal exits 2,
  a failed plan 1), but one that crashes (exit 3, or a traceback) fails the test whatever it printed.
- A ```python block of ``>>>`` lines is a doctest, run in the page's scratch directory.

To see what a page's commands print now (to update an example after a change):
``.venv/bin/python tests/test_docs.py docs/experiments.md``.
"""

from __future__ import annotations

import ast
import dataclasses
import doctest
import importlib.util
import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
PAGES = [ROOT / "README.md", *sorted(DOCS.glob("*.md"))]
ELISION = "..."
COMMAND_SECONDS = 120   # no example may take long; this only stops one that hangs


@dataclass(frozen=True)
class Example:
    """One command of a console block and what the page says it prints."""

    line: int          # where the command is written (1-based)
    command: str
    expected: tuple[str, ...]


def fenced_blocks(text: str, language: str) -> list[tuple[int, list[str]]]:
    """(line of the first content line, its lines) of every fenced block of ``language``."""
    blocks: list[tuple[int, list[str]]] = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].strip() == f"```{language}":
            start = i + 1
            end = start
            while end < len(lines) and lines[end].strip() != "```":
                end += 1
            blocks.append((start + 1, lines[start:end]))
            i = end
        i += 1
    return blocks


def block_examples(first: int, lines: list[str]) -> list[Example]:
    """The commands of one console block (its first line is line ``first`` of the page)."""
    examples: list[Example] = []
    i = 0
    while i < len(lines):
        if not lines[i].startswith("$ "):
            raise AssertionError(f"line {first + i}: a console block starts with a '$ ' command")
        at, command = first + i, [lines[i][2:]]
        while command[-1].endswith("\\") and i + 1 < len(lines):
            i += 1
            command.append(lines[i])
        i += 1
        output = []
        while i < len(lines) and not lines[i].startswith("$ "):
            output.append(lines[i])
            i += 1
        examples.append(Example(at, "\n".join(command), tuple(output)))
    return examples


def console_examples(text: str) -> list[Example]:
    """The commands of every console block, in page order."""
    return [example for first, lines in fenced_blocks(text, "console") for example in block_examples(first, lines)]


def matches(expected: tuple[str, ...], actual: str) -> bool:
    """Whether ``actual`` is what ``expected`` shows: an ``...`` line stands for any lines, an ``...``
    inside a line for any text on it."""
    def lines(text_lines: list[str]) -> list[str]:
        out = [line.rstrip() for line in text_lines]
        while out and not out[-1]:
            out.pop()
        return out

    pattern = "".join(r"(?:[^\n]*\n)*?" if line == ELISION
                      else r"[^\n]*?".join(re.escape(part) for part in line.split(ELISION)) + r"\n"
                      for line in lines(list(expected)))
    return re.fullmatch(pattern, "".join(line + "\n" for line in lines(actual.split("\n")))) is not None


def scratch_directory(tmp: Path) -> Path:
    """A directory to run a page's commands in, with the shipped examples beside them."""
    (tmp / "examples").symlink_to(ROOT / "examples", target_is_directory=True)
    return tmp


def environment() -> dict[str, str]:
    """The environment the commands see: the installed CLI first, a fixed terminal width, no colours."""
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env["COLUMNS"] = "120"
    env["PYTHONUNBUFFERED"] = "1"   # standard output and error interleaved as a terminal shows them
    env["NO_COLOR"] = "1"
    env.pop("FORCE_COLOR", None)
    return env


def run_command(command: str, cwd: Path) -> tuple[int, str]:
    """Run one command as a user would type it; its exit status and what it printed."""
    done = subprocess.run(["bash", "-c", command], cwd=cwd, env=environment(), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, text=True,
                          timeout=COMMAND_SECONDS)
    return done.returncode, done.stdout


def page_id(page: Path) -> str:
    return str(page.relative_to(ROOT))


@pytest.mark.parametrize("page", [p for p in PAGES if console_examples(p.read_text(encoding="utf-8"))],
                         ids=page_id)
def test_console_examples_print_what_the_page_shows(page, tmp_path):
    cwd = scratch_directory(tmp_path)
    wrong = []
    for example in console_examples(page.read_text(encoding="utf-8")):
        status, out = run_command(example.command, cwd)
        if "Traceback" in out or status == 3:
            wrong.append(f"{page_id(page)}:{example.line}: $ {example.command}\ncrashed:\n{out}")
        elif not matches(example.expected, out):
            wrong.append(f"{page_id(page)}:{example.line}: $ {example.command}\nthe page shows:\n"
                         + "\n".join(example.expected) + f"\nit prints (exit {status}):\n{out}")
    assert not wrong, "\n\n".join(wrong)


@pytest.mark.parametrize("page", [p for p in PAGES if ">>>" in p.read_text(encoding="utf-8")], ids=page_id)
def test_python_examples_run_as_doctests(page, tmp_path, monkeypatch):
    monkeypatch.chdir(scratch_directory(tmp_path))
    parser, globs = doctest.DocTestParser(), {"__name__": "__docs__"}
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for first, lines in fenced_blocks(page.read_text(encoding="utf-8"), "python"):
        test = parser.get_doctest("\n".join(lines), globs, page_id(page), str(page), first - 1)
        runner.run(test)
    assert runner.tries > 0 and runner.failures == 0, \
        f"{runner.failures} of {runner.tries} Python example(s) of {page_id(page)} failed (above)"


# -- the rules of the examples themselves ----------------------------------------------------------

def test_the_matcher_reads_elisions():
    assert matches(("a", "...", "d"), "a\nb\nc\nd\n")
    assert matches(("a", "...", "b"), "a\nb")
    assert matches(("a   ", ""), "a\n\n\n")
    assert not matches(("a", "d"), "a\nb\nd")
    assert not matches(("a", "...", "d"), "a\nb\nc")
    assert not matches(("a.b",), "axb")
    assert matches(("id (...): x",), "id (12c8aa6c1359): x")
    assert not matches(("id (...): x",), "id (1)\n: x")


def test_console_blocks_are_read_command_by_command():
    text = "```console\n$ semplan a \\\n  --b\nout 1\n...\n$ semplan c\n```\n"
    assert console_examples(text) == [Example(2, "semplan a \\\n  --b", ("out 1", "...")),
                                      Example(6, "semplan c", ())]


def test_every_file_an_example_names_is_shipped():
    missing = []
    for page in PAGES:
        for example in console_examples(page.read_text(encoding="utf-8")):
            for name in re.findall(r"examples/[\w./-]+", example.command):
                if not (ROOT / name).exists():
                    missing.append(f"{page_id(page)}:{example.line}: {name}")
    assert not missing, missing


# -- what the pages say about the code ------------------------------------------------------------

def test_the_readme_is_short():
    assert len((ROOT / "README.md").read_text(encoding="utf-8").splitlines()) <= 250


def test_the_readme_links_to_files_that_exist():
    """MkDocs checks the links between the site's pages; the README is outside the site."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    targets = [t for t in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text) if "://" not in t]
    assert targets and [t for t in targets if not (ROOT / t).exists()] == []


def test_every_page_is_in_the_site_navigation():
    nav = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    assert [p.name for p in sorted(DOCS.glob("*.md")) if p.name not in nav] == []


def _schema_hook():
    spec = importlib.util.spec_from_file_location("docs_schema_hook", DOCS / "hooks" / "schema.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_store_page_is_generated_from_the_tables():
    from semplan.traces.store import metadata

    hook = _schema_hook()
    page = (DOCS / "store.md").read_text(encoding="utf-8")
    assert hook.MARKER in page
    built = hook.on_page_markdown(page, None, None, None)
    for table in metadata.sorted_tables:
        for column in table.columns:
            assert f"| `{column.name}` | {column.type} |" in built, f"{table.name}.{column.name}"


def test_columns_the_pages_name_exist():
    from semplan.traces.store import metadata

    columns = {f"{t.name}.{c.name}" for t in metadata.sorted_tables for c in t.columns}
    wrong = []
    for page in PAGES:
        for table, column in re.findall(r"`(runs|tasks|events|explorations)\.(\w+)`",
                                        page.read_text(encoding="utf-8")):
            if f"{table}.{column}" not in columns:
                wrong.append(f"{page_id(page)}: {table}.{column}")
    assert not wrong, wrong


def test_the_architecture_page_lists_the_layers_in_order():
    """The layer diagram is the order ``tests/test_layers.py`` enforces, highest first."""
    tree = ast.parse((ROOT / "tests" / "test_layers.py").read_text(encoding="utf-8"))
    layers = next(ast.literal_eval(node.value) for node in tree.body
                  if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "LAYERS")
    page = (DOCS / "architecture.md").read_text(encoding="utf-8")
    diagram = next(lines for _, lines in fenced_blocks(page, "text") if lines[0].startswith("layers"))
    shown = [set(re.split(r"\s{2,}", line.removeprefix("│ "))[0].split(", ")) for line in diagram[1:]]
    assert shown == [set(layer) - {"__init__", "__main__"} for layer in reversed(layers)]


def test_the_limits_table_gives_the_defaults_of_the_code():
    from semplan.limits import Limits

    page = (DOCS / "plan-language.md").read_text(encoding="utf-8")
    rows = dict(re.findall(r"^\| `(\w+)` \| ([\d.]+) \|", page, flags=re.MULTILINE))
    defaults = {f.name: str(getattr(Limits(), f.name)) for f in dataclasses.fields(Limits)}
    assert rows == defaults


def test_the_scenes_page_names_every_field_a_scene_may_have():
    from semplan.world import scene

    page = (DOCS / "scenes.md").read_text(encoding="utf-8")
    fields = {f for name in dir(scene) if name.endswith("_FIELDS") for f in getattr(scene, name)}
    assert sorted(f for f in fields if f"`{f}`" not in page) == []


def test_the_scene_shown_is_the_example_shipped():
    page = (DOCS / "scenes.md").read_text(encoding="utf-8")
    shown = ["\n".join(lines) for _, lines in fenced_blocks(page, "yaml")]
    shipped = (ROOT / "examples" / "breakfast.yaml").read_text(encoding="utf-8")
    assert "\n".join(line for line in shipped.splitlines() if not line.startswith("#")) in shown


if __name__ == "__main__":
    # print what every command of the pages named prints now, to update their examples
    import tempfile

    for name in sys.argv[1:]:
        with tempfile.TemporaryDirectory() as tmp:
            cwd = scratch_directory(Path(tmp))
            for example in console_examples(Path(name).read_text(encoding="utf-8")):
                status, out = run_command(example.command, cwd)
                print(f"--- {name}:{example.line} (exit {status})\n$ {example.command}\n{out}")
