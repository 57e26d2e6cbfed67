"""An offscreen picture of a problem: the scene, the robot at its start and at its goal.

Matplotlib's 3D axes on the Agg canvas (no display): every scene object and
every link collision geometry becomes triangles (trimesh), all in one
``Poly3DCollection`` so that faces are depth-sorted together, shaded by one
directional light. Links that do not move between start and goal (a base,
a torso, Baxter's other arm) are drawn once, in grey; the moving links are
blue at the start and orange at the goal.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import UserError
from ..robot.kinematics import Kinematics
from ..robot.model import RobotModel
from .problem import load_problem

SCENE_RGBA = (0.62, 0.66, 0.72, 0.30)
STATIC_RGBA = (0.45, 0.45, 0.48, 0.55)
START_RGBA = (0.16, 0.42, 0.78, 0.55)
GOAL_RGBA = (0.95, 0.50, 0.08, 0.85)
TARGET_RGBA = (0.85, 0.1, 0.1, 0.9)
LIGHT = np.array([0.35, -0.45, 0.82]) / np.linalg.norm([0.35, -0.45, 0.82])


def mesh_triangles(shape, pose: np.ndarray) -> np.ndarray:
    mesh = shape.to_trimesh()
    v = np.asarray(mesh.vertices, dtype=float) @ pose[:3, :3].T + pose[:3, 3]
    return v[np.asarray(mesh.faces)]


def shade(tris: np.ndarray, rgba) -> np.ndarray:
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.divide(n, norm, out=np.zeros_like(n), where=norm > 0)
    k = 0.55 + 0.45 * np.abs(n @ LIGHT)
    colors = np.tile(np.asarray(rgba, dtype=float), (len(tris), 1))
    colors[:, :3] *= k[:, None]
    return colors


def frame_axes(ax, points: np.ndarray, prob, *, elev: float, azim: float | None, title: str | None) -> None:
    """Cube limits around ``points``, the camera (default: behind the robot's shoulder), labels, title."""
    pts = points if len(points) else np.zeros((1, 3))
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 0.1)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    if azim is None:
        c = np.mean([o.pose[:3, 3] for o in prob.scene.obstacles], axis=0) if prob.scene.obstacles else [1, 0, 0]
        azim = math.degrees(math.atan2(c[1], c[0])) + 180.0 + 55.0
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.tick_params(labelsize=7)
    ax.set_title(title or f"{prob.id} ({prob.robot.name})", fontsize=10)



def mesh_figure(tris: list, colors: list, width: int, height: int):
    """An off-screen figure of ``width`` x ``height`` pixels with one 3-D axis showing the triangle arrays
    ``tris`` in ``colors``; returns (figure, axis, all triangles as one array, dpi)."""
    all_tris = np.concatenate(tris) if tris else np.zeros((0, 3, 3))
    all_colors = np.concatenate(colors) if colors else np.zeros((0, 4))

    import matplotlib
    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    dpi = 100
    fig = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
    ax = fig.add_subplot(projection="3d")
    ax.add_collection3d(Poly3DCollection(all_tris, facecolors=all_colors, edgecolors="none"))
    return fig, ax, all_tris, dpi


def render_problem(path: str | Path, out: str | Path, *, width: int = 800, height: int = 600,
                   elev: float = 22.0, azim: float | None = None, title: str | None = None,
                   highlight: tuple[str, ...] = ()) -> Path:
    """Write a PNG of the problem at ``path``; returns the PNG's path.

    ``highlight`` names scene objects to draw in red (e.g. the grasp target).
    """
    out = Path(out)
    if out.suffix.lower() != ".png":
        raise UserError(f"expected a .png file name, got {out.name!r}", field="--out")
    prob = load_problem(path)
    model = RobotModel(prob.robot, prob.other_joints)
    geoms = model.geometries
    kin = Kinematics(prob.robot.urdf_joints, prob.robot.root_link, prob.robot.joints, model.other_values)
    kin.set_frames([(g.link, g.origin) for g in geoms])
    at_start = kin.frames(np.asarray(prob.start)[None, :])[0]
    at_goal = kin.frames(np.asarray(prob.goal)[None, :])[0]

    tris, colors = [], []

    def add(t, rgba):
        tris.append(t)
        colors.append(shade(t, rgba))

    names = {o.name for o in prob.scene.obstacles}
    for n in highlight:
        if n not in names:
            raise UserError(f"no object {n!r} in the scene; objects: {', '.join(sorted(names))}", field="--highlight")
    for o in prob.scene.obstacles:
        add(mesh_triangles(o.shape, o.pose), TARGET_RGBA if o.name in highlight else SCENE_RGBA)
    moving = []
    for g, ps, pg in zip(geoms, at_start, at_goal):
        if np.allclose(ps, pg, atol=1e-9):
            add(mesh_triangles(g.shape, ps), STATIC_RGBA)
        else:
            moving.append((g, ps, pg))
    for g, ps, _ in moving:
        add(mesh_triangles(g.shape, ps), START_RGBA)
    for g, _, pg in moving:
        add(mesh_triangles(g.shape, pg), GOAL_RGBA)
    fig, ax, all_tris, dpi = mesh_figure(tris, colors, width, height)
    from matplotlib.patches import Patch
    frame_axes(ax, all_tris.reshape(-1, 3), prob, elev=elev, azim=azim, title=title)
    fig.legend(handles=[Patch(color=START_RGBA[:3], label="start"), Patch(color=GOAL_RGBA[:3], label="goal"),
                        Patch(color=SCENE_RGBA[:3], label="scene")], loc="lower center", ncol=3, fontsize=8,
               frameon=False)
    fig.subplots_adjust(left=0, right=1, bottom=0.05, top=0.95)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    return out
