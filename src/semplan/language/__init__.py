"""English instructions to GUM semspecs (a Lark grammar over a data lexicon), and choosing among
several readings by projecting each.

Parsing loads at once; choosing (``choose``, ``learn``, ...) projects readings in PyBullet and loads
on first use (PEP 562), so ``parse`` alone does not start a simulator.
"""

import importlib
from typing import Any

from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon
from semplan.language.parser import parse

_CHOOSING = ("Candidate", "Choice", "choose", "learn", "load_scores", "save_scores")


def __getattr__(name: str) -> Any:
    if name not in _CHOOSING:
        raise AttributeError(f"module 'semplan.language' has no attribute {name!r}")
    return getattr(importlib.import_module("semplan.language.choice"), name)


__all__ = ["Candidate", "Choice", "Lexicon", "SentenceError", "choose", "learn", "load_lexicon", "load_scores",
           "parse", "save_scores"]
