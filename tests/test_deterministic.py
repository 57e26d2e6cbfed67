"""--deterministic: losses from the planners' validity checks, so two runs give the same schedule and losses.

Real runs of ``hyperplan optimize`` in subprocesses, in fresh directories,
on the native engine (wall-time runs of the same config differ in their
losses from run to run)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from hyperplan.storage.store import open_store
from tests.faults import TINY_TOTAL, cli, one_error_line, tiny_config


def _native_built() -> bool:
    return subprocess.run([sys.executable, "-c", "import hyperplan.engines.native.engine"],
                          capture_output=True).returncode == 0


needs_native = pytest.mark.skipif(not _native_built(), reason="native engine not built")


def evaluations(out) -> list[tuple]:
    with open_store(out) as store:
        return [(r["job_id"], r["config"], r["budget"], r["status"], r["loss"])
                for r in store.results(include_records=False)]


def records(out) -> dict:
    with open_store(out) as store:
        return {r["job_id"]: [(x["problem"], x["run"], x["status"], x["time"], x["checks"], x["length"])
                              for x in r["records"]] for r in store.results()}


@needs_native
@pytest.mark.parametrize("loss", ["L_q", pytest.param("D_q", marks=pytest.mark.slow)])   # D_q: the simplification is bounded by checks too
def test_two_deterministic_runs_give_the_same_schedule_losses_and_winner(tmp_path, loss):
    outs = []
    for name in ("a", "b"):
        folder = tmp_path / name
        folder.mkdir()
        config = tiny_config(folder, budgets=(0.05, 0.15), extra="engine: native\n")
        config.write_text(config.read_text().replace("loss: L_q", f"loss: {loss}"))
        proc = cli("optimize", config, "--no-baseline", "--deterministic", "--workers", "2")
        assert proc.returncode == 0, proc.stderr
        assert "deterministic (time = checks at 150000/s)" in proc.stdout
        assert "note: --deterministic leaves out PRM, which plan(s) in several threads" in proc.stdout
        outs.append(folder / "out")
    a, b = (sorted(evaluations(o)) for o in outs)
    assert len(a) == TINY_TOTAL and a == b
    assert records(outs[0]) == records(outs[1])
    assert (outs[0] / "best.yaml").read_text().replace(str(outs[0]), "") == \
        (outs[1] / "best.yaml").read_text().replace(str(outs[1]), "")
    # every run's time is its checks at the rate, cut at the time it had left
    for recs in records(outs[0]).values():
        for _, _, _, time, checks, _ in recs:
            assert time == pytest.approx(checks / 150_000, rel=1e-12) or checks / 150_000 > time
    assert "deterministic:\n  checks_per_second: 150000.0" in (outs[0] / "run.yaml").read_text()


def test_deterministic_is_refused_for_c_q_and_the_python_engine(tmp_path):
    config = tiny_config(tmp_path)
    config.write_text(config.read_text().replace("loss: L_q", "loss: C_q"))
    proc = cli("optimize", config, "--no-baseline", "--deterministic")
    assert proc.returncode == 2
    assert f"{config}: deterministic: is for the speed losses (L_q, D_q), not C_q" in one_error_line(proc.stderr)
    config = tiny_config(tmp_path, extra="engine: python\n")
    proc = cli("optimize", config, "--no-baseline", "--deterministic")
    assert proc.returncode == 2
    assert "deterministic: needs the native engine" in one_error_line(proc.stderr)
    assert not (tmp_path / "out").exists()


@needs_native
@pytest.mark.parametrize("deterministic", [False, True])
def test_results_are_taken_in_submission_order_when_deterministic(tmp_path, deterministic):
    from hyperplan.study.config import load_config
    from hyperplan.executors.local import LocalExecutor
    from hyperplan.study.runner import Ask, planning_job, problem_ids, run_jobs
    from tests.faults import FETCH_BOX
    (tmp_path / "c.yaml").write_text(f"problems: [{FETCH_BOX}]\nloss: L_q\nbudgets: {{min: 0.05, max: 1}}\n"
                                     f"engine: native\ndeterministic: {str(deterministic).lower()}\n")
    cfg = load_config(tmp_path / "c.yaml")
    ids = problem_ids(cfg)
    budgets = [1.0, 0.05]          # speed mode re-plans until its budget is used: job 0 ends last
    asked, seen = [], []

    def next_ask():
        if len(asked) == len(budgets):
            return None
        n = len(asked)
        asked.append(n)
        return Ask(f"j{n}", {"planner": "RRTConnect"}, budgets[n],
                   planning_job(cfg, {"planner": "RRTConnect"}, budgets[n], f"j{n}"), ids, tag=n)

    with LocalExecutor(2, cfg.engine) as ex:
        run_jobs(cfg, ex, next_ask, lambda scored: seen.append(scored.ask.tag))
    assert seen == ([0, 1] if deterministic else [1, 0])
