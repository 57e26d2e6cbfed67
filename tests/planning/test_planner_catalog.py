"""The planner catalogue against both engines' live registries, and everything that reads it.

Native: OMPL's ParamSet of every planner the extension allocates (names,
types, defaults, range suggestions), its projection and optimizing flags,
asked of a child process (the two libompl builds never meet in one).
Python: every setter the catalogue names is called on the ``ompl`` wheel and
read back with its getter. A disagreement fails unless the catalogue lists it
in KNOWN_DIFFERENCES.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from hyperplan.planning import catalog
from hyperplan.errors import UserError
from hyperplan.exports.moveit import export_moveit
from hyperplan.planning.names import KNOWN_PLANNERS
from hyperplan.planning.registry import python_registry
from tests.engines.test_native import _AVAILABLE, probe

ROOT = Path(__file__).resolve().parents[2]
SPACES = ROOT / "configs" / "spaces"
DIFFERENT = {(planner, param) for planner, param, _ in catalog.KNOWN_DIFFERENCES}
#: values both engines must refuse, and what they must say
REFUSED = [("RRT", {"goal_bias": 1.5}), ("KPIECE1", {"border_fraction": -0.1}), ("RRTConnect", {"range": -1.0}),
           ("BITstar", {"samples_per_batch": 0})]

#: every parameter OMPL ignores, to set to its other value on the native engine
INERT = [(e.name, p.name) for e in catalog.on_engine("native") for p in e.params if p.inert]

native_only = pytest.mark.skipif(not _AVAILABLE["available"], reason="the native engine is not built")


# -- the catalogue itself and what reads it -------------------------------------------------------
def test_every_default_is_of_its_type_and_inside_its_bounds_or_listed():
    for e in catalog.CATALOG:
        for p in e.params:
            assert p.type in ("bool", "int", "float"), (e.name, p.name)
            kind = {"bool": bool, "int": int, "float": float}[p.type]
            assert type(p.default) is kind, (e.name, p.name, p.default)
            inside = (p.low is None or p.default >= p.low) and (p.high is None or p.default <= p.high)
            assert inside or (e.name, p.name) in DIFFERENT, (e.name, p.name)


def test_known_planner_names_and_the_moveit_projection_are_the_catalogues():
    assert set(KNOWN_PLANNERS) == set(catalog.names())
    for name in catalog.names():
        entry = export_moveit(name, {}, group="arm", name=None, projection_joints=["a", "b"],
                              end_effector="ee").entry
        assert ("projection_evaluator" in entry) == (name in catalog.projection_planners()), name


@pytest.mark.parametrize("space", ["speed", "convergence"])
def test_the_spaces_agree_with_the_catalogue(space):
    """Each parameter a space gives a planner is the planner's (projection: exactly the planners that
    take one), with the space's range and default inside the catalogue's bounds."""
    data = yaml.safe_load((SPACES / f"{space}.yaml").read_text())["parameters"]
    planners = data["planner"]["choices"]
    assert set(planners) <= set(catalog.names())
    for name, spec in data.items():
        if name == "planner":
            continue
        active = spec.get("active_when", {}).get("planner", planners)
        if name == "projection":
            assert set(active) == set(planners) & catalog.projection_planners()
            assert set(spec["choices"]) == set(catalog.PROJECTIONS)
            continue
        for planner in active:
            p = catalog.entry(planner).param(name)
            assert p is not None, (space, planner, name)
            values = spec.get("choices", [spec.get("low"), spec.get("high"), spec["default"]])
            for v in values:
                if v is None or isinstance(v, bool):
                    continue
                assert (p.low is None or v >= p.low) and (p.high is None or v <= p.high), (space, planner, name, v)


def test_convergence_planners_record_costs_or_are_refused_on_python():
    """Every optimizing planner of the convergence space either is on the Python engine, whose best
    cost over time tests/engines/test_python.py checks, or is dropped from a python run with a warning."""
    planners = yaml.safe_load((SPACES / "convergence.yaml").read_text())["parameters"]["planner"]["choices"]
    python = python_registry()
    for name in planners:
        e = catalog.entry(name)
        if e.optimizing and name in python:
            assert e.wheel_slices, name
    # LBTRRT and SST are near-optimal, but OMPL does not call them optimizing: one cost, at the end of a run
    assert {n for n in planners if not catalog.entry(n).optimizing} == {"LBTRRT", "SST"}


def test_application_order_sets_range_first_and_leaves_out_the_projection():
    order = catalog.application_order({"max_nearest_neighbors": 5, "projection": "shoulder", "range": 2.0})
    assert order == [("range", 2.0), ("max_nearest_neighbors", 5)]


# -- the native engine's live registry ------------------------------------------------------------
@pytest.fixture(scope="module")
def native():
    return probe("catalog", {"refused": REFUSED, "inert": [[planner, name, not catalog.entry(planner).param(name).default]
                                                          for planner, name in INERT]})


def _bounds_of(suggestion: str) -> tuple[float, float] | None:
    """OMPL's range suggestion ("0.:.05:1.", "8:1000", "0,1") as (low, high); None when it gives none."""
    parts = suggestion.split(":")
    if len(parts) < 2:
        return None
    return float(parts[0]), float(parts[-1])


@native_only
def test_native_planners_are_the_catalogues(native):
    assert set(native["live"]) == {e.name for e in catalog.on_engine("native")}


@native_only
def test_native_paramsets_are_the_catalogues(native):
    problems = []
    for name, info in native["live"].items():
        e = catalog.entry(name)
        live = {p["name"]: p for p in info["params"] if p["type"] != "string"}
        if set(live) != {p.name for p in e.params}:
            problems.append(f"{name}: ParamSet {sorted(live)}, catalogue {sorted(p.name for p in e.params)}")
            continue
        for p in e.params:
            got = live[p.name]
            if {"uint": "int"}.get(got["type"], got["type"]) != p.type:
                problems.append(f"{name}.{p.name}: type {got['type']}, catalogue {p.type}")
            default = {"bool": lambda t: t == "1", "int": int,
                       "float": lambda t: math.inf if t == "inf" else float(t)}[p.type](got["default"])
            if default != p.default:
                problems.append(f"{name}.{p.name}: default {got['default']}, catalogue {p.default}")
            hint = _bounds_of(got["range"]) if p.type != "bool" else None
            if hint and ((p.low is not None and hint[0] < p.low) or (p.high is not None and hint[1] > p.high)):
                problems.append(f"{name}.{p.name}: OMPL suggests {got['range']}, outside the catalogue's "
                                f"[{p.low}, {p.high}]")
        for flag in ("projection", "optimizing", "multithreaded"):
            if bool(info[flag]) != getattr(e, flag):
                problems.append(f"{name}: {flag} {info[flag]}, catalogue {getattr(e, flag)}")
    assert not problems, "\n".join(problems)


@native_only
def test_inert_parameters_are_ignored_on_native_too(native):
    for (planner, name), got in zip(INERT, native["inert"]):
        p = catalog.entry(planner).param(name)
        assert got == ("1" if p.default else "0"), (planner, name, got)


@native_only
def test_both_engines_refuse_out_of_bounds_values_alike(native):
    python = python_registry()
    for (planner, params), said in zip(REFUSED, native["refused"]):
        with pytest.raises(UserError) as err:
            python.get(planner).parse_params(params)
        assert said is not None and said == str(err.value), (planner, params, said)
        assert "is outside" in said


# -- the Python engine's wheel --------------------------------------------------------------------
def _test_value(p: catalog.Param):
    """A value of ``p`` other than its default, inside its bounds."""
    if p.type == "bool":
        return not p.default
    if p.type == "int":
        return max(p.default + 3, p.low or 0)
    low = p.low if p.low is not None else 0.0
    high = p.high if p.high is not None else low + 2.0
    value = low + 0.37 * (high - low)
    return value if value != p.default else low + 0.61 * (high - low)


_WHEEL_PROBE = r"""
import json, sys
from ompl import base as ob, geometric as og, util as ou
ou.setLogLevel(ou.LogLevel.LOG_ERROR)
checks = json.loads(sys.argv[1])
space = ob.RealVectorStateSpace(2)
bounds = ob.RealVectorBounds(2)
bounds.setLow(-1.0)
bounds.setHigh(1.0)
space.setBounds(bounds)
si = ob.SpaceInformation(space)
kept, out = [], {"classes": sorted(n for n in dir(og) if hasattr(getattr(og, n), "solve")), "planners": {}}
for name, params in checks.items():
    made = [getattr(og, name)(si), getattr(og, name)(si)]
    kept += made  # the wheel's AORRTC segfaults when destroyed without setup
    got = {}
    for param, setter, value, absent in params:
        if absent:  # a parameter the catalogue says the wheel lacks: no setter of that name
            got[param] = {"has_setter": hasattr(made[0], setter)}
            continue
        getter = "get" + setter[3:]
        before = getattr(made[0], getter)()
        getattr(made[1], setter)(value)
        got[param] = {"before": before, "after": getattr(made[1], getter)()}
    out["planners"][name] = got
sys.stdout.write(json.dumps(out) + "\n")
sys.stdout.flush()
import os
os._exit(0)
"""

#: the setters the wheel would have for parameters the catalogue says it lacks
_LACKING_SETTERS = {("BFMT", "balanced"): "setBalanced", ("BFMT", "optimality"): "setOptimality"}


@pytest.fixture(scope="module")
def wheel():
    pytest.importorskip("ompl")
    checks = {}
    for e in catalog.on_engine("python"):
        rows = [[p.name, p.wheel, _test_value(p), False] for p in e.params if p.wheel]
        rows += [[p.name, _LACKING_SETTERS[(e.name, p.name)], None, True] for p in e.params if not p.wheel]
        checks[e.name] = rows
    import json
    proc = subprocess.run([sys.executable, "-c", _WHEEL_PROBE, json.dumps(checks)], capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_the_wheels_planners_are_the_catalogues(wheel):
    planners = set(wheel["classes"]) - {"SimpleSetup"}
    assert planners == {e.name for e in catalog.on_engine("python")}


def test_every_wheel_setter_sets_and_every_default_is_the_catalogues(wheel):
    problems = []
    for e in catalog.on_engine("python"):
        got = wheel["planners"][e.name]
        for p in e.params:
            if not p.wheel:
                if got[p.name]["has_setter"] or (e.name, p.name) not in DIFFERENT:
                    problems.append(f"{e.name}.{p.name}: the catalogue says the wheel lacks it")
                continue
            value = _test_value(p)
            before, after = got[p.name]["before"], got[p.name]["after"]
            if before != p.default and (e.name, p.name) not in DIFFERENT:
                problems.append(f"{e.name}.{p.name}: the wheel's default {before!r}, catalogue {p.default!r}")
            took = after == value or (p.type == "float" and math.isclose(after, value))
            if took == p.inert:
                problems.append(f"{e.name}.{p.name}: set {value!r}, read back {after!r}"
                                + (" (the catalogue says OMPL ignores it)" if p.inert else ""))
    assert not problems, "\n".join(problems)


def test_known_differences_name_real_planners_and_parameters():
    for planner, param, text in catalog.KNOWN_DIFFERENCES:
        assert text
        if planner:
            assert catalog.entry(planner) is not None, planner
        if param:
            assert catalog.entry(planner).param(param) is not None, (planner, param)


def test_a_c_q_run_on_python_leaves_out_aorrtc_and_says_why(tmp_path):
    from hyperplan.study.config import load_config
    from hyperplan.study.optimize import restricted_space, space_warnings, unavailable_planners
    from tests.faults import tiny_config

    (tmp_path / "mine.yaml").write_text("name: mine\nparameters:\n  planner: {type: categorical, "
                                        "choices: [RRTstar, AORRTC], default: RRTstar}\n")
    path = tiny_config(tmp_path)
    path.write_text(path.read_text().replace("space: speed.yaml", "space: mine.yaml").replace("loss: L_q", "loss: C_q"))
    cfg = load_config(path)
    said = []
    space = restricted_space(cfg, python_registry(), said.append)
    assert space["planner"].choices == ("RRTstar",)
    assert unavailable_planners(cfg, python_registry()) == ["AORRTC"]
    assert said == space_warnings(cfg, python_registry(), ["AORRTC"])
    assert said[0] == ("warning: C_q on the python engine leaves out AORRTC: the wheel's planner crashes when "
                       "solve() resumes, so its best cost over time cannot be read")
    # in speed mode it stays
    cfg = load_config(path.write_text(path.read_text().replace("loss: C_q", "loss: L_q")) and path)
    assert restricted_space(cfg, python_registry(), said.append)["planner"].choices == ("RRTstar", "AORRTC")
