"""The two interfaces plans run on: ``Robot`` (acting, resolving designators) and ``WorldKnowledge``
(what rules ask about the scene), each complete, each a field of the plan context; the manner the
plans hand the robot, and the resolved arguments the plan layer records."""

import inspect

from fakerobot import FakeRobot
from semplan.lisp import Designator, Symbol, read_all, to_string
from semplan.plan import PlanContext, plan_language, run_forms
from semplan.plan.manner import PARAMETERS, Manner
from semplan.plan.robot import Acted, Robot, WorldKnowledge
from semplan.world import World, load_scene
from semplan.world.simulation.projection import Projection
from semplan.world.spatial.knowledge import ProjectedKnowledge, SceneKnowledge


def _run(program: str, **fields):
    return run_forms(read_all(program), PlanContext(plan_language(), **fields))


def _same_signatures(impl: object, protocol: type) -> None:
    for name, method in vars(protocol).items():
        if callable(method) and not name.startswith("_"):
            want = list(inspect.signature(method).parameters)[1:]
            got = list(inspect.signature(getattr(impl, name)).parameters)
            assert got == want, (type(impl).__name__, name, got, want)


def test_the_projection_is_a_robot_and_its_knowledge_is_world_knowledge():
    world = World(load_scene("kitchen"))
    try:
        projection = Projection(world, 0)
        assert isinstance(projection, Robot) and not isinstance(projection, WorldKnowledge)
        _same_signatures(projection, Robot)
        knowledge = ProjectedKnowledge(projection.resolution)
        assert isinstance(knowledge, WorldKnowledge) and not isinstance(knowledge, Robot)
        _same_signatures(knowledge, WorldKnowledge)
        scene = SceneKnowledge(world.scene)
        assert isinstance(scene, WorldKnowledge) and not isinstance(scene, Robot)
    finally:
        world.close()
    assert isinstance(FakeRobot(), Robot)


def test_knowledge_is_asked_of_the_knowledge_field_not_of_the_robot():
    scene = load_scene("kitchen")
    asked = _run("(length (goal-objects))", knowledge=SceneKnowledge(scene))
    assert asked.failure is None and asked.value == 4
    # a robot alone knows nothing about the scene; and knowledge alone cannot act
    no_knowledge = _run("(goal-objects)", robot=FakeRobot())
    assert no_knowledge.failure.type.name == "no-world"
    no_robot = _run("(go-to (a location (pose (0 0 0))))", knowledge=SceneKnowledge(scene))
    assert no_robot.failure.type.name == "no-world"


class _Recording(FakeRobot):
    """Says what it resolved, and remembers the manners it was given."""

    def __init__(self) -> None:
        super().__init__()
        self.manners: list[Manner] = []

    def pick(self, obj, manner=None):
        self.manners.append(manner)
        found = Designator("an", Symbol("object"), ((Symbol("name"), Symbol("cup-7")),))
        return Acted(Symbol("picked"), (found,))


def test_the_plan_layer_records_what_the_robot_resolved_and_returns_the_value():
    robot = _Recording()
    result = _run("(pick (an object (type cup)))", robot=robot)
    assert result.failure is None and result.value == Symbol("picked")
    (node,) = result.tasks.root.children
    assert node.name == "pick" and [to_string(a) for a in node.args] == ["(an object (name cup-7))"]
    plain = _run("(pick (an object (type cup)))", robot=FakeRobot())   # a plain value: the args stay
    assert [to_string(a) for a in plain.tasks.root.children[0].args] == ["(an object (type cup))"]


def test_manners_reach_the_robot_as_declared_parameters():
    robot = _Recording()
    result = _run("(defvar *grasp-strength* 2.0) (pick (an object (type cup)))"
                  "(let ((*grasp-strength* (* *grasp-strength* 0.25)) (*base-candidates* 3))"
                  "  (pick (an object (type cup))))", robot=robot)
    assert result.failure is None
    assert [(m.grasp_strength, m.base_candidates) for m in robot.manners] == [(2.0, 10), (0.5, 3)]
    assert {p.name for p in PARAMETERS} >= {"grasp-strength", "base-candidates", "drive-weight", "target-weight"}


def test_a_bad_manner_value_is_a_type_error_naming_the_variable():
    for program in ("(let ((*grasp-strength* 'hard)) (pick (an object (type cup))))",
                    "(let ((*base-candidates* 0)) (go-to (a location (pose (0 0 0)))))",
                    "(let ((*drive-weight* -1)) (place (an object (type cup)) (a location (pose (0 0 0)))))"):
        result = _run(program, robot=FakeRobot())
        assert result.failure is not None and result.failure.type.name == "type-error"
        name = program.split("*")[1]
        assert f"*{name}*" in result.failure.message
