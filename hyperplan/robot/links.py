"""Collision geometry of each link, read from the URDF."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..geometry import Shape, load_mesh
from .description import RobotDescription, mesh_resolver


@dataclass(frozen=True, eq=False)
class LinkGeometry:
    link: str
    origin: np.ndarray  # 4x4 in the link frame
    shape: Shape


def link_geometries(desc: RobotDescription) -> list[LinkGeometry]:
    resolve = mesh_resolver(Path(desc.urdf_path).parent, desc.packages)
    out = []
    for link in desc.urdf.robot.links:
        if link.name in desc.collision_meshes:   # the robot file replaces this link's geometry
            mesh = desc.collision_meshes[link.name]
            if mesh is not None:
                out.append(LinkGeometry(link.name, np.eye(4), load_mesh(mesh, (1.0, 1.0, 1.0))))
            continue
        for col in link.collisions:
            g = col.geometry
            origin = np.eye(4) if col.origin is None else np.asarray(col.origin, dtype=float)
            if g.box is not None:
                shape = Shape("box", tuple(float(v) for v in g.box.size))
            elif g.cylinder is not None:
                shape = Shape("cylinder", (float(g.cylinder.radius), float(g.cylinder.length)))
            elif g.sphere is not None:
                shape = Shape("sphere", (float(g.sphere.radius),))
            elif g.mesh is not None:
                path = resolve.resolve(g.mesh.filename, what=f"link {link.name}: collision mesh",
                                       file=str(desc.urdf_path))
                scale = g.mesh.scale if g.mesh.scale is not None else (1.0, 1.0, 1.0)
                if np.isscalar(scale):
                    scale = (float(scale),) * 3
                shape = load_mesh(path, scale)
            else:
                continue
            out.append(LinkGeometry(link.name, origin, shape))
    return out
