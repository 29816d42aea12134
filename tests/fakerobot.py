"""A robot backend for tests: records what the plans asked for, with a tray of limited capacity."""

from semplan.lisp import NIL, Designator, failure, to_string


def _is_on_tray(loc: Designator) -> bool:
    target = loc.get("on")
    return isinstance(target, Designator) and to_string(target.get("type")) == "tray"


def _is_tray(obj: Designator) -> bool:
    return to_string(obj.get("type")) == "tray"


class FakeRobot:
    """Implements ``semplan.plan.robot.Robot`` without a world."""

    def __init__(self, tray_capacity: int = 3) -> None:
        self.capacity = tray_capacity
        self.log: list[tuple[str, ...]] = []
        self.on_tray: list[str] = []
        self.trips: list[int] = []
        self.delivered: dict[str, str] = {}
        self.held = None

    def go_to(self, location, manner=None):
        self.log.append(("go-to", to_string(location)))
        return location

    def perceive(self, obj):
        self.log.append(("perceive", to_string(obj)))
        return obj

    def pick(self, obj, manner=None):
        self.log.append(("pick", to_string(obj)))
        name = to_string(obj.get("name") or obj.get("type"))
        if name in self.on_tray:
            self.on_tray.remove(name)
        self.held = name
        return obj

    def place(self, obj, location, manner=None):
        self.log.append(("place", to_string(obj), to_string(location)))
        name = to_string(obj.get("name") or obj.get("type"))
        if _is_on_tray(location):
            if len(self.on_tray) >= self.capacity:
                raise failure("desig-not-resolved", location, message="no free place on the tray")
            self.on_tray.append(name)
        elif _is_tray(obj):
            if self.on_tray:
                self.trips.append(len(self.on_tray))
        else:
            self.delivered[name] = to_string(location)
        self.held = None
        return location

    def holding(self):
        return self.held or NIL

    def robot_pose(self):
        return (0.0, 0.0, 0.0)

    def reference(self, location, obj=None, manner=None):
        raise failure("designator-error", location, message="reference: this robot has no designator generators")

    def next_solution(self, location):
        raise failure("designator-error", location, message="next-solution: this robot has no designator generators")
