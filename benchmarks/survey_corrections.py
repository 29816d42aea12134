"""What the reader's typo corrector does to real English words: every English word form (lemminflect's
tables) within two edits of a word the shipped lexicon may correct to (the kitchen scene's words
included) and not itself in the lexicon, put to the corrector before a noun ("the WORD cup") and at a
sentence's end; it prints how many it rewrote into another word, and some of them.
Run: .venv/bin/python benchmarks/survey_corrections.py [--show N]
"""

from __future__ import annotations

import argparse

from semplan.language import load_lexicon
from semplan.language.normalise import levenshtein
from semplan.language.realwords import english_words
from semplan.world import load_scene


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--show", type=int, default=20, help="how many rewritten words to print")
    args = p.parse_args()
    lexicon = load_lexicon().reading_scene(load_scene("kitchen"))
    _, vocabulary, targets, _ = lexicon._index()
    near = sorted(w for w in english_words() if w not in vocabulary and len(w) >= 2
                  and any(abs(len(w) - len(t)) <= 2 and levenshtein(w, t, 3) <= 2 for t in targets))
    rewritten = {}
    for w in near:
        for after in ("cup", ""):
            options = lexicon._corrections(w, after)
            if options and options[0].replace(" ", "") != w.replace("-", ""):
                rewritten[w] = options[0]
                break
    print(f"real words within 2 edits of a correction target: {len(near)}")
    print(f"rewritten into another word: {len(rewritten)}")
    for w, o in list(rewritten.items())[:args.show]:
        print(f"  {w!r} -> {o!r}")


if __name__ == "__main__":
    main()
