import functools
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@functools.cache
def vamp_available() -> bool:
    """Whether the native engine was built with collision: vamp and this CPU runs it (asked in a
    child process, so the extension never loads next to the ompl wheel of other tests)."""
    proc = subprocess.run([sys.executable, "-c", "from hyperplan.engines.native import _native as n; "
                           "import sys; sys.exit(not (n.VAMP_BUILT and n.vamp_cpu()))"],
                          cwd=ROOT, capture_output=True)
    return proc.returncode == 0


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def _tiny_run_once(tmp_path_factory) -> Path:
    """The tiny real optimization (tests/tiny_run.py), run once per session: it costs seconds of planning."""
    from tests.tiny_run import make_tiny_run
    return make_tiny_run(tmp_path_factory.mktemp("tiny-run"))


@pytest.fixture(scope="session")
def tiny_run_copy(_tiny_run_once, tmp_path_factory):
    """``tiny_run_copy(name)``: a private copy of the session's tiny run, for a module that writes into it
    (evaluate, baseline, report add rows and files), so no test sees another's writes."""
    def copy(name: str) -> Path:
        folder = tmp_path_factory.mktemp(name)
        shutil.copytree(_tiny_run_once.parent, folder, dirs_exist_ok=True)
        return folder / _tiny_run_once.name
    return copy


@pytest.fixture(scope="session")
def easy_run(tmp_path_factory):
    """``(run folder, optimize's output)`` of one real optimization on problems too easy to tune
    (tests/easy_run.py), run once per session; tests read it, they do not write into it."""
    import contextlib
    import io

    from hyperplan.cli import main
    from tests.easy_run import write_easy_problems
    folder = tmp_path_factory.mktemp("easy-run")
    cfg = write_easy_problems(folder)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["optimize", str(cfg)]) == 0
    return folder / "out", out.getvalue()
