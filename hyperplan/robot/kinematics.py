"""Forward kinematics over a URDF joint tree, vectorised in NumPy.

yourdfpy's own FK walks a scene graph per configuration (~600/s), far too
slow inside a validity checker. Here the tree is compiled once: every frame
we need is "the frame after actuated joint a" times a constant, and each
actuated joint is "its parent anchor" times a constant times its motion.
Rotation about a unit axis is Rodrigues' formula, so a joint costs one
scaled sum and one 4x4 product, batched over any number of configurations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class URDFJoint:
    name: str
    type: str  # fixed, revolute, continuous, prismatic
    parent: str
    child: str
    origin: np.ndarray  # 4x4, child joint frame in parent link frame
    axis: np.ndarray  # unit 3-vector in the joint frame


def _skew_hom(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """[a]x and [a]x^2 embedded in 4x4 (zero translation, zero last row)."""
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    k1 = np.zeros((4, 4))
    k2 = np.zeros((4, 4))
    k1[:3, :3] = k
    k2[:3, :3] = k @ k
    return k1, k2


def joint_motion(joint: URDFJoint, value: float) -> np.ndarray:
    """The 4x4 motion of one joint at one value (used for constant joints)."""
    m = np.eye(4)
    if joint.type in ("revolute", "continuous"):
        k1, k2 = _skew_hom(joint.axis)
        m = m + np.sin(value) * k1 + (1.0 - np.cos(value)) * k2
    elif joint.type == "prismatic":
        m[:3, 3] = joint.axis * value
    elif joint.type != "fixed":
        raise ValueError(f"joint {joint.name}: unsupported type {joint.type!r}")
    return m


class Kinematics:
    """FK for a planning group: configurations in, frames of named links out.

    ``active`` are the group's joints in state-vector order; every other
    movable joint takes its value from ``other_values`` (missing ones are an
    error raised by the caller, which knows the file). ``frames`` asks for
    link frames, each optionally composed with a fixed local offset (e.g. a
    collision geometry's origin), so geometry poses come out of one product.
    """

    def __init__(self, joints: list[URDFJoint], root: str, active: list[str],
                 other_values: dict[str, float]):
        self.root = root
        self.active = list(active)
        by_child = {j.child: j for j in joints}
        by_name = {j.name: j for j in joints}
        missing = [n for n in active if n not in by_name]
        if missing:
            raise ValueError(f"joints not in the URDF: {missing}")
        self._by_child = by_child
        self._active_index = {n: i for i, n in enumerate(active)}
        self._other = dict(other_values)
        # anchor of a link: (index of the last actuated joint above it, or -1, constant)
        self._anchor_cache: dict[str, tuple[int, np.ndarray]] = {root: (-1, np.eye(4))}
        order = self._topological_active(joints)
        self._joint_names = order
        n = len(order)
        self._parent = np.full(n, -1, dtype=int)
        self._pre = np.zeros((n, 4, 4))
        self._k1 = np.zeros((n, 4, 4))
        self._k2 = np.zeros((n, 4, 4))
        self._is_prismatic = np.zeros(n, dtype=bool)
        self._qindex = np.zeros(n, dtype=int)
        self._order_of = {name: i for i, name in enumerate(order)}
        for i, name in enumerate(order):
            j = by_name[name]
            parent_anchor, parent_const = self._anchor(j.parent)
            pre = parent_const @ j.origin
            self._parent[i] = parent_anchor
            self._pre[i] = pre
            self._qindex[i] = self._active_index[name]
            if j.type == "prismatic":
                self._is_prismatic[i] = True
                self._k1[i] = 0.0
                self._k1[i][:3, 3] = pre[:3, :3] @ j.axis
            else:
                k1, k2 = _skew_hom(j.axis)
                self._k1[i] = pre @ k1
                self._k2[i] = pre @ k2
            self._anchor_cache[j.child] = (i, np.eye(4))
        self._frame_anchor = np.zeros(0, dtype=int)
        self._frame_const = np.zeros((0, 4, 4))

    def _topological_active(self, joints: list[URDFJoint]) -> list[str]:
        depth: dict[str, int] = {}

        def d(link: str) -> int:
            if link == self.root:
                return 0
            if link not in depth:
                depth[link] = d(self._by_child[link].parent) + 1
            return depth[link]

        act = [j for j in joints if j.name in self._active_index]
        return [j.name for j in sorted(act, key=lambda j: (d(j.child), self._active_index[j.name]))]

    def _anchor(self, link: str) -> tuple[int, np.ndarray]:
        """(actuated joint index or -1, constant from that anchor to the link frame)."""
        if link in self._anchor_cache:
            return self._anchor_cache[link]
        if link not in self._by_child:
            raise ValueError(f"link {link!r} is not connected to the root {self.root!r}")
        j = self._by_child[link]
        if j.name in self._active_index:
            # an actuated joint above `link` that has not been compiled yet
            raise ValueError(f"joint {j.name} compiled out of order")
        a, c = self._anchor(j.parent)
        value = self._other.get(j.name, 0.0)
        result = (a, c @ j.origin @ joint_motion(j, value))
        self._anchor_cache[link] = result
        return result

    def set_frames(self, frames: list[tuple[str, np.ndarray]]) -> None:
        """Choose which frames :meth:`frames` returns: (link, local offset) pairs."""
        anchors, consts = [], []
        for link, offset in frames:
            a, c = self._anchor(link)
            anchors.append(a)
            consts.append(c @ offset)
        self._frame_anchor = np.array(anchors, dtype=int)
        self._frame_const = np.array(consts).reshape(-1, 4, 4)

    @property
    def frame_anchors(self) -> np.ndarray:
        """For each chosen frame, the actuated joint it rides on (-1: the root's rigid body)."""
        return self._frame_anchor

    def compiled(self) -> dict[str, np.ndarray]:
        """The compiled tree as plain arrays (copies), for an FK written elsewhere (the native engine).

        ``parent[i]`` is the anchor joint i rides on (-1: root), ``qindex[i]``
        its index in the state vector; its local motion is ``pre[i] + sin q
        k1[i] + (1 - cos q) k2[i]`` (prismatic: ``pre[i] + q k1[i]``), and
        anchor i is ``anchor[parent[i]] @ local``. Joints come parents first.
        Frame f (see :meth:`set_frames`) is ``anchor[frame_anchor[f]] @ frame_const[f]``.
        """
        return {
            "parent": self._parent.copy(), "pre": self._pre.copy(), "k1": self._k1.copy(),
            "k2": self._k2.copy(), "is_prismatic": self._is_prismatic.copy(),
            "qindex": self._qindex.copy(), "frame_anchor": self._frame_anchor.copy(),
            "frame_const": self._frame_const.copy(),
        }

    def anchors(self, q: np.ndarray) -> np.ndarray:
        """World transforms after each actuated joint: (N, n_active + 1, 4, 4); last is identity."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        n = q.shape[0]
        out = np.empty((n, len(self._joint_names) + 1, 4, 4))
        out[:, -1] = np.eye(4)
        for i in range(len(self._joint_names)):
            v = q[:, self._qindex[i]][:, None, None]
            if self._is_prismatic[i]:
                local = self._pre[i] + v * self._k1[i]
            else:
                local = self._pre[i] + np.sin(v) * self._k1[i] + (1.0 - np.cos(v)) * self._k2[i]
            out[:, i] = out[:, self._parent[i]] @ local
        return out

    def frames(self, q: np.ndarray) -> np.ndarray:
        """World transforms of the frames chosen by :meth:`set_frames`: (N, F, 4, 4)."""
        a = self.anchors(q)
        return a[:, self._frame_anchor] @ self._frame_const

    def link_transform(self, q: np.ndarray, link: str) -> np.ndarray:
        """World transform(s) of one link: (N, 4, 4)."""
        anchor, const = self._anchor(link)
        return self.anchors(q)[:, anchor] @ const
