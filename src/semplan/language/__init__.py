"""English instructions to GUM semspecs: a Lark grammar over a data lexicon, and the semantics that
turns a parse into semspecs. (Choosing among readings by projecting them is ``semplan.pipeline``.)"""

from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon
from semplan.language.parser import parse

__all__ = ["Lexicon", "SentenceError", "load_lexicon", "parse"]
