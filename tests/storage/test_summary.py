"""``hyperplan status``: read a store (while its writer holds it open) and show progress, incumbent, failures."""

from hyperplan.cli import main
from hyperplan.storage.store import open_study

CONFIG = {"problems": ["a.yaml", "b.yaml"], "budgets": {"min": 1.0, "max": 9.0, "eta": 3},
          "optimizer": {"name": "hyperband", "seed": 0, "brackets": 1}, "space": {}, "engine": "native"}


def test_status_of_a_running_store(tmp_path, capsys):
    store = open_study(tmp_path, CONFIG)      # the writer keeps it open, as a running optimize does
    store.log_ask("j1", {"planner": "RRTConnect", "range": 2.0}, 1.0)
    store.log_result("j1", "SUCCESS", 0.4, {"a": 0.4}, [], 1.1, "w0")
    store.log_ask("j2", {"planner": "BKPIECE1", "range": 1.29, "projection": "end_effector"}, 1.0)
    store.log_result("j2", "SUCCESS", 0.2, {"a": 0.2}, [], 1.0, "w1")
    store.log_ask("j3", {"planner": "EST"}, 1.0)
    store.log_result("j3", "CRASHED", None, None, [], 0.3, "w0", {"message": "worker died (signal 11)"})
    store.log_ask("j4", {"planner": "RRTConnect"}, 3.0)
    files = sorted(tmp_path.glob("hyperplan.sqlite*"))
    before = [(f.name, f.stat().st_size, f.stat().st_mtime_ns) for f in files]
    assert main(["status", str(tmp_path)]) == 0
    out = capsys.readouterr().out.splitlines()
    # Hyperband with min 1, max 9, eta 3, one bracket: 9 + 3 + 1 evaluations
    assert out[0].startswith(f"{tmp_path}: optimize store, 3 of 13 evaluations finished, 1 asked and not finished")
    assert "incumbent: BKPIECE1(range=1.29, projection=end_effector) loss 0.2 at 1 s (j2)" in out[2]
    text = "\n".join(out)
    assert "RRTConnect       SUCCESS 1  CRASHED 0" in text and "EST              SUCCESS 0  CRASHED 1" in text
    assert "j3 EST t=1s CRASHED: worker died (signal 11)" in text
    assert [(f.name, f.stat().st_size, f.stat().st_mtime_ns) for f in files] == before   # read-only
    store.close()


def test_status_counts_confirmation_repeats_apart(tmp_path, capsys):
    config = {**CONFIG, "optimizer": {**CONFIG["optimizer"], "confirm": 2}}
    store = open_study(tmp_path, config)
    for job_id, cfg, loss in [("0-0-2", {"planner": "RRTConnect", "range": 2.0}, 0.4),
                              ("0-0-2-r1", {"planner": "RRTConnect", "range": 2.0}, 0.6),
                              ("0-1-2", {"planner": "EST", "range": 1.0}, 0.2)]:
        store.log_ask(job_id, cfg, 9.0)
        store.log_result(job_id, "SUCCESS", loss, {"a": loss}, [], 1.0, "w0")
    assert main(["status", str(tmp_path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith(f"{tmp_path}: optimize store, 2 of 13 evaluations finished and 1 confirmation "
                             f"repeat, 0 asked")
    # EST's 0.2 is one draw; RRTConnect's 0.5 is the mean of two
    assert "incumbent: RRTConnect(range=2) loss 0.5 (mean of 2 evaluations) at 9 s (0-0-2)" in out[2]
    store.close()


def test_bad_input(tmp_path, capsys):
    assert main(["status", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"hyperplan: error: {tmp_path / 'hyperplan.sqlite'}: no HyperPlan results store here"]
