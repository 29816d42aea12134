"""Interpretation speed: "set the table for two using the tray" with the shipped transport rules,
alone and with 1,000 distractor rules loaded (the rules' knowledge is loaded once, outside the timing). Targets: under 5 ms; with distractors under 10x the plain time.
Run: .venv/bin/python benchmarks/bench_interpret.py [--json]
"""

from __future__ import annotations

import json
import statistics
import time

from semplan.bench.arguments import options
from semplan.bench.targets import below, judge, verdict
from semplan.pipeline.single import shipped_rule_paths
from semplan.rules import interpret, knowledge_context, load_rule_text, load_rules
from semplan.semspec import read_semspec
from semplan.world.scene import load_scene
from semplan.world.spatial.knowledge import SceneKnowledge

RULES = shipped_rule_paths()
KNOWLEDGE = SceneKnowledge(load_scene("kitchen"))  # get-obj / get-loc answer from the scene
SENTENCE = ("[(:dispositivematerialaction . set) (:actee . table) (:client . [(:quantity . 2)]) "
            "(:manner . [(:affectingspatialaction . use) (:actee . tray)])]")


def distractors(n: int) -> str:
    """Rules that look like real ones but never apply here: other verbs, other keys, other scopes."""
    out = []
    for i in range(n):
        kind = i % 5
        if kind == 0:
            out.append(f"(:- [(:dispositivematerialaction . verb{i}) (:actee . ?x) ...] "
                       f"[(:affectingspatialaction . transport) (:actee . ?x) ...])")
        elif kind == 1:
            out.append(f"(:- [(:affectingspatialaction . (defun motion{i} (?a ?b) ...)) ...] "
                       f"[(:affectingspatialaction . (defun m{i} (?a ?b) (list ?a ?b))) ...])")
        elif kind == 2:
            out.append(f"(:- [(:actee . ?x) (:quality{i} . ?q) ...] [(:actee . ?x) ...])")
        elif kind == 3:
            out.append(f"((:- [(:dispositivematerialaction . tool{i}) (:actee . ?t)] "
                       f"[(:precede . (defun p{i} (o) (perceive o)))]) (:@ :thing* :manner))")
        else:
            out.append(f"(:- [(:affectingspatialaction . ?f) (:colour . hue{i}) ...] [(:fn . ?f) (:args . nil)])")
    return "\n".join(out)


def time_interpret(base, semspec, repeat: int = 200) -> list[float]:
    ctx = knowledge_context(base, knowledge=KNOWLEDGE)    # the rules' knowledge, loaded once
    interpret(semspec, base, ctx=ctx)  # warm caches (compiled knowledge, subsumption pairs)
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        interpret(semspec, base, ctx=ctx)
        times.append(time.perf_counter() - start)
    return times


TARGETS = {"plain_ms": below("plain_ms", 5.0, "< 5 ms"),
           "ratio": below("ratio", 10.0, "< 10x the plain time")}


def main() -> None:
    args = options("Interpretation speed, alone and with 1,000 distractor rules.").parse_args()
    semspec = read_semspec(SENTENCE)
    plain = load_rules(RULES)
    loaded = load_rules(RULES)
    loaded.add(load_rule_text(distractors(1000), "distractors.rules").rules)
    t_plain = statistics.median(time_interpret(plain, semspec))
    t_loaded = statistics.median(time_interpret(loaded, semspec))
    result = {"plain_ms": t_plain * 1000, "with_1000_distractors_ms": t_loaded * 1000,
              "ratio": t_loaded / t_plain, "rules": len(plain.rules), "rules_with_distractors": len(loaded.rules)}
    result["targets"] = t = judge(result, TARGETS)
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"interpret, {result['rules']} rules:              median {result['plain_ms']:.2f} ms "
          f"(target {t['plain_ms']['target']}: {verdict(t['plain_ms']['met'])})")
    print(f"interpret, {result['rules_with_distractors']} rules (1,000 distractors): median "
          f"{result['with_1000_distractors_ms']:.2f} ms, {result['ratio']:.2f}x "
          f"(target {t['ratio']['target']}: {verdict(t['ratio']['met'])})")


if __name__ == "__main__":
    main()
