"""benchmarks/native_ab.py: a build of the native engine under its own module name, loadable beside others."""

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))

from native_ab import module_local, share  # noqa: E402


def test_the_real_module_source_is_renamed_and_every_class_made_module_local():
    source = (ROOT / "hyperplan/engines/native/src/module.cpp").read_text()
    out = module_local(source, "old")
    assert "PYBIND11_MODULE(_native_old, m)" in out and "PYBIND11_MODULE(_native, m)" not in out
    classes = source.count("py::class_<")
    assert classes >= 3
    # every registration, templates with nested <...> included, now passes py::module_local()
    assert out.count("py::module_local()") == classes
    assert 'py::class_<hp::Robot, std::shared_ptr<hp::Robot>>(m, "Robot", py::module_local())' in out


def test_a_source_of_another_shape_is_refused_not_half_patched():
    with pytest.raises(SystemExit, match="no PYBIND11_MODULE"):
        module_local('PYBIND11_MODULE(other, m) { py::class_<A>(m, "A"); }', "x")
    with pytest.raises(SystemExit, match="no py::class_"):
        module_local("PYBIND11_MODULE(_native, m) { }", "x")


def test_share_refuses_a_build_without_the_check_timers():
    """a build without timers would report every plan as all planner and no checks"""
    with pytest.raises(SystemExit, match="--timers"):
        share(SimpleNamespace(CHECK_TIMERS=False, check_seconds=lambda: 0.0), SimpleNamespace())
