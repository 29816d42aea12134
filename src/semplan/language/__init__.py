"""English instructions to GUM semspecs: a Lark grammar over a data lexicon, and the semantics that
turns a parse into semspecs. (Choosing among readings by projecting them is ``semplan.pipeline``.)"""

from semplan.lazy import lazy_names

__getattr__, __dir__ = lazy_names(__name__, {"noun_plurals": "semplan.language.inflection",
                                             "word_forms": "semplan.language.inflection"})

from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon  # noqa: E402 - after the lazy names it uses
from semplan.language.parser import parse  # noqa: E402

__all__ = ["Lexicon", "SentenceError", "load_lexicon", "noun_plurals", "parse", "word_forms"]
