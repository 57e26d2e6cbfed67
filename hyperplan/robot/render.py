"""A picture of a robot alone (no scene): its collision geometry at one configuration.

The robot is drawn in green, a colour no problem picture uses for anything
(scenes are grey-blue, start and goal blue and orange), so a robot picture
is not mistaken for a problem's; links in self-collision are red.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import UserError
from ..problems.render import shade, mesh_triangles, mesh_figure
from .description import RobotDescription
from .kinematics import Kinematics
from .links import link_geometries

ROBOT_RGBA = (0.18, 0.60, 0.32, 0.80)
TOUCHING_RGBA = (0.85, 0.10, 0.10, 0.90)


def render_robot(desc: RobotDescription, out: str | Path, q=None, *, touching: set[str] = frozenset(),
                 width: int = 800, height: int = 600, elev: float = 22.0, azim: float = 35.0,
                 title: str | None = None) -> Path:
    """Write a PNG of ``desc`` at ``q`` (default home); ``touching`` links are drawn red."""
    out = Path(out)
    if out.suffix.lower() != ".png":
        raise UserError(f"expected a .png file name, got {out.name!r}", field="--output")
    q = desc.home if q is None else np.asarray(q, dtype=float)
    geoms = link_geometries(desc)
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, desc.other_joints)
    kin.set_frames([(g.link, g.origin) for g in geoms])
    frames = kin.frames(np.asarray(q, dtype=float)[None, :])[0]
    tris, colors = [], []
    for g, pose in zip(geoms, frames):
        t = mesh_triangles(g.shape, pose)
        tris.append(t)
        colors.append(shade(t, TOUCHING_RGBA if g.link in touching else ROBOT_RGBA))
    fig, ax, all_tris, dpi = mesh_figure(tris, colors, width, height)
    from matplotlib.patches import Patch
    pts = all_tris.reshape(-1, 3) if len(all_tris) else np.zeros((1, 3))
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 0.1)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.tick_params(labelsize=7)
    ax.set_title(title or f"{desc.name} at home ({len(geoms)} collision geometries)", fontsize=10)
    handles = [Patch(color=ROBOT_RGBA[:3], label="robot")]
    if touching:
        handles.append(Patch(color=TOUCHING_RGBA[:3], label="links in collision"))
    fig.legend(handles=handles, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.subplots_adjust(left=0, right=1, bottom=0.05, top=0.95)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    return out
