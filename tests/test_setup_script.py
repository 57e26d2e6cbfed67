"""setup.sh's refusals: each is one clear line and a non-zero exit, before anything is installed.

The successful paths (a fresh clone on the distribution's python3, a rerun,
a non-root user) are what ``.ci/run`` does on every submission.
"""

from __future__ import annotations

import glob
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SETUP = ROOT / "setup.sh"


def _lines(proc: subprocess.CompletedProcess) -> list[str]:
    return [line for line in proc.stderr.splitlines() if line.strip()]


@pytest.fixture()
def clone(tmp_path: Path) -> Path:
    """A copy of setup.sh alone: a refusal must happen before it looks at anything else."""
    d = tmp_path / "clone"
    d.mkdir()
    shutil.copy(SETUP, d / "setup.sh")
    return d


def _fake_python(tmp_path: Path, version: tuple[int, int, int]) -> Path:
    """An interpreter that reports ``version`` to the code setup.sh runs with ``-c``."""
    fake = tmp_path / "python-old"
    fake.write_text(
        f"#!{sys.executable}\n"
        "import sys\n"
        f"sys.version_info = {version + ('final', 0)!r}\n"
        f"sys.version = '{'.'.join(map(str, version))} (fake)'\n"
        "if len(sys.argv) > 2 and sys.argv[1] == '-c':\n"
        "    code = sys.argv[2]\n"
        "    sys.argv = ['-c'] + sys.argv[3:]\n"
        "    exec(compile(code, '<string>', 'exec'))\n"
        "else:\n"
        "    sys.exit('the fake python only runs -c')\n")
    fake.chmod(0o755)
    return fake


def _refusal(clone: Path, python: Path) -> str:
    """setup.sh run with ``PYTHON=python``: it must exit 1 with exactly one line, which is returned."""
    proc = subprocess.run(["bash", str(clone / "setup.sh")], cwd=clone, capture_output=True, text=True,
                          env={**os.environ, "PYTHON": str(python)}, timeout=60)
    assert proc.returncode == 1
    lines = _lines(proc)
    assert len(lines) == 1, proc.stderr
    return lines[0]


def test_old_python_is_one_clear_line(tmp_path, clone):
    line = _refusal(clone, _fake_python(tmp_path, (3, 9, 18)))
    assert "Python 3.11 or newer is needed" in line and "3.9.18" in line
    assert not (clone / ".venv").exists()


def test_externally_managed_python_is_refused(clone):
    system = Path("/usr/bin/python3")
    if not system.exists() or not glob.glob("/usr/lib/python3*/EXTERNALLY-MANAGED"):
        pytest.skip("no externally managed system python here (/usr/bin/python3 with EXTERNALLY-MANAGED)")
    line = _refusal(clone, system)
    assert "externally managed (PEP 668)" in line and "unset PYTHON" in line


def test_native_libraries_without_a_compiler_is_one_clear_line(tmp_path, clone):
    if not glob.glob("/usr/include/ompl-*/ompl/config.h"):
        pytest.skip("libompl-dev is not installed here: the no-compiler case cannot arise")
    # A PATH with the tools setup.sh needs up to its compiler check, but no
    # apt-get (so nothing is installed) and no C++ compiler.
    bindir = tmp_path / "bin"
    bindir.mkdir()
    for tool in ("python3", "id", "ls", "dirname", "cat", "grep"):
        found = shutil.which(tool)
        assert found, tool
        (bindir / tool).symlink_to(found)
    (bindir / "python3").unlink()
    (bindir / "python3").symlink_to(sys.executable)
    env = {"PATH": str(bindir), "HOME": str(tmp_path)}
    proc = subprocess.run([shutil.which("bash"), str(clone / "setup.sh")], cwd=clone, capture_output=True,
                          text=True, env=env, timeout=60)
    assert proc.returncode == 1, proc.stderr
    last = _lines(proc)[-1]
    assert "no C++ compiler" in last and "apt-get install g++" in last
    assert not (clone / ".venv").exists()
