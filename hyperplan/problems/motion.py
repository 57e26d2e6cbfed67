"""Pictures of a solution path: the end effector's trace and ghosted poses (PNG), or an animation (GIF).

The path is read with :func:`hyperplan.planning.paths.read_path` (our format or a
MoveIt trajectory) and played back in time under the robot's velocity
limits, as its duration is computed: poses and frames are equally spaced
in time, not in waypoints. Drawing follows :mod:`hyperplan.problems.render`
(matplotlib 3D on the Agg canvas, one depth-sorted triangle collection);
the GIF is written by matplotlib's Pillow writer.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import UserError
from ..planning.paths import SolutionPath, read_path
from ..robot.kinematics import Kinematics
from ..robot.model import RobotModel
from .problem import load_problem
from .render import GOAL_RGBA, SCENE_RGBA, START_RGBA, STATIC_RGBA, TARGET_RGBA, shade, mesh_triangles, frame_axes

TRACE_RGB = (0.75, 0.05, 0.15)
GHOST_RGBA = (0.42, 0.36, 0.62, 0.16)  # poses between start and goal
ROBOT_RGBA = (0.08, 0.52, 0.50, 0.85)  # the moving robot of an animation
TRACE_SAMPLES = 300


def states_at(path: SolutionPath, times: np.ndarray, velocity_limits: np.ndarray) -> np.ndarray:
    """Joint states at ``times`` (seconds from the start), each segment at its timed speed."""
    t_way = path.times(velocity_limits)
    if t_way[-1] <= 0:
        return np.repeat(path.waypoints[:1], len(times), axis=0)
    t = np.clip(np.asarray(times, dtype=float), 0.0, t_way[-1])
    return np.stack([np.interp(t, t_way, path.waypoints[:, j]) for j in range(path.waypoints.shape[1])], axis=1)


class _Scene:
    """What every picture of one problem and path shares: geometry, kinematics, the trace."""

    def __init__(self, problem_path, path_file, highlight: tuple[str, ...]):
        self.prob = load_problem(problem_path)
        robot = self.prob.robot
        self.path = read_path(path_file, robot)
        model = RobotModel(robot, self.prob.other_joints)
        self.model = model
        self.geoms = model.geometries
        self.kin = Kinematics(robot.urdf_joints, robot.root_link, robot.joints, model.other_values)
        self.kin.set_frames([(g.link, g.origin) for g in self.geoms])
        self.v = robot.velocity_limits
        self.duration = float(self.path.times(self.v)[-1])
        names = {o.name for o in self.prob.scene.obstacles}
        for n in highlight:
            if n not in names:
                raise UserError(f"no object {n!r} in the scene; objects: {', '.join(sorted(names))}",
                                field="--highlight")
        self.fixed_tris, self.fixed_colors = [], []
        for o in self.prob.scene.obstacles:
            self._add_fixed(mesh_triangles(o.shape, o.pose), TARGET_RGBA if o.name in highlight else SCENE_RGBA)
        samples = states_at(self.path, np.linspace(0, self.duration, 24), self.v)
        frames = self.kin.frames(samples)
        self.moving = [i for i in range(len(self.geoms))
                       if not np.allclose(frames[:, i], frames[:1, i], atol=1e-9)]
        for i in range(len(self.geoms)):
            if i not in self.moving:
                self._add_fixed(mesh_triangles(self.geoms[i].shape, frames[0, i]), STATIC_RGBA)
        dense = states_at(self.path, np.linspace(0, self.duration, TRACE_SAMPLES), self.v)
        self.trace = model.end_effector_pose(dense)[:, :3, 3]
        self.waypoints_ee = model.end_effector_pose(self.path.waypoints)[:, :3, 3]

    def _add_fixed(self, tris, rgba):
        self.fixed_tris.append(tris)
        self.fixed_colors.append(shade(tris, rgba))

    def pose(self, q: np.ndarray, rgba) -> tuple[np.ndarray, np.ndarray]:
        frames = self.kin.frames(np.asarray(q, dtype=float)[None, :])[0]
        tris = np.concatenate([mesh_triangles(self.geoms[i].shape, frames[i]) for i in self.moving]) \
            if self.moving else np.zeros((0, 3, 3))
        return tris, shade(tris, rgba)

    def collection(self, poses: list[tuple[np.ndarray, np.ndarray]]):
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
        tris = np.concatenate(self.fixed_tris + [t for t, _ in poses])
        colors = np.concatenate(self.fixed_colors + [c for _, c in poses])
        return Poly3DCollection(tris, facecolors=colors, edgecolors="none"), tris

    def figure(self, width: int, height: int):
        import matplotlib
        matplotlib.use("Agg", force=False)
        from matplotlib.figure import Figure
        dpi = 100
        fig = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
        return fig, fig.add_subplot(projection="3d"), dpi

    def legend(self, fig, *first):
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
        handles = [*first, Patch(color=GOAL_RGBA[:3], label="goal"),
                   Line2D([], [], color=TRACE_RGB, lw=2, label="end-effector trace"),
                   Patch(color=SCENE_RGBA[:3], label="scene")]
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
        fig.subplots_adjust(left=0, right=1, bottom=0.08, top=0.95)

    def title(self, title: str | None) -> str:
        p = self.path
        what = f"{p.planner} " if p.planner else ""
        return title or (f"{self.prob.id}: {what}{p.kind} path, {len(p.waypoints)} waypoints, "
                         f"{self.duration:.2f} s")


def render_motion(problem_path: str | Path, path_file: str | Path, out: str | Path, *, width: int = 800,
                  height: int = 600, elev: float = 22.0, azim: float | None = None, title: str | None = None,
                  highlight: tuple[str, ...] = (), poses: int = 5, frames: int = 48, fps: int = 12) -> Path:
    """Draw the motion of ``path_file`` in ``problem_path``'s scene to ``out`` (.png or .gif)."""
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in (".png", ".gif"):
        raise UserError(f"expected a .png (picture) or .gif (animation) file name, got {out.name!r}",
                        field="--out")
    if poses < 2 or frames < 2:
        raise UserError("needs at least 2", field="--poses" if poses < 2 else "--frames")
    scene = _Scene(problem_path, path_file, highlight)
    out.parent.mkdir(parents=True, exist_ok=True)
    if suffix == ".png":
        _picture(scene, out, width, height, elev, azim, title, poses)
    else:
        _animation(scene, out, width, height, elev, azim, title, frames, fps)
    return out


def _picture(scene: _Scene, out: Path, width, height, elev, azim, title, poses: int) -> None:
    fig, ax, dpi = scene.figure(width, height)
    qs = states_at(scene.path, np.linspace(0, scene.duration, poses), scene.v)
    drawn = []
    for k, q in enumerate(qs):
        drawn.append(scene.pose(q, START_RGBA if k == 0 else GOAL_RGBA if k == poses - 1 else GHOST_RGBA))
    coll, tris = scene.collection(drawn)
    ax.add_collection3d(coll)
    t = scene.trace
    ax.plot(t[:, 0], t[:, 1], t[:, 2], color=TRACE_RGB, lw=2.2, zorder=10)
    w = scene.waypoints_ee
    ax.scatter(w[:, 0], w[:, 1], w[:, 2], color=TRACE_RGB, s=14, depthshade=False, zorder=11)
    frame_axes(ax, np.concatenate([tris.reshape(-1, 3), t]), scene.prob, elev=elev, azim=azim,
               title=scene.title(title))
    from matplotlib.patches import Patch
    scene.legend(fig, Patch(color=START_RGBA[:3], label="start"),
                 Patch(color=GHOST_RGBA[:3], alpha=0.5, label=f"{poses - 2} poses, equal time apart"))
    fig.savefig(out, dpi=dpi)


def _animation(scene: _Scene, out: Path, width, height, elev, azim, title, frames: int, fps: int) -> None:
    from matplotlib.animation import FuncAnimation, PillowWriter
    fig, ax, dpi = scene.figure(width, height)
    times = np.linspace(0, scene.duration, frames)
    qs = states_at(scene.path, times, scene.v)
    goal = scene.pose(scene.path.waypoints[-1], GOAL_RGBA[:3] + (0.18,))
    coll, tris = scene.collection([scene.pose(qs[0], ROBOT_RGBA), goal])
    ax.add_collection3d(coll)
    t = scene.trace
    ax.plot(t[:, 0], t[:, 1], t[:, 2], color=TRACE_RGB, lw=1.0, alpha=0.35, ls="--")
    (done,) = ax.plot(t[:1, 0], t[:1, 1], t[:1, 2], color=TRACE_RGB, lw=2.2)
    frame_axes(ax, np.concatenate([tris.reshape(-1, 3), t]), scene.prob, elev=elev, azim=azim,
               title=scene.title(title))
    from matplotlib.patches import Patch
    scene.legend(fig, Patch(color=ROBOT_RGBA[:3], label="robot"))
    label = fig.text(0.03, 0.9, "", fontsize=9)
    state = {"coll": coll}

    def draw(k: int):
        s = k / (frames - 1)
        state["coll"].remove()
        state["coll"], _ = scene.collection([scene.pose(qs[k], ROBOT_RGBA), goal])
        ax.add_collection3d(state["coll"])
        n = max(1, int(round(s * (len(t) - 1))) + 1)
        done.set_data_3d(t[:n, 0], t[:n, 1], t[:n, 2])
        label.set_text(f"t = {times[k]:.2f} s / {scene.duration:.2f} s")
        return state["coll"], done, label

    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    anim.save(str(out), writer=PillowWriter(fps=fps), dpi=dpi)
