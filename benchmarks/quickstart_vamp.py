"""The quickstart tuned under collision: vamp against the quickstart on meshes: wall time, and whether it carries over.

    python benchmarks/quickstart_vamp.py [--out runs/quickstart_vamp] [--budget 4.5] [--skip-mesh] [--vamp-scale S]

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
"""

from __future__ import annotations

import argparse
import json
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


def config_for(out: Path, collision: str, scale: float = 1.0) -> Path:
    """configs/quickstart.yaml with absolute paths, the given collision model and output, budgets times scale."""
    src = ROOT / "configs" / "quickstart.yaml"
    cfg = yaml.safe_load(src.read_text())
    cfg["problems"] = [str((src.parent / p).resolve()) for p in cfg["problems"]]
    cfg["robot"] = str((src.parent / cfg["robot"]).resolve())
    cfg["space"] = str((src.parent / cfg["space"]).resolve())
    cfg["output"] = str(out / collision)
    if collision != "mesh":
        cfg["collision"] = collision
    if scale != 1.0:
        cfg["budgets"] = {k: v * scale if k in ("min", "max") else v for k, v in cfg["budgets"].items()}
    path = out / f"quickstart_{collision}.yaml"
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path


def optimize(out: Path, collision: str, scale: float = 1.0) -> float:
    cfg = config_for(out, collision, scale)
    t0 = time.monotonic()
    text = hyperplan("optimize", str(cfg), "--no-baseline", "--force-new")
    wall = time.monotonic() - t0
    (out / collision).mkdir(parents=True, exist_ok=True)
    (out / collision / "wall.txt").write_text(f"{wall:.1f}\n")
    print(f"--- optimize, collision {collision}{f', budgets x {scale:g}' if scale != 1 else ''}: {wall:.0f} s wall")
    print("\n".join(line for line in text.splitlines() if line.startswith(("best", "re-validation"))))
    return wall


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
    args = parser.parse_args()
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    if args.skip_mesh:
        mesh_wall = float((out / "mesh" / "wall.txt").read_text())
        print(f"--- optimize, collision mesh: {mesh_wall:.0f} s wall (from {out / 'mesh'})")
    else:
        mesh_wall = optimize(out, "mesh")
    vamp_wall = optimize(out, "vamp", args.vamp_scale)
    print(f"wall time vamp / mesh: {vamp_wall / mesh_wall:.2f} ({mesh_wall / vamp_wall:.1f}x faster)")
    for collision in ("mesh", "vamp"):
        ev = evaluate_on_meshes(out, collision, args.budget)
        print(f"evaluated on meshes at t = {args.budget:g} s: the {collision}-tuned {ev.pop('config')}: "
              + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in ev.items()))


if __name__ == "__main__":
    main()
