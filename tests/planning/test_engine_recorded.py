"""A run is tied to the engine it started with: resuming on another engine is refused."""

from hyperplan.study.config import FINGERPRINT_KEYS, load_config
from hyperplan.engines.describe import engine_info
from hyperplan.storage.store import open_study
from tests.faults import cli, one_error_line, tiny_config


def test_resume_on_another_engine_is_refused(tmp_path):
    path = tiny_config(tmp_path)
    cfg = load_config(path)
    now = engine_info("auto")
    other = {"engine_resolved": "python" if now["engine_resolved"] == "native" else "native",
             "ompl_version": "0.0.0"}
    open_study(cfg.output, {**cfg.fingerprint_dict(), **other}, FINGERPRINT_KEYS).close()
    proc = cli("optimize", path, "--no-baseline")
    assert proc.returncode == 2, proc.stderr
    line = one_error_line(proc.stderr)
    assert f"made with the {other['engine_resolved']} engine (OMPL 0.0.0)" in line
    assert f"now the {now['engine_resolved']} engine" in line and f"{path}: engine:" in line
