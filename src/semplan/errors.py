"""The root of the errors semplan reports to its user: bad input (a file, a sentence, a scene, a rule),
a request the scene cannot give, a store that cannot be opened. At the command line each is a message
and exit status 2, never a traceback; ``describe()`` is that message (where in the input, what was
expected). Failures of a robot plan are not errors: they are results, in the task tree."""


class SemplanError(Exception):
    """An error a user can act on; ``describe()`` says what was wrong and where."""

    def describe(self) -> str:
        return str(self)


__all__ = ["SemplanError"]
