"""The declared layers: a package imports only its own layer and the layers below it (every import
statement counts, inside functions too), and imports of semplan sit at the top of their module."""

import ast
from pathlib import Path

import semplan

SRC = Path(semplan.__file__).parent

# lowest first; a module may import its own layer and any layer before it
LAYERS = [
    {"errors", "inputs", "outputs", "limits", "framestack", "lazy"},   # user errors; reading and writing files; the
                                                    # bounds; room on Python's frame stack; lazy names
    {"lisp"},               # the plan language: reader, printer, evaluator, failures
    {"plan"},               # plans: failure handling, task tree, designators, the robot interface
    {"semspec"},            # semspecs, ontology, unification
    {"rules"},              # interpretation rules and the interpreter
    {"world"},              # projection in PyBullet: scenes, simulation, spatial reasoning, views
    {"goals"},              # what must hold at the end: the scene's goal, the instruction's own
    {"traces"},             # the trace store
    {"language"},           # English to semspecs: lexicon, grammar, semantics
    {"pipeline"},           # one run, and choosing among readings by projecting them
    {"experiment"},         # many runs, statistics, parameters, plots, report, the paper's replication
    {"bench"},              # the benchmarks' shared code
    {"cli", "__init__", "__main__"},  # the command line, and the package's own entry points
]
RANK = {name: i for i, layer in enumerate(LAYERS) for name in layer}


def _layer_of(path: Path) -> str:
    rel = path.relative_to(SRC)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


def _semplan_imports(tree: ast.AST) -> list[tuple[int, str, bool]]:
    """(line, the semplan package imported, at the module's top level?) for every import of semplan
    (an ``if TYPE_CHECKING:`` block at the top counts as the top: it names types, it runs nothing)."""
    top = {id(node) for node in getattr(tree, "body", [])}
    for node in getattr(tree, "body", []):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            top |= {id(n) for n in node.body}
    out = []
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        for name in names:
            parts = name.split(".")
            if parts[0] == "semplan" and len(parts) > 1:
                out.append((node.lineno, parts[1], id(node) in top))
    return out


def _modules() -> list[Path]:
    return sorted(p for p in SRC.rglob("*.py") if "data" not in p.relative_to(SRC).parts)


def test_every_package_has_a_layer():
    assert {_layer_of(p) for p in _modules()} <= set(RANK)


def test_a_package_imports_only_the_layers_below_it():
    wrong = []
    for path in _modules():
        own = _layer_of(path)
        for line, imported, _ in _semplan_imports(ast.parse(path.read_text(encoding="utf-8"))):
            if imported in RANK and RANK[imported] > RANK[own]:
                wrong.append(f"{path.relative_to(SRC)}:{line} ({own}) imports {imported}")
    assert not wrong, "\n".join(wrong)


def test_imports_of_semplan_are_at_the_top_of_the_module():
    inside = []
    for path in _modules():
        for line, imported, at_top in _semplan_imports(ast.parse(path.read_text(encoding="utf-8"))):
            if not at_top:
                inside.append(f"{path.relative_to(SRC)}:{line} imports semplan.{imported} inside a block")
    assert not inside, "\n".join(inside)
