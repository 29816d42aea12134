"""Which words are English words: the word forms of lemminflect's tables (its lemma and inflection
look-up files, some 60,000 lower-case forms), so that a typo is never "corrected" from one real word
into another ("the light blue cup" is not "the eight blue cup"). The forms are shipped in
``data/lexicon/words.txt.gz`` (regenerate it with ``python -m semplan.language.realwords``; a test
checks it is current) and loaded only when a word the lexicon lacks is met."""

from __future__ import annotations

import functools
import gzip
import importlib.util
import sys
from collections.abc import Iterator
from importlib import resources
from pathlib import Path

TABLES = ("lemma_lu.csv.gz", "infl_lu.csv.gz")   # lemminflect's look-up files: form,tag,forms/forms


@functools.lru_cache(maxsize=1)
def english_words() -> frozenset[str]:
    """The shipped English word forms (lower-case, letters only)."""
    path = resources.files("semplan") / "data" / "lexicon" / "words.txt.gz"
    return frozenset(gzip.decompress(path.read_bytes()).decode("ascii").split())


def is_english(word: str) -> bool:
    """Whether ``word`` is an English word form (of lemminflect's tables): a word a typo correction
    must leave as it is."""
    return word.isalpha() and word.isascii() and word in english_words()


def lemminflect_words() -> Iterator[str]:
    """The lower-case, letters-only forms of lemminflect's look-up tables, read as files (importing
    lemminflect would load numpy and its models)."""
    spec = importlib.util.find_spec("lemminflect")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("lemminflect is not installed")
    folder = Path(next(iter(spec.submodule_search_locations))) / "resources"
    for name in TABLES:
        with gzip.open(folder / name, "rt", encoding="utf-8") as lines:
            for line in lines:
                form, _, rest = line.rstrip("\n").split(",", 2)
                for w in (form, *rest.split("/")):
                    if w.isalpha() and w.isascii() and w.islower():
                        yield w


def words_text() -> str:
    """The shipped table's text: the forms sorted, one a line."""
    return "\n".join(sorted(set(lemminflect_words()))) + "\n"


def main(argv: list[str]) -> None:
    """Write the words table (to the package's data folder, or to the path given)."""
    target = Path(argv[0]) if argv else Path(str(resources.files("semplan") / "data" / "lexicon" / "words.txt.gz"))
    target.write_bytes(gzip.compress(words_text().encode("ascii"), mtime=0))
    print(f"wrote {target}")


if __name__ == "__main__":
    main(sys.argv[1:])


__all__ = ["english_words", "is_english", "lemminflect_words", "words_text"]
