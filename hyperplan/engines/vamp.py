"""``collision: vamp``: which robots VAMP covers, and a scene as VAMP's shapes.

VAMP (KavrakiLab, Apache-2.0) generates SIMD sphere forward kinematics and
collision checks per robot; the native engine compiles the headers of the
vamp-planner sdist that setup caches (``docs/vamp.md``). This module is pure
Python and loads no engine; :mod:`hyperplan.engines.vamp_check` refuses a run before
anything is written, from what the native engine says about itself in a
child process (:func:`hyperplan.engines.describe.engine_vamp`).

A robot is VAMP's when its joint names are: every planned joint is one of
VAMP's joints for that robot and every other VAMP joint is held in
``other_joints`` (a one-arm Baxter file holds the other arm there). The file
name does not matter.

Scenes, in the robot's base frame (obstacle poses already include the
scene's ``base_offset``):

* boxes become VAMP cuboids (the z-aligned kind when upright);
* cylinders become capsules: VAMP's checks skip its cylinder list, and a
  capsule of the same axis and radius holds the cylinder, so the caps make
  the obstacle up to one radius longer at each end (never shorter);
* spheres stay spheres;
* ``representation: octomap``: the octomap's cells become VAMP's point cloud
  (CAPT), one point per cell centre with the radius of the cell's
  circumscribed sphere (so every cell is covered);
* scene meshes are refused with ``representation: mesh``: VAMP has no mesh
  shape. Their octomap (``representation: octomap``) is the way to plan
  around them;
* every shape grows by the run's padding (:class:`VampOptions`), fitted down
  per obstacle where the start or goal would collide (:func:`fitted_padding`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

import numpy as np

from ..constants import OCTOMAP_RESOLUTION, VAMP_LAZY, VAMP_PADDING, VAMP_SELF_CHECK
from ..errors import UserError
from ..scene.octomap import occupied_cells

#: VAMP's robots, for messages when the engine cannot say (VAMP not built, no AVX2)
VAMP_ROBOT_NAMES = ("Fetch", "Baxter", "Panda", "UR5")


@dataclass(frozen=True)
class VampOptions:
    """What ``collision: vamp`` adds to VAMP's own check, where VAMP's spheres fall short of the meshes.

    ``padding``: metres every obstacle grows by on every side before VAMP checks it.
    ``self_check``: after VAMP, self-collisions are checked again with our sphere model
    (which covers the meshes), a hit confirmed on the meshes; on an edge at the states the
    meshes' own motion validator checks. True: every pair the meshes check; a tuple of link
    names: the pairs with one of those links (cheaper, e.g. Fetch's head and base); False: none.
    ``lazy``: a run that stops at its first solution (the speed losses) plans with VAMP alone,
    then checks its solution path with the self check, inside the run's time, and plans again
    with the self check on every state only when the path self-collides (False: on every state
    from the start). The path a run returns has had the same self check either way.
    """

    padding: float = VAMP_PADDING
    self_check: bool | tuple[str, ...] = VAMP_SELF_CHECK
    lazy: bool = VAMP_LAZY

    @classmethod
    def of(cls, job) -> "VampOptions":
        own = job.vamp_self_check
        return cls(float(job.vamp_padding), own if isinstance(own, bool) else tuple(own), bool(job.vamp_lazy))

    def checks_lazily(self) -> bool:
        """Whether runs check their solution path rather than every state: ``lazy``, with a self check."""
        return self.lazy and bool(self.self_check)

    def self_links(self) -> tuple[str, ...] | None:
        """The links whose pairs the self check covers (None: every pair)."""
        return None if isinstance(self.self_check, bool) else self.self_check


#: the options of a job that names none (frozen, so one instance serves as every default)
DEFAULT_VAMP_OPTIONS = VampOptions()


def _known(robots: list[dict]) -> str:
    names = [r["name"] for r in robots] or [n.lower() for n in VAMP_ROBOT_NAMES]
    return ", ".join(names)


def match_robot(joints: Iterable[str], held: dict[str, float], robots: list[dict],
                robot_name: str = "") -> tuple[str, list[int], list[float]]:
    """``(vamp robot, qindex, held values)`` of a robot planning ``joints`` with ``held`` fixed.

    ``qindex[j]`` is the index in ``joints`` of VAMP's joint j, or -1 when it
    is held (its value in ``held values``). Raises :class:`UserError` when no
    VAMP robot has these joints.
    """
    joints = list(joints)
    for r in robots:
        names = list(r["joints"])
        if not set(joints) <= set(names):
            continue
        missing = [n for n in names if n not in joints and n not in held]
        if missing:
            raise UserError(f"collision: vamp: robot {robot_name or '?'} plans joints of VAMP's {r['name']}, "
                            f"but VAMP's joint(s) {', '.join(missing)} are neither planned nor held in "
                            "other_joints")
        qindex = [joints.index(n) if n in joints else -1 for n in names]
        values = [0.0 if n in joints else float(held[n]) for n in names]
        return r["name"], qindex, values
    raise UserError(f"collision: vamp: robot {robot_name or '?'} (joints {', '.join(joints)}) is none of VAMP's "
                    f"robots; vamp covers {_known(robots)} (matched by joint names)")


def robot_match(desc, other_joints: dict[str, float] | None, robots: list[dict]) -> tuple[str, list[int], list[float]]:
    """:func:`match_robot` for a :class:`~hyperplan.robot.description.RobotDescription` and a problem's held joints."""
    held = dict(desc.other_joints)
    held.update(other_joints or {})
    return match_robot(desc.joints, held, robots, desc.name)


def check_scene(scene, representation: str, file: str | None = None) -> None:
    """One line refusing a scene VAMP cannot hold under ``representation``."""
    if representation == "octomap":
        return
    meshes = [o.name for o in scene.obstacles if o.shape.kind == "mesh"]
    if meshes:
        raise UserError(f"collision: vamp: scene {scene.name} has mesh obstacle(s) {', '.join(meshes[:3])}"
                        f"{' ...' if len(meshes) > 3 else ''}; VAMP has no mesh shape: use representation: "
                        "octomap (its cells become VAMP's point cloud)", file=file)


def _shape_row(o, pad: float) -> tuple[str, np.ndarray] | None:
    """One obstacle as a row of VAMP's cuboids, capsules or spheres, grown by ``pad`` on every side."""
    pose = np.asarray(o.pose, dtype=float)
    rot, centre = pose[:3, :3], pose[:3, 3]
    if o.shape.kind == "box":
        half = np.asarray(o.shape.size, dtype=float) / 2.0 + pad
        return "cuboids", np.concatenate([centre, rot[:, 0], rot[:, 1], rot[:, 2], half])
    if o.shape.kind == "cylinder":
        radius, length = (float(v) for v in o.shape.size)
        axis = rot[:, 2] * length / 2.0
        return "capsules", np.concatenate([centre + axis, centre - axis, [radius + pad]])
    if o.shape.kind == "sphere":
        return "spheres", np.concatenate([centre, [float(o.shape.size[0]) + pad]])
    return None


_WIDTH = {"cuboids": 15, "capsules": 7, "spheres": 4}


def _arrays(rows: dict[str, list], points: np.ndarray, point_radius: float) -> dict:
    out = {k: np.array(rows.get(k, []), dtype=float).reshape(-1, w) for k, w in _WIDTH.items()}
    out["points"] = np.ascontiguousarray(points, dtype=float).reshape(-1, 3)
    out["point_radius"] = float(point_radius)
    return out


def scene_arrays(scene, representation: str = "mesh", resolution: float = OCTOMAP_RESOLUTION,
                 padding: float | Sequence[float] = 0.0) -> dict:
    """The keyword arguments of ``_native.VampChecker`` for ``scene`` (cuboids, capsules, spheres, points).

    ``padding`` (metres) grows the obstacles by that much on every side (half extents, radii, the
    point radius): VAMP's spheres sit millimetres inside the links' meshes, so a pad keeps the
    states VAMP calls free off the meshes' obstacles (``docs/vamp.md``). A sequence gives one pad
    per obstacle of the scene (primitives only).
    """
    if representation == "octomap":
        if not np.isscalar(padding):
            raise ValueError("an octomap's cells take one padding")
        cells = occupied_cells(scene, resolution)
        points = (np.asarray(cells, dtype=float) + 0.5) * resolution
        return _arrays({}, points, resolution * np.sqrt(3.0) / 2.0 + float(padding))
    check_scene(scene, representation)
    pads = [float(padding)] * len(scene.obstacles) if np.isscalar(padding) else [float(p) for p in padding]
    rows: dict[str, list] = {}
    for o, pad in zip(scene.obstacles, pads):
        row = _shape_row(o, pad)
        if row is not None:
            rows.setdefault(row[0], []).append(row[1])
    return _arrays(rows, np.zeros((0, 3)), 0.0)


def fitted_padding(scene, representation: str, resolution: float, padding: float,
                   free: Callable[[dict], bool]) -> float | list[float]:
    """``padding`` for each obstacle, or less where the problem's start or goal would collide with it.

    ``free(arrays)`` says whether start and goal are free for VAMP in the scene ``arrays``. A
    grasp's fingers sit millimetres from its object, so a full pad would wall the goal in: each
    obstacle gets the largest of padding, padding/2, ..., padding/16 and 0 that leaves both free
    against it alone (a state collides with a union of obstacles exactly when it collides with
    one of them, so the pads can be fitted one obstacle at a time). An octomap's cells share one
    radius, fitted the same way for the whole cloud.
    """
    tries = [padding / 2 ** k for k in range(5)] + [0.0]
    if padding <= 0:
        return 0.0
    if representation == "octomap":
        base = scene_arrays(scene, representation, resolution, 0.0)
        for pad in tries:
            if pad == 0.0 or free({**base, "point_radius": base["point_radius"] + pad}):
                return pad
    check_scene(scene, representation)
    pads = []
    for o in scene.obstacles:
        for pad in tries:
            row = _shape_row(o, pad)
            if pad == 0.0 or row is None or free(_arrays({row[0]: [row[1]]}, np.zeros((0, 3)), 0.0)):
                pads.append(pad)
                break
    return pads


def vamp_unavailable(info: dict | None, engine: str) -> str | None:
    """Why ``collision: vamp`` cannot run on ``engine`` (described as ``info``), or None when it can."""
    if info is None:
        return (f"collision: vamp needs the native engine; the {engine} engine has no VAMP "
                f"(engines with vamp: native, for {', '.join(VAMP_ROBOT_NAMES)})")
    if not info.get("built"):
        return ("collision: vamp is not built into this native engine (VAMP's headers or pdqsort were missing "
                "at build time: run `python -m hyperplan.robot.models`, apt-get install pdqsort-dev, then "
                "reinstall; docs/vamp.md)")
    if not info.get("cpu"):
        return "collision: vamp needs a CPU with AVX2 and FMA; this one has not (mesh and spheres still work)"
    return None
