import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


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
