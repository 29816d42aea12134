"""Language speed and coverage: parse time per sentence over the test sentences and the instruction
table (tests/fixtures/instructions.yaml; target median <= 10 ms, the scene's words read once), the
whole --explain choice for "put the cup on the tray on the table": four readings, 5 seeds each
(target <= 3 s, scene loading included), and with --table the share of the table's instructions
whose chosen program does what they ask in each of 3 seeds, and of its impossible requests refused.

With --commands [FILE] (default benchmarks/commands/heldout.yaml, the held-out split nobody improving
the reader reads; benchmarks/commands/dev.yaml and dev-2.yaml are the development splits) it judges commands as people
say them by what holds in the world when the robot is done, not by how the sentence was read: a
possible command is done when its chosen reading's program, projected for seeds 0-2, lets no failure
escape and meets every ``expect`` in all three; an impossible one is refused when the reader refuses
it or every reading is refused, and its refusal "names the missing thing" when a message contains
what the entry ``lacks``. --list names every command missed and how.
Run: .venv/bin/python benchmarks/bench_language.py [--json] [--table] [--commands [FILE]] [--list]
"""

from __future__ import annotations

import argparse
import json
import random
import re
import statistics
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).parent.parent / "tests"))

import yaml

from semplan.errors import SemplanError
from semplan.goals.request import Condition, Request, check_request, resting_on
from semplan.inputs import InputError, load_yaml, read_input
from semplan.language import SentenceError, load_lexicon, parse
from semplan.pipeline import choose
from semplan.pipeline.projecting import RunResult
from semplan.pipeline.settings import RunSettings
from semplan.pipeline.single import project
from semplan.world import World, load_scene
from semplan.world.scene import Scene
from semplan.world.simulation.world import RunState
from test_language import SINGLE

TABLE = yaml.safe_load((Path(__file__).parent.parent / "tests" / "fixtures" / "instructions.yaml").read_text())

AMBIGUOUS = ["put the cup on the tray on the table", "carry the cups to the table with the tray"]

COMMANDS = Path(__file__).parent / "commands" / "heldout.yaml"
KINDS = ("on", "at", "holding", "perceived")   # what an ``expect`` item may say holds at the end
DESCRIBED_BY = ("type", "color")               # the keys of an object description
STYLES = ("human", "template")
SEEDS = 3                                      # a possible command is done only when done in seeds 0-2


def main() -> None:
    args = _arguments()
    commands = None
    if args.commands is not None:
        try:   # a malformed command file is named before anything runs
            commands = load_commands(args.commands, load_scene("kitchen"))
        except ValueError as e:
            print(f"bench_language: {e}", file=sys.stderr)
            sys.exit(2)
    lexicon = load_lexicon()
    table = [e["say"] for e in TABLE["instructions"]]
    sentences = [s for s, _ in SINGLE] + AMBIGUOUS + table
    parse(sentences[0], lexicon, scene="kitchen")  # compile the grammar once
    times = _parse_times(sentences, lexicon)
    start = time.perf_counter()
    choice = choose(AMBIGUOUS[0], seeds=5, lexicon=lexicon)
    explain = time.perf_counter() - start
    result: dict[str, Any] = {"sentences": len(sentences), "parse_median_ms": statistics.median(times) * 1000,
                              "parse_max_ms": max(times) * 1000, "explain_s": explain,
                              "readings": len(choice.candidates),
                              "chosen": choice.chosen.reading if choice.chosen else None}
    if args.table:
        result.update(_table(lexicon))
    if commands is not None:
        verdicts = judge_commands(commands, lexicon)
        shown = args.commands.resolve()
        root = Path(__file__).resolve().parent.parent
        result["commands"] = commands_report(
            verdicts, str(shown.relative_to(root) if shown.is_relative_to(root) else args.commands),
            _parse_times([c["say"] for c in commands], lexicon, refusals=True), misses=args.list)
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"parse: {len(sentences)} sentences, median {result['parse_median_ms']:.2f} ms, "
          f"max {result['parse_max_ms']:.2f} ms (target median <= 10 ms)")
    print(f"--explain choice over {result['readings']} readings x 5 seeds: {explain:.2f} s (target <= 3 s)")
    if args.table:
        print(f"instructions doing what they ask in 3 of 3 seeds: {result['done']}/{result['possible']}; "
              f"impossible requests refused: {result['refused']}/{result['impossible']}")
    if commands is not None:
        print("\n".join(report_lines(result["commands"])))


def _arguments() -> argparse.Namespace:
    p = argparse.ArgumentParser(description="Language speed and coverage.")
    p.add_argument("--json", action="store_true", help="every figure as JSON")
    p.add_argument("--table", action="store_true", help="the instruction table's coverage")
    p.add_argument("--commands", nargs="?", const=COMMANDS, type=Path, metavar="FILE",
                   help="judge the commands in FILE (default benchmarks/commands/heldout.yaml)")
    p.add_argument("--list", action="store_true", help="with --commands: which commands were missed and how")
    return p.parse_args()


def _parse_times(sentences: list[str], lexicon: Any, refusals: bool = False) -> list[float]:
    """Seconds per parse, 5 times each sentence; with ``refusals`` a sentence the reader refuses is
    timed as well (without, its ``SentenceError`` propagates: the test sentences must all parse)."""
    times = []
    for s in sentences:
        for _ in range(5):
            start = time.perf_counter()
            try:
                parse(s, lexicon, scene="kitchen")   # the kitchen's words: its scene file is read once, not per call
            except SentenceError:
                if not refusals:
                    raise
            times.append(time.perf_counter() - start)
    return times


def _table(lexicon: object) -> dict:
    """How the instruction table fares: the chosen program's runs for seeds 0-2 with the instruction's
    own goal met and no failure escaped, and the refusals (exit 2 in the CLI) of impossible requests."""
    world = World(load_scene("kitchen"))
    done = refused = 0
    try:
        for e in TABLE["instructions"]:
            choice = choose(e["say"], world=world, lexicon=lexicon, seeds=3)
            if choice.chosen is None:
                continue
            runs = [project(choice.chosen.program, world, RunSettings(seed=k)) for k in range(3)]
            done += all(r.success and r.instruction is not None and r.instruction.met for r in runs)
        for e in TABLE["refusals"]:
            try:
                choice = choose(e["say"], world=world, lexicon=lexicon, seeds=1)
            except SentenceError:
                refused += 1
                continue
            refused += choice.chosen is None and all(c.refused for c in choice.candidates)
    finally:
        world.close()
    return {"possible": len(TABLE["instructions"]), "done": done, "impossible": len(TABLE["refusals"]),
            "refused": refused}


# -- the command files ---------------------------------------------------------------------------------
def load_commands(path: Path, scene: Scene) -> list[dict[str, Any]]:
    """The entries of a command file; ``ValueError`` naming the file and every malformed entry."""
    try:
        data = load_yaml(read_input(path), str(path))
    except InputError as e:
        raise ValueError(str(e)) from None
    data = with_on_keys(data)
    problems = command_problems(data, scene)
    if problems:
        raise ValueError(f"{path}: " + "; ".join(problems))
    return list(data["commands"])


def with_on_keys(data: Any) -> Any:
    """The file's contents with each ``expect`` item's key ``on`` as written: YAML 1.1 (PyYAML)
    reads a bare ``on:`` key as ``True``."""
    if not isinstance(data, dict) or not isinstance(data.get("commands"), list):
        return data
    for entry in data["commands"]:
        if isinstance(entry, dict) and isinstance(entry.get("expect"), list):
            entry["expect"] = [{("on" if k is True else k): v for k, v in item.items()} if isinstance(item, dict)
                               else item for item in entry["expect"]]
    return data


def command_problems(data: Any, scene: Scene) -> list[str]:
    """What is wrong with a command file's contents (empty: well-formed): each entry has its fields,
    ``expect`` items are of the known kinds, places and descriptions name what ``scene`` has."""
    if not isinstance(data, dict) or not isinstance(data.get("commands"), list) or not data["commands"]:
        return ["expected a mapping with a non-empty list 'commands'"]
    problems: list[str] = []
    seen: set[str] = set()
    for i, entry in enumerate(data["commands"], 1):
        where = f"command {i}"
        if not isinstance(entry, dict):
            problems.append(f"{where}: expected a mapping with say, style, possible")
            continue
        say = entry.get("say")
        if not isinstance(say, str) or not say.strip():
            problems.append(f"{where}: 'say' must be a non-empty string")
        else:
            where = f"command {i} ({say!r})"
            if say in seen:
                problems.append(f"{where}: said twice in the file")
            seen.add(say)
        if entry.get("style") not in STYLES:
            problems.append(f"{where}: 'style' must be human or template, not {entry.get('style')!r}")
        possible = entry.get("possible")
        if not isinstance(possible, bool):
            problems.append(f"{where}: 'possible' must be true or false")
            continue
        extra = set(entry) - {"say", "style", "possible", "expect" if possible else "lacks"}
        if extra:
            problems.append(f"{where}: unexpected field(s) {', '.join(sorted(map(str, extra)))}")
        if possible:
            expect = entry.get("expect")
            if not isinstance(expect, list) or not expect:
                problems.append(f"{where}: a possible command needs a non-empty list 'expect'")
                continue
            problems += [f"{where}: {p}" for item in expect for p in _expectation_problems(item, scene)]
        else:
            lacks = entry.get("lacks")
            alternatives = lacks if isinstance(lacks, list) else [lacks]
            if not alternatives or not all(isinstance(a, str) and a.strip() for a in alternatives):
                problems.append(f"{where}: an impossible command needs 'lacks': a word or a list of words")
    return problems


def _expectation_problems(item: Any, scene: Scene) -> list[str]:
    if not isinstance(item, dict) or len(item) != 1:
        return [f"an expect item is one of {', '.join(KINDS)}, got {item!r}"]
    (kind, value), = item.items()
    if kind not in KINDS:
        return [f"unknown expect kind {kind!r} (known: {', '.join(KINDS)})"]
    furniture = {f.name for f in scene.furniture}
    if kind == "at":
        return [] if value in furniture else [f"at: {value!r} is no furniture of the scene ({', '.join(sorted(furniture))})"]
    if kind in ("holding", "perceived"):
        return _description_problems(value, scene, kind)
    if not isinstance(value, dict) or set(value) - {"object", "place", "count"} or not {"object", "place"} <= set(value):
        return [f"on: expected {{object: ..., place: ..., count: N|all}}, got {value!r}"]
    problems = _description_problems(value["object"], scene, "on: object")
    place = value["place"]
    if place not in furniture and _place_object(scene, place) is None:
        problems.append(f"on: place {place!r} is neither furniture ({', '.join(sorted(furniture))}) "
                        f"nor the scene's one object of that type")
    count = value.get("count", 1)
    if not (count == "all" or (isinstance(count, int) and not isinstance(count, bool) and count >= 0)):
        problems.append(f"on: count must be a number >= 0 or 'all', not {count!r}")
    elif isinstance(count, int) and not problems and count > len(described(scene, value["object"])):
        problems.append(f"on: count {count} is more than the scene has of {value['object']}")
    return problems


def _description_problems(desc: Any, scene: Scene, what: str) -> list[str]:
    if not isinstance(desc, dict) or set(desc) - set(DESCRIBED_BY):
        return [f"{what}: a description is a mapping of {' and '.join(DESCRIBED_BY)}, got {desc!r}"]
    if not described(scene, desc):
        return [f"{what}: the scene has no {desc}"]
    return []


def described(scene: Scene, desc: dict[str, Any]) -> tuple[str, ...]:
    """The names of the scene's movable objects that fit a description ({type: cup, color: red})."""
    return tuple(o.name for o in scene.objects
                 if desc.get("type") in (None, o.type) and desc.get("color") in (None, o.color))


def _place_object(scene: Scene, place: str) -> str | None:
    """The object a place names (the tray: by its name or, when the scene has one of it, its type)."""
    names = [o.name for o in scene.objects if place in (o.name, o.type)]
    return names[0] if len(names) == 1 else None


# -- judging -------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Verdict:
    """How one command fared: ``outcome`` is done / refused for a success, else what went wrong
    (parse error, refused wrongly, no program, failed run, expectation unmet, not refused; error
    and crash: an exception other than a refusal);
    ``named`` says whether a refusal named what the kitchen lacks (impossible commands only)."""

    say: str
    style: str
    possible: bool
    outcome: str
    detail: str = ""
    named: bool | None = None

    @property
    def ok(self) -> bool:
        return self.outcome == ("done" if self.possible else "refused")

    def to_json(self) -> dict[str, Any]:
        return {"say": self.say, "style": self.style, "possible": self.possible, "outcome": self.outcome,
                "detail": self.detail, "named": self.named}


def judge_commands(commands: list[dict[str, Any]], lexicon: Any) -> list[Verdict]:
    """Every command judged in one kitchen world (a run restores it for its seed)."""
    world = World(load_scene("kitchen"), visuals=False)
    try:
        return [judge_possible(c, world, lexicon) if c["possible"] else judge_impossible(c, world, lexicon)
                for c in commands]
    finally:
        world.close()


def judge_possible(entry: dict[str, Any], world: World, lexicon: Any) -> Verdict:
    """Whether a possible command's chosen program does what ``expect`` says in each of seeds 0-2."""
    say, style = entry["say"], entry["style"]

    def verdict(outcome: str, detail: str = "") -> Verdict:
        return Verdict(say, style, True, outcome, detail)

    try:
        choice = choose(say, world=world, lexicon=lexicon, seeds=SEEDS)
    except SentenceError as e:
        return verdict("parse error", _first_line(e))
    except SemplanError as e:
        return verdict("error", f"{type(e).__name__}: {e}")
    except Exception as e:   # a bug on one command is a miss that says so, not the end of the report
        return verdict("crash", f"{type(e).__name__}: {e}")
    if choice.chosen is None:
        refusals = [c.refusal for c in choice.candidates if c.refusal is not None]
        if refusals:
            return verdict("refused wrongly", refusals[0])
        reasons = [c.rejected or "" for c in choice.candidates]
        kind = "no program" if all(r.startswith("no program") for r in reasons) else "failed run"
        return verdict(kind, reasons[0].removeprefix("no program: ") if reasons else "no reading")
    for seed in range(SEEDS):
        try:
            result = project(choice.chosen.program, world, RunSettings(seed=seed))
        except SemplanError as e:
            return verdict("error", f"seed {seed}: {type(e).__name__}: {e}")
        except Exception as e:
            return verdict("crash", f"seed {seed}: {type(e).__name__}: {e}")
        if not result.success:
            return verdict("failed run", f"seed {seed}: {failure_text(result)}")
        unmet = unmet_expectations(entry["expect"], world, result)
        if unmet:
            return verdict("expectation unmet", f"seed {seed}: " + "; ".join(unmet))
    return verdict("done")


def judge_impossible(entry: dict[str, Any], world: World, lexicon: Any) -> Verdict:
    """Whether an impossible command is refused (by the reader, or every reading for what the scene
    lacks), and whether the refusal names what the entry ``lacks``."""
    say, style = entry["say"], entry["style"]
    try:
        choice = choose(say, world=world, lexicon=lexicon, seeds=1)
    except SentenceError as e:
        return Verdict(say, style, False, "refused", _first_line(e), lack_named(entry["lacks"], [_first_line(e)]))
    except SemplanError as e:
        return Verdict(say, style, False, "error", f"{type(e).__name__}: {e}")
    except Exception as e:
        return Verdict(say, style, False, "crash", f"{type(e).__name__}: {e}")
    refusals = [c.refusal for c in choice.candidates if c.refusal is not None]
    if choice.chosen is None and choice.candidates and len(refusals) == len(choice.candidates):
        return Verdict(say, style, False, "refused", refusals[0], lack_named(entry["lacks"], refusals))
    if choice.chosen is not None:
        return Verdict(say, style, False, "not refused", f"reading {choice.chosen.reading} ran")
    return Verdict(say, style, False, "not refused",
                   "every reading rejected, not all for what the scene lacks: "
                   + "; ".join(c.rejected or "" for c in choice.candidates))


def lack_named(lacks: str | list[str], messages: list[str]) -> bool:
    """Whether a refusal's messages name what is lacking: one of the alternatives as a whole word
    (or its plural), case aside."""
    alternatives = lacks if isinstance(lacks, list) else [lacks]
    patterns = [re.compile(rf"\b{re.escape(a.lower())}(s|es)?\b") for a in alternatives]
    return any(p.search(m.lower()) for p in patterns for m in messages)


def _first_line(e: Exception) -> str:
    """An error's message without the sentence and caret the reader shows under it (a refusal must
    name what is lacking in its own words, not by echoing the sentence)."""
    message = getattr(e, "message", None)
    text = message if isinstance(message, str) and message else str(e)
    return text.splitlines()[0] if text else type(e).__name__


def failure_text(result: RunResult) -> str:
    """The failure that escaped a run: its type and arguments, and its message."""
    f = result.failure
    text = f.describe()
    message = getattr(f, "message", "")
    return f"{text}: {message}" if message and message not in text else text


def held_at_end(result: RunResult) -> str | None:
    """What the gripper holds when a run ends, from its events: one gripper, so picks and places
    alternate and every place puts down what the last pick took."""
    m = result.metrics
    return m.grasps[-1][0] if m.picks > m.places and m.grasps else None


def unmet_expectations(expect: list[dict[str, Any]], world: World, result: RunResult) -> list[str]:
    """The ``expect`` items that do not hold in ``world`` at the end of the run ``result`` came from."""
    held = held_at_end(result)
    state = RunState(random.Random(0), held=held)   # what the checks read of a run's state: the hand
    perceived = {name for name, _ in result.metrics.perceptions}
    unmet = []
    for item in expect:
        (kind, value), = item.items()
        if kind == "on":
            names = described(world.scene, value["object"])
            place = value["place"] if value["place"] in world.bodies else _place_object(world.scene, value["place"])
            there = [n for n in names if n != held and n != place and str(place) in resting_on(world, n)]
            count = value.get("count", 1)
            want = len([n for n in names if n != place]) if count == "all" else count
            if len(there) != want:
                unmet.append(f"{want} of {_words(value['object'])} on {value['place']}, found {len(there)}"
                             + (f" ({', '.join(there)})" if there else ""))
            continue
        if kind == "at":
            condition = Condition("robot-near", (), 1, value, f"the robot at {value}")
        elif kind == "holding":
            condition = Condition("holds", described(world.scene, value), 1, None, f"holding {_words(value)}")
        else:
            condition = Condition("perceived", described(world.scene, value), 1, None, f"{_words(value)} seen")
        check = check_request(Request((condition,)), world, state, perceived=perceived)
        if not check.met:
            unmet.append(condition.phrase + (f" (holding {held})" if kind == "holding" and held else ""))
    return unmet


def _words(desc: dict[str, Any]) -> str:
    """A description in words: {type: cup, color: red} is "red cup"."""
    return " ".join(str(w) for w in (desc.get("color"), desc.get("type", "thing")) if w is not None)


# -- reporting -----------------------------------------------------------------------------------------
def _share(part: int, whole: int) -> float | None:
    return part / whole if whole else None


def commands_report(verdicts: list[Verdict], source: str, parse_times: list[float],
                    misses: bool = False) -> dict[str, Any]:
    """The figures: possible commands done (overall, by style), impossible ones refused and refusals
    naming what is lacking, the parse median, the misses by outcome (and each miss with ``misses``)."""
    possible = [v for v in verdicts if v.possible]
    impossible = [v for v in verdicts if not v.possible]
    by_style = {}
    for style in STYLES:
        p = [v for v in possible if v.style == style]
        i = [v for v in impossible if v.style == style]
        by_style[style] = {"possible": len(p), "done": sum(v.ok for v in p), "done_share": _share(sum(v.ok for v in p), len(p)),
                           "impossible": len(i), "refused": sum(v.ok for v in i),
                           "refused_share": _share(sum(v.ok for v in i), len(i))}
    done = sum(v.ok for v in possible)
    refused = sum(v.ok for v in impossible)
    named = sum(bool(v.named) for v in impossible if v.ok)
    outcomes: dict[str, int] = {}
    for v in verdicts:
        if not v.ok:
            key = f"{'possible' if v.possible else 'impossible'}: {v.outcome}"
            outcomes[key] = outcomes.get(key, 0) + 1
    report: dict[str, Any] = {
        "file": source, "commands": len(verdicts), "seeds": SEEDS,
        "possible": len(possible), "done": done, "done_share": _share(done, len(possible)),
        "impossible": len(impossible), "refused": refused, "refused_share": _share(refused, len(impossible)),
        "refused_naming_lack": named, "refused_naming_lack_share": _share(named, len(impossible)),
        "by_style": by_style, "misses_by_outcome": dict(sorted(outcomes.items())),
        "parse_median_ms": statistics.median(parse_times) * 1000 if parse_times else None,
        "parse_max_ms": max(parse_times) * 1000 if parse_times else None,
    }
    if misses:
        report["misses"] = [v.to_json() for v in verdicts if not v.ok or (not v.possible and not v.named)]
    return report


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{x:.0%}"


def report_lines(r: dict[str, Any]) -> list[str]:
    """The commands' figures in words (and the misses, when the report has them)."""
    h, t = r["by_style"]["human"], r["by_style"]["template"]
    lines = [f"commands ({r['file']}): {r['commands']}, parse median {r['parse_median_ms']:.2f} ms "
             f"(max {r['parse_max_ms']:.2f} ms)",
             f"  possible, done in {r['seeds']} of {r['seeds']} seeds: {r['done']}/{r['possible']} "
             f"({_pct(r['done_share'])}); human {h['done']}/{h['possible']} ({_pct(h['done_share'])}), "
             f"template {t['done']}/{t['possible']} ({_pct(t['done_share'])})",
             f"  impossible, refused: {r['refused']}/{r['impossible']} ({_pct(r['refused_share'])}); "
             f"human {h['refused']}/{h['impossible']}, template {t['refused']}/{t['impossible']}; "
             f"the refusal names what is lacking: {r['refused_naming_lack']}/{r['impossible']} "
             f"({_pct(r['refused_naming_lack_share'])})",
             "  misses: " + (", ".join(f"{k} {n}" for k, n in r["misses_by_outcome"].items()) or "none")]
    for m in r.get("misses", []):
        what = m["outcome"] if m["outcome"] != "refused" else "refused, not naming what is lacking"
        lines.append(f"  [{m['style']}] {m['say']!r}: {what}" + (f": {m['detail']}" if m["detail"] else ""))
    return lines


if __name__ == "__main__":
    main()
