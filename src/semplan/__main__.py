"""``python -m semplan``: the command line."""

from semplan.cli import main

main()
