"""Shapes and poses shared by robot links and scene objects.

A :class:`Shape` is plain data (box, cylinder, sphere, triangle mesh), so the
same description can become FCL objects here, be voxelised into an octomap,
or be handed to another engine. Cylinders follow URDF/FCL: axis along z,
centred at the origin.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

KINDS = ("box", "cylinder", "sphere", "mesh")


@dataclass(frozen=True, eq=False)
class Shape:
    kind: str
    size: tuple[float, ...] = ()  # box (x, y, z); cylinder (radius, length); sphere (radius,)
    vertices: np.ndarray | None = field(default=None, repr=False)
    faces: np.ndarray | None = field(default=None, repr=False)
    source: str = ""  # mesh file, for messages and caching

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"unknown shape kind {self.kind!r}")

    def local_aabb(self) -> tuple[np.ndarray, np.ndarray]:
        """(centre, half extents) of the axis-aligned box around the shape in its own frame."""
        if self.kind == "box":
            return np.zeros(3), np.asarray(self.size, dtype=float) / 2
        if self.kind == "cylinder":
            r, length = self.size
            return np.zeros(3), np.array([r, r, length / 2])
        if self.kind == "sphere":
            return np.zeros(3), np.full(3, self.size[0])
        lo, hi = self.vertices.min(axis=0), self.vertices.max(axis=0)
        return (lo + hi) / 2, (hi - lo) / 2

    def bounding_sphere(self) -> tuple[np.ndarray, float]:
        """(centre, radius) in the shape's own frame."""
        if self.kind == "sphere":
            return np.zeros(3), float(self.size[0])
        if self.kind == "mesh":
            c, _ = self.local_aabb()
            return c, float(np.linalg.norm(self.vertices - c, axis=1).max())
        c, h = self.local_aabb()
        return c, float(np.linalg.norm(h))

    def to_fcl(self):
        import fcl
        if self.kind == "box":
            return fcl.Box(*self.size)
        if self.kind == "cylinder":
            return fcl.Cylinder(self.size[0], self.size[1])
        if self.kind == "sphere":
            return fcl.Sphere(self.size[0])
        bvh = fcl.BVHModel()
        bvh.beginModel(len(self.vertices), len(self.faces))
        bvh.addSubModel(np.ascontiguousarray(self.vertices, dtype=float),
                        np.ascontiguousarray(self.faces, dtype=np.int32))
        bvh.endModel()
        return bvh

    def to_trimesh(self):
        import trimesh
        if self.kind == "box":
            return trimesh.creation.box(extents=self.size)
        if self.kind == "cylinder":
            return trimesh.creation.cylinder(radius=self.size[0], height=self.size[1], sections=24)
        if self.kind == "sphere":
            return trimesh.creation.icosphere(subdivisions=2, radius=self.size[0])
        return trimesh.Trimesh(self.vertices, self.faces, process=False)


_MESH_CACHE: dict[tuple[str, tuple[float, float, float]], Shape] = {}


def load_mesh(path: str | Path, scale=(1.0, 1.0, 1.0)) -> Shape:
    """A mesh file (STL, DAE, OBJ, ...) as one triangle soup, cached per file and scale."""
    import trimesh
    key = (str(path), tuple(float(s) for s in scale))
    if key not in _MESH_CACHE:
        mesh = trimesh.load(str(path), force="mesh")
        vertices = np.asarray(mesh.vertices, dtype=float) * np.asarray(key[1])
        _MESH_CACHE[key] = Shape("mesh", (), vertices, np.asarray(mesh.faces, dtype=np.int32), str(path))
    return _MESH_CACHE[key]


def quat_to_matrix(q) -> np.ndarray:
    """Rotation matrix of a quaternion given as (x, y, z, w), as ROS/MoveIt write it."""
    x, y, z, w = (float(v) for v in q)
    n = x * x + y * y + z * z + w * w
    if n < 1e-12:
        raise ValueError("zero quaternion")
    s = 2.0 / n
    return np.array([
        [1 - s * (y * y + z * z), s * (x * y - z * w), s * (x * z + y * w)],
        [s * (x * y + z * w), 1 - s * (x * x + z * z), s * (y * z - x * w)],
        [s * (x * z - y * w), s * (y * z + x * w), 1 - s * (x * x + y * y)],
    ])


def pose_matrix(position=(0.0, 0.0, 0.0), orientation=(0.0, 0.0, 0.0, 1.0)) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = quat_to_matrix(orientation)
    m[:3, 3] = np.asarray(position, dtype=float)
    return m


def matrix_to_quat(r: np.ndarray) -> np.ndarray:
    """(x, y, z, w) of a rotation matrix."""
    m = np.asarray(r, dtype=float)[:3, :3]
    tr = np.trace(m)
    if tr > 0:
        s = np.sqrt(tr + 1.0) * 2
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    q = np.array([x, y, z, w])
    return q / np.linalg.norm(q)
