"""The two interfaces plans run on: ``Robot`` (acting, resolving designators) and ``WorldKnowledge``
(what rules ask about the scene), each complete, each a field of the plan context."""

from fakerobot import FakeRobot
from semplan.lisp import read_all
from semplan.plan import PlanContext, plan_language, run_forms
from semplan.plan.robot import Robot, WorldKnowledge
from semplan.world import World, load_scene
from semplan.world.knowledge import SceneKnowledge
from semplan.world.projection import Projection


def _run(program: str, **fields):
    return run_forms(read_all(program), PlanContext(plan_language(), **fields))


def test_the_projection_is_both_a_robot_and_world_knowledge_the_scene_is_knowledge():
    world = World(load_scene("kitchen"))
    try:
        projection = Projection(world, 0)
        assert isinstance(projection, Robot) and isinstance(projection, WorldKnowledge)
        knowledge = SceneKnowledge(world.scene)
        assert isinstance(knowledge, WorldKnowledge) and not isinstance(knowledge, Robot)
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
