"""The lexicon a command reads sentences with, in a module of its own: ``semplan parse`` needs only
this, not the rules and the checker the other loaders bring."""

from __future__ import annotations

from pathlib import Path

from semplan.cli.common import bad_input
from semplan.language.lexicon import Lexicon, load_lexicon


def load_words(lexicon_file: Path | None, shipped: bool = True) -> Lexicon:
    """The shipped lexicon extended by (or, ``shipped=False``, replaced with) a lexicon file."""
    if lexicon_file is None and not shipped:
        raise bad_input("--no-shipped-lexicon needs --lexicon FILE.yaml")
    return load_lexicon(lexicon_file, shipped=shipped)
