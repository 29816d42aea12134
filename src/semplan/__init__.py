"""semplan: robot programs from GUM semantic specifications, interpretation rules and projection."""

__version__ = "0.1.0"


def run(source, scene="kitchen", seed=0, params=None, **kwargs):  # noqa: ANN001, ANN201
    """Interpret (a semspec) or read (a program) and project it: see ``semplan.experiment.single``."""
    from semplan.experiment.single import run as _run

    return _run(source, scene, seed, params, **kwargs)
