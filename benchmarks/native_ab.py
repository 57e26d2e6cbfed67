"""Two or more builds of the native engine side by side in one process: collision checks and planning.

    python benchmarks/native_ab.py build REV NAME          # the extension at git revision REV, as NAME
    python benchmarks/native_ab.py checks NAME NAME ... [--rounds 20] [--scene box] [--modes confirm,alone]
    python benchmarks/native_ab.py plan NAME NAME ... --mbm-dir DIR [--every 20] [--time 10] [--sets box,cage]
                                        [--collision spheres|mesh|vamp] [--vamp PADDING:SELF]
    python benchmarks/native_ab.py build REV NAME --timers  # the same, timing its collision checks
    python benchmarks/native_ab.py share NAME --mbm-dir DIR [--every 10] [--time 10] [--sets box,cage]
                                        [--against spheres|vamp]

A change to the sphere checker is judged against the build before it on the
same states and the same planning problems, alternating between the builds
in one process, so that the load of a shared machine hits both alike (runs
in separate processes here differ by up to 1.5x from one minute to the
next). ``build`` compiles ``hyperplan/engines/native`` as it was at REV
(any git revision: a commit, a branch, ``HEAD``) into
``benchmarks/.cache/native/_native_NAME.so``, a module of its own name whose
classes are module-local, so several load beside each other (and beside
the installed engine, which ``installed`` names). It needs cmake and
pybind11 (``pip install cmake pybind11``) besides the native engine's
libraries.

``checks``: Fetch's validity checks on collision.py's states (half uniform,
half on segments between valid states) with the sphere model, confirmed
(``collision: spheres``) and alone, or ``mesh``; prints checks per
CPU-second of each build, the ratio to the first, and on how many states
its verdicts differ from the first's.

``plan``: default RRTConnect, collision: spheres (or ``--collision``), on every ``--every``-th
problem of each MotionBenchMaker set (``hyperplan problems import-mbm``);
prints the summed solve time per set and, over the problems every build
solved, the summed time, its ratio to the first build and the median.
With the same verdicts the builds plan the same plans from the same seed,
so a difference in check counts on a solved problem means the verdicts
differ; the script counts such problems.

``share``: how much of a plan the collision checks take, with one build made
``--timers`` (compiled with -DHP_CHECK_TIMERS: the motion and state checks
time themselves). Default RRTConnect on meshes and on ``collision: spheres``,
alternating, one run per problem; per set and over all, the median solve
time of each (unsolved runs count as ``--time``), the median time the
spheres' plans spend outside the checker, and their ratio: how much faster
than meshes planning on spheres could get if its checks cost nothing (the
planner, its nearest-neighbour search and OMPL's bookkeeping stay). It also
prints the mean cost of a check during planning, on each side. ``--against
vamp``: the same with VAMP alone (no padding, no self check) in place of
spheres, an upper bound on what any cheaper check could give RRTConnect here.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))
CACHE = ROOT / "benchmarks" / ".cache" / "native"
NATIVE = "hyperplan/engines/native"


def fail(message: str) -> None:
    sys.exit(f"native_ab.py: {message}")


def module_local(source: str, name: str) -> str:
    """module.cpp as module ``_native_NAME`` whose pybind11 classes are module-local (so builds coexist)."""
    source, n = re.subn(r"PYBIND11_MODULE\(_native, m\)", f"PYBIND11_MODULE(_native_{name}, m)", source)
    if n != 1:
        fail("module.cpp: no PYBIND11_MODULE(_native, m) to rename (has the module's definition moved?)")
    source, n = re.subn(r'py::class_<(.*?)>\(m, "(\w+)"\)', r'py::class_<\1>(m, "\2", py::module_local())', source)
    if n == 0:
        fail('module.cpp: no py::class_<...>(m, "Name") registrations found to make module-local')
    return source


def build(rev: str, name: str, timers: bool = False) -> Path:
    if not re.fullmatch(r"\w+", name):
        fail(f"build name {name!r}: letters, digits and _ only (it becomes part of a module name)")
    try:
        import pybind11
    except ImportError:
        fail("build needs pybind11 (pip install pybind11)")
    cmake = shutil.which("cmake") or fail("build needs cmake (pip install cmake)")
    CACHE.mkdir(parents=True, exist_ok=True)
    src = CACHE / f"src-{name}"
    shutil.rmtree(src, ignore_errors=True)
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev, NATIVE], capture_output=True)
    if archive.returncode != 0:
        fail(f"git archive {rev}: {archive.stderr.decode().strip()}")
    with tempfile.TemporaryFile() as f:
        f.write(archive.stdout)
        f.seek(0)
        with tarfile.open(fileobj=f) as tar:
            # our own repository's files; the "data" filter (Python >= 3.11.4) where there is one
            kwargs = {"filter": "data"} if hasattr(tarfile, "data_filter") else {}
            tar.extractall(src, **kwargs)
    module = src / NATIVE / "src" / "module.cpp"
    module.write_text(module_local(module.read_text(), name))
    out = CACHE / f"build-{name}"
    for cmd in ([cmake, "-S", str(src / NATIVE), "-B", str(out), "-DCMAKE_BUILD_TYPE=Release",
                 f"-Dpybind11_DIR={pybind11.get_cmake_dir()}", f"-DPython_EXECUTABLE={sys.executable}",
                 f"-DCMAKE_CXX_FLAGS={'-DHP_CHECK_TIMERS' if timers else ''}"],
                [cmake, "--build", str(out), "-j2"]):
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            fail(f"{' '.join(cmd[:2])} failed:\n{(proc.stdout + proc.stderr)[-3000:]}")
    built = next(out.glob("_native*.so"), None) or fail(f"no extension built in {out}")
    target = CACHE / f"_native_{name}.so"
    shutil.copy2(built, target)
    print(f"{name}: {rev} ({subprocess.run(['git', '-C', str(ROOT), 'rev-parse', '--short', rev], capture_output=True, text=True).stdout.strip()}) -> {target}")
    return target


def load(name: str):
    if name == "installed":
        return importlib.import_module("hyperplan.engines.native._native")
    path = CACHE / f"_native_{name}.so"
    if not path.exists():
        fail(f"no build named {name} ({path}); make it with: python benchmarks/native_ab.py build REV {name}")
    spec = importlib.util.spec_from_file_location(f"_native_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def alternating(worlds: dict, states: np.ndarray, rounds: int) -> tuple[dict, dict]:
    """Each world's validity checks of the states, ``rounds`` times, the worlds taking turns (in
    reverse order every other round), so that a shared machine's load hits them alike: the CPU
    seconds per world and its verdicts."""
    names = list(worlds)
    cpu = dict.fromkeys(names, 0.0)
    verdicts = {}
    for r in range(rounds):
        for v in names if r % 2 == 0 else names[::-1]:
            t0 = time.process_time()
            verdicts[v] = worlds[v].is_valid_many(states)
            cpu[v] += time.process_time() - t0
    return cpu, verdicts


def checks(mods: dict, rounds: int, scene_name: str, modes: list[str]) -> None:
    from collision import draw_states

    from hyperplan.engines.native import robot_arrays
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.engines.native.spheres import sphere_arrays
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.model import RobotModel
    from hyperplan.robot.spheres import robot_spheres
    from hyperplan.scene.scene import load_scene

    model = RobotModel(load_robot(ROOT / "robots" / "fetch.yaml"))
    scene = load_scene(ROOT / "scenes" / f"{scene_name}.yaml")
    states = draw_states(model, model.checker(scene.obstacles), 5000, np.random.default_rng(0))
    spheres = robot_spheres(model.desc, geometries=model.geometries)
    obstacles = obstacle_dicts(scene.obstacles)
    names = list(mods)
    print(f"Fetch, {scene_name}: {len(states)} states, {rounds} rounds per build, alternating")
    for mode in modes:
        worlds = {}
        for v, m in mods.items():
            robot = m.Robot(**robot_arrays(model.desc, geometries=model.geometries))
            arrays = None if mode == "mesh" else sphere_arrays(model.desc, spheres, confirm=mode == "confirm")
            worlds[v] = m.World(robot, obstacles, spheres=arrays) if arrays else m.World(robot, obstacles)
            worlds[v].is_valid_many(states[:500])  # warm up
        cpu, verdicts = alternating(worlds, states, rounds)
        first = names[0]
        print(f"  {mode:8s} " + "; ".join(
            f"{v}: {rounds * len(states) / cpu[v]:,.0f} checks/CPU-s ({cpu[first] / cpu[v]:.2f}x), "
            f"{int((verdicts[v] != verdicts[first]).sum())} verdicts differ" for v in names), flush=True)


def plan(mods: dict, args: argparse.Namespace) -> None:
    import hyperplan.engines.native.engine as engine_module
    from mbm_sets import problem_sets

    from hyperplan.planning.job import PlanningJob

    names = list(mods)
    first = names[0]
    engines = {v: engine_module.NativeEngine() for v in names}
    pad, _, own = args.vamp.partition(":")
    vamp = {"vamp_padding": float(pad), "vamp_self_check": own != "0"} if args.vamp else {}
    records: dict[str, dict] = {}
    installed = engine_module._native
    try:
        for set_name, files in problem_sets(args):
            summed = dict.fromkeys(names, 0.0)
            for k, path in enumerate(files):
                for v in names if k % 2 == 0 else names[::-1]:
                    engine_module._native = mods[v]  # the engine builds its worlds from this module
                    job = PlanningJob(problems=[str(path)], planner="RRTConnect", budget=args.time, max_runs=1,
                                      collision=args.collision, seed=args.seed, **vamp)
                    rec = next(iter(engines[v].run(job)))
                    records.setdefault(str(path), {})[v] = rec
                    summed[v] += rec.time
            print(f"  {set_name:17s} {len(files):3d} problems; " + "; ".join(
                f"{v}: {summed[v]:.2f} s ({summed[first] / summed[v]:.2f}x)" for v in names), flush=True)
    finally:
        engine_module._native = installed
    both = [r for r in records.values() if all(x.status == "exact" for x in r.values())]
    total = {v: sum(r[v].time for r in both) for v in names}
    differ = sum(len({x.checks for x in r.values()}) > 1 for r in both)
    print(f"all: {len(records)} problems, {len(both)} solved by every build (checks differ on {differ}); summed "
          "solve time there: " + "; ".join(
              f"{v}: {total[v]:.2f} s ({total[first] / total[v]:.3f}x), median "
              f"{np.median([r[v].time for r in both]) * 1e3:.1f} ms, {sum(r[v].checks for r in both):,} checks"
              for v in names))


def share(mod, args: argparse.Namespace) -> None:
    if not getattr(mod, "CHECK_TIMERS", False):
        fail("share needs a build made with --timers (native_ab.py build REV NAME --timers)")
    import hyperplan.engines.native.engine as engine_module
    from mbm_sets import problem_sets, solve_time

    from hyperplan.planning.job import PlanningJob

    other = args.against
    sides = ("mesh", other)
    # collision: vamp as VAMP alone (no padding, no self check): its planner loop around the cheapest checks
    vamp = {"vamp_padding": 0.0, "vamp_self_check": False} if other == "vamp" else {}
    engine = engine_module.NativeEngine()
    installed = engine_module._native
    engine_module._native = mod  # the engine builds its worlds from this module
    rows = {side: [] for side in sides}  # (set, solve time, seconds in checks, checks)
    set_names = []
    try:
        for set_name, files in problem_sets(args):
            set_names.append(set_name)
            for k, path in enumerate(files):
                for side in sides if k % 2 == 0 else sides[::-1]:
                    job = PlanningJob(problems=[str(path)], planner="RRTConnect", budget=args.time, max_runs=1,
                                      collision=side, seed=args.seed, **(vamp if side == "vamp" else {}))
                    before = mod.check_seconds()
                    rec = next(iter(engine.run(job)))
                    rows[side].append((set_name, solve_time(rec, args.time), mod.check_seconds() - before,
                                       rec.checks))
    finally:
        engine_module._native = installed

    def line(label: str, keep) -> str:
        mesh = [r for r in rows["mesh"] if keep(r)]
        them = [r for r in rows[other] if keep(r)]
        m = np.median([r[1] for r in mesh])
        s = np.median([r[1] for r in them])
        outside = np.median([max(r[1] - r[2], 0.0) for r in them])
        return (f"  {label:17s} {len(mesh):3d} problems; median mesh {m * 1e3:8.1f} ms, {other} {s * 1e3:8.1f} ms "
                f"({m / s:.1f}x), {other} outside the checker {outside * 1e3:7.1f} ms: at most {m / outside:.1f}x "
                "with free checks")

    for set_name in set_names:
        print(line(set_name, lambda r, n=set_name: r[0] == n), flush=True)
    print(line("all", lambda r: True))
    for side in sides:
        spent, made, total = (sum(r[i] for r in rows[side]) for i in (2, 3, 1))
        print(f"  {side}: {spent:.1f} of {total:.1f} s in collision checks ({spent / total:.0%}), "
              f"{made:,} checks, {spent / made * 1e6:.2f} us per check")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build")
    b.add_argument("rev")
    b.add_argument("name")
    b.add_argument("--timers", action="store_true", help="compile the checks' timers in (for share)")
    c = sub.add_parser("checks")
    c.add_argument("names", nargs="+")
    c.add_argument("--rounds", type=int, default=20)
    c.add_argument("--scene", default="box")
    c.add_argument("--modes", default="confirm,alone", help="comma-separated: confirm, alone, mesh")

    def problem_options(parser: argparse.ArgumentParser, every: int) -> None:
        parser.add_argument("--mbm-dir", required=True, help="the sets hyperplan problems import-mbm --robot fetch wrote")
        parser.add_argument("--every", type=int, default=every)
        parser.add_argument("--time", type=float, default=10.0)
        parser.add_argument("--seed", type=int, default=0)
        parser.add_argument("--sets", default=None, help="comma-separated set folders (default: all)")

    p = sub.add_parser("plan")
    p.add_argument("names", nargs="+")
    p.add_argument("--collision", default="spheres", choices=("spheres", "mesh", "vamp"))
    p.add_argument("--vamp", default="", metavar="PADDING:SELF",
                   help="collision: vamp's options, e.g. 0:0 for VAMP alone, 0.005:1 (the defaults, as without this)")
    problem_options(p, every=20)
    h = sub.add_parser("share")
    h.add_argument("name")
    h.add_argument("--against", default="spheres", choices=("spheres", "vamp"),
                   help="the model measured against meshes (vamp: VAMP alone, no padding, no self check)")
    problem_options(h, every=10)
    args = parser.parse_args()
    if args.command == "build":
        build(args.rev, args.name, timers=args.timers)
        return
    if args.command == "share":
        mod = load(args.name)
        sys.modules["hyperplan.engines.native._native"] = mod  # as for plan, below: one set of pybind11 types
        share(mod, args)
        return
    mods = {name: load(name) for name in args.names}
    if "installed" not in mods:
        # the engine's Python code then imports the first build as its extension: with the installed one
        # loaded too, its global pybind11 types shadow the builds' module-local ones (World(...) refused
        # a build's own Robot with "incompatible constructor arguments")
        sys.modules["hyperplan.engines.native._native"] = mods[args.names[0]]
    if args.command == "checks":
        modes = args.modes.split(",")
        bad = sorted(set(modes) - {"confirm", "alone", "mesh"})
        if bad:
            fail(f"--modes: {bad[0]!r} is not one of confirm, alone, mesh")
        checks(mods, args.rounds, args.scene, modes)
    else:
        plan(mods, args)


if __name__ == "__main__":
    main()
