"""Two Table I runs side by side: the summary counts and median speed-ups of each, and what moved per row.

    python benchmarks/table1_compare.py OLD/table1.csv NEW/table1.csv [--names "pass 1" "pass 2"]

Reads the CSVs `hyperplan table1` writes (docs/results/table1.csv is one)
and prints, over the speed rows (L_q and D_q): in how many the optimized
configuration beats the baseline, the planner family agrees with the
paper's, the advantage carries over to the octomaps, and no N/A occurs
within and across classes; the median baseline/optimized ratio per loss
beside the paper's; then every row whose verdict or family changed.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
from pathlib import Path

QUESTIONS = (("optimized<baseline", "optimized below baseline"), ("planner family", "same planner family"),
             ("octomap", "advantage carries over to the octomaps"), ("other classes", "no N/A within and across classes"))


def read(path: Path) -> dict[str, dict]:
    with open(path, newline="") as f:
        return {r["key"]: r for r in csv.DictReader(f) if r["loss"] in ("L_q", "D_q")}


def _ratio(text: str) -> float | None:
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if v > 0 else None


def summary(rows: dict[str, dict]) -> dict:
    out = {}
    for col, _ in QUESTIONS:
        if col == "planner family":
            out[col] = (None, None, sum(r[f"{col} agrees"] == "yes" for r in rows.values()))
        else:
            out[col] = (sum(r[f"{col} ours"] == "yes" for r in rows.values()),
                        sum(r[f"{col} paper"] == "yes" for r in rows.values()),
                        sum(r[f"{col} agrees"] == "yes" for r in rows.values()))
    for loss in ("L_q", "D_q"):
        ours = [v for r in rows.values() if r["loss"] == loss and (v := _ratio(r["baseline/optimized"]))]
        paper = [v for r in rows.values() if r["loss"] == loss and (v := _ratio(r["paper baseline/optimized"]))]
        out[loss] = (statistics.median(ours) if ours else None, statistics.median(paper) if paper else None,
                     len(ours))
    out["dagger"] = sum(bool(r.get("start or goal in collision")) for r in rows.values())
    return out


def _fmt(v: float | None) -> str:
    return "–" if v is None else f"{v:.2f}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--names", nargs=2, default=("old", "new"))
    args = ap.parse_args(argv)
    old, new = read(args.old), read(args.new)
    a, b = summary(old), summary(new)
    n1, n2 = args.names
    print(f"speed rows: {n1} {len(old)}, {n2} {len(new)}")
    print(f"| question | {n1}: ours yes | {n2}: ours yes | paper yes | {n1}: agree | {n2}: agree |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for col, title in QUESTIONS:
        (o1, p1, g1), (o2, _, g2) = a[col], b[col]
        print(f"| {title} | {'–' if o1 is None else o1} | {'–' if o2 is None else o2} | "
              f"{'–' if p1 is None else p1} | {g1} | {g2} |")
    for loss in ("L_q", "D_q"):
        (m1, p, k1), (m2, _, k2) = a[loss], b[loss]
        print(f"| median baseline/optimized, {loss} | {_fmt(m1)} ({k1} rows) | {_fmt(m2)} ({k2} rows) | {_fmt(p)} | | |")
    print(f"| rows with a start or goal in collision (†) | {a['dagger']} | {b['dagger']} | | | |")
    print("\nrows whose verdicts or family changed:")
    for key in new:
        if key not in old:
            continue
        o, n = old[key], new[key]
        changes = [f"{col}: {o[f'{col} ours']} -> {n[f'{col} ours']}" for col, _ in QUESTIONS
                   if o[f"{col} ours"] != n[f"{col} ours"]]
        if changes or o["configuration"].split(",")[0] != n["configuration"].split(",")[0]:
            print(f"- {key}: {o['configuration']} ({o['baseline/optimized']}x) -> {n['configuration']} "
                  f"({n['baseline/optimized']}x); " + "; ".join(changes))
    return 0


if __name__ == "__main__":
    sys.exit(main())
