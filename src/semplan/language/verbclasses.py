"""Verbs by meaning: a verb's sense (the GUM process type and value its semspecs carry, what it means
with no place, which places it takes) comes from its class in a table (``data/lexicon/verbs.yaml``,
after VerbNet), not from one entry per verb."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from semplan.errors import SemplanError

PROCESSES = {"dispositivematerialaction": "VERB_DMA", "affectingspatialaction": "VERB_MOVE",
             "nonaffectingdirectedmotion": "VERB_GO", "saying": "VERB_SAY"}
CLASS_FIELDS = {"process", "value", "alone", "places", "object", "destination", "refuse", "members"}


class VerbTableError(SemplanError, ValueError):
    """A verb class or verb entry that does not say what the verb means."""


@dataclass(frozen=True)
class VerbSense:
    """What a verb means: its process type and value; ``alone``, the (process, value) it means with no
    place; ``directional``: only "to"-like phrases give it a place; ``object_is_source``: its object is
    where things are taken from; ``object_is_destination``: its object is where things go, its "with"
phrase what goes there ("fill the tray with cups"); ``refuse``: understood, but no plan does it (why); ``to_start``: the
    destination is where the robot started ("come back")."""

    process: str
    value: str
    alone: tuple[str, str] | None = None
    directional: bool = False
    object_is_source: bool = False
    refuse: str | None = None
    verb_class: str | None = None
    to_start: bool = False
    object_is_destination: bool = False
    to_speaker: bool = False   # with no place, the thing goes to the speaker ("bring the cup")

    @property
    def category(self) -> str:
        """The grammar terminal of the verb."""
        if self.value == "set" and self.process == "dispositivematerialaction":
            return "VERB_SET"
        return PROCESSES.get(self.process, "VERB_DMA")


def sense_of_entry(word: str, meaning: Any, source: str) -> VerbSense:
    """A single ``verbs`` entry: ``[process type, value]`` or ``[process type, value, [process, value]]``."""
    alone = meaning[2] if isinstance(meaning, list) and len(meaning) == 3 else None
    if not (isinstance(meaning, list) and len(meaning) in (2, 3)) or (
            alone is not None and not (isinstance(alone, list) and len(alone) == 2)):
        raise VerbTableError(f"{source}: verbs.{word}: expected [process type, value] or [process type, "
                             f"value, [process type, value without a place]]")
    return VerbSense(str(meaning[0]), str(meaning[1]),
                     (str(alone[0]), str(alone[1])) if alone is not None else None)


def senses_of_classes(classes: Any, source: str) -> dict[str, VerbSense]:
    """Each member of each class with the class's sense; a member in two classes is an error."""
    if not isinstance(classes, dict):
        raise VerbTableError(f"{source}: classes: expected a mapping of class name to its fields")
    out: dict[str, VerbSense] = {}
    for name, spec in classes.items():
        where = f"{source}: classes.{name}"
        if not isinstance(spec, dict):
            raise VerbTableError(f"{where}: expected fields process, value, members")
        unknown = set(spec) - CLASS_FIELDS
        if unknown:
            raise VerbTableError(f"{where}: unknown field {sorted(unknown)[0]!r} (expected "
                                 f"{', '.join(sorted(CLASS_FIELDS))})")
        members = spec.get("members")
        if "process" not in spec or "value" not in spec or not isinstance(members, list) or not members:
            raise VerbTableError(f"{where}: needs process, value and a list of members")
        alone = spec.get("alone")
        to_speaker = alone == "speaker"
        alone = None if to_speaker else alone
        if alone is not None and not (isinstance(alone, list) and len(alone) == 2):
            raise VerbTableError(f"{where}.alone: expected [process type, value] or speaker")
        places = spec.get("places", "any")
        if places not in ("any", "directional"):
            raise VerbTableError(f"{where}.places: expected any or directional, got {places!r}")
        obj = spec.get("object")
        if obj not in (None, "source", "destination"):
            raise VerbTableError(f"{where}.object: expected source or destination, got {obj!r}")
        if spec.get("destination") not in (None, "start"):
            raise VerbTableError(f"{where}.destination: expected start, got {spec.get('destination')!r}")
        sense = VerbSense(str(spec["process"]), str(spec["value"]),
                          (str(alone[0]), str(alone[1])) if alone is not None else None,
                          places == "directional", obj == "source",
                          str(spec["refuse"]) if spec.get("refuse") is not None else None, str(name),
                          spec.get("destination") == "start", obj == "destination", to_speaker)
        for member in members:
            word = " ".join(str(member).lower().split())
            if word in out:
                raise VerbTableError(f"{where}: {word!r} is already a member of {out[word].verb_class}")
            out[word] = sense
    return out


__all__ = ["VerbSense", "VerbTableError", "sense_of_entry", "senses_of_classes"]
