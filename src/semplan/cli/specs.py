"""What the commands that make many runs (``explore``, ``optimize``) run, as a ``Spec``: a sentence's
chosen reading, a semspec file or a program, read here so that a read error exits 2 before any worker
starts."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from semplan.cli.common import bad_input, read_text
from semplan.cli.loading import Source, rules_with_scores
from semplan.cli.words import load_words
from semplan.experiment.worker import SourceKind, Spec
from semplan.language.lexicon import Lexicon
from semplan.lisp.printer import to_string
from semplan.lisp.reader import read_all
from semplan.pipeline.choice import choose
from semplan.pipeline.worlds import opened_world
from semplan.rules import load_rules
from semplan.semspec import read_semspec


def source_spec(source: Source, *, lexicon: Path | None, shipped_lexicon: bool, scene: str,
                scene_params: dict[str, Any], rules: list[Path] | None, params: dict[str, Any],
                preferred: dict) -> Spec:
    """The ``Spec`` of ``source``: a sentence's best reading (projected for a few seeds), or the file."""
    if source.sentence is not None:
        text = _sentence_semspec(source.sentence, load_words(lexicon, shipped_lexicon), scene, scene_params, rules)
        what, kind = "<reading>", SourceKind.SEMSPEC
    else:
        path = _file_of(source)
        text, what = read_text(path), str(path)
        kind = SourceKind.SEMSPEC if source.file is not None else SourceKind.PROGRAM
    return spec_from(text, what, kind, scene=scene, scene_params=scene_params, rules=rules, params=params,
                     preferred=preferred)


def spec_from(text: str, name: str, kind: SourceKind, *, scene: str, scene_params: dict[str, Any],
              rules: list[Path] | None, params: dict[str, Any], preferred: dict) -> Spec:
    """What to run, read here (a read error names ``name``, the file) before any worker starts."""
    if kind == SourceKind.SEMSPEC:
        read_semspec(text, name)
    else:
        read_all(text, name)
    return Spec(text, kind, scene, tuple(sorted(scene_params.items())), tuple(str(r) for r in rules or ()),
                tuple(sorted(params.items())), tuple((k, tuple(tuple(p) for p in v)) for k, v in preferred.items()))


def _file_of(source: Source) -> Path:
    path = source.file if source.file is not None else source.program
    assert path is not None   # source_from gives exactly one of the three
    return path


def _sentence_semspec(sentence: str, words: Lexicon, scene: str, scene_params: dict, rules: Any) -> str:
    """Choose the reading of ``sentence`` to run; its semspec text."""
    base = rules_with_scores(load_rules(rules) if rules else None, None)
    with opened_world(scene, scene_params) as world:
        choice = choose(sentence, seeds=5, rules=base, lexicon=words, world=world)
    if choice.chosen is None:
        raise bad_input(f"no reading of {sentence!r} works: " +
                        "; ".join(f"reading {c.reading}: {c.rejected}" for c in choice.candidates))
    return f"; {sentence}\n{to_string(choice.chosen.semspec)}\n"
