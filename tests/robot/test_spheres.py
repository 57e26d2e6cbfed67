"""Sphere models: reading spherized URDFs, conservative fitting, the cache, an unseen robot."""

from __future__ import annotations

import contextlib
import io
import shutil
from types import SimpleNamespace

import numpy as np
import pytest
import trimesh

from hyperplan.errors import UserError
from hyperplan.geometry import _MESH_CACHE
from hyperplan.robot import spheres as S
from hyperplan.robot.description import load_robot
from hyperplan.robot.links import link_geometries

URDF = """<?xml version="1.0"?>
<robot name="stick">
  <link name="base"><collision><geometry><box size="0.3 0.3 0.1"/></geometry></collision></link>
  <link name="upper">
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.4"/></geometry></collision>
  </link>
  <link name="lower">
    <collision><origin xyz="0 0 0.15" rpy="0.3 0 0"/><geometry><mesh filename="lower.stl"/></geometry></collision>
  </link>
  <link name="tip"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="lower"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="j3" type="fixed"><parent link="lower"/><child link="tip"/><origin xyz="0 0 0.3"/></joint>
</robot>
"""

ROBOT = """name: stick
urdf: stick.urdf
joints: [j1, j2]
end_effector: tip
home: [0.0, 0.0]
allowed_collisions: [[base, upper], [upper, lower], [lower, tip]]
"""


def write_stick(folder):
    """A robot no sphere file exists for: a box, a cylinder, a mesh (a capsule) and a sphere."""
    trimesh.creation.capsule(height=0.2, radius=0.03, count=[12, 12]).export(folder / "lower.stl")
    (folder / "stick.urdf").write_text(URDF)
    (folder / "stick.yaml").write_text(ROBOT)
    return load_robot(folder / "stick.yaml")


@pytest.fixture
def stick(tmp_path):
    return write_stick(tmp_path)


@pytest.fixture(scope="module")
def fitted(tmp_path_factory):
    """The stick fitted once for the module (a fit takes about a minute on 2 cores): its folder, its
    sphere cache, the model and what the fit printed. Tests that change the cache take a copy of it."""
    folder = tmp_path_factory.mktemp("stick")
    write_stick(folder)
    err = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stderr(err):
        mp.setenv("HYPERPLAN_CACHE", str(folder / "cache"))
        model = S.robot_spheres(load_robot(folder / "stick.yaml"))
    return SimpleNamespace(folder=folder, cache=folder / "cache" / "spheres", model=model, printed=err.getvalue())


@pytest.fixture
def fitted_copy(fitted, tmp_path, monkeypatch):
    """A private copy of the fitted stick and its cache, in ``tmp_path``, with HYPERPLAN_CACHE pointing at it."""
    shutil.copytree(fitted.folder, tmp_path, dirs_exist_ok=True)
    monkeypatch.setenv("HYPERPLAN_CACHE", str(tmp_path / "cache"))
    _MESH_CACHE.clear()
    return SimpleNamespace(stick=load_robot(tmp_path / "stick.yaml"), cache=tmp_path / "cache" / "spheres",
                           model=fitted.model)


def all_triangles_covered(model: S.SphereModel, desc) -> int:
    """How many triangles of the robot's collision geometry no single sphere of its link holds."""
    by_link = {s.link: s for s in model.links}
    missing = 0
    for g in link_geometries(desc):
        s = by_link[g.link]
        if g.shape.kind == "sphere":  # an exact sphere: some sphere must contain it
            d = np.linalg.norm(s.centres - g.origin[:3, 3], axis=1) + g.shape.size[0] - s.radii
            missing += int(not (d <= 0).any())
            continue
        tri, slack = S.link_triangles(g)
        missing += int(S.uncovered_surface(tri, s.centres, s.radii, S.MARGIN + slack).sum())
    return missing


def surface_points(centres: np.ndarray, radii: np.ndarray, per_sphere: int, seed: int) -> np.ndarray:
    """Random points on the surface of every sphere, (N * per_sphere, 3)."""
    u = np.random.default_rng(seed).normal(size=(len(radii), per_sphere, 3))
    return (centres[:, None] + radii[:, None, None] * u / np.linalg.norm(u, axis=2, keepdims=True)).reshape(-1, 3)


def test_fit_covers_every_triangle_with_the_inset():
    rng = np.random.default_rng(3)
    corners = rng.normal(size=(400, 1, 3)) * [0.2, 0.05, 0.05]
    tri = corners + rng.normal(size=(400, 3, 3)) * 0.01  # small triangles around a long blob
    centres, radii = S.fit_spheres(tri, 0.002)
    assert 1 < len(radii) <= S.MAX_SPHERES
    assert not S.uncovered(tri, centres, radii, 0.002).any()
    # tight, not merely big: 5 mm smaller and some triangle is left out
    assert S.uncovered(tri, centres, radii - 0.005, 0.0).any()


def test_bounded_fit_reaches_no_further_than_reach_past_a_closed_solid():
    solid = trimesh.creation.box(extents=[0.3, 0.08, 0.05])          # sharp corners, flat faces
    tri = S._subdivided(solid.triangles, S.EDGE)
    centres, radii, left = S.fit_bounded(tri, solid, S.MARGIN, S.REACH)
    assert len(left) == 0 and not S.uncovered_surface(tri, centres, radii, S.MARGIN).any()
    def past_box(points):
        return np.linalg.norm(np.maximum(np.abs(points) - [0.15, 0.04, 0.025], 0.0), axis=1).max()

    # points on the spheres' surfaces: none farther than REACH from the box
    assert past_box(surface_points(centres, radii, 200, seed=0)) <= S.REACH + 1e-9
    # and tight: the old cluster fit of the same triangles sticks out several times as far
    assert past_box(surface_points(*S.fit_spheres(tri, S.MARGIN), 200, seed=0)) > 2 * S.REACH


def test_subdivision_keeps_the_surface():
    tri = np.array([[[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0]]], dtype=float)
    sub = S._subdivided(tri, 0.02)
    assert len(sub) == 64  # longest edge 0.141: n = 8, n^2 similar triangles
    area = 0.5 * np.linalg.norm(np.cross(sub[:, 1] - sub[:, 0], sub[:, 2] - sub[:, 0]), axis=1).sum()
    assert area == pytest.approx(0.005)
    assert np.linalg.norm(sub - np.roll(sub, -1, axis=1), axis=2).max() <= 0.02 + 1e-12


@pytest.mark.slow   # fits the stick robot (about a minute); Fetch's model is checked in the default tier
def test_unseen_robot_gets_fitted_conservative_spheres(fitted_copy):
    stick, model = fitted_copy.stick, fitted_copy.model
    assert S.shipped_file(stick) is None
    assert model.source == "fitted"
    assert {s.link for s in model.links} == {"base", "upper", "lower", "tip"}
    assert all_triangles_covered(model, stick) == 0
    tip = next(s for s in model.links if s.link == "tip")
    assert tip.radii.tolist() == [pytest.approx(0.05 + S.MARGIN)]  # exact sphere geometry, taken as it is
    upper = next(s for s in model.links if s.link == "upper")
    # the cylinder's round side (radius 0.04) is inside with the margin: sample it densely
    a = np.linspace(0, 2 * np.pi, 720)
    z = np.linspace(0.0, 0.4, 81)
    pts = np.array([[0.04 * np.cos(t), 0.04 * np.sin(t), h] for t in a for h in z])
    d = (np.linalg.norm(pts[:, None] - upper.centres[None], axis=2) - upper.radii[None]).min(axis=1)
    assert d.max() <= -S.MARGIN + 1e-9
    # not far outside: no point of the cylinder's spheres is more than REACH from it
    p = surface_points(upper.centres, upper.radii, 100, seed=1) - [0.0, 0.0, 0.2]   # the cylinder's frame
    radial = np.maximum(np.linalg.norm(p[:, :2], axis=1) - 0.04, 0.0)
    axial = np.maximum(np.abs(p[:, 2]) - 0.2, 0.0)
    assert np.hypot(radial, axial).max() <= S.REACH + 1e-6


@pytest.mark.slow   # fits the stick robot (about a minute); Fetch's model is checked in the default tier
def test_inner_spheres_lie_inside_each_solid(fitted_copy):
    """Inner spheres confirm collisions without the meshes, so every point of them must be in the solid."""
    stick, model = fitted_copy.stick, fitted_copy.model
    geoms = {g.link: g for g in link_geometries(stick)}
    counts = {}
    for s in model.links:
        counts[s.link] = len(s.inner_radii)
        if geoms[s.link].shape.kind == "sphere":
            continue   # (its triangulation is inscribed in it; checked exactly below)
        solid = S.solid_of(geoms[s.link])
        pts = surface_points(s.inner_centres, s.inner_radii, 200, seed=2)
        # inside (or on) the solid: positive signed distance means inside for trimesh
        assert trimesh.proximity.signed_distance(solid, pts).min() >= S.INNER_MARGIN - 1e-6, s.link
        # spread out, not stacked: no centre inside another ball's inner 70 %
        d = np.linalg.norm(s.inner_centres[:, None] - s.inner_centres[None], axis=2)
        np.fill_diagonal(d, np.inf)
        assert (d >= 0.7 * (s.inner_radii[None, :] + S.INNER_MARGIN) - 1e-9).all(), s.link
    # box, cylinder and capsule are closed solids thick enough for the most balls; the sphere is its own ball
    assert counts == {"base": S.INNER_PER_GEOMETRY, "upper": S.INNER_PER_GEOMETRY,
                      "lower": S.INNER_PER_GEOMETRY, "tip": 1}
    tip = next(s for s in model.links if s.link == "tip")
    assert tip.inner_radii[0] == pytest.approx(0.05 - S.INNER_MARGIN)


@pytest.mark.slow   # fits the stick robot (about a minute); Fetch's model is checked in the default tier
def test_fine_spheres_cover_tighter_on_the_moving_links(fitted_copy):
    """The fine covering holds the surface too (a miss there is a miss), reaches no more than
    FINE_REACH past a closed solid, and is fitted only for links that move and are not spheres."""
    stick, model = fitted_copy.stick, fitted_copy.model
    fine = {s.link: len(s.fine_radii) for s in model.links}
    assert fine["base"] == 0 and fine["tip"] == 0 and fine["upper"] > 0 and fine["lower"] > 0
    as_fine = S.SphereModel([S.LinkSpheres(s.link, s.fine_centres, s.fine_radii) for s in model.links
                             if s.link in ("upper", "lower")], "fine")
    geoms = [g for g in link_geometries(stick) if g.link in ("upper", "lower")]
    missing = 0
    for g in geoms:
        s = next(x for x in as_fine.links if x.link == g.link)
        tri, slack = S.link_triangles(g)
        missing += int(S.uncovered_surface(tri, s.centres, s.radii, S.MARGIN + slack).sum())
    assert missing == 0
    upper = next(s for s in model.links if s.link == "upper")
    p = surface_points(upper.fine_centres, upper.fine_radii, 100, seed=1) - [0.0, 0.0, 0.2]  # the cylinder's frame
    past = np.hypot(np.maximum(np.linalg.norm(p[:, :2], axis=1) - 0.04, 0.0), np.maximum(np.abs(p[:, 2]) - 0.2, 0.0))
    assert past.max() <= S.FINE_REACH + 1e-6
    # and tighter than the covering it refines, which reaches REACH past the cylinder
    q = surface_points(upper.centres, upper.radii, 100, seed=1) - [0.0, 0.0, 0.2]
    coarse_past = np.hypot(np.maximum(np.linalg.norm(q[:, :2], axis=1) - 0.04, 0.0), np.maximum(np.abs(q[:, 2]) - 0.2, 0.0))
    assert coarse_past.max() > 2 * S.FINE_REACH
    assert S.robot_spheres(stick, fine=False).links[1].fine_radii.size == 0


@pytest.mark.slow   # fits the stick robot (about a minute); Fetch's model is checked in the default tier
def test_cache_is_keyed_by_mesh_contents(fitted, fitted_copy, tmp_path, capsys):
    stick, cache, first = fitted_copy.stick, fitted_copy.cache, fitted_copy.model
    # a fit says so once (it can take a minute); a model from the cache says nothing
    assert fitted.printed.count("fitting the sphere model of stick") == 1
    files = sorted(cache.glob("*.npz"))
    # one entry per link, and one per fine covering (the moving links but the sphere)
    assert len([f for f in files if not f.name.startswith("fine-")]) == 4
    assert len([f for f in files if f.name.startswith("fine-")]) == 2
    again = S.robot_spheres(stick)
    for a, b in zip(first.links, again.links):
        assert np.array_equal(a.centres, b.centres) and np.array_equal(a.radii, b.radii)
        assert np.array_equal(a.fine_centres, b.fine_centres) and np.array_equal(a.fine_radii, b.fine_radii)
    assert sorted(cache.glob("*.npz")) == files  # nothing refitted
    assert capsys.readouterr().err == ""
    # a changed mesh gets new entries (its covering and its fine covering); the others stay
    trimesh.creation.capsule(height=0.25, radius=0.03, count=[12, 12]).export(tmp_path / "lower.stl")
    _MESH_CACHE.clear()
    changed = S.robot_spheres(load_robot(tmp_path / "stick.yaml"))
    assert len(list(cache.glob("*.npz"))) == 8
    lower = next(s for s in changed.links if s.link == "lower")
    assert not np.array_equal(lower.centres, next(s for s in first.links if s.link == "lower").centres)


@pytest.mark.slow   # a whole refit: about two minutes on 2 cores
def test_damaged_cache_entry_is_refitted(fitted_copy):
    stick, cache = fitted_copy.stick, fitted_copy.cache
    for f in cache.glob("*.npz"):
        f.write_bytes(b"not an npz")
    model = S.robot_spheres(stick)
    assert all_triangles_covered(model, stick) == 0


@pytest.mark.slow   # fits the stick robot (about a minute); Fetch's model is checked in the default tier
def test_robot_yaml_names_its_sphere_file(fitted_copy, tmp_path):
    (tmp_path / "mine.urdf").write_text(
        '<robot name="s"><link name="upper"><collision><origin xyz="0 0 0.2"/>'
        '<geometry><sphere radius="0.25"/></geometry></collision></link></robot>')
    (tmp_path / "stick2.yaml").write_text(ROBOT + "spheres: mine.urdf\n")
    desc = load_robot(tmp_path / "stick2.yaml")
    assert S.shipped_file(desc) == tmp_path / "mine.urdf"
    shipped = S.robot_spheres(desc, "shipped")
    assert [s.link for s in shipped.links] == ["upper"] and shipped.links[0].radii.tolist() == [0.25]
    # augmented: that one big sphere already holds the whole cylinder, so nothing is added to it
    aug = S.robot_spheres(desc, "auto")
    assert aug.source == "augmented"
    upper = next(s for s in aug.links if s.link == "upper")
    assert len(upper.radii) == 1
    assert all_triangles_covered(aug, desc) == 0


def test_bad_sphere_files_are_one_line_errors(stick, tmp_path):
    (tmp_path / "bad.yaml").write_text(ROBOT + "spheres: missing.urdf\n")
    with pytest.raises(UserError, match="spheres"):
        load_robot(tmp_path / "bad.yaml")
    (tmp_path / "broken.urdf").write_text('<robot><link name="a"><collision><geometry><sphere radius="x"/>'
                                          "</geometry></collision></link></robot>")
    with pytest.raises(UserError, match="numeric radius"):
        S.read_spherized_urdf(tmp_path / "broken.urdf")
    with pytest.raises(UserError, match="expected one of"):
        S.robot_spheres(stick, "magic")
    with pytest.raises(UserError, match="spherized URDF"):
        S.robot_spheres(stick, "shipped")


def test_fetch_shipped_spheres_and_the_default_model(root):
    desc = load_robot(root / "robots" / "fetch.yaml")
    shipped = S.read_spherized_urdf(S.shipped_file(desc))
    assert sum(len(s.radii) for s in shipped.values()) == 111
    model = S.robot_spheres(desc)
    assert model.source == "augmented"
    # every triangle of every Fetch link is inside one sphere of its link, margin included
    assert all_triangles_covered(model, desc) == 0
