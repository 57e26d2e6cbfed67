"""How hard a problem set is for the default planner: measured right after a set is made.

``problems generate`` keeps instances without asking a planner (see
docs/class.md), so it measures default RRTConnect on what it kept, briefly
(re-planned for at most ``time`` seconds and ``runs`` runs per problem): a set it solves in
a few milliseconds is too easy to tune, and that is cheapest to learn
before an optimization is started on it.
"""

from __future__ import annotations

from ..executors.process import WorkerProcess
from ..planning.job import PlanningJob
from ..study.baseline import BASELINE
from ..study.comparison import Side, side_of, too_easy


def measure_default(problem_files: list[str], *, engine: str = "auto", time: float = 1.0,
                    runs: int = 50) -> Side:
    """Default RRTConnect on the problems: re-planned for ``time`` seconds per problem, at most ``runs``
    times. Many runs, since on a loaded machine a run of microseconds can take a time slice of
    milliseconds when the process is descheduled; the median over 50 is not moved by a few."""
    job = PlanningJob(problems=list(problem_files), planner=BASELINE["planner"], budget=time,
                      max_runs=runs, id="difficulty")
    worker = WorkerProcess(engine=engine)
    try:
        outcome = worker.run(job)
    finally:
        worker.close()
    by_problem: dict[str, list] = {}
    for r in outcome.records:
        by_problem.setdefault(r.problem, []).append(r)
    return side_of("default", dict(BASELINE), None, by_problem, None, time)


def describe(side: Side) -> list[str]:
    """One line of what was measured, and the too-easy warning when it applies."""
    times = [t for t in side.median_times.values() if t is not None]
    line = (f"default {side.config['planner']}: solved {side.problems_solved}/{side.problems} problems "
            f"({side.runs_solved}/{side.runs} runs)" + (f", median time per problem {min(times) * 1e3:.3g}.."
                                                       f"{max(times) * 1e3:.3g} ms" if times else ""))
    warning = too_easy(side)
    return [line] + ([f"warning: {warning}"] if warning else [])
