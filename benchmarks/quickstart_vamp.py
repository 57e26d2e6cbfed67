"""The quickstart tuned under collision: vamp against the quickstart on meshes: wall time, and whether it carries over.

    python benchmarks/quickstart_vamp.py [--out runs/quickstart_vamp] [--budget 4.5] [--skip-mesh] [--vamp-scale S]
                                         [--max-runs N]

Runs, one after the other from this one script on the same machine:

1. ``hyperplan optimize configs/quickstart.yaml`` (meshes) into OUT/mesh;
2. the same config with ``collision: vamp`` into OUT/vamp (its solutions are
   re-validated on the meshes, the default; a rejected one counts as unsolved);
3. ``hyperplan evaluate`` of both runs' best configurations on the meshes
   (``--collision mesh --no-octomap``, test budget ``--budget``), so the
   VAMP-tuned configuration is scored where the mesh-tuned one is.

Prints the wall time of each optimization and their ratio, each best
configuration, and the mesh evaluation of both (L_q of the optimized
configuration and of default RRTConnect on the three training problems).
``--skip-mesh`` reuses OUT/mesh from an earlier run (its wall time is then
read from OUT/mesh/wall.txt). ``--vamp-scale S`` multiplies the VAMP run's
budgets by S (an L_q evaluation re-plans until its budget is used, so at the
quickstart's budgets a faster checker makes more runs, not a shorter run).
``--max-runs N`` sets the run config's ``max_runs`` to N in both configs
(meshes and VAMP alike, and so in both mesh evaluations): an evaluation
then stops re-planning a problem after N runs even when budget is left
(docs/stopping.md).

Besides each optimization's wall time it prints its CPU time (user + system
of the ``hyperplan optimize`` process and its workers, from
``getrusage(RUSAGE_CHILDREN)``) and the load average before and after: on a
shared machine the wall time of a run of fixed budgets hardly depends on the
checker, and that of a shorter one depends on the load as much.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def hyperplan(*args: str) -> str:
    proc = subprocess.run([sys.executable, "-m", "hyperplan.cli", *args], cwd=ROOT, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"hyperplan {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    return proc.stdout


def children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def load() -> str:
    return "%.2f %.2f %.2f" % os.getloadavg()


def config_for(out: Path, collision: str, scale: float = 1.0, max_runs: int | None = None) -> Path:
    """configs/quickstart.yaml with absolute paths, the given collision model and output, budgets times scale."""
    src = ROOT / "configs" / "quickstart.yaml"
    cfg = yaml.safe_load(src.read_text())
    cfg["problems"] = [str((src.parent / p).resolve()) for p in cfg["problems"]]
    cfg["robot"] = str((src.parent / cfg["robot"]).resolve())
    cfg["space"] = str((src.parent / cfg["space"]).resolve())
    cfg["output"] = str(out / collision)
    if collision != "mesh":
        cfg["collision"] = collision
    if max_runs is not None:
        cfg["max_runs"] = max_runs
    if scale != 1.0:
        cfg["budgets"] = {k: v * scale if k in ("min", "max") else v for k, v in cfg["budgets"].items()}
    path = out / f"quickstart_{collision}.yaml"
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path


def optimize(out: Path, collision: str, scale: float = 1.0, max_runs: int | None = None) -> tuple[float, float]:
    cfg = config_for(out, collision, scale, max_runs)
    before = load()
    t0, c0 = time.monotonic(), children_cpu()
    text = hyperplan("optimize", str(cfg), "--no-baseline", "--force-new")
    wall, cpu = time.monotonic() - t0, children_cpu() - c0
    (out / collision).mkdir(parents=True, exist_ok=True)
    (out / collision / "wall.txt").write_text(f"{wall:.1f}\n")
    (out / collision / "cpu.txt").write_text(f"{cpu:.1f}\n")
    print(f"--- optimize, collision {collision}{f', budgets x {scale:g}' if scale != 1 else ''}"
          f"{f', max_runs {max_runs}' if max_runs is not None else ''}: {wall:.0f} s wall, {cpu:.0f} CPU-s "
          f"(load average {before} before, {load()} after)")
    print("\n".join(line for line in text.splitlines() if line.startswith(("best", "re-validation"))))
    return wall, cpu


def evaluate_on_meshes(out: Path, collision: str, budget: float) -> dict:
    dest = out / f"{collision}-evaluated-on-mesh"
    hyperplan("evaluate", str(out / collision), "--collision", "mesh", "--no-octomap", "--budget", f"{budget:g}",
              "--output", str(dest), "--force-new")
    table = json.loads((dest / "table1.json").read_text())[0]
    return {"config": table["config"], **{k: v["loss"] for k, v in table["columns"].items()}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "runs" / "quickstart_vamp"))
    parser.add_argument("--budget", type=float, default=4.5, help="test budget of the mesh evaluation (s)")
    parser.add_argument("--skip-mesh", action="store_true")
    parser.add_argument("--vamp-scale", type=float, default=1.0, help="the VAMP run's budgets times this")
    parser.add_argument("--max-runs", type=int, default=None,
                        help="max_runs of both run configs (default: the quickstart's, 1000)")
    args = parser.parse_args()
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    if args.max_runs is not None and args.max_runs < 1:
        sys.exit("--max-runs: expected at least 1")
    if args.skip_mesh:
        mesh_wall = float((out / "mesh" / "wall.txt").read_text())
        cpu_file = out / "mesh" / "cpu.txt"
        mesh_cpu = float(cpu_file.read_text()) if cpu_file.exists() else float("nan")
        print(f"--- optimize, collision mesh: {mesh_wall:.0f} s wall, {mesh_cpu:.0f} CPU-s (from {out / 'mesh'})")
    else:
        mesh_wall, mesh_cpu = optimize(out, "mesh", max_runs=args.max_runs)
    vamp_wall, vamp_cpu = optimize(out, "vamp", args.vamp_scale, args.max_runs)
    print(f"wall time vamp / mesh: {vamp_wall / mesh_wall:.2f} ({mesh_wall / vamp_wall:.1f}x faster); "
          f"CPU time vamp / mesh: {vamp_cpu / mesh_cpu:.2f}")
    for collision in ("mesh", "vamp"):
        ev = evaluate_on_meshes(out, collision, args.budget)
        print(f"evaluated on meshes at t = {args.budget:g} s: the {collision}-tuned {ev.pop('config')}: "
              + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in ev.items()))


if __name__ == "__main__":
    main()
