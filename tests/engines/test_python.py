"""The Python engine on the real robots, scenes and OMPL."""

import dataclasses
import math
import subprocess
import sys

import pytest

pytest.importorskip("ompl")

from hyperplan.planning import catalog as planner_catalog  # noqa: E402
from hyperplan.engines.python import PythonEngine  # noqa: E402
from hyperplan.errors import UserError  # noqa: E402
from hyperplan.planning.job import PlanningJob  # noqa: E402
from tests.conftest import ROOT  # noqa: E402

FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")
BAXTER_TABLE = str(ROOT / "scenes" / "problems" / "baxter_table.yaml")


@pytest.fixture(scope="module")
def engine():
    return PythonEngine()


@pytest.mark.parametrize("problem", [FETCH_BOX, BAXTER_TABLE])
def test_rrtconnect_solves(engine, problem):
    recs = list(engine.run(PlanningJob(problems=[problem], planner="RRTConnect", budget=10.0, max_runs=1,
                               simplify=True)))
    assert len(recs) == 1
    r = recs[0]
    assert r.status == "exact", r
    assert 0 < r.time < 10 and r.goal_distance == 0
    assert r.simplified_length <= r.length + 1e-9
    assert r.duration > 0 and r.checks > 0


def test_an_exact_run_carries_its_path_only_when_the_job_asks(engine):
    import numpy as np
    from hyperplan.problems.problem import load_problem

    prob = load_problem(FETCH_BOX)
    job = PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=3.0, max_runs=2, simplify=True)
    asked = list(engine.planned_runs(dataclasses.replace(job, paths=True)))
    assert asked and all((p.path is not None) == (p.record.status == "exact") for p in asked)
    for p in asked:
        if p.path is not None:
            assert set(p.path.by_kind()) == {"raw", "simplified"}
            for states in p.path.by_kind().values():
                assert np.allclose(states[0], prob.start) and np.allclose(states[-1], prob.goal)
    # without paths or validate_paths the runs carry none
    plain = list(engine.planned_runs(job))
    assert plain and all(p.path is None for p in plain)


def test_speed_mode_replans_until_budget(engine):
    recs = list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=3.0)))
    assert len(recs) >= 2
    # every run but the last is exact; their times fit in the budget
    assert all(r.status == "exact" for r in recs[:-1])
    assert sum(r.time for r in recs) <= 3.0 + 0.1
    assert [r.run for r in recs] == list(range(len(recs)))


def test_convergence_mode_runs_m_times(engine):
    recs = list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTstar", params={"range": 2.0},
                               budget=1.0, mode="convergence", runs=2)))
    assert len(recs) == 2
    # each run gets t/m = 0.5 s: an anytime planner uses its whole slot, not the whole budget
    assert all(0.45 <= r.time < 1.0 for r in recs)
    for r in recs:
        if r.status == "exact":
            costs = [c for _, c in r.cost_over_time]
            assert costs == sorted(costs, reverse=True)  # best cost only improves


def test_projection_planners_accept_both_projections(engine):
    for proj in ("shoulder", "end_effector"):
        recs = list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="LBKPIECE1",
                                   params={"projection": proj, "range": 1.0}, budget=2.0, max_runs=1)))
        assert recs and recs[0].status in ("exact", "approximate", "timeout")


def test_unknown_planner_and_parameter_list_valid_ones(engine):
    with pytest.raises(UserError, match=r"no planner 'RRTFoo'; valid: .*RRTConnect"):
        list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTFoo")))
    with pytest.raises(UserError, match=r"RRTConnect has no parameter 'goal_bias'; valid: intermediate_states, range"):
        list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", params={"goal_bias": 0.1})))


# -- in step with the native engine (issue 34) ------------------------------------------------------
class _FailingWorld:
    """The problem's collision world, raising from its validity check after ``after`` checks: what a
    collision library's exception inside OMPL's solve() looks like to the engine."""

    def __init__(self, world, after: int):
        self._world, self._after, self._n = world, after, 0

    def is_valid(self, q):
        self._n += 1
        if self._n > self._after:
            raise RuntimeError("collision check failed")
        return self._world.is_valid(q)

    def contact(self, q):
        return self._world.contact(q)


@pytest.mark.parametrize("mode, runs", [("speed", 1), ("convergence", 3)])
def test_a_solve_exception_is_one_crash_record_per_run(engine, capfd, mode, runs):
    job = PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=0.6, mode=mode, runs=3)
    prep = engine.prepare(FETCH_BOX)
    failing = dataclasses.replace(prep, world=_FailingWorld(prep.world, after=50))
    spec = engine.registry().get("RRTConnect")
    recs = [planned.record for planned in engine._run_problem(failing, job, spec, {})]
    assert [r.status for r in recs] == ["crash"] * runs and [r.run for r in recs] == list(range(runs))
    assert all(r.length is None and r.goal_distance is None for r in recs)
    line = f"hyperplan: RRTConnect crashed on {prep.problem.id}: collision check failed"
    assert capfd.readouterr().err.count(line) == runs


def test_values_set_reach_ompl_after_setup(engine):
    """Parameters are set in the catalogue's order before setup and again after it, as on the native engine."""
    prep = engine.prepare(FETCH_BOX)
    job = PlanningJob(problems=[FETCH_BOX], planner="KPIECE1")
    for planner, params in {"KPIECE1": {"border_fraction": 0.8, "range": 1.17, "goal_bias": 0.2},
                            "PRM": {"max_nearest_neighbors": 7},
                            "RRTstar": {"range": 1.5, "use_k_nearest": False, "rewire_factor": 1.3}}.items():
        spec = engine.registry().get(planner)
        _ss, planner_obj, _counter, _keep = engine._setup(prep, dataclasses.replace(job, planner=planner), spec,
                                                         spec.parse_params(params))
        for name, value in params.items():
            got = getattr(planner_obj, "get" + spec.params[name].setter[3:])()
            assert math.isclose(got, value) if isinstance(value, float) else got == value, (planner, name, got)


def _vertices(engine, planner) -> int:
    pd = engine._ob.PlannerData(planner.getSpaceInformation())
    planner.getPlannerData(pd)
    return pd.numVertices()


@pytest.fixture(scope="module")
def fetch_empty(tmp_path_factory):
    """The box problem's start and goal without the box: quick to solve with the Python engine's checks."""
    import yaml
    data = yaml.safe_load(open(FETCH_BOX))
    data.update(id="fetch-empty", robot=str(ROOT / "robots" / "fetch.yaml"), scene=str(ROOT / "scenes" / "empty.yaml"))
    path = tmp_path_factory.mktemp("problems") / "fetch_empty.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


@pytest.mark.parametrize("name", [e.name for e in planner_catalog.on_engine("python")
                                  if e.optimizing and e.wheel_slices])
def test_every_optimizing_planner_resumes_between_slices(engine, fetch_empty, name):
    """What reading the best cost between slices of solve() assumes: the next slice goes on with the
    planner's tree or roadmap instead of starting over (FMT and BFMT would not; OMPL does not call them
    optimizing)."""
    prep = engine.prepare(fetch_empty)
    job = PlanningJob(problems=[fetch_empty], planner=name, mode="convergence", runs=1, budget=1.0)
    spec = engine.registry().get(name)
    ss, planner, _counter, _keep = engine._setup(prep, job, spec, {})
    # pruning drops vertices once a better path is found: off, so that a count that falls means a restart
    for prune in ("setPruning", "setTreePruning"):
        if hasattr(planner, prune):
            getattr(planner, prune)(False)
    ss.clear()
    sizes = []
    for _ in range(4):
        ss.solve(0.3)
        sizes.append(_vertices(engine, planner))
    assert sizes == sorted(sizes) and sizes[-1] > sizes[0], sizes


@pytest.mark.parametrize("name", ["RRTstar", "BITstar"])
def test_convergence_planners_record_their_best_cost_over_time(engine, fetch_empty, name):
    """The convergence space's optimizing planners that the wheel binds (the rest are dropped on this engine)."""
    recs = list(engine.run(PlanningJob(problems=[fetch_empty], planner=name, budget=3.0, mode="convergence", runs=1)))
    r = recs[0]
    assert r.status == "exact", r
    times, costs = zip(*r.cost_over_time)
    assert list(costs) == sorted(costs, reverse=True) and list(times) == sorted(times)
    assert times[-1] <= r.time and math.isclose(costs[-1], r.length, rel_tol=1e-9)


def test_aorrtc_is_refused_in_convergence_mode_because_its_second_solve_crashes(engine):
    with pytest.raises(UserError, match="AORRTC on the python engine cannot record its best cost over time"):
        list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="AORRTC", mode="convergence", runs=1)))
    # still true of the wheel? (a segmentation fault, so in a process of its own)
    script = ("from ompl import base as ob, geometric as og\n"
              "s = ob.RealVectorStateSpace(2); b = ob.RealVectorBounds(2); b.setLow(0); b.setHigh(1); s.setBounds(b)\n"
              "ss = og.SimpleSetup(s); ss.setStateValidityChecker(lambda q: not (0.4 < q[0] < 0.6 and q[1] < 0.8))\n"
              "a, g = s.allocState(), s.allocState(); a[0] = a[1] = g[1] = 0.1; g[0] = 0.9\n"
              "ss.setStartAndGoalStates(a, g); o = ob.PathLengthOptimizationObjective(ss.getSpaceInformation())\n"
              "o.setCostThreshold(ob.Cost(0.0)); ss.setOptimizationObjective(o)\n"
              "ss.setPlanner(og.AORRTC(ss.getSpaceInformation())); ss.setup()\n"
              "ss.solve(0.05); print('first', flush=True); ss.solve(0.05); print('second', flush=True)\n"
              "import os; os._exit(0)\n")
    try:
        proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return  # the second solve() hangs: no better
    assert "first" in proc.stdout, proc.stderr[-2000:]
    if proc.returncode == 0 and "second" in proc.stdout:
        pytest.fail("the wheel's AORRTC now survives a second solve(): set wheel_slices=True in the catalogue")


def test_speed_mode_plans_aorrtc(engine):
    recs = list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="AORRTC", budget=5.0, max_runs=1)))
    assert recs[0].status == "exact", recs
