"""benchmarks/same_schedule.py: two real stores compared evaluation by evaluation."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

from same_schedule import differences, main, schedule  # noqa: E402

from hyperplan.storage.store import open_study  # noqa: E402

CONFIG = {"problems": ["p.yaml"], "loss": {"name": "L_q"}}


def write_run(path, losses, planner="RRTConnect"):
    with open_study(path, dict(CONFIG), fingerprint_keys=[]) as store:
        for i, loss in enumerate(losses):
            job = f"0-0-{i}"
            store.log_ask(job, {"planner": planner, "range": 1.0 + i}, 0.5, 0, 0, 0)
            store.log_result(job, "SUCCESS" if loss is not None else "CRASHED", loss, {"p": loss}, [], 1.0,
                             "w0", {})
    return path


def test_the_same_schedule_reads_the_same(tmp_path, capsys):
    a = write_run(tmp_path / "a", [0.5, 1.25, None])
    b = write_run(tmp_path / "b", [0.5, 1.25, None])
    assert differences(schedule(str(a)), schedule(str(b))) == []
    assert main([str(a), str(b)]) == 0
    assert "the same schedule" in capsys.readouterr().out


def test_a_changed_loss_status_or_configuration_is_named(tmp_path):
    a = write_run(tmp_path / "a", [0.5, 1.25, None])
    diff = differences(schedule(str(a)), schedule(str(write_run(tmp_path / "b", [0.5, 1.2500001, 2.0]))))
    assert any(d.startswith("#2 loss") for d in diff) and any(d.startswith("#3 status") for d in diff)
    other = differences(schedule(str(a)), schedule(str(write_run(tmp_path / "c", [0.5, 1.25, None], "RRT"))))
    assert [d[:9] for d in other] == ["#1 config", "#2 config", "#3 config"]
    assert main([str(a), str(tmp_path / "c")]) == 1
