"""semplan: robot programs from GUM semantic specifications, interpretation rules and projection."""

__version__ = "0.1.0"
