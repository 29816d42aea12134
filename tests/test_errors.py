"""Errors and what the user sees of them: every error semplan raises for bad input is a SemplanError
with a message (describe), and one that escapes a command still ends as that message and exit 2."""

import importlib
import inspect
import pkgutil

import pytest

import semplan
from semplan.cli.guard import guarded
from semplan.errors import SemplanError
from semplan.lisp.errors import LispSignal
from semplan.world.scene import SceneError


def _error_classes() -> list[type]:
    found = []
    for info in pkgutil.walk_packages(semplan.__path__, "semplan."):
        if info.name == "semplan.__main__":   # importing it runs the command line
            continue
        module = importlib.import_module(info.name)
        for _, value in inspect.getmembers(module, inspect.isclass):
            if value.__module__ == info.name and issubclass(value, BaseException):
                found.append(value)
    return found


def test_every_error_of_semplan_is_a_semplan_error():
    classes = _error_classes()
    assert len(classes) > 15
    loose = [c.__qualname__ for c in classes if not issubclass(c, SemplanError | LispSignal)]
    assert not loose, loose   # (LispSignal: the plan language's failures and signals, which are results)


def test_a_semplan_error_that_escapes_a_command_is_a_message_and_exit_2(capsys):
    def command():
        raise SceneError("kitchen.yaml:3:5: furniture[0].pose: expected three numbers")

    with pytest.raises(SystemExit) as exit_:
        guarded(command)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "error: kitchen.yaml:3:5: furniture[0].pose: expected three numbers" in err
    assert "internal error" not in err and "Traceback" not in err


class _BrokenRobot:
    """A robot whose code has a bug: a KeyError inside ``go_to``, an arity mistake inside ``pick``."""

    def go_to(self, location, manner):
        return {}["no such key"]

    def pick(self, obj, manner):
        return self.go_to(obj)   # called with too few arguments: a TypeError inside the simulator


def _run(program: str, robot):
    from semplan.lisp import read_all
    from semplan.plan import PlanContext, plan_language, run_forms

    return run_forms(read_all(program), PlanContext(plan_language(), robot=robot))


def test_a_bug_inside_the_simulator_propagates_it_is_not_a_plan_failure():
    # a failure handler must not retry semplan's own bug as if the robot had failed
    handled = """(with-failure-handling ((failure (e) (return 'handled)))
                   (go-to (a location (pose (0 0 0)))))"""
    with pytest.raises(KeyError):
        _run(handled, _BrokenRobot())
    with pytest.raises(TypeError):
        _run("(pick (an object (type cup)))", _BrokenRobot())


def test_wrong_arguments_to_a_plan_are_the_programs_failure():
    result = _run("(go-to)", _BrokenRobot())
    assert result.failure is not None and result.failure.type.name == "type-error"
    assert _run("(+ 1 'a)", _BrokenRobot()).failure.type.name == "type-error"
