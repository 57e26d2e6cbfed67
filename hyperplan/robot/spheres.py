"""Sphere models of a robot: each link a few spheres that cover its collision geometry.

A sphere model stands in for the meshes in fast collision checks (the
native engine's ``collision: spheres``). It is only safe if it is
*conservative*: wherever a link's mesh is, one of its spheres is too, so a
state the spheres call free is free for the meshes as well.

Where the spheres come from (:func:`robot_spheres`):

``shipped``
    A spherized URDF (every collision element a ``<sphere>``), named by the
    robot YAML's ``spheres:`` field or found next to the robot's URDF as
    ``<name>_spherized.urdf``. Such files are hand-made and need not cover
    the meshes.
``fitted``
    Our own fitting from the link's collision geometry (:func:`fit_spheres`).
``augmented`` (the default when a spherized URDF exists, else ``fitted``)
    The shipped spheres, plus fitted spheres over whatever part of the
    link's surface they leave uncovered.

Coverage is decided triangle by triangle: a ball is convex, so a triangle
whose three corners lie in one ball lies in it entirely. A link's geometry
is triangulated (meshes as they are, boxes by their faces, cylinders by a
fine inscribed prism whose distance to the round surface is added to the
inset) and triangles longer than :data:`EDGE` are split into similar ones
so that clusters can be small; every triangle is then assigned to a sphere
that holds its corners at least :data:`MARGIN` inside. So the whole surface,
not only its vertices, is inside the spheres by at least :data:`MARGIN`.
FCL's mesh tests are surface tests, so this is what conservativeness against
them needs. A sphere geometry is taken as it is (plus the margin).

How tight (:func:`fit_bounded`): where a geometry is a closed solid (boxes,
cylinders, all of Fetch's collision meshes, 5 of Baxter's 7), each fitted sphere is centred
inside it with radius ``depth + REACH``, ``depth`` being the centre's
distance to the surface. Any point of such a ball lies within
:data:`REACH` of the solid (the segment from the centre to a point outside
crosses the surface at least ``depth`` from the centre), so the model is
never more than :data:`REACH` fatter than the meshes. The spheres are
picked greedily from candidates (points moved inward from faces and
vertices by doubling depths, and an interior grid) by how many still
uncovered triangles they hold; a triangle no candidate holds is quartered
and its quarters tried again (:data:`ROUNDS` times), so the surface is then
held piecewise (:func:`uncovered_surface` checks it so). What is still left
(and geometry that is not a closed solid) goes to :func:`fit_spheres`,
which encloses triangle clusters and bounds only its count of spheres.

Inner spheres (:func:`inner_spheres`): a few balls *inside* each closed
solid (radius = the centre's distance to the surface, less
:data:`INNER_MARGIN`). One touching an obstacle means the link's solid
overlaps it: a collision, with no need to ask the meshes. The native engine
uses them to confirm most collisions without FCL.

Fitted spheres are cached in ``$HYPERPLAN_CACHE/spheres`` (default
``~/.cache/hyperplan/spheres``), keyed by a hash of the link's geometry
(mesh vertices and faces, primitive sizes, origins), the spheres it
augments and the fitting parameters.
"""

from __future__ import annotations

import hashlib
import heapq
import io
import os
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable

import numpy as np
from scipy.spatial import cKDTree

from ..errors import UserError
from ..fsio import atomic_write_bytes
from .kinematics import Kinematics
from .links import LinkGeometry, link_geometries

#: how far (m) inside a sphere every surface point of a link lies
MARGIN = 0.001
#: triangles longer than this (m) are split before fitting (small enough for spheres of REACH near a face)
EDGE = 0.01
#: the most (m) any fitted sphere reaches past a closed solid's surface, MARGIN included
REACH = 0.012
#: the same for the fine covering (see :func:`fine_spheres`), and the cell its surface candidates are
#: thinned to (twice its reach: a third of the fitting time for about 10 % more spheres)
FINE_REACH = 0.004
FINE_CELL = 0.008
#: interior grid of candidate centres, points per axis of the solid's box
GRID = 10
#: times a triangle no candidate holds is quartered and tried again
ROUNDS = 3
#: sides of the prism that stands in for a cylinder
CYLINDER_SECTIONS = 64
#: fitting stops splitting once no sphere sticks out more than this (m) past its points ...
TOLERANCE = 0.008
#: ... or the link has this many spheres
MAX_SPHERES = 32
#: inner spheres per closed geometry, at most, and the least depth (m) one may have
INNER_PER_GEOMETRY = 8
INNER_MIN_DEPTH = 0.005
#: how far (m) inside its solid an inner sphere stays
INNER_MARGIN = 1e-4
SOURCES = ("auto", "shipped", "fitted", "augmented")
_FIT_VERSION = 7


@dataclass(frozen=True, eq=False)
class LinkSpheres:
    """The spheres of one link; centres (N, 3) in the link frame, radii (N,); its inner spheres
    (inside its closed solids; none for shipped spheres or open meshes); and its fine covering
    (:func:`fine_spheres`; none if not fitted)."""

    link: str
    centres: np.ndarray
    radii: np.ndarray
    inner_centres: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    inner_radii: np.ndarray = field(default_factory=lambda: np.zeros(0))
    fine_centres: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    fine_radii: np.ndarray = field(default_factory=lambda: np.zeros(0))


@dataclass(frozen=True, eq=False)
class SphereModel:
    """A robot's spheres, link by link, and where they came from."""

    links: list[LinkSpheres]
    source: str  # shipped, fitted or augmented
    file: str = ""  # the spherized URDF, if any

    @property
    def count(self) -> int:
        return int(sum(len(s.radii) for s in self.links))


# ---------------------------------------------------------------- spherized URDFs
def read_spherized_urdf(path: str | Path) -> dict[str, LinkSpheres]:
    """The ``<sphere>`` collision elements of every link of a URDF (centres from their origins)."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError:
        raise UserError("sphere file not found", file=str(path)) from None
    except ET.ParseError as exc:
        raise UserError(f"not valid XML: {exc}", file=str(path)) from None
    out = {}
    for link in root.findall("link"):
        centres, radii = [], []
        for col in link.findall("collision"):
            sphere = col.find("geometry/sphere")
            if sphere is None:
                continue
            origin = col.find("origin")
            try:
                xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
                r = float(sphere.get("radius"))
            except (TypeError, ValueError):
                raise UserError(f"link {link.get('name')}: a sphere needs a numeric radius and origin xyz",
                                file=str(path)) from None
            if len(xyz) != 3 or not r > 0:
                raise UserError(f"link {link.get('name')}: expected origin xyz of 3 numbers and a positive radius",
                                file=str(path))
            centres.append(xyz)
            radii.append(r)
        if radii:
            out[link.get("name")] = LinkSpheres(link.get("name"), np.array(centres, dtype=float),
                                                np.array(radii, dtype=float))
    return out


def shipped_file(desc) -> Path | None:
    """The robot's spherized URDF: the YAML's ``spheres`` field, else ``<urdf stem>_spherized.urdf`` beside it."""
    given = getattr(desc, "spheres_path", None)
    if given is not None:
        return Path(given)
    candidate = Path(desc.urdf_path).with_name(Path(desc.urdf_path).stem + "_spherized.urdf")
    return candidate if candidate.exists() else None


# ---------------------------------------------------------------- triangles
def _subdivided(tri: np.ndarray, edge: float) -> np.ndarray:
    """Triangles (F, 3, 3), each longer than ``edge`` split into n^2 similar ones (n = ceil(longest / edge))."""
    lengths = np.linalg.norm(tri - np.roll(tri, -1, axis=1), axis=2).max(axis=1)
    n_all = np.maximum(1, np.ceil(lengths / edge).astype(int))
    out = [tri[n_all == 1]]
    for n in np.unique(n_all):
        if n == 1:
            continue
        t = tri[n_all == n]
        # sub-triangles in barycentric steps of 1/n: "up" (i, j), (i+1, j), (i, j+1) and "down" ones
        ups = [((i, j), (i + 1, j), (i, j + 1)) for i in range(n) for j in range(n - i)]
        downs = [((i + 1, j), (i + 1, j + 1), (i, j + 1)) for i in range(n) for j in range(n - i - 1)]
        w = np.array([[(1 - (a + b) / n, a / n, b / n) for a, b in corners] for corners in ups + downs])
        out.append(np.einsum("skc,fcd->fskd", w, t).reshape(-1, 3, 3))
    return np.concatenate(out)


def _quartered(tri: np.ndarray) -> np.ndarray:
    """Each triangle (F, 3, 3) as its four similar quarters (cut at the edge midpoints)."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
    return np.stack([np.stack(q, axis=1) for q in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))],
                    axis=1).reshape(-1, 3, 3)


def link_triangles(geometry: LinkGeometry, edge: float = EDGE) -> tuple[np.ndarray, float]:
    """The geometry's surface as triangles (F, 3, 3) in the link frame, and how far the true surface may lie
    outside them (a cylinder's round side beyond its prism's faces; 0 otherwise)."""
    shape = geometry.shape
    slack = 0.0
    if shape.kind == "mesh":
        v, f = np.asarray(shape.vertices, dtype=float), np.asarray(shape.faces, dtype=np.int64)
    elif shape.kind == "cylinder":
        import trimesh
        r, length = shape.size
        mesh = trimesh.creation.cylinder(radius=r, height=length, sections=CYLINDER_SECTIONS)
        v, f = np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.int64)
        slack = r * (1 - np.cos(np.pi / CYLINDER_SECTIONS))
    else:
        mesh = shape.to_trimesh()
        v, f = np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.int64)
    v = v @ geometry.origin[:3, :3].T + geometry.origin[:3, 3]
    return _subdivided(v[f], edge), slack


def uncovered(tri: np.ndarray, centres: np.ndarray, radii: np.ndarray, inset: float) -> np.ndarray:
    """Mask of the triangles (F, 3, 3) whose corners are not all at least ``inset`` inside one sphere."""
    out = np.ones(len(tri), dtype=bool)
    if len(radii) == 0:
        return out
    for start in range(0, len(tri), 2048):
        t = tri[start:start + 2048]  # (B, 3, 3)
        d = np.linalg.norm(t[:, :, None, :] - centres[None, None], axis=3) - radii[None, None]  # (B, 3, S)
        out[start:start + 2048] = ~(d.max(axis=1) <= -inset).any(axis=1)
    return out


# ---------------------------------------------------------------- fitting
def _enclosing(points: np.ndarray) -> tuple[np.ndarray, float]:
    """A small ball around the points: the better of the box centre and Badoiu-Clarkson iterations."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    best_c = (lo + hi) / 2
    best_r = float(np.linalg.norm(points - best_c, axis=1).max())
    c = best_c.copy()
    for i in range(1, 60):
        d = np.linalg.norm(points - c, axis=1)
        far = int(d.argmax())
        if d[far] < best_r:
            best_c, best_r = c.copy(), float(d[far])
        c += (points[far] - c) / (i + 1)
    d = float(np.linalg.norm(points - c, axis=1).max())
    return (c, d) if d < best_r else (best_c, best_r)


def _axes(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Principal axes (rows) of the points and their extents along them, longest first."""
    centred = points - points.mean(axis=0)
    axes = np.linalg.svd(centred[:: max(1, len(points) // 2000)], full_matrices=False)[2]
    proj = centred @ axes.T
    return axes, proj.max(axis=0) - proj.min(axis=0)


def _excess(points: np.ndarray, radius: float) -> float:
    """How far a ball of this radius around the points sticks out past them, roughly.

    A slice of a tube or a round lump has a ball about as big as half its
    middle extent; more than that is slack that splitting can remove.
    """
    if len(points) < 2:
        return 0.0
    _, ext = _axes(points)
    return radius - 0.5 * float(np.sort(ext)[-2]) if len(ext) > 1 else radius


def _box_ball(points: np.ndarray) -> float:
    """Radius of the ball around the points' box centre that holds them (a quick size estimate)."""
    centre = (points.min(axis=0) + points.max(axis=0)) / 2
    return float(np.sqrt(((points - centre) ** 2).sum(axis=1).max()))


def _split(tri: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two halves of the triangles: a cut through the middle of their centroids across one principal
    axis, the one whose halves need the least ball volume."""
    centroids = tri.mean(axis=1)
    axes, _ = _axes(centroids) if len(centroids) > 1 else (np.eye(3), None)
    best, best_volume = None, np.inf
    for axis in axes:
        proj = (centroids - centroids.mean(axis=0)) @ axis
        left = proj < 0.5 * (proj.min() + proj.max())
        if left.all() or not left.any():
            continue
        volume = _box_ball(tri[left].reshape(-1, 3)) ** 3 + _box_ball(tri[~left].reshape(-1, 3)) ** 3
        if volume < best_volume:
            best, best_volume = left, volume
    if best is None:  # degenerate (all centroids equal): split by index
        best = np.arange(len(tri)) < len(tri) // 2
    return tri[best], tri[~best]


def fit_spheres(tri: np.ndarray, inset: float, tolerance: float = TOLERANCE,
                max_spheres: int = MAX_SPHERES) -> tuple[np.ndarray, np.ndarray]:
    """Few spheres, each triangle (F, 3, 3) with all three corners at least ``inset`` inside one of them.

    Starts from one ball around every corner and keeps cutting the
    triangles of the ball that sticks out most (:func:`_excess`) in two
    across their longest axis, until no ball sticks out more than
    ``tolerance`` or there are ``max_spheres``. Each ball encloses the
    corners of its own triangles, so coverage holds at every step.
    """
    tri = np.asarray(tri, dtype=float).reshape(-1, 3, 3)
    if len(tri) == 0:
        return np.zeros((0, 3)), np.zeros(0)
    clusters = [tri]
    balls = [_enclosing(tri.reshape(-1, 3))]
    excess = [_excess(tri.reshape(-1, 3), balls[0][1])]
    while len(balls) < max_spheres:
        k = int(np.argmax(excess))
        if excess[k] <= tolerance or len(clusters[k]) < 2:
            break
        halves = _split(clusters.pop(k))
        balls.pop(k)
        excess.pop(k)
        for h in halves:
            pts = h.reshape(-1, 3)
            clusters.append(h)
            balls.append(_enclosing(pts))
            excess.append(_excess(pts, balls[-1][1]))
    centres = np.array([c for c, _ in balls])
    radii = np.array([r + inset + 1e-9 for _, r in balls])  # (+1e-9: the farthest corner is on the ball)
    return centres, radii


def solid_of(geometry: LinkGeometry):
    """The geometry as a trimesh in the link frame (a cylinder as the prism :func:`link_triangles` uses)."""
    import trimesh
    shape = geometry.shape
    if shape.kind == "mesh":
        mesh = trimesh.Trimesh(np.asarray(shape.vertices, dtype=float), np.asarray(shape.faces, dtype=np.int64))
    elif shape.kind == "cylinder":
        r, length = shape.size
        mesh = trimesh.creation.cylinder(radius=r, height=length, sections=CYLINDER_SECTIONS)
    else:
        mesh = shape.to_trimesh()
    mesh.apply_transform(geometry.origin)
    return mesh


def _candidates(solid, tri: np.ndarray, reach: float, cell: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Candidate centres inside the solid and their distances to its surface.

    Surface points (the triangles' centroids thinned to one per ``cell``
    (default ``reach``), and the solid's vertices) moved inward along their
    normals by doubling depths from ``reach / 2``, and an interior grid."""
    import trimesh
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
    cells = np.floor(tri.mean(axis=1) / (cell or reach)).astype(np.int64)
    _, first = np.unique(cells, axis=0, return_index=True)
    points = np.vstack([tri.mean(axis=1)[first], solid.vertices])
    normals = np.vstack([normals[first], solid.vertex_normals])
    half = 0.5 * float(solid.extents.max())
    depths = reach * 2.0 ** np.arange(-1, 16)
    depths = depths[depths < half]
    centres = [(points[None] - depths[:, None, None] * normals[None]).reshape(-1, 3)]
    lo, hi = solid.bounds
    axes = [np.linspace(lo[i], hi[i], GRID + 2)[1:-1] for i in range(3)]
    centres.append(np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3))
    centres = np.vstack(centres)
    centres = centres[solid.contains(centres)]
    if len(centres) == 0:
        return centres, np.zeros(0)
    _, depth, _ = trimesh.proximity.closest_point(solid, centres)
    return centres, np.asarray(depth, dtype=float)


def _greedy_cover(tri: np.ndarray, centres: np.ndarray, radii: np.ndarray, inset: float,
                  left: np.ndarray) -> list[int]:
    """Indices of balls that hold the ``left`` triangles, most newly held first (lazy greedy set cover);
    clears ``left`` for every triangle held."""
    idx = np.flatnonzero(left)
    sub = tri[idx]
    mid = sub.mean(axis=1)
    spread = float(np.linalg.norm(sub - mid[:, None], axis=2).max()) if len(sub) else 0.0
    near = cKDTree(mid).query_ball_point(centres, np.maximum(radii - inset, 0.0) + spread)
    holds = []
    for c, r, cand in zip(centres, radii, near):
        cand = np.asarray(cand, dtype=np.int64)
        if len(cand):
            far = np.linalg.norm(sub[cand] - c, axis=2).max(axis=1)
            cand = cand[far <= r - inset]
        holds.append(idx[cand])
    heap = [(-len(h), k) for k, h in enumerate(holds) if len(h)]
    heapq.heapify(heap)
    chosen = []
    while heap and left.any():
        _, k = heapq.heappop(heap)
        gain = int(left[holds[k]].sum())
        if gain == 0:
            continue
        if heap and gain < -heap[0][0]:
            heapq.heappush(heap, (-gain, k))   # a stale gain: re-rank it
            continue
        chosen.append(k)
        left[holds[k]] = False
    return chosen


def fit_bounded(tri: np.ndarray, solid, inset: float, reach: float = REACH,
                rounds: int = ROUNDS, cell: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Spheres centred inside the closed ``solid``, radius = depth + ``reach`` (so none reaches more
    than ``reach`` past it), that hold the surface of the triangles ``tri`` (F, 3, 3) with
    ``inset``; and the triangles they leave (finest subdivision).

    Candidates come from :func:`_candidates` and are picked by
    :func:`_greedy_cover`. A triangle no candidate holds (at a corner
    sharper than ``reach`` allows for its size) is split in four and its
    quarters tried again, up to ``rounds`` times: the surface is then held
    piecewise (see :func:`uncovered_surface`).
    """
    tri = np.asarray(tri, dtype=float).reshape(-1, 3, 3)
    out_c, out_r = [np.zeros((0, 3))], [np.zeros(0)]
    for k in range(rounds + 1):
        if k > 0:
            tri = _quartered(tri)
            tri = tri[uncovered(tri, np.vstack(out_c), np.concatenate(out_r), inset)]
        if len(tri) == 0:
            break
        centres, depth = _candidates(solid, tri, reach, cell)
        radii = depth + reach
        left = np.ones(len(tri), dtype=bool)
        chosen = _greedy_cover(tri, centres, radii, inset, left)
        out_c.append(centres[chosen])
        out_r.append(radii[chosen])
        tri = tri[left]
    return np.vstack(out_c), np.concatenate(out_r), tri


def uncovered_surface(tri: np.ndarray, centres: np.ndarray, radii: np.ndarray, inset: float,
                      rounds: int = ROUNDS) -> np.ndarray:
    """Mask of the triangles (F, 3, 3) whose surface the spheres do not hold ``inset`` inside:
    a triangle is held when one sphere holds its corners, or, up to ``rounds`` levels down, when
    each of its four quarters is held."""
    tri = np.asarray(tri, dtype=float).reshape(-1, 3, 3)
    out = uncovered(tri, centres, radii, inset)
    if rounds == 0 or not out.any():
        return out
    idx = np.flatnonzero(out)
    for i in idx:
        out[i] = uncovered_surface(_quartered(tri[i:i + 1]), centres, radii, inset, rounds - 1).any()
    return out


def fit_geometry(tri: np.ndarray, geometry: LinkGeometry, inset: float,
                 reach: float = REACH, cell: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Spheres holding the triangles ``tri`` of one collision geometry: :func:`fit_bounded` where the
    geometry is a closed solid, :func:`fit_spheres` for what that leaves (or for an open mesh)."""
    if len(tri) == 0:
        return np.zeros((0, 3)), np.zeros(0)
    solid = solid_of(geometry)
    if not solid.is_watertight:
        return fit_spheres(tri, inset)
    centres, radii, left = fit_bounded(tri, solid, inset, reach, cell=cell)
    if len(left):
        c, r = fit_spheres(left, inset)
        centres, radii = np.vstack([centres, c]), np.concatenate([radii, r])
    return centres, radii


def inner_spheres(geometry: LinkGeometry, count: int = INNER_PER_GEOMETRY,
                  min_depth: float = INNER_MIN_DEPTH) -> tuple[np.ndarray, np.ndarray]:
    """Up to ``count`` balls inside the closed solid of ``geometry`` (none if it is not closed).

    The candidates of :func:`_candidates`, deepest first; a candidate is
    skipped if its centre lies within ``0.7 r + 0.3 r'`` of a ball already
    taken (r that ball's radius, r' its own), which spreads the balls over
    the solid instead of stacking them in its thickest part. A ball's radius
    is its centre's distance to the surface less :data:`INNER_MARGIN`, so it
    lies inside the solid.
    """
    if geometry.shape.kind == "sphere":
        r = geometry.shape.size[0] - INNER_MARGIN
        return (geometry.origin[:3, 3][None].copy(), np.array([r])) if r > 0 else (np.zeros((0, 3)), np.zeros(0))
    solid = solid_of(geometry)
    if not solid.is_watertight:
        return np.zeros((0, 3)), np.zeros(0)
    tri, _ = link_triangles(geometry)
    centres, depth = _candidates(solid, tri, REACH)
    taken: list[int] = []
    for i in np.argsort(-depth, kind="stable"):
        if len(taken) >= count or depth[i] < min_depth:
            break
        if any(np.linalg.norm(centres[i] - centres[j]) < 0.7 * depth[j] + 0.3 * depth[i] for j in taken):
            continue
        taken.append(int(i))
    return centres[taken].reshape(-1, 3), depth[taken] - INNER_MARGIN


# ---------------------------------------------------------------- the model
def _cache_dir() -> Path:
    env = os.environ.get("HYPERPLAN_CACHE")
    base = Path(env) if env else Path.home() / ".cache" / "hyperplan"
    return base / "spheres"


def _geometry_key(geoms: list[LinkGeometry], base: LinkSpheres | None, margin: float, reach: float = REACH,
                  cell: float | None = None) -> str:
    h = hashlib.sha256()
    h.update(repr((_FIT_VERSION, EDGE, CYLINDER_SECTIONS, margin, TOLERANCE, MAX_SPHERES, reach, GRID, ROUNDS,
                   INNER_PER_GEOMETRY, INNER_MIN_DEPTH, INNER_MARGIN) + ((cell,) if cell is not None else ())).encode())
    for g in geoms:
        s = g.shape
        h.update(s.kind.encode())
        h.update(repr(tuple(float(v) for v in s.size)).encode())
        h.update(np.ascontiguousarray(g.origin, dtype=float).tobytes())
        if s.kind == "mesh":
            h.update(np.ascontiguousarray(s.vertices, dtype=float).tobytes())
            h.update(np.ascontiguousarray(s.faces, dtype=np.int64).tobytes())
    if base is not None:
        h.update(np.ascontiguousarray(base.centres, dtype=float).tobytes())
        h.update(np.ascontiguousarray(base.radii, dtype=float).tobytes())
    return h.hexdigest()[:32]


def _cover(geoms: list[LinkGeometry], given_c: np.ndarray, given_r: np.ndarray, margin: float, reach: float,
           cell: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The given spheres plus what covers the rest of a link's geometry: sphere geometries as they
    are (plus ``margin``), and fitted spheres (:func:`fit_geometry` with ``reach``) over every
    triangle the given spheres do not hold."""
    centres, radii = [given_c], [given_r]
    for g in geoms:
        if g.shape.kind == "sphere":
            centres.append(g.origin[:3, 3][None])
            radii.append(np.array([g.shape.size[0] + margin]))
            continue
        tri, slack = link_triangles(g)
        inset = margin + slack
        c, r = fit_geometry(tri[uncovered(tri, given_c, given_r, inset)], g, inset, max(reach, 2 * inset), cell=cell)
        centres.append(c)
        radii.append(r)
    return np.vstack(centres), np.concatenate(radii)


def link_spheres(link: str, geoms: list[LinkGeometry], base: LinkSpheres | None = None,
                 margin: float = MARGIN, cache: bool = True, on_fit: Callable[[], None] | None = None) -> LinkSpheres:
    """Spheres covering one link's geometry: ``base`` plus fitted spheres over what it leaves uncovered.

    Sphere geometries are used as they are (radius + margin); the rest is
    triangulated and fitted. The result is cached by the geometry's contents.
    """
    path = _cache_dir() / f"{_geometry_key(geoms, base, margin)}.npz"
    names = ("centres", "radii", "inner_centres", "inner_radii")
    if cache and (hit := _load(path, names)) is not None:
        return LinkSpheres(link, *hit)
    if on_fit:
        on_fit()
    given = (np.zeros((0, 3)), np.zeros(0)) if base is None else (base.centres, base.radii)
    centres, radii = _cover(geoms, *given, margin, REACH)
    inner = [inner_spheres(g) for g in geoms]
    out = LinkSpheres(link, centres, radii,
                      np.vstack([np.zeros((0, 3))] + [c for c, _ in inner]),
                      np.concatenate([np.zeros(0)] + [r for _, r in inner]))
    if cache:
        _store(path, **{n: getattr(out, n) for n in names})
    return out


def _load(path: Path, names: tuple[str, ...]) -> tuple[np.ndarray, ...] | None:
    """The arrays ``names`` of a cache entry, or None if it is missing or damaged (then refitted and rewritten)."""
    if not path.exists():
        return None
    try:
        with np.load(path) as data:
            return tuple(data[n] for n in names)
    except (OSError, ValueError, KeyError):
        return None


def _store(path: Path, **arrays: np.ndarray) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()     # the same bytes np.savez writes to a file
    np.savez(buf, **arrays)
    atomic_write_bytes(path, buf.getvalue())


def fine_spheres(geoms: list[LinkGeometry], margin: float = MARGIN, reach: float = FINE_REACH,
                 cell: float = FINE_CELL, cache: bool = True,
                 on_fit: Callable[[], None] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A link's fine covering: fitted spheres alone (no shipped ones, which reach further past the
    meshes), centred in the closed solids with radius = depth + ``reach``; sphere geometries as they
    are (plus the margin). Empty when the link is spheres only (its covering is already exact).

    The native engine asks it only where the link's spheres hit something: it covers the meshes
    too, so a miss is a miss, and since it reaches a third as far past them it settles most of the
    states that are within the spheres' reach of contact but clear of it, without a mesh test.
    More spheres than the covering, and slower to fit (about 30 CPU-seconds for Fetch's moving links and
    50 for Baxter's left arm here, once: cached like the rest)."""
    if all(g.shape.kind == "sphere" for g in geoms):
        return np.zeros((0, 3)), np.zeros(0)
    path = _cache_dir() / f"fine-{_geometry_key(geoms, None, margin, reach, cell)}.npz"
    if cache and (hit := _load(path, ("centres", "radii"))) is not None:
        return hit
    if on_fit:
        on_fit()
    out = _cover(geoms, np.zeros((0, 3)), np.zeros(0), margin, reach, cell)
    if cache:
        _store(path, centres=out[0], radii=out[1])
    return out


def moving_links(desc) -> set[str]:
    """The links that move with the robot's joints (not rigidly on its root)."""
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, dict(desc.other_joints))
    names = [link.name for link in desc.urdf.robot.links]
    kin.set_frames([(name, np.eye(4)) for name in names])
    return {name for name, anchor in zip(names, kin.frame_anchors) if anchor >= 0}


def robot_spheres(desc, source: str = "auto", geometries: list[LinkGeometry] | None = None,
                  cache: bool = True, fine: bool = True) -> SphereModel:
    """The sphere model of a robot (see the module docstring for ``source``); with ``fine``, every
    link that moves also gets its fine covering (:func:`fine_spheres`; not for ``shipped``)."""
    if source not in SOURCES:
        raise UserError(f"spheres: expected one of {', '.join(SOURCES)}, got {source!r}")
    geoms = geometries if geometries is not None else link_geometries(desc)
    by_link: dict[str, list[LinkGeometry]] = {}
    for g in geoms:
        by_link.setdefault(g.link, []).append(g)
    file = shipped_file(desc)
    if source == "auto":
        source = "augmented" if file is not None else "fitted"
    if source in ("shipped", "augmented") and file is None:
        raise UserError(f"spheres: {source} spheres need a spherized URDF (the robot's `spheres:` field, "
                        f"or {Path(desc.urdf_path).stem}_spherized.urdf beside its URDF)", file=str(desc.file))
    shipped = read_spherized_urdf(file) if file is not None and source != "fitted" else {}
    told = []

    def on_fit() -> None:  # fitting takes a minute or so: say why nothing seems to happen, once
        if not told:
            told.append(True)
            print(f"hyperplan: fitting the sphere model of {desc.name} (once; cached in {_cache_dir()})",
                  file=sys.stderr, flush=True)

    links = []
    if source == "shipped":
        links = [shipped[name] for name in shipped]
    else:
        for name in dict.fromkeys(list(by_link) + list(shipped)):
            if name in by_link:  # (a shipped link without collision geometry has nothing to cover)
                links.append(link_spheres(name, by_link[name], shipped.get(name), cache=cache, on_fit=on_fit))
        if fine:
            moving = moving_links(desc)
            for i, s in enumerate(links):
                if s.link in moving:
                    c, r = fine_spheres(by_link[s.link], cache=cache, on_fit=on_fit)
                    links[i] = replace(s, fine_centres=c, fine_radii=r)
    links = [s for s in links if len(s.radii)]
    return SphereModel(links, source, str(file) if file is not None and source != "fitted" else "")
