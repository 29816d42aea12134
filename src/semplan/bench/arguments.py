"""The benchmark scripts' command lines: counts that must be whole numbers of at least 1, refused
with a usage message and exit status 2 otherwise (as argparse refuses)."""

from __future__ import annotations

import argparse


def count(text: str) -> int:
    """A whole number of at least 1 (else argparse says so, and exits with status 2)."""
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, not {text!r}")
    return int(text)


def options(description: str, **counts: tuple[int, str]) -> argparse.ArgumentParser:
    """A parser with ``--json`` and one ``--NAME N`` count per keyword (default, help)."""
    parser = argparse.ArgumentParser(description=description)
    for name, (default, text) in counts.items():
        parser.add_argument(f"--{name.replace('_', '-')}", type=count, default=default, help=text)
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    return parser


__all__ = ["count", "options"]
