"""The import graph of the package has no cycle, counting imports inside functions too."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import hyperplan

PACKAGE = Path(hyperplan.__file__).resolve().parent
ROOT = PACKAGE.parent
#: modules that are compiled, not .py files (engines/native/CMakeLists.txt builds it)
COMPILED = {"hyperplan.engines.native._native"}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _modules() -> dict[str, Path | None]:
    return {**{_module_name(p): p for p in PACKAGE.rglob("*.py")}, **{m: None for m in COMPILED}}


def _resolve(module: str, is_package: bool, level: int, target: str | None) -> str:
    if level == 0:
        return target or ""
    base = module.split(".") if is_package else module.split(".")[:-1]
    base = base[:len(base) - (level - 1)]
    return ".".join(base + ([target] if target else []))


def import_graph() -> dict[str, set[str]]:
    """module -> the package modules it imports anywhere in its body (functions included)."""
    modules = _modules()
    graph: dict[str, set[str]] = {m: set() for m in modules}
    for name, path in modules.items():
        if path is None:
            continue
        is_package = path.name == "__init__.py"
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = _resolve(name, is_package, node.level, node.module)
                # ``from pkg import sub`` imports the module pkg.sub; ``from mod import f`` imports mod
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names]
            for t in targets:
                if t in modules and t != name:
                    graph[name].add(t)
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_graph_sees_function_local_imports():
    graph = import_graph()
    # engines/describe.py imports the engines package only inside main()
    assert "hyperplan.engines" in graph["hyperplan.engines.describe"]


def test_cycles_are_found():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_no_import_cycle_in_the_package():
    assert cycles(import_graph()) == []


def function_local_imports() -> list[tuple[str, int, str]]:
    """(file, line, source) of every import of a package module inside a function."""
    out = []
    for path in PACKAGE.rglob("*.py"):
        lines = path.read_text().splitlines()
        for fn in ast.walk(ast.parse("\n".join(lines), str(path))):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            for node in ast.walk(fn):
                inside = isinstance(node, ast.ImportFrom) and (
                    node.level > 0 or (node.module or "").startswith("hyperplan"))
                inside = inside or (isinstance(node, ast.Import)
                                    and any(a.name.startswith("hyperplan") for a in node.names))
                if inside:
                    context = " ".join(lines[max(0, node.lineno - 2):node.end_lineno])
                    out.append((str(path.relative_to(PACKAGE)), node.lineno, context))
    return out


def test_function_local_imports_only_keep_ompl_out():
    """A package module is imported inside a function only to keep OMPL (or the robot stack, for
    config loading) out of the importing process, and the line before says so."""
    unexplained = [(f, n) for f, n, context in function_local_imports()
                   if not any(why in context.lower() for why in ("ompl", "robot stack"))]
    assert unexplained == []
    assert function_local_imports(), "the engines load OMPL lazily"


def test_loading_a_run_config_imports_no_robot_stack():
    """Reading and checking a run config (the CLI does it before any job) loads no URDF, mesh or
    collision library and no engine: those belong to the worker that plans."""
    loaded = loaded_after("from hyperplan.study.config import load_config\nload_config('configs/quickstart.yaml')",
                          ("yourdfpy", "trimesh", "fcl", "ompl"), ("hyperplan.robot",) + ENGINE_MODULES)
    assert loaded == []


#: the modules that load an OMPL
ENGINE_MODULES = ("hyperplan.engines.native", "hyperplan.engines.python")


def loaded_after(code: str, packages: tuple[str, ...], prefixes: tuple[str, ...]) -> list[str]:
    """The modules of ``packages`` and under ``prefixes`` that a fresh process has loaded after ``code``."""
    probe = (f"{code}\nimport sys\nprint(sorted(m for m in sys.modules if m.split('.')[0] in {packages!r} "
             f"or m.startswith({prefixes!r})))")
    proc = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    return ast.literal_eval(proc.stdout)


def test_the_probe_sees_what_a_process_loaded():
    assert "fcl" in loaded_after("import fcl", ("fcl",), ())
    assert loaded_after("import json", ("fcl",), ENGINE_MODULES) == []


#: the top level holds the command line, the user's errors and utilities every layer uses (docs/architecture.md)
TOP_LEVEL = {"__init__", "__main__", "cli", "errors", "constants", "yamlio", "fsio", "geometry"}


def test_the_top_level_holds_only_the_cli_errors_and_shared_utilities():
    assert {p.stem for p in PACKAGE.glob("*.py")} == TOP_LEVEL


def private_imports() -> list[tuple[str, int, str]]:
    """(module, line, name) of every ``from X import _name`` where X is another module of the package."""
    out = []
    for path in PACKAGE.rglob("*.py"):
        module = _module_name(path)
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if not isinstance(node, ast.ImportFrom):
                continue
            if node.level == 0 and not (node.module or "").startswith("hyperplan"):
                continue
            source = _resolve(module, path.name == "__init__.py", node.level, node.module)
            modules = _modules()
            out += [(module, node.lineno, a.name) for a in node.names
                    if a.name.startswith("_") and not a.name.startswith("__") and source != module
                    and f"{source}.{a.name}" not in modules]   # a submodule such as _native is no private name
    return out


def test_no_module_imports_another_modules_private_name():
    assert private_imports() == []


def test_the_private_import_scan_sees_one(tmp_path, monkeypatch):
    fake = tmp_path / "hyperplan"
    (fake / "sub").mkdir(parents=True)
    (fake / "sub" / "a.py").write_text("from ..b import _hidden\nfrom ..b import visible\n")
    (fake / "b.py").write_text("_hidden = visible = 1\n")
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", fake)
    assert private_imports() == [("hyperplan.sub.a", 1, "_hidden")]


def test_planning_and_storage_load_no_ompl_and_no_engine():
    """What a job is, what it returns and where it is stored are read by the optimizing process,
    which never loads OMPL (docs/architecture.md). (Paths and their re-validation need the robot
    model, so the robot stack may load here; reading a run config may not: the test above.)"""
    code = ("import importlib, pkgutil, hyperplan.planning, hyperplan.storage\n"
            "for pkg in (hyperplan.planning, hyperplan.storage):\n"
            "    for m in pkgutil.iter_modules(pkg.__path__, pkg.__name__ + '.'):\n"
            "        importlib.import_module(m.name)")
    assert loaded_after(code, ("ompl",), ENGINE_MODULES) == []
