"""Collision-aware inverse kinematics on our FK: least squares from random restarts.

A pose target is met when the end effector is within ``position_tolerance``
metres and ``orientation_tolerance`` radians of it; a solution also has to
be within joint limits (least squares is bounded) and collision-free.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from ..robot.model import RobotModel


def pose_error(current: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    """(position error in m, rotation angle error in rad) between two 4x4 poses."""
    dp = float(np.linalg.norm(current[:3, 3] - target[:3, 3]))
    dr = Rotation.from_matrix(target[:3, :3].T @ current[:3, :3]).magnitude()
    return dp, float(dr)


def solve_ik(model: RobotModel, target: np.ndarray, rng: np.random.Generator, *, checker=None,
             seed_q: np.ndarray | None = None, restarts: int = 50, position_tolerance: float = 0.01,
             orientation_tolerance: float = 0.05, orientation_weight: float = 0.3) -> np.ndarray | None:
    """A configuration whose end effector reaches ``target`` (4x4, robot base frame), or None."""
    desc = model.desc
    lo, hi = desc.lower, desc.upper
    rt = target[:3, :3]

    def residual(q):
        pose = model.end_effector_pose(q)[0]
        rot = Rotation.from_matrix(rt.T @ pose[:3, :3]).as_rotvec()
        return np.concatenate([pose[:3, 3] - target[:3, 3], orientation_weight * rot])

    for attempt in range(restarts):
        q0 = seed_q if (attempt == 0 and seed_q is not None) else rng.uniform(lo, hi)
        q0 = np.clip(q0, lo + 1e-9, hi - 1e-9)
        sol = least_squares(residual, q0, bounds=(lo, hi), xtol=1e-10, ftol=1e-10, max_nfev=200)
        q = sol.x
        dp, dr = pose_error(model.end_effector_pose(q)[0], target)
        if dp > position_tolerance or dr > orientation_tolerance:
            continue
        if checker is not None and not checker.is_valid(q):
            continue
        return q
    return None
