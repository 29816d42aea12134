"""English instructions to GUM semspecs (a Lark grammar over a data lexicon), and choosing among
several readings by projecting each."""

from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon
from semplan.language.parser import parse

__all__ = ["Lexicon", "SentenceError", "load_lexicon", "parse"]
