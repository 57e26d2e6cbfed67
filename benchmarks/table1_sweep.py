"""How Table I's speed-up grows with the optimization's budget: rows of `hyperplan table1` runs at several scales.

    hyperplan table1 configs/paper --rows fetch-L_q-shelf fetch-D_q-shelf --scale S --iterations 3 \\
        --across-per-class 2 --workers 2 --output runs/sweep/mesh-S          # for each scale S
    python benchmarks/table1_sweep.py runs/sweep/mesh-* runs/sweep/vamp-* \\
        --csv docs/results/table1_sweep.csv --png docs/results/table1_sweep.png

Reads every finished row (``ROW/row.json``) under the given table1 output
folders and prints, per row, collision model and scale: the planner-seconds
the optimization was given (the sum over its evaluations of budget × training
problems: an L_q evaluation re-plans until its budget is used, so this is
what it spent), the optimized and baseline test losses and their ratio, and
the paper's ratio for the row (configs/paper/published.yaml, at the paper's
34,992 budget-seconds per problem). The figure draws baseline / optimized
against planner-seconds, one line per row and model, with the paper's ratio
dashed in the same colour and the paper's own point as a star.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
PAPER_BUDGET_SECONDS_PER_PROBLEM = 34_992   # HpBandSter BOHB, eta 3, max 729 s, 7 iterations (configs/paper)
PAPER_TRAINING_PROBLEMS = 3

FIELDS = ("key", "collision", "scale", "iterations", "evaluations", "planner_seconds", "optimized",
          "baseline", "ratio", "paper_ratio", "configuration", "wall_seconds")


def published_ratios(path: Path) -> dict[str, float | None]:
    rows = yaml.safe_load(path.read_text())["rows"]
    out = {}
    for r in rows:
        opt, base = r["values"][0], r["values"][1]
        out[r["key"]] = base / opt if opt and base else None
    return out


def _collision(row_dir: Path) -> str:
    run = row_dir / "optimize" / "run.yaml"
    if run.exists():
        return (yaml.safe_load(run.read_text()) or {}).get("collision", "mesh") or "mesh"
    return "mesh"


def _spent(row_dir: Path) -> tuple[int, float]:
    """(evaluations, planner-seconds) of the row's optimization."""
    with open(row_dir / "optimize" / "evaluations.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return 0, 0.0
    problems = sum(1 for k in rows[0] if k.startswith("loss["))
    return len(rows), sum(float(r["budget"]) for r in rows) * problems


def collect(dirs: list[Path], keys: set[str] | None, paper: dict[str, float | None]) -> list[dict]:
    out = []
    for d in dirs:
        for rj in sorted(d.glob("*/row.json")):
            row = json.loads(rj.read_text())
            if keys and row["key"] not in keys:
                continue
            cols = row.get("columns", {})
            opt = (cols.get("optimized") or {}).get("loss")
            base = (cols.get("baseline") or {}).get("loss")
            if opt is None or base is None:
                continue   # the row has not finished its evaluation
            evaluations, seconds = _spent(rj.parent)
            out.append({
                "key": row["key"], "collision": _collision(rj.parent), "scale": row["settings"]["scale"],
                "iterations": row["budgets"].get("iterations"), "evaluations": evaluations,
                "planner_seconds": round(seconds, 1), "optimized": opt, "baseline": base,
                "ratio": base / opt if opt > 0 else None, "paper_ratio": paper.get(row["key"]),
                "configuration": row.get("description", ""), "wall_seconds": row.get("wall_seconds"),
            })
    return sorted(out, key=lambda r: (r["key"], r["collision"], r["scale"]))


def plot(rows: list[dict], png: Path) -> None:
    import matplotlib
    matplotlib.use("Agg", force=True)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.5, 4.8))
    ax = fig.add_subplot(1, 1, 1)
    series: dict[tuple[str, str], list[dict]] = {}
    for r in rows:
        series.setdefault((r["key"], r["collision"]), []).append(r)
    paper_x = PAPER_BUDGET_SECONDS_PER_PROBLEM * PAPER_TRAINING_PROBLEMS
    colours = {}
    for (key, model), pts in sorted(series.items()):
        colour = colours.setdefault(key, f"C{len(colours)}")
        pts = [p for p in pts if p["ratio"]]
        style = "-o" if model == "mesh" else "--s"
        ax.plot([p["planner_seconds"] for p in pts], [p["ratio"] for p in pts], style, color=colour,
                label=f"{key} ({model})", alpha=1.0 if model == "mesh" else 0.7)
        for p in pts:
            ax.annotate(f"{p['scale']:g}", (p["planner_seconds"], p["ratio"]), textcoords="offset points",
                        xytext=(4, 4), fontsize=7, color=colour)
        paper = pts[0]["paper_ratio"] if pts else None
        if paper and model == "mesh":
            ax.axhline(paper, color=colour, linestyle=":", linewidth=1.2, label=f"{key}: paper {paper:.1f}×")
            ax.plot([paper_x], [paper], "*", color=colour, markersize=11)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_xlabel("planner-seconds given to the optimization (budget × training problems, summed)")
    ax.set_ylabel("baseline / optimized test loss")
    ax.set_title("Table I rows against budget (numbers: --scale; star: the paper's run)", fontsize=10)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", type=Path, help="hyperplan table1 output folders (one per scale and model)")
    ap.add_argument("--rows", nargs="*", default=None, help="only these row keys")
    ap.add_argument("--published", type=Path, default=ROOT / "configs" / "paper" / "published.yaml")
    ap.add_argument("--csv", type=Path, default=None, help="write the rows here")
    ap.add_argument("--png", type=Path, default=None, help="draw the figure here")
    args = ap.parse_args(argv)
    rows = collect(args.dirs, set(args.rows) if args.rows else None, published_ratios(args.published))
    if not rows:
        print("no finished rows under " + ", ".join(map(str, args.dirs)), file=sys.stderr)
        return 1
    print(f"{'row':18s} {'model':7s} {'scale':>6s} {'evals':>5s} {'planner-s':>10s} {'optimized':>10s} "
          f"{'baseline':>10s} {'ratio':>7s} {'paper':>6s}  configuration")
    for r in rows:
        ratio = f"{r['ratio']:.2f}" if r["ratio"] else "-"
        paper = f"{r['paper_ratio']:.1f}" if r["paper_ratio"] else "-"
        print(f"{r['key']:18s} {r['collision']:7s} {r['scale']:6g} {r['evaluations']:5d} {r['planner_seconds']:10.0f} "
              f"{r['optimized']:10.4g} {r['baseline']:10.4g} {ratio:>7s} {paper:>6s}  {r['configuration']}")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            w.writerows(rows)
    if args.png:
        plot(rows, args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
