"""Can a problem be planned at all? Start and goal checked before any planning job.

One check for every command: ``plan`` reports each invalid problem and plans
the rest, ``optimize`` refuses to start (a problem nobody can solve would
spend the whole budget at the worst loss). Joint limits are checked when the
problem file is read (:func:`hyperplan.problems.problem.load_problem`); this adds the
collision check of the start and goal states with the same checker the
Python engine plans with (self-collision and the scene).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from ..errors import UserError
from ..planning.records import INVALID_GOAL, INVALID_START
from ..robot.check import allowed_collisions_hint, self_contact
from ..robot.model import RobotModel
from .problem import JointLimitError, Problem, load_problem


@dataclass(frozen=True)
class Unloaded:
    """What is known of a problem whose start or goal could not be built: its id and file."""

    id: str
    file: str


@dataclass(frozen=True)
class Invalid:
    """Why a problem cannot be planned: ``status`` is ``invalid_start`` or ``invalid_goal``."""

    problem: Problem | Unloaded = field(repr=False)
    status: str
    field: str
    reason: str

    def error(self) -> UserError:
        return UserError(self.reason, file=self.problem.file, field=self.field)


class ProblemChecker:
    """Checks problems, building one collision model per robot (and held joints)."""

    def __init__(self):
        self._models: dict[tuple, object] = {}

    def _checker(self, problem: Problem):
        key = (str(problem.robot.file), tuple(sorted(problem.other_joints.items())))
        if key not in self._models:
            self._models[key] = RobotModel(problem.robot, problem.other_joints)
        return self._models[key].checker(problem.scene.obstacles)

    def check(self, problem: Problem) -> Invalid | None:
        """None when start and goal are collision-free, else the first problem found."""
        checker = self._checker(problem)
        is_request = problem.from_request
        for status, name, q in ((INVALID_START, "start", problem.start), (INVALID_GOAL, "goal", problem.goal)):
            contact = checker.contact(q)
            if contact:
                hint = f"; {allowed_collisions_hint(problem.robot)}" if self_contact(problem.robot, contact) else ""
                return Invalid(problem, status, "request" if is_request else name,
                               f"the {name} state is in collision ({contact}){hint}")
        return None


def out_of_limits(exc: JointLimitError, path: str) -> Invalid:
    """A problem refused by :func:`load_problem` for a joint outside its limits, as an Invalid."""
    status = INVALID_START if exc.which == "start" else INVALID_GOAL
    return Invalid(Unloaded(exc.problem_id or Path(path).stem, exc.file or path), status, exc.field or exc.which,
                   f"the {exc.which} state is outside the joint limits ({exc.detail})")


def require_valid(paths: list[str]) -> list[Problem]:
    """Load and check every problem; the first invalid one is a UserError naming its file."""
    checker = ProblemChecker()
    problems = []
    for path in paths:
        problem = load_problem(path)
        invalid = checker.check(problem)
        if invalid:
            raise invalid.error()
        problems.append(problem)
    return problems
