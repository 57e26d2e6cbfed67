"""OMPL versions guarded (issue 34): the native engine builds against OMPL 1.5 to 1.7 only,
setup.sh finds OMPL's headers wherever they are, and a run says what its engine lacks."""

from __future__ import annotations

import glob
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from hyperplan.study.config import load_config
from hyperplan.study.optimize import space_warnings, unavailable_planners
from hyperplan.planning.registry import python_registry
from tests.faults import cli, tiny_config

ROOT = Path(__file__).resolve().parents[1]
NATIVE = ROOT / "hyperplan" / "engines" / "native"


def _configure(tmp_path: Path, version: str) -> subprocess.CompletedProcess:
    """CMake's configure step of the native engine against a stand-in OMPL of ``version``."""
    fake = tmp_path / "ompl"
    fake.mkdir()
    (fake / "omplConfig.cmake").write_text(
        f"set(OMPL_VERSION {version})\nset(OMPL_INCLUDE_DIRS {tmp_path})\nset(OMPL_LIBRARY_DIRS {tmp_path})\n")
    return subprocess.run([shutil.which("cmake"), "-S", str(NATIVE), "-B", str(tmp_path / "build"),
                           f"-Dompl_DIR={fake}"], capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("version", ["2.0.1", "1.4.2", "1.8.0"])
def test_cmake_refuses_ompl_outside_1_5_to_1_7(tmp_path, version):
    if shutil.which("cmake") is None:
        pytest.skip("no cmake here")
    proc = _configure(tmp_path, version)
    out = proc.stdout + proc.stderr
    if "missing:" in out:
        pytest.skip(f"the native engine's other libraries are missing here: {out[out.index('missing:'):][:200]}")
    assert proc.returncode == 0, out   # the package still installs, with the Python engine
    text = " ".join(out.split())
    assert f"supports OMPL 1.5 to 1.7, found OMPL {version}" in text
    assert "installs with the Python engine only" in text
    assert "building the native engine against" not in text


def test_cmake_takes_ompl_in_range(tmp_path):
    if shutil.which("cmake") is None:
        pytest.skip("no cmake here")
    out = " ".join((lambda p: p.stdout + p.stderr)(_configure(tmp_path, "1.7.0")).split())
    assert "supports OMPL 1.5 to 1.7" not in out


def _setup_functions() -> str:
    text = (ROOT / "setup.sh").read_text()
    return "\n".join(re.findall(r"^ompl_(?:include|version)\(\) \{\n.*?^\}", text, flags=re.M | re.S))


def _bash(script: str) -> str:
    proc = subprocess.run(["bash", "-c", _setup_functions() + "\n" + script], capture_output=True, text=True,
                          timeout=30)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.strip()


def test_setup_reads_the_version_from_config_h(tmp_path):
    (tmp_path / "ompl").mkdir()
    (tmp_path / "ompl" / "config.h").write_text(
        '#define OMPL_VERSION ""\n#define OMPL_MAJOR_VERSION 2\n#define OMPL_MINOR_VERSION 0\n'
        "#define OMPL_PATCH_VERSION 1\n#define OMPL_VERSION_VALUE ( OMPL_MAJOR_VERSION * 1000000 \\\n")
    assert _bash(f"ompl_version {tmp_path}") == "2.0.1"


def test_setup_finds_the_installed_ompl_headers():
    found = glob.glob("/usr/include/ompl-*/ompl/config.h")
    if not found:
        pytest.skip("libompl-dev is not installed here")
    include = _bash("ompl_include")
    assert (Path(include) / "ompl" / "config.h").is_file() and include == str(Path(found[0]).parents[1])
    assert re.fullmatch(r"1\.[5-7]\.\d+", _bash(f"ompl_version {include}"))
    assert "/usr/include/ompl-1.5" not in (ROOT / "setup.sh").read_text()


def test_c_q_on_python_warns_and_lists_the_planners_it_lacks(tmp_path):
    path = tiny_config(tmp_path)
    path.write_text(path.read_text().replace("loss: L_q", "loss: C_q").replace("speed.yaml", "convergence.yaml"))
    cfg = load_config(path)
    registry = python_registry()
    missing = unavailable_planners(cfg, registry)
    assert missing and set(missing) < {"RRTstar", "RRTXstatic", "BITstar", "AITstar", "LBTRRT", "SST"}
    lines = space_warnings(cfg, registry, missing)
    assert lines[0] == (f"warning: the python engine lacks {len(missing)} of the space's 6 planners "
                        f"({', '.join(missing)}); searching over the rest")
    assert lines[1].startswith("warning: C_q on the python engine")


def test_a_run_that_loses_planners_says_so_first_and_in_its_report(tmp_path):
    """A real run on the Python engine with a space one of whose planners only the native engine has."""
    (tmp_path / "mine.yaml").write_text(
        "name: mine\nparameters:\n  planner: {type: categorical, choices: [RRTConnect, STRIDE], default: RRTConnect}\n")
    path = tiny_config(tmp_path, budgets=(0.05, 0.1))
    path.write_text(path.read_text().replace("space: speed.yaml", "space: mine.yaml") + "engine: python\n")
    if "STRIDE" in python_registry():
        pytest.skip("this ompl wheel has STRIDE")
    proc = cli("optimize", path, "--no-baseline", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    warning = "warning: the python engine lacks 1 of the space's 2 planners (STRIDE); searching over the rest"
    assert warning in (proc.stdout + proc.stderr).splitlines()[:3]
    proc = cli("report", tmp_path / "out", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    md = (tmp_path / "out" / "report" / "report.md").read_text().splitlines()
    assert f"- {warning}" in md[:4]
