"""State validity for one robot in one scene, with python-fcl.

The cost of a check is dominated by Python overhead, not by FCL, so most
pairs are ruled out before FCL is asked: robot geometries are bounded by
spheres, scene objects by oriented boxes, and only the pairs whose bounds
overlap (vectorised in NumPy) reach ``fcl.collide``. Pairs whose relative
pose can never change (both on the same rigid part of the robot, or a
fixed link against the scene) are decided once at construction.
"""

from __future__ import annotations

from dataclasses import dataclass

import fcl
import numpy as np

from ..geometry import Shape
from .kinematics import Kinematics
from .links import LinkGeometry


@dataclass(frozen=True, eq=False)
class Obstacle:
    name: str
    shape: Shape
    pose: np.ndarray  # 4x4 in the robot base frame


def fcl_transform(t: np.ndarray) -> "fcl.Transform":
    return fcl.Transform(np.ascontiguousarray(t[:3, :3]), np.ascontiguousarray(t[:3, 3]))


def collide_objects(a, b) -> bool:
    return fcl.collide(a, b, _REQUEST, fcl.CollisionResult()) > 0


_REQUEST = fcl.CollisionRequest()


def self_collision_pairs(geometries: list[LinkGeometry], allowed: set[frozenset[str]],
                         anchors: np.ndarray) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """The pairs of robot geometries to check against each other, as an ``(n, 2)`` index array,
    and the rigidly attached pairs left out.

    A pair is checked when its links differ, are not allowed to touch (the
    SRDF's disabled pairs) and are not rigidly attached (same anchor): no
    motion can change the answer of a rigid pair, so one that touches is part
    of the model (MoveIt's setup assistant disables such "always" pairs too).
    """
    pairs, rigid = [], []
    for i in range(len(geometries)):
        for j in range(i + 1, len(geometries)):
            gi, gj = geometries[i], geometries[j]
            if gi.link == gj.link or frozenset((gi.link, gj.link)) in allowed:
                continue
            (rigid if anchors[i] == anchors[j] else pairs).append((i, j))
    return np.array(pairs, dtype=np.int64).reshape(-1, 2), rigid


class CollisionChecker:
    """Decides whether configurations of the planning group are collision-free.

    ``obstacles`` are in the robot base frame. An ``octree`` (an FCL OcTree
    object, optional) is checked against every moving link geometry.
    """

    def __init__(self, kinematics: Kinematics, geometries: list[LinkGeometry],
                 allowed_pairs: set[frozenset[str]], obstacles: list[Obstacle], octree=None):
        self.kin = kinematics
        self.geoms = geometries
        self.obstacles = obstacles
        kinematics.set_frames([(g.link, g.origin) for g in geometries])
        anchor = kinematics.frame_anchors
        n_act = len(kinematics.active)
        static = anchor == -1  # on the root's rigid body: never moves
        self._robot_objs = [fcl.CollisionObject(g.shape.to_fcl(), fcl.Transform()) for g in geometries]
        self._obs_objs = [fcl.CollisionObject(o.shape.to_fcl(), fcl_transform(o.pose)) for o in obstacles]
        self._octree_obj = fcl.CollisionObject(octree, fcl.Transform()) if octree is not None else None

        centres, radii = zip(*(g.shape.bounding_sphere() for g in geometries)) if geometries else ((), ())
        self._sphere_c = np.array(centres).reshape(-1, 3)
        self._sphere_r = np.array(radii)

        q0 = np.zeros((1, n_act))
        frames0 = kinematics.frames(q0)[0]
        for obj, t in zip(self._robot_objs, frames0):
            obj.setTransform(fcl_transform(t))

        self.static_collisions: list[str] = []
        self.notes: list[str] = []
        self._self_pairs, rigid = self_collision_pairs(geometries, allowed_pairs, anchor)
        for i, j in rigid:
            if collide_objects(self._robot_objs[i], self._robot_objs[j]):
                self.notes.append(f"{geometries[i].link} and {geometries[j].link} are rigidly attached "
                                  "and touch: not checked")
        self._self_rsum = (self._sphere_r[self._self_pairs[:, 0]] + self._sphere_r[self._self_pairs[:, 1]]
                           if len(self._self_pairs) else np.zeros(0))

        # obstacles as oriented boxes: world -> box-local transform and half extents
        inv_r, inv_t, half = [], [], []
        for o in obstacles:
            c, h = o.shape.local_aabb()
            r = o.pose[:3, :3]
            centre_world = o.pose[:3, :3] @ c + o.pose[:3, 3]
            inv_r.append(r.T)
            inv_t.append(-r.T @ centre_world)
            half.append(h)
        self._obs_inv_r = np.array(inv_r).reshape(-1, 3, 3)
        self._obs_inv_t = np.array(inv_t).reshape(-1, 3)
        self._obs_half = np.array(half).reshape(-1, 3)

        moving = np.nonzero(~static)[0]
        for i in np.nonzero(static)[0]:
            for k, o in enumerate(obstacles):
                if collide_objects(self._robot_objs[i], self._obs_objs[k]):
                    self.static_collisions.append(f"{geometries[i].link} touches {o.name}")
            if self._octree_obj is not None and collide_objects(self._robot_objs[i], self._octree_obj):
                self.static_collisions.append(f"{geometries[i].link} touches the octomap")
        self._moving = moving
        self.checks = 0

    def _sphere_centres(self, frames: np.ndarray) -> np.ndarray:
        return np.einsum("fij,fj->fi", frames[:, :3, :3], self._sphere_c) + frames[:, :3, 3]

    def is_valid(self, q) -> bool:
        """True when ``q`` is free of self- and scene collision (bounds are the caller's)."""
        self.checks += 1
        if self.static_collisions:
            return False
        frames = self.kin.frames(np.asarray(q, dtype=float)[None, :])[0]
        return self._first_contact(frames) is None

    def contact(self, q) -> str | None:
        """A description of the first collision at ``q`` (for messages), or None."""
        if self.static_collisions:
            return self.static_collisions[0]
        frames = self.kin.frames(np.asarray(q, dtype=float)[None, :])[0]
        return self._first_contact(frames)

    def first_contact_many(self, states, chunk: int = 256) -> tuple[int, str] | None:
        """``(index, contact)`` of the first of ``states`` in collision, or None.

        Forward kinematics is batched, which halves the cost per state
        against :meth:`is_valid` one state at a time (re-validating paths).
        """
        states = np.asarray(states, dtype=float)
        if self.static_collisions:
            return (0, self.static_collisions[0]) if len(states) else None
        for lo in range(0, len(states), chunk):
            for k, frames in enumerate(self.kin.frames(states[lo:lo + chunk])):
                contact = self._first_contact(frames)
                if contact is not None:
                    return lo + k, contact
        return None

    def _first_contact(self, frames: np.ndarray) -> str | None:
        centres = self._sphere_centres(frames)
        placed = set()

        def place(i):
            if i not in placed:
                self._robot_objs[i].setTransform(fcl_transform(frames[i]))
                placed.add(i)

        if len(self._obs_objs):
            mc = centres[self._moving]
            local = np.einsum("kij,mj->kmi", self._obs_inv_r, mc) + self._obs_inv_t[:, None, :]
            excess = np.maximum(np.abs(local) - self._obs_half[:, None, :], 0.0)
            close = np.einsum("kmi,kmi->km", excess, excess) <= self._sphere_r[self._moving][None, :] ** 2
            for k, m in zip(*np.nonzero(close)):
                i = int(self._moving[m])
                place(i)
                if collide_objects(self._robot_objs[i], self._obs_objs[k]):
                    return f"{self.geoms[i].link} touches {self.obstacles[k].name}"
        if self._octree_obj is not None:
            for i in self._moving:
                place(int(i))
                if collide_objects(self._robot_objs[i], self._octree_obj):
                    return f"{self.geoms[i].link} touches the octomap"
        if len(self._self_pairs):
            d = centres[self._self_pairs[:, 0]] - centres[self._self_pairs[:, 1]]
            close = np.einsum("pi,pi->p", d, d) <= self._self_rsum ** 2
            for p in np.nonzero(close)[0]:
                i, j = (int(v) for v in self._self_pairs[p])
                place(i)
                place(j)
                if collide_objects(self._robot_objs[i], self._robot_objs[j]):
                    return f"{self.geoms[i].link} touches {self.geoms[j].link}"
        return None
