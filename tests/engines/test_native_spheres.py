"""collision: spheres in the native engine: conservative against meshes, usable for planning.

Every check runs in a child process (``spheres_probe.py``): the native
extension never loads next to the ``ompl`` wheel of the other tests.
The large-N measurement (100,000 states per robot and scene) is
``benchmarks/spheres.py`` and the slow test below.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PROBE = Path(__file__).with_name("spheres_probe.py")


def probe(command: str, args: dict, timeout: float = 900) -> dict:
    proc = subprocess.run([sys.executable, str(PROBE), command, json.dumps(args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise AssertionError(f"probe {command} failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _native_built() -> bool:
    proc = subprocess.run([sys.executable, "-c", "import hyperplan.engines.native"], cwd=ROOT, capture_output=True)
    return proc.returncode == 0


pytestmark = pytest.mark.skipif(not _native_built(), reason="native engine not built")


# The default tier checks Fetch (its model mostly comes from the shipped spheres); Baxter's fit takes minutes on a fresh
# machine, so its cases, and the larger sweeps, are in the slow tier.
FETCH = ("robots/fetch.yaml", "scenes/box.yaml")
BAXTER = pytest.param("robots/baxter_left.yaml", "scenes/baxter_table.yaml", marks=pytest.mark.slow, id="baxter")
CASES = [FETCH, BAXTER]


def states(default: int, full: int):
    """How many states a sweep checks: ``default`` in the default run, ``full`` with ``-m slow``. The culling
    oracle tests every sphere in NumPy: at 2,000 states it took 425 s (Baxter) and 146 s (Fetch) of the test
    run's 31 minutes on a 2-core AMD EPYC, at 500 states 108 s and 38 s."""
    return pytest.mark.parametrize("n", [default, pytest.param(full, marks=pytest.mark.slow)])


@states(1000, 3000)
@pytest.mark.parametrize("robot,scene", CASES)
def test_spheres_alone_never_call_a_colliding_state_free(robot, scene, n):
    r = probe("agreement", {"robot": robot, "scene": scene, "n": n, "confirm": False})
    for kind in ("uniform", "near"):
        c = r[kind]
        assert c["false_free"] == 0, (kind, c)
        assert 0 < c["mesh_free"] < c["n"]  # both verdicts occur, so the comparison means something
    # the sphere slack costs some free states, not most of them (near the boundary it costs most: the
    # free "near" states are a few millimetres from contact, well inside the spheres' slack)
    u = r["uniform"]
    assert u["false_collision"] <= 0.3 * u["mesh_free"], u


# fetch_mbm.yaml replaces links' collision geometry (collision_meshes): the spheres follow the replacements
@pytest.mark.parametrize("robot,scene", CASES + [
    pytest.param("robots/fetch_mbm.yaml", "scenes/box.yaml", marks=pytest.mark.slow, id="fetch_mbm")])
def test_collision_spheres_agrees_with_meshes(robot, scene):
    """Spheres decide "free", meshes confirm a hit: the verdicts are the meshes'."""
    r = probe("agreement", {"robot": robot, "scene": scene, "n": 3000})
    for kind in ("uniform", "near"):
        assert r[kind]["false_free"] == 0 and r[kind]["false_collision"] == 0, (kind, r[kind])
    assert r["home"] is None and r["home_mesh"] is None  # the start pose stays free
    assert r["static"] == []


@states(200, 2000)
@pytest.mark.parametrize("robot,scene", CASES)
def test_sphere_culling_drops_no_touching_pair(robot, scene, n):
    """The engine tests link bounds, then clusters, then spheres; NumPy tests every sphere: same verdicts."""
    r = probe("oracle", {"robot": robot, "scene": scene, "n": n})
    for kind in ("uniform", "near"):
        assert r[kind]["disagree"] == 0, (kind, r[kind])
        assert 0 < r[kind]["free"] < r[kind]["n"], (kind, r[kind])


def test_shipped_spheres_are_measured_not_trusted():
    """The spherized URDF the model cache ships is thinner than Fetch's meshes: it calls colliding states free."""
    r = probe("agreement", {"robot": "robots/fetch.yaml", "scene": "scenes/box.yaml", "n": 3000,
                            "source": "shipped"})
    assert r["source"] == "shipped" and r["n_spheres"] == 111
    assert r["near"]["false_free"] > 0


def test_sphere_robot_against_an_octree():
    alone = probe("octree", {"robot": "robots/fetch.yaml", "resolution": 0.02, "n": 3000, "confirm": False})
    confirmed = probe("octree", {"robot": "robots/fetch.yaml", "resolution": 0.02, "n": 3000})
    for kind in ("uniform", "near"):
        assert alone[kind]["false_free"] == 0, (kind, alone[kind])
        assert confirmed[kind]["false_free"] == 0 and confirmed[kind]["false_collision"] == 0, confirmed[kind]
    assert alone["uniform"]["false_collision"] <= 0.3 * alone["uniform"]["mesh_free"], alone["uniform"]
    assert confirmed["octomap_contact"] and "touches the octomap" in confirmed["octomap_contact"]


def test_planning_on_spheres_box_and_octomap():
    base = {"planner": "RRTConnect", "budget": 10.0, "max_runs": 1, "collision": "spheres"}
    r = probe("plan", {"jobs": [dict(base, problems=["scenes/problems/fetch_box.yaml"]),
                                dict(base, problems=["scenes/problems/fetch_box.yaml"], representation="octomap")]})
    for records in r["jobs"]:
        assert records[0]["status"] == "exact", records
        assert records[0]["checks"] > 0


@pytest.mark.slow
@pytest.mark.parametrize("robot,scene", [("robots/fetch.yaml", s) for s in
                                         ("scenes/box.yaml", "scenes/shelf.yaml", "scenes/table.yaml")]
                         + [("robots/baxter_left.yaml", s) for s in  # (in baxter_box every state collides)
                            ("scenes/baxter_shelf.yaml", "scenes/baxter_table.yaml")])
def test_no_false_free_on_100k_states(robot, scene):
    r = probe("agreement", {"robot": robot, "scene": scene, "n": 50_000, "confirm": False}, timeout=3600)
    assert r["uniform"]["false_free"] == 0 and r["near"]["false_free"] == 0, r
