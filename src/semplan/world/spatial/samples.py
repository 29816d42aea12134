"""Samples and their generators, as CRAM resolves designators: a generator proposes samples, validators
reject them, and a designator's solutions are the valid samples drawn so far."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

Sample = tuple[float, float, float, float]  # x, y, z, yaw


@dataclass
class Solutions:
    """The valid samples a generator produced so far (shared by a designator and its next-solutions)."""

    generator: Iterator[Sample]
    found: list[Sample] = field(default_factory=list)

    def get(self, index: int) -> Sample | None:
        while len(self.found) <= index:
            nxt = next(self.generator, None)
            if nxt is None:
                return None
            self.found.append(nxt)
        return self.found[index]


def sampler(propose: Callable[[], Sample | None], valid: Callable[[Sample], bool], limit: int,
            resumed: Callable[[], None] | None = None) -> Iterator[Sample]:
    """Yield valid proposals; stop after ``limit`` consecutive rejections (or when ``propose`` gives None).
    ``resumed`` is called when the generator goes on after a yield (what the sample was used for may
    have changed the world the validator saw)."""
    rejected = 0
    while rejected < limit:
        s = propose()
        if s is None:
            return
        if valid(s):
            rejected = 0
            yield s
            if resumed is not None:
                resumed()
        else:
            rejected += 1


def fixed(sample: Sample, valid: Callable[[Sample], bool]) -> Iterator[Sample]:
    """The one sample, if it is valid (a named place, a given pose)."""
    if valid(sample):
        yield sample
