"""The Python engine: OMPL through the ``ompl`` wheel, collision checking with python-fcl.

The validity checker is a Python callback, so a check costs what
:class:`~hyperplan.robot.collision.CollisionChecker` costs (thousands per
second, not the native engine's hundreds of thousands).
"""

from __future__ import annotations

import math
import time
from typing import Iterator

import numpy as np

from ..constants import PROJECTION_CELLS
from ..errors import UserError
from ..planning.catalog import application_order, slices_on_wheel
from ..planning.job import PlanningJob
from ..planning.paths import path_duration
from ..planning.records import (APPROXIMATE, CRASH, EXACT, INVALID_GOAL, INVALID_START, TIMEOUT,
                                RunRecord)
from ..planning.registry import Registry, python_registry, with_defaults
from ..planning.seeding import run_seed
from ..problems.problem import Problem
from ..robot.model import RobotModel
from ..scene.octomap import scene_octree
from .base import (Engine, PlannedRun, Prepared, SolutionPath, finish_record, keeps_paths, projection_of,
                   records_costs, report_crash, schedule_runs, goal_distance as goal_distance_of)


class PythonEngine(Engine):
    name = "python"

    def __init__(self):
        super().__init__()
        from importlib.metadata import version
        from ompl import base as ob, geometric as og, util as ou  # this engine's OMPL: only in its worker
        self.ompl_version = version("ompl")  # the wheel is versioned as the OMPL release it binds
        self._ob, self._og, self._ou = ob, og, ou
        ou.setLogLevel(ou.LogLevel.LOG_WARN)
        self._registry = python_registry()
        self._classes = {name: getattr(og, name) for name in self._registry.names()}

    def registry(self) -> Registry:
        return self._registry

    def planned_runs(self, job: PlanningJob) -> Iterator[PlannedRun]:
        if job.mode == "convergence" and not slices_on_wheel(job.planner):
            raise UserError(f"{job.planner} on the python engine cannot record its best cost over time (the "
                            "wheel's planner crashes when solve() resumes): mode convergence needs another "
                            "planner")
        yield from super().planned_runs(job)

    def described_registry(self) -> Registry:
        """The registry with each parameter's default, read from a planner made on a dummy space.

        The wheel binds no ParamSet, so the default is what the setter's getter
        (``setRange`` -> ``getRange``) returns before setup, as OMPL's ParamSet would.
        """
        ob, ou = self._ob, self._ou
        space = ob.RealVectorStateSpace(2)
        bounds = ob.RealVectorBounds(2)
        bounds.setLow(-1.0)
        bounds.setHigh(1.0)
        space.setBounds(bounds)
        si = ob.SpaceInformation(space)
        defaults: dict[str, dict] = {}
        # kept alive with the engine: the wheel's AORRTC segfaults when destroyed without setup
        self._described = []
        ou.setLogLevel(ou.LogLevel.LOG_ERROR)   # getters of options that no longer do anything warn
        try:
            for name in self._registry.names():
                planner = self._classes[name](si)
                self._described.append(planner)
                defaults[name] = {p.name: getattr(planner, "get" + p.setter[3:])()
                                  for p in self._registry.get(name).params.values()
                                  if p.setter.startswith("set") and hasattr(planner, "get" + p.setter[3:])}
        finally:
            ou.setLogLevel(ou.LogLevel.LOG_WARN)
        return with_defaults(self._registry, defaults)

    def _seed(self, seed: int) -> None:
        """Reseed OMPL's seed generator, without its 'generation already started' error message."""
        ou = self._ou
        ou.setLogLevel(ou.LogLevel.LOG_NONE)
        try:
            ou.RNG.setSeed(seed)
        finally:
            ou.setLogLevel(ou.LogLevel.LOG_WARN)

    # -- problems -----------------------------------------------------------
    def _world(self, problem: Problem, representation: str, resolution: float, collision: str = "mesh",
               vamp=None):
        if collision != "mesh":
            raise UserError(f"collision: {collision} needs the native engine (engine: native); "
                            "the Python engine checks meshes only")
        model = RobotModel(problem.robot, problem.other_joints)
        if representation == "octomap":
            return model.checker([], scene_octree(problem.scene, resolution)), model
        return model.checker(problem.scene.obstacles), model

    # -- planning -----------------------------------------------------------
    def _setup(self, prep: Prepared, job: PlanningJob, spec, params):
        ob, og = self._ob, self._og
        robot = prep.problem.robot
        dof = robot.dof
        space = ob.RealVectorStateSpace(dof)
        bounds = ob.RealVectorBounds(dof)
        for i in range(dof):
            bounds.setLow(i, float(robot.lower[i]))
            bounds.setHigh(i, float(robot.upper[i]))
        space.setBounds(bounds)
        space.setLongestValidSegmentFraction(job.segment_fraction)
        ss = og.SimpleSetup(space)
        checker = prep.world
        idx = range(dof)
        counter = [0]

        def valid(state) -> bool:
            counter[0] += 1
            return checker.is_valid([state[i] for i in idx])

        ss.setStateValidityChecker(valid)
        start, goal = space.allocState(), space.allocState()
        for i in idx:
            start[i] = float(prep.problem.start[i])
            goal[i] = float(prep.problem.goal[i])
        ss.setStartAndGoalStates(start, goal)
        si = ss.getSpaceInformation()
        objective = ob.PathLengthOptimizationObjective(si)
        # speed: any solution ends the run; convergence: never satisfied, run until the time is up
        objective.setCostThreshold(ob.Cost(math.inf if job.mode == "speed" else 0.0))
        ss.setOptimizationObjective(objective)
        planner = self._classes[spec.name](si)
        ordered = application_order(params)
        for name, value in ordered:
            getattr(planner, spec.params[name].setter)(value)
        if spec.projection:
            planner.setProjectionEvaluator(self._projection(space, prep, projection_of(spec, params)))
        ss.setPlanner(planner)
        ss.setup()
        for name, value in ordered:  # as the native engine does (see application_order)
            getattr(planner, spec.params[name].setter)(value)
        return ss, planner, counter, (start, goal, space)

    def _projection(self, space, prep: Prepared, kind: str):
        ob = self._ob
        robot = prep.problem.robot
        if kind == "shoulder":
            joints = robot.projection_joints
            cells = [float(robot.upper[j] - robot.lower[j]) / PROJECTION_CELLS for j in joints]
            return ob.RealVectorOrthogonalProjectionEvaluator(space, cells, joints)
        model = prep.model
        dof = robot.dof

        class EndEffectorProjection(ob.ProjectionEvaluator):
            def getDimension(self):
                return 3

            def project(self, state, out):
                p = model.end_effector_pose(np.array([state[i] for i in range(dof)]))[0, :3, 3]
                out[0], out[1], out[2] = p

        # cell sizes are inferred by OMPL from sampled states (its own 20 per axis, which PROJECTION_CELLS follows)
        return EndEffectorProjection(space)

    def _run_problem(self, prep: Prepared, job: PlanningJob, spec, params) -> Iterator[PlannedRun]:
        anytime = records_costs(job, spec)

        def one_run(run: int, limit: float, _convergence: bool) -> PlannedRun:
            # a fresh planner after reseeding OMPL: the run draws the same numbers whenever it is re-run
            self._seed(run_seed(job.seed, job.id, prep.problem.id, run))
            ss, _planner, counter, _keep = self._setup(prep, job, spec, params)
            planned = self._one_run(ss, ss.getProblemDefinition(), prep, job, run, limit, counter, anytime=anytime)
            return PlannedRun(finish_record(planned.record, job), planned.path)

        yield from schedule_runs(job, one_run)

    def _solve_anytime(self, ss, limit: float,
                       improvements: list[tuple[float, float]]) -> tuple[object, list[tuple[float, float]]]:
        """Solve in growing slices, reading the best cost between them.

        The wheel cannot bind OMPL's intermediate-solution callback, and
        RRT*-like planners hand their path to the problem definition only
        when ``solve`` returns; they resume their tree on the next call, so
        slicing changes nothing but when we look (tests/engines/test_python.py
        checks that every optimizing planner the wheel binds resumes). Slices start at 5 ms and
        double up to 1/20 of the run, so the first solution time is known to
        within its slice.
        """
        started = time.perf_counter()
        slice_len = min(0.005, limit)
        status = None
        while True:
            elapsed = time.perf_counter() - started
            left = limit - elapsed
            if left <= 1e-4:
                break
            status = ss.solve(min(slice_len, left))
            if ss.haveExactSolutionPath():
                cost = float(ss.getSolutionPath().length())
                if not improvements or cost < improvements[-1][1] - 1e-12:
                    improvements.append((time.perf_counter() - started, cost))
            slice_len = min(slice_len * 2, max(limit / 20, 0.005))
        return status, improvements

    @staticmethod
    def _states(path, dof: int) -> np.ndarray:
        return np.array([[s[i] for i in range(dof)] for s in path.getStates()])

    def _one_run(self, ss, pdef, prep: Prepared, job: PlanningJob, run: int, limit: float,
                 counter, *, anytime: bool) -> PlannedRun:
        ob = self._ob
        ss.clear()
        counter[0] = 0
        started = time.perf_counter()
        status, improvements, crashed = None, [], False
        try:
            if anytime:
                status, improvements = self._solve_anytime(ss, limit, improvements)
            else:
                status = ss.solve(limit)
        except Exception as exc:  # noqa: BLE001 - what OMPL threw ends this run, as on the native engine
            crashed = True
            report_crash(job, prep.problem.id, str(exc) or type(exc).__name__)
        elapsed = time.perf_counter() - started
        S = ob.PlannerStatus
        code = S.CRASH if crashed else status.getStatus() if status is not None else S.TIMEOUT
        robot = prep.problem.robot
        if code == S.CRASH:
            kind = CRASH
        elif code == S.EXACT_SOLUTION and ss.haveExactSolutionPath():
            kind = EXACT
        elif code in (S.EXACT_SOLUTION, S.APPROXIMATE_SOLUTION) and ss.haveSolutionPath():
            kind = APPROXIMATE
        elif code == S.INVALID_START:
            kind = INVALID_START
        elif code == S.INVALID_GOAL:
            kind = INVALID_GOAL
        else:
            kind = TIMEOUT
        length = simplified = duration = goal_distance = solution = None
        if kind in (EXACT, APPROXIMATE):
            path = ss.getSolutionPath()
            length = float(path.length())
            goal_distance = 0.0 if kind == EXACT else goal_distance_of(pdef.getSolutionDifference())
            keep = kind == EXACT and keeps_paths(job)
            raw_states = self._states(path, robot.dof) if keep else None
            if kind == EXACT and job.simplify:
                simplifier = self._og.PathSimplifier(ss.getSpaceInformation())
                simplifier.simplify(path, job.simplify_time)
                simplified = float(path.length())
            states = self._states(path, robot.dof)
            duration = path_duration(states, robot.velocity_limits)
            if keep:
                solution = SolutionPath(raw_states, states if job.simplify else None)
        return PlannedRun(RunRecord(prep.problem.id, run, kind, float(elapsed), length, simplified, duration,
                                    goal_distance, tuple(improvements), int(counter[0])), solution)
