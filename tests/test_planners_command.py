"""``hyperplan planners``: each engine's planners, their parameters (type, default, bounds) and projections,
read from the engine itself in a child process (OMPL's ParamSet natively, the wheel's getters in Python)."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys

import pytest

from hyperplan.planning.registry import python_registry

NATIVE_BUILT = importlib.util.find_spec("hyperplan.engines.native._native") is not None


def planners(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "hyperplan", "planners", *args], capture_output=True, text=True,
                          timeout=300)


def listed(engine: str) -> dict:
    proc = planners("--engine", engine, "--json")
    assert proc.returncode == 0, proc.stderr[-2000:]
    data = json.loads(proc.stdout)
    assert data["engine"] == engine == data["engine_resolved"] and data["ompl_version"]
    return {p["name"]: p for p in data["planners"]}


def params(planner: dict) -> dict:
    return {p["name"]: p for p in planner["params"]}


def test_python_engine_lists_its_planners_with_defaults_read_from_ompl():
    got = listed("python")
    assert list(got) == python_registry().names()
    rrt = params(got["RRT"])
    assert rrt["goal_bias"] == {"name": "goal_bias", "type": "float", "default": 0.05, "low": 0.0, "high": 1.0}
    assert rrt["intermediate_states"]["default"] is False and rrt["range"]["default"] == 0.0
    assert params(got["FMT"])["num_samples"]["default"] == 1000
    assert got["KPIECE1"]["projection"] and not got["RRTConnect"]["projection"]
    proj = params(got["KPIECE1"])["projection"]
    assert proj["choices"] == ["shoulder", "end_effector"] and proj["default"] == "shoulder"
    # every parameter the wheel has a getter for has its default
    assert all(p["default"] is not None for spec in got.values() for p in spec["params"])


@pytest.mark.skipif(not NATIVE_BUILT, reason="native engine not built")
def test_native_engine_lists_ompl_paramset_with_defaults_and_suggestions():
    got = listed("native")
    assert {"RRTConnect", "KPIECE1", "AITstar", "SST", "STRIDE"} <= set(got)
    rc = params(got["RRTConnect"])
    assert rc["range"]["type"] == "float" and rc["range"]["default"] == 0.0 and rc["range"]["ompl_range"]
    assert rc["intermediate_states"]["default"] is False
    sst = params(got["SST"])
    assert sst["range"]["default"] == 5.0 and sst["selection_radius"]["default"] == 5.0
    # bounds are the catalogue's (a count: at least 1), defaults typed as integers
    n = params(got["AITstar"])["samples_per_batch"]
    assert n["type"] == "int" and n["low"] == 1 and n["high"] is None and n["default"] == 100
    assert params(got["RRT"])["goal_bias"]["low"] == 0 and params(got["RRT"])["goal_bias"]["high"] == 1
    assert params(got["BiTRRT"])["cost_threshold"]["default"] == "inf"   # JSON has no infinity
    for name in ("KPIECE1", "BKPIECE1", "SBL", "STRIDE"):
        assert got[name]["projection"] and params(got[name])["projection"]["default"] == "shoulder"
    assert not got["RRTConnect"]["projection"] and "projection" not in params(got["RRTConnect"])


@pytest.mark.parametrize("engine", ["python", pytest.param("native", marks=pytest.mark.skipif(
    not NATIVE_BUILT, reason="native engine not built"))])
def test_listing_of_some_planners(engine):
    proc = planners("KPIECE1", "RRTConnect", "--engine", engine)
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout
    assert out.startswith(f"{engine} engine (OMPL ")
    assert "\nKPIECE1 (takes a projection)\n" in out and "\nRRTConnect\n" in out and "RRTstar" not in out
    kp = out.split("\nKPIECE1 (takes a projection)\n")[1].split("\n\n")[0].splitlines()
    assert any(line.split()[:3] == ["goal_bias", "float", "0.05"] for line in kp)
    assert any(line.split()[:4] == ["projection", "choice", "shoulder", "shoulder|end_effector"] for line in kp)


def test_unknown_planner_is_one_line_exit_2():
    proc = planners("RRTConect", "--engine", "python")
    assert proc.returncode == 2
    assert proc.stderr.startswith("hyperplan: error: the python engine has no planner 'RRTConect'; valid: ")
    assert len(proc.stderr.strip().splitlines()) == 1


def test_parameters_ompl_ignores_are_marked():
    proc = planners("BITstar", "--engine", "python")
    assert proc.returncode == 0, proc.stderr[-2000:]
    row = next(line for line in proc.stdout.splitlines() if line.strip().startswith("use_strict_queue_ordering"))
    assert "ignored by OMPL" in row
    got = params(listed("python")["BITstar"])
    assert got["use_strict_queue_ordering"]["inert"] and "inert" not in got["rewire_factor"]
