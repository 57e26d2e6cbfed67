"""The outputs of ``hyperplan benchmark``: its tables (Markdown, CSV) and box plots.

Apart from :mod:`.benchmark`, which runs the benchmark and computes its statistics: this module
only formats what :func:`.benchmark.summarize` returns.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

from .benchmark import BenchConfig, ProblemEntry
from .report import matplotlib_figure


def _fmt(value, unit: str = "", digits: int = 3) -> str:
    if value is None:
        return "-"
    return f"{value:.{digits}g}{unit}"


def _q_cell(s: dict, budget: float) -> str:
    if s["q_time"] is None:
        return "-"
    return f"> {budget:g}" if s["q_censored"] else _fmt(s["q_time"])


def write_outputs(output: Path, summary: dict, problems: list[ProblemEntry], configs: list[BenchConfig], *,
                  time: float, q: float, runs: int) -> dict[str, Path]:
    classes = sorted({p.cls for p in problems if p.invalid is None}) + ["all"]
    head = (f"| configuration | class | problems | solved | median time (s) | q={q:g} time (s) | length |\n"
            f"|---|---|---|---|---|---|---|\n")
    lines = [f"# Benchmark: {len(configs)} configuration(s), {runs} run(s) per problem, t = {time:g} s\n",
             "", "Configurations: " + "; ".join(
                 f"`{c.label}` = {c.planner}" + (f" ({', '.join(f'{k}={v}' for k, v in c.params.items())})"
                                                 if c.params else "") for c in configs), "",
             "## Per class", "", head.rstrip("\n")]
    for cls in classes:
        for c in configs:
            s = summary["classes"].get((c.label, cls))
            if not s:
                continue
            n = sum(1 for p in problems if p.invalid is None and (cls == "all" or p.cls == cls))
            lines.append(f"| {c.label} | {cls} | {n} | {s['solved']}/{s['runs']} ({s['solved_pct']:.0f} %) | "
                         f"{_fmt(s['median_time'])} | {_q_cell(s, time)} | {_fmt(s['length'])} |")
    invalid = [p for p in problems if p.invalid]
    if invalid:
        lines += ["", f"## Invalid problems ({len(invalid)})", ""]
        lines += [f"- {p.id} ({p.path}): {p.invalid}" for p in invalid]
    lines += ["", "## Per problem", "", "| configuration | problem | class | solved | median time (s) | "
              f"q={q:g} time (s) | length |", "|---|---|---|---|---|---|---|"]
    rows = []
    for p in problems:
        for c in configs:
            s = summary["problems"].get((c.label, p.id))
            if p.invalid:
                rows.append([c.label, p.id, p.cls, "invalid", "", "", "", "", "", p.invalid])
                continue
            if not s:
                continue
            lines.append(f"| {c.label} | {p.id} | {p.cls} | {s['solved']}/{s['runs']} | {_fmt(s['median_time'])} | "
                         f"{_q_cell(s, time)} | {_fmt(s['length'])} |")
            rows.append([c.label, p.id, p.cls, s["runs"], s["solved"], s["median_time"], s["q_time"], s["length"],
                         s["failures"], ""])
    md = output / "benchmark.md"
    md.write_text("\n".join(lines) + "\n")
    csv_path = output / "benchmark.csv"
    with open(csv_path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["configuration", "problem", "class", "runs", "solved", "median_time", f"q{q:g}_time",
                    "length", "failed_jobs", "invalid"])
        w.writerows(rows)
    cls_csv = output / "classes.csv"
    with open(cls_csv, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["configuration", "class", "runs", "solved", "solved_pct", "median_time", f"q{q:g}_time",
                    "length", "failed_jobs"])
        for (label, cls), s in sorted(summary["classes"].items()):
            w.writerow([label, cls, s["runs"], s["solved"], s["solved_pct"], s["median_time"], s["q_time"],
                        s["length"], s["failures"]])
    png = output / "benchmark.png"
    plot_boxes(summary["times"], configs, classes, time, png)
    return {"markdown": md, "csv": csv_path, "classes": cls_csv, "png": png}


def plot_boxes(times: dict, configs: list[BenchConfig], classes: list[str], budget: float, path: Path) -> None:
    """Box plots of planning time per class, one box per configuration (unsolved runs at t)."""
    Figure = matplotlib_figure()
    fig = Figure(figsize=(max(6.0, 1.2 * len(classes) * len(configs)), 4.0))
    ax = fig.add_subplot(1, 1, 1)
    colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"]
    width = 0.8 / max(1, len(configs))
    for j, c in enumerate(configs):
        data = [times.get((c.label, cls), []) or [math.nan] for cls in classes]
        pos = [i + (j - (len(configs) - 1) / 2) * width for i in range(len(classes))]
        bp = ax.boxplot(data, positions=pos, widths=width * 0.9, patch_artist=True, manage_ticks=False)
        for box in bp["boxes"]:
            box.set_facecolor(colours[j % len(colours)])
        bp["boxes"][0].set_label(c.label)
    ax.axhline(budget, color="#9a9a9a", linestyle="--", linewidth=1, label=f"t = {budget:g} s (unsolved)")
    ax.set_xticks(range(len(classes)), classes)
    ax.set_yscale("log")
    ax.set_ylabel("planning time (s)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
