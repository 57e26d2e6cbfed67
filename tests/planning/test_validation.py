"""Re-validation of solution paths: interpolation, both checkers, and the worker's invalid_path runs.

The pytest process never loads the native extension (other tests load the
``ompl`` wheel here): planning runs in worker processes, and the native
checker in :class:`PathValidator`'s child process.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hyperplan.executors.process import WorkerProcess
from hyperplan.planning.job import PlanningJob
from hyperplan.planning.statuses import Status
from hyperplan.planning.paths import SolutionPath, segment_durations
from hyperplan.problems.problem import load_problem
from hyperplan.planning.records import EXACT, INVALID_PATH
from hyperplan.planning.validation import PathValidator, _can_load_here, densify, motion_resolution, other_checker
from tests import faults

ROOT = Path(__file__).resolve().parents[2]
FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")
GENERATED = ROOT / "scenes" / "generated"
CLASSES = ("box", "shelf", "table", "tall", "narrow")


def native_built() -> bool:
    return subprocess.run([sys.executable, "-c", "import hyperplan.engines.native.engine"],
                          capture_output=True).returncode == 0


needs_native = pytest.mark.skipif(not native_built(), reason="native engine not built")


def test_densify_keeps_waypoints_and_the_step():
    states = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.35]])
    dense, seg, frac = densify(states, 0.1)
    steps = np.linalg.norm(np.diff(dense, axis=0), axis=1)
    assert steps.max() <= 0.1 + 1e-12
    for w in states:
        assert np.any(np.all(np.isclose(dense, w), axis=1))
    assert seg[0] == 0 and seg[-1] == 1 and frac[-1] == 1.0
    assert len(dense) == 10 + 4 + 1  # ceil(1/0.1) + ceil(0.35/0.1) pieces, plus the last waypoint
    assert np.allclose(dense[12], [1.0, 0.35 * 2 / 4])  # segment 1, 2 of its 4 pieces
    assert seg[12] == 1 and np.isclose(frac[12], 0.5)


def test_a_segment_a_whole_number_of_steps_long_is_cut_as_ompl_cuts_it():
    """RRTConnect extends by exactly its range, 40 motion-validator steps at the defaults; the
    norm of such a segment can round a hair above 40 steps, and one piece more would check
    states the planner never did (OMPL's validSegmentCount: 40)."""
    step = 0.06620587116630448
    v = np.array([1.2701207217903683, 0.13216481286731793, -1.0452296295084547, -1.2957843257709454,
                  -0.6434822840702761, 0.30955574941629127, -1.419346207601906, -0.2940641955125045])
    assert np.linalg.norm(v) / step > 40                      # the rounding the pieces must not follow
    dense, segment, fraction = densify(np.array([np.zeros(8), v]), step)
    assert len(dense) == 41 and fraction[1] == 1 / 40
    dense, _, _ = densify(np.array([np.zeros(8), v * 1.001]), step)
    assert len(dense) == 42                                  # a little longer: one piece more, as before


def test_motion_resolution_is_ompls_longest_valid_segment():
    lo, hi = np.array([-1.0, 0.0]), np.array([2.0, 4.0])
    assert np.isclose(motion_resolution(lo, hi, 0.005), 5.0 * 0.005)


def test_other_checker():
    assert other_checker("native") == "fcl" and other_checker("python") == "native"


def test_a_path_through_the_scene_is_named_with_segment_and_pair():
    prob = load_problem(FETCH_BOX)
    straight = np.array([prob.start, prob.goal])  # the straight line runs through the box
    v = PathValidator("fcl").check(FETCH_BOX, straight)
    assert not v.valid and v.segment == 0 and 0 < v.fraction < 1 and " touches " in v.contact
    msg = v.describe("RRTConnect", prob.id)
    assert "RRTConnect" in msg and prob.id in msg and "segment 0" in msg and v.contact in msg
    # the same contact is missed when the path is only checked at its waypoints
    assert PathValidator("fcl").check(FETCH_BOX, straight[:1].repeat(2, axis=0)).valid


def test_leaving_the_joint_limits_is_invalid():
    prob = load_problem(FETCH_BOX)
    q = prob.start.copy()
    q[0] = prob.robot.upper[0] + 0.05
    v = PathValidator("fcl").check(FETCH_BOX, np.array([prob.start, q]))
    assert not v.valid and "torso_lift_joint" in v.contact and "limits" in v.contact


@needs_native
def test_the_native_checker_runs_in_a_child_and_agrees():
    prob = load_problem(FETCH_BOX)
    straight = np.array([prob.start, prob.goal])
    # another test in this worker process may have loaded the native engine: then it checks here
    loaded_before = _can_load_here("native")
    native = PathValidator("native")
    try:
        a = native.check(FETCH_BOX, straight)
        b = PathValidator("fcl").check(FETCH_BOX, straight)
        assert (native._child is None) == loaded_before
        assert (a.valid, a.segment, a.fraction, a.contact) == (b.valid, b.segment, b.fraction, b.contact)
        assert a.checker == "native" and b.checker == "fcl"
    finally:
        native.close()
    if not loaded_before:   # the child's engine never came into this process
        assert "hyperplan.engines.native._native" not in sys.modules


@pytest.mark.parametrize("engine", [pytest.param("native", marks=needs_native), "python"])
def test_paths_come_from_both_engines_and_match_their_records(engine):
    prob = load_problem(FETCH_BOX)
    w = WorkerProcess(engine=engine)
    try:
        out = w.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=10.0, max_runs=2,
                        simplify=True, simplify_time=0.5, paths=True, validate_paths=True))
    finally:
        w.close()
    assert out.status == Status.SUCCESS
    solved = [r for r in out.records if r.status in (EXACT, INVALID_PATH)]
    assert solved, [r.status for r in out.records]
    v = prob.robot.velocity_limits
    for r in solved:
        p = out.paths[(r.problem, r.run)]
        raw, simp = np.array(p["raw"]), np.array(p["simplified"])
        for states in (raw, simp):
            assert np.allclose(states[0], prob.start) and np.allclose(states[-1], prob.goal, atol=1e-9)
        assert np.isclose(SolutionPath("fetch", prob.robot.joints, raw).length(), r.length)
        assert np.isclose(SolutionPath("fetch", prob.robot.joints, simp).length(), r.simplified_length)
        # the record's duration (the D_q one) is the simplified path timed by segment_durations
        assert np.isclose(segment_durations(simp, v).sum(), r.duration)
        verdicts = out.validations[(r.problem, r.run)]
        assert [x["path"] for x in verdicts] == ["raw", "simplified"]
        assert {x["checker"] for x in verdicts} == {other_checker(engine)}
        assert (r.status == EXACT) == all(x["valid"] for x in verdicts)


def test_paths_stay_out_of_records_unless_asked():
    w = WorkerProcess(engine="python")
    try:
        out = w.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=3.0, max_runs=1))
    finally:
        w.close()
    assert out.paths == {} and out.validations == {}
    assert all("path" not in r.to_dict() for r in out.records)


@needs_native
def test_a_coarse_motion_check_gives_invalid_paths_that_count_as_unsolved():
    # 10x the default segment fraction: the planner checks every 0.66 rad and
    # cuts through the box's walls; re-validation at 10x finer is the default resolution
    w = WorkerProcess(engine="native")
    try:
        out = w.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=1.0, max_runs=6,
                        segment_fraction=0.05, validate_paths=True))
    finally:
        w.close()
    invalid = [r for r in out.records if r.status == INVALID_PATH]
    assert invalid, [r.status for r in out.records]
    for r in invalid:
        assert not r.solved and r.goal_distance is None and r.length > 0
        (v,) = out.validations[(r.problem, r.run)]
        assert not v["valid"] and v["segment"] is not None and " touches " in v["contact"]
    from hyperplan.study.losses import get_loss
    loss = get_loss("L_q")
    per = loss.per_problem({"fetch-box-nominal": out.records}, 1.0)
    solved = [r.time for r in out.records if r.status == EXACT]
    assert (per["fetch-box-nominal"] <= 1.0) == bool(solved)


def _sweep(engine: str, planners: list[str], per_class: int, budget: float, max_runs: int,
           segment_fraction: float, simplify: bool, factor: float) -> list[str]:
    """Plan every shipped class for both robots with validate_paths; the failures, one line each."""
    problems = [str(f) for robot in ("fetch", "baxter") for cls in CLASSES
                for f in sorted((GENERATED / robot / cls).glob("problem*.yaml"))[:per_class]]
    failures, solved = [], 0
    w = WorkerProcess(engine=engine)
    try:
        for planner in planners:
            out = w.run(PlanningJob(problems=problems, planner=planner, budget=budget, max_runs=max_runs,
                            simplify=simplify, simplify_time=0.5, segment_fraction=segment_fraction,
                            validate_paths=True, validation_factor=factor))
            assert out.status == Status.SUCCESS, out.message
            for r in out.records:
                solved += r.status in (EXACT, INVALID_PATH)
                for v in out.validations.get((r.problem, r.run), []):
                    if not v["valid"]:
                        failures.append(f"{planner} on {r.problem} (run {r.run}): {v['path']} path, segment "
                                        f"{v['segment']} at {v['fraction']:.3f}: {v['contact']}")
    finally:
        w.close()
    assert solved >= len(problems) // 2, f"only {solved} solutions to check"
    return failures


# At the planner's own resolution (factor 1) a raw path's re-checked states are exactly the ones
# the planner's motion validator checked, so the other engine's checker must find nothing. Not so
# for simplified paths: a shortcut starts and ends inside old segments, and the shortened pieces
# are re-gridded, so their states were never checked (about 1 % of simplified paths collide
# even at 1x). Finer re-checks do find collisions between checked states
# (benchmarks/path_validation.py measures how many; see docs/results/path-validation.md), so "no invalid state" at
# 10x is not a property of these planners at any practical segment_fraction.

@needs_native
def test_no_invalid_state_on_every_class_for_both_robots_quick():
    """One instance per class and robot, RRTConnect, raw paths, re-checked by python-fcl."""
    failures = _sweep("native", ["RRTConnect"], 1, 0.5, 3, 0.005, simplify=False, factor=1)
    assert not failures, "\n".join(failures)


@pytest.mark.slow
@needs_native
def test_no_invalid_state_sweep_native():
    """Three instances per class and robot, four planners, up to 10 runs each, raw paths."""
    failures = _sweep("native", ["RRTConnect", "BKPIECE1", "KPIECE1", "RRT"], 3, 2.0, 10, 0.005,
                      simplify=False, factor=1)
    assert not failures, "\n".join(failures)


@pytest.mark.slow
@needs_native
def test_no_invalid_state_sweep_python_engine():
    """The Python engine's paths re-checked by the native checker (in its own process)."""
    failures = _sweep("python", ["RRTConnect", "KPIECE1"], 1, 3.0, 3, 0.005, simplify=False, factor=1)
    assert not failures, "\n".join(failures)


def test_batched_fcl_checks_agree_with_one_at_a_time():
    from hyperplan.robot.model import RobotModel
    prob = load_problem(FETCH_BOX)
    checker = RobotModel(prob.robot, prob.other_joints).checker(prob.scene.obstacles)
    dense, _, _ = densify(np.array([prob.start, prob.goal]), 0.02)
    first = next(m for m, q in enumerate(dense) if not checker.is_valid(q))
    assert checker.first_contact_many(dense, chunk=7) == (first, checker.contact(dense[first]))
    assert checker.first_contact_many(dense[:first]) is None


def _validating_worker(seconds: float) -> list[str]:
    """A stand-in worker whose one run took ``seconds`` of re-validation, then 1.5 s more."""
    validation = {"valid": True, "states": 10, "seconds": seconds, "checker": "fcl", "factor": 10.0,
                  "segment": None, "fraction": None, "contact": None, "path": "raw"}
    return faults.fake_worker("time.sleep(1.5)",
                              record_extra=repr({"validation": [validation], "path": {"raw": [[0.0], [1.0]]}}))


@pytest.mark.parametrize("seconds, status", [(3.0, Status.SUCCESS), (0.0, Status.TIMEOUT)])
def test_validation_time_extends_the_wall_limit(seconds, status):
    w = WorkerProcess(command=_validating_worker(seconds))
    try:
        out = w.run(PlanningJob(problems=["p.yaml"], planner="RRTConnect", budget=0.2, id="j"), grace=0.5)
    finally:
        w.close()
    assert out.status == status  # the wall limit is 0.74 s; the job needs 1.5 s after its record
    assert out.paths[("p", 0)] == {"raw": [[0.0], [1.0]]} and out.validations[("p", 0)][0]["seconds"] == seconds
