"""A robot ready to plan with: description, forward kinematics, link geometry."""

from __future__ import annotations

import numpy as np

from .collision import CollisionChecker, Obstacle
from .description import RobotDescription
from .kinematics import Kinematics
from .links import LinkGeometry, link_geometries
from .reach import geometry_bodies, reach, within_reach


class RobotModel:
    """One robot with the non-planned joints held at given values.

    ``other_joints`` overrides the description's values (a MoveIt request may
    set the other arm differently); it never adds joints the robot lacks.
    """

    def __init__(self, desc: RobotDescription, other_joints: dict[str, float] | None = None,
                 geometries: list[LinkGeometry] | None = None):
        self.desc = desc
        values = dict(desc.other_joints)
        values.update(other_joints or {})
        self.other_values = values
        self.geometries = geometries if geometries is not None else link_geometries(desc)
        self.kinematics = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, values)
        self._ee = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, values)
        self._ee.set_frames([(desc.end_effector, np.eye(4))])
        self._reach: float | None = None

    def end_effector_pose(self, q) -> np.ndarray:
        """World (robot base) pose(s) of the end effector link: (N, 4, 4)."""
        return self._ee.frames(q)[:, 0]

    @property
    def reach(self) -> float:
        """Metres from the base origin beyond which no link ever is (:mod:`hyperplan.robot.reach`)."""
        if self._reach is None:
            self._reach = reach(self.desc, self.other_values, geometry_bodies(self.geometries))
        return self._reach

    def checker(self, obstacles: list[Obstacle], octree=None) -> CollisionChecker:
        """A checker against the ``obstacles`` within the robot's reach (the others cannot be touched)."""
        kin = Kinematics(self.desc.urdf_joints, self.desc.root_link, self.desc.joints, self.other_values)
        return CollisionChecker(kin, self.geometries, self.desc.allowed_pairs,
                                within_reach(obstacles, self.reach), octree)
