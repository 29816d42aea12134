"""English instructions to GUM semspecs (a Lark grammar over a data lexicon), and choosing among
several readings by projecting each."""

from semplan.language.choose import Candidate, Choice, choose, learn, load_scores, save_scores
from semplan.language.lexicon import Lexicon, SentenceError, load_lexicon
from semplan.language.parser import parse

__all__ = ["Candidate", "Choice", "Lexicon", "SentenceError", "choose", "learn", "load_lexicon", "load_scores",
           "parse", "save_scores"]
