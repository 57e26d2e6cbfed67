"""A tuned configuration as MoveIt's ``ompl_planning.yaml`` entries.

MoveIt's OMPL plugin (``moveit_planners_ompl``) reads, per robot, a mapping
of named planner configurations and, per planning group, the list of the
configurations that group may use::

    planner_configs:
      HyperPlanBKPIECE1:
        type: geometric::BKPIECE          # MoveIt's name for OMPL's BKPIECE1
        range: 1.29                        # OMPL ParamSet names, set by setParams()
        projection_evaluator: link(gripper_link)
    arm_with_torso:
      default_planner_config: HyperPlanBKPIECE1
      planner_configs: [HyperPlanBKPIECE1]
      longest_valid_segment_fraction: 0.005

Every key of a planner configuration other than ``type`` and the few MoveIt
consumes itself (``projection_evaluator``, ``longest_valid_segment_fraction``
...) goes to the planner's ``params().setParams``, i.e. must be an OMPL
parameter name; HyperPlan's parameters already are, except ``projection``,
which becomes a ``projection_evaluator``: ``joints(a,b)`` (the robot's
projection joints, what ``shoulder`` projects onto) or ``link(name)`` (the
end effector's position, what ``end_effector`` projects onto). Booleans are
written as 1/0, as MoveIt's own configurations do.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import yaml

from ..errors import UserError
from ..planning.catalog import DEFAULT_PROJECTION, projection_planners

#: OMPL class name -> the type name MoveIt's OMPL plugin registers it under
#: (moveit_planners_ompl, planning_context_manager.cpp). Only these three differ.
_RENAMED = {"KPIECE1": "KPIECE", "BKPIECE1": "BKPIECE", "LBKPIECE1": "LBKPIECE"}

#: The planners MoveIt's OMPL plugin registers (MoveIt 1 Noetic; MoveIt 2 adds the last three).
MOVEIT_PLANNERS = frozenset({
    "AnytimePathShortening", "BFMT", "BiEST", "BiTRRT", "BKPIECE1", "EST", "FMT", "KPIECE1",
    "LazyPRM", "LazyPRMstar", "LazyRRT", "LBKPIECE1", "LBTRRT", "PDST", "PRM", "PRMstar",
    "ProjEST", "RRT", "RRTConnect", "RRTstar", "SBL", "SPARS", "SPARStwo", "STRIDE", "TRRT",
    "AITstar", "ABITstar", "BITstar",
})


#: What MoveIt accepts as a projection evaluator.
PROJECTION_PATTERN = re.compile(r"^(joints\([A-Za-z0-9_./-]+(,[A-Za-z0-9_./-]+)*\)|link\([A-Za-z0-9_./-]+\))$")


def moveit_type(planner: str) -> str:
    """``geometric::X``, with X as MoveIt's OMPL plugin names the planner."""
    return f"geometric::{_RENAMED.get(planner, planner)}"


def projection_evaluator(kind: str, projection_joints: list[str], end_effector: str) -> str:
    """MoveIt's spelling of HyperPlan's ``projection`` choice."""
    if kind == "shoulder":
        return f"joints({','.join(projection_joints)})"
    if kind == "end_effector":
        return f"link({end_effector})"
    raise UserError(f"projection: expected shoulder or end_effector, got {kind!r}")


def _value(v: Any) -> Any:
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, float):
        return float(v)
    return v


@dataclass
class MoveItExport:
    name: str
    group: str
    entry: dict[str, Any]
    notes: list[str]
    segment_fraction: float | None = None

    def document(self) -> dict[str, Any]:
        """The ompl_planning.yaml fragment: the planner config and the group's list."""
        group: dict[str, Any] = {"default_planner_config": self.name, "planner_configs": [self.name]}
        if self.segment_fraction is not None:
            group["longest_valid_segment_fraction"] = self.segment_fraction
        return {"planner_configs": {self.name: self.entry}, self.group: group}

    def text(self, source: str) -> str:
        head = (f"# HyperPlan's tuned planner ({source}) for MoveIt: merge into your MoveIt config\n"
                f"# package's config/ompl_planning.yaml (add the entry to planner_configs, the name\n"
                f"# to the {self.group} group's planner_configs list), then plan with planner_id\n"
                f"# {self.name}.\n")
        return head + yaml.safe_dump(self.document(), sort_keys=False)


def export_moveit(planner: str, params: dict[str, Any], *, group: str, name: str | None,
                  projection_joints: list[str], end_effector: str,
                  segment_fraction: float | None = None) -> MoveItExport:
    """The MoveIt entries for one configuration (``params`` as HyperPlan stores them)."""
    notes = []
    if planner not in MOVEIT_PLANNERS:
        notes.append(f"MoveIt's OMPL plugin does not register {planner}: MoveIt will reject "
                     f"type {moveit_type(planner)} unless your build adds it")
    name = name or f"HyperPlan{planner}"
    if not re.fullmatch(r"[A-Za-z0-9_]+", name):
        raise UserError(f"--name: expected letters, digits and _, got {name!r}")
    entry: dict[str, Any] = {"type": moveit_type(planner)}
    projection = None
    for key, value in params.items():
        if key == "projection":
            projection = value
            continue
        entry[key] = _value(value)
    # a planner that takes a projection gets the engines' default when the configuration names none
    if projection is not None or planner in projection_planners():
        entry["projection_evaluator"] = projection_evaluator(projection or DEFAULT_PROJECTION, projection_joints,
                                                             end_effector)
    return MoveItExport(name=name, group=group, entry=entry, notes=notes, segment_fraction=segment_fraction)
