"""``hyperplan report``: the paper's Fig. 2, the incumbent over time, and a short report.

Fig. 2 (:func:`plot_search`): every sampled configuration is a dot. x is the
Hyperband round -- the successive-halving stages of every iteration in the
order they ran, ``(iteration, rung)`` -- labelled with the round's budget in
seconds; y is the loss on a log scale; colour is the planner. The legend
lists planners by how often they were sampled; past the ``top`` most
sampled, planners are grey ("other"). Evaluations that failed (crash,
timeout, memout: no loss) are drawn as grey crosses on the top edge.

The incumbent plot (:func:`plot_incumbent`) shows, per budget, the best loss
found so far against the wall-clock time since the run started (the time a
result was stored), so one can see when the search stopped paying off.

:func:`write_report` writes ``fig2.png``, ``incumbent.png``, ``report.md``
and ``report.html`` (same content: run summary, best configuration,
planners sampled, best per budget, Table I if ``hyperplan evaluate`` has
made one, and the portfolio if ``hyperplan portfolio`` has).
"""

from __future__ import annotations

import html
from collections import Counter
from pathlib import Path
from typing import Any

from .config import RUN_CONFIG, load_run
from .config_file import describe_config, split_config
from .errors import UserError
from .fsio import writable_dir
from .evaluate import EVAL_DIR
from .optimizers.base import is_repeat
from .store import open_store

GREY = "#9a9a9a"
#: planners past this rank in the legend are grey
TOP_PLANNERS = 7


def _matplotlib():
    try:
        import matplotlib
    except ImportError:
        raise UserError("hyperplan report needs matplotlib (pip install matplotlib)") from None
    matplotlib.use("Agg", force=True)
    from matplotlib.figure import Figure
    return Figure


def load_results(run_dir: str | Path) -> list[dict[str, Any]]:
    """The run's evaluations (without run records), each with ``time``: seconds since the run's first ask."""
    with open_store(Path(run_dir)) as store:
        rows = store.results(include_records=False)
        at = store.event_times()
    t0 = min(at.values()) if at else 0.0
    for r in rows:
        r["time"] = at.get(r["tell_seq"], t0) - t0
        r["planner"] = str(r["config"].get("planner", "?"))
    return rows


def run_progress(cfg, rows) -> tuple[int, int] | None:
    """(evaluations done, evaluations the schedule has), confirmation repeats left out of both."""
    from .optimize import make_optimizer  # the optimizer knows its schedule; imported late: a heavy module
    try:
        total = make_optimizer(cfg, cfg.space).total_jobs
    except UserError:
        return None
    if total is None:  # random search without n_configs: no end to be short of
        return None
    return sum(not is_repeat(r["job_id"]) for r in rows), total


def engines_used(rows) -> str:
    """``the native engine (OMPL 1.5.2)``: the engines the evaluations say they ran on."""
    seen = Counter((r["timings"] or {}).get("engine") and
                   f"the {r['timings']['engine']} engine (OMPL {r['timings'].get('ompl_version') or '?'})"
                   for r in rows)
    named = [k for k in seen if k]
    if not named:
        return "an engine not recorded (a store from before engines were recorded)"
    unknown = seen.get(None, 0) + seen.get("", 0)
    return " and ".join(named) + (f" ({unknown} evaluations without an engine: no worker started)" if unknown else "")


def planner_order(rows) -> list[tuple[str, int]]:
    """Planners by how often they were sampled (most first; ties by name)."""
    counts = Counter(r["planner"] for r in rows)
    return sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))


def planner_colours(rows, top: int = TOP_PLANNERS) -> dict[str, str]:
    palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
               "#17becf", "#bcbd22", "#7f7f7f"]
    out = {}
    for i, (planner, _) in enumerate(planner_order(rows)):
        out[planner] = palette[i % len(palette)] if i < top else GREY
    return out


def rounds(rows) -> list[tuple[int, int, float]]:
    """The Hyperband rounds that ran, in order: (iteration, rung, budget)."""
    seen: dict[tuple[int, int], float] = {}
    for r in rows:
        key = (r["iteration"] if r["iteration"] is not None else 0, r["rung"] if r["rung"] is not None else 0)
        seen.setdefault(key, r["budget"])
    return [(i, k, seen[(i, k)]) for i, k in sorted(seen)]


def plot_search(rows, path: str | Path, *, title: str | None = None, top: int = TOP_PLANNERS) -> Path:
    """Fig. 2: every sampled configuration by round (x), loss (y, log) and planner (colour)."""
    Figure = _matplotlib()
    import numpy as np
    from matplotlib.lines import Line2D
    if not rows:
        raise UserError("the run has no finished evaluation to plot")
    order = rounds(rows)
    index = {(i, k): n for n, (i, k, _) in enumerate(order)}
    colours = planner_colours(rows, top)
    losses = [r["loss"] for r in rows if r["loss"] is not None and r["loss"] > 0]
    lo = min(losses) if losses else 1e-2
    hi = max(losses) if losses else 1.0
    top_y = hi * 2.0
    rng = np.random.default_rng(0)
    fig = Figure(figsize=(max(6.0, 0.55 * len(order) + 3.0), 4.2), dpi=130)
    ax = fig.add_subplot(1, 1, 1)
    ranked = [p for p, _ in planner_order(rows)]
    # draw rare planners first so the frequent ones are on top
    for planner in reversed(ranked):
        xs, ys = [], []
        for r in rows:
            if r["planner"] != planner or r["loss"] is None:
                continue
            key = (r["iteration"] or 0, r["rung"] or 0)
            xs.append(index[key] + rng.uniform(-0.22, 0.22))
            ys.append(max(r["loss"], lo / 2))
        if xs:
            ax.scatter(xs, ys, s=16, color=colours[planner], alpha=0.8, linewidths=0, zorder=3)
    failed = [r for r in rows if r["loss"] is None]
    if failed:
        ax.scatter([index[(r["iteration"] or 0, r["rung"] or 0)] + rng.uniform(-0.22, 0.22) for r in failed],
                   [top_y] * len(failed), marker="x", s=18, color=GREY, zorder=3)
    ax.set_yscale("log")
    ax.set_ylim(lo / 2.5, top_y * 1.6)
    ax.set_xticks(range(len(order)))
    ax.set_xticklabels([f"{b:g}" for _, _, b in order], fontsize=7)
    ax.set_xlim(-0.6, len(order) - 0.4)
    starts = [n for n in range(len(order)) if n == 0 or order[n][0] != order[n - 1][0]]
    for n in starts:   # a line between Hyperband iterations, and the iteration's number
        if n:
            ax.axvline(n - 0.5, color="#dddddd", lw=0.8, zorder=1)
        ax.text(n - 0.45, 0.985, f"it {order[n][0]}", transform=ax.get_xaxis_transform(),
                fontsize=6, color="#777777", va="top")
    ax.set_xlabel("Hyperband round (budget, s)")
    ax.set_ylabel("loss")
    ax.grid(axis="y", which="major", color="#eeeeee", zorder=0)
    counts = dict(planner_order(rows))
    handles = [Line2D([], [], marker="o", ls="", color=colours[p], label=f"{p} ({counts[p]})")
               for p in ranked[:top]]
    if len(ranked) > top:
        rest = sum(counts[p] for p in ranked[top:])
        handles.append(Line2D([], [], marker="o", ls="", color=GREY,
                              label=f"other: {len(ranked) - top} planners ({rest})"))
    if failed:
        handles.append(Line2D([], [], marker="x", ls="", color=GREY, label=f"failed ({len(failed)})"))
    ax.legend(handles=handles, fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    ax.set_title(title or "sampled configurations", fontsize=9)
    return _save(fig, path)


def _save(fig, path: str | Path) -> Path:
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    return path


def incumbent_series(rows) -> dict[float, list[tuple[float, float, dict]]]:
    """Per budget: [(time, best loss so far, its config)] at each improvement, in time order."""
    out: dict[float, list[tuple[float, float, dict]]] = {}
    for r in sorted(rows, key=lambda r: r["tell_seq"]):
        if r["loss"] is None:
            continue
        series = out.setdefault(r["budget"], [])
        if not series or r["loss"] < series[-1][1]:
            series.append((r["time"], r["loss"], r["config"]))
    return dict(sorted(out.items()))


def plot_incumbent(rows, path: str | Path, *, title: str | None = None) -> Path:
    Figure = _matplotlib()
    series = incumbent_series(rows)
    if not series:
        raise UserError("the run has no successful evaluation to plot")
    end = max(r["time"] for r in rows)
    fig = Figure(figsize=(6.0, 3.6), dpi=130)
    ax = fig.add_subplot(1, 1, 1)
    for n, (budget, pts) in enumerate(series.items()):
        xs = [t for t, _, _ in pts] + [end]
        ys = [loss for _, loss, _ in pts] + [pts[-1][1]]
        largest = n == len(series) - 1
        ax.step(xs, ys, where="post", lw=2.0 if largest else 1.0, label=f"t = {budget:g} s",
                alpha=1.0 if largest else 0.7)
        ax.plot(xs[:-1], ys[:-1], "o", ms=3, color=ax.lines[-1].get_color())
    ax.set_yscale("log")
    ax.set_xlabel("wall-clock time since the run started (s)")
    ax.set_ylabel("best loss so far")
    ax.grid(color="#eeeeee")
    ax.legend(fontsize=7, title="budget", title_fontsize=7, frameon=False)
    ax.set_title(title or "incumbent over time", fontsize=9)
    return _save(fig, path)


# ----------------------------------------------------------------------------- text
def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def _md_table(header: list[str], rows: list[list[Any]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(_fmt(c) for c in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def _md_to_html(md: str) -> str:
    """Enough Markdown for this report: headings, tables, images, lists, paragraphs, code."""
    out, in_table, in_list = [], False, False
    for line in md.splitlines():
        s = line.strip()
        if in_table and not s.startswith("|"):
            out.append("</table>")
            in_table = False
        if in_list and not s.startswith("- "):
            out.append("</ul>")
            in_list = False
        if s.startswith("|"):
            cells = [c.strip() for c in s.strip("|").split("|")]
            if all(set(c) <= set("-: ") for c in cells):
                continue
            tag = "th" if not in_table else "td"
            if not in_table:
                out.append("<table>")
                in_table = True
            out.append("<tr>" + "".join(f"<{tag}>{html.escape(c)}</{tag}>" for c in cells) + "</tr>")
        elif s.startswith("!["):
            alt, src = s[2:].split("](", 1)
            out.append(f'<p><img src="{html.escape(src.rstrip(")"))}" alt="{html.escape(alt)}"></p>')
        elif s.startswith("#"):
            level = len(s) - len(s.lstrip("#"))
            out.append(f"<h{level}>{html.escape(s[level:].strip())}</h{level}>")
        elif s.startswith("- "):
            if not in_list:
                out.append("<ul>")
                in_list = True
            out.append(f"<li>{html.escape(s[2:])}</li>")
        elif s.startswith("    ") or line.startswith("    "):
            out.append(f"<pre>{html.escape(line[4:])}</pre>")
        elif s:
            out.append(f"<p>{html.escape(s)}</p>")
    if in_table:
        out.append("</table>")
    if in_list:
        out.append("</ul>")
    style = ("body{font-family:sans-serif;max-width:60em;margin:2em auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}img{max-width:100%}")
    return f"<!doctype html>\n<html><head><meta charset='utf-8'><title>HyperPlan report</title>" \
           f"<style>{style}</style></head><body>\n" + "\n".join(out) + "\n</body></html>\n"


def write_report(run_dir: str | Path, out_dir: str | Path | None = None, *, top: int = TOP_PLANNERS,
                 title: str | None = None) -> dict[str, Path]:
    """Write fig2.png, incumbent.png, report.md and report.html for a run (default: into RUN_DIR/report)."""
    run_dir = Path(run_dir)
    out = Path(out_dir) if out_dir is not None else run_dir / "report"
    writable_dir(out, "report directory")
    rows = load_results(run_dir)
    if not rows:
        raise UserError("the run has no finished evaluation yet", file=str(run_dir))
    name = title or run_dir.name
    fig2 = plot_search(rows, out / "fig2.png", title=f"{name}: sampled configurations", top=top)
    inc = plot_incumbent(rows, out / "incumbent.png", title=f"{name}: incumbent over time")

    statuses = Counter(r["status"] for r in rows)
    budgets = sorted({r["budget"] for r in rows})
    md = [f"# HyperPlan report: {name}", ""]
    run_yaml = run_dir / RUN_CONFIG
    loss_name = ""
    cfg = None
    if run_yaml.is_file():
        try:
            cfg = load_run(run_dir)
            loss_name = cfg.loss.name
            lp = ", ".join(f"{k}={_fmt(v)}" for k, v in cfg.loss.params().items() if k != "name")
            probs = ", ".join(Path(p).stem for p in cfg.problems[:6]) + (", ..." if len(cfg.problems) > 6 else "")
            md += [f"{len(cfg.problems)} problem(s) ({probs}), loss {loss_name} ({lp}), optimizer {cfg.optimizer} "
                   f"(seed {cfg.seed}), engine {cfg.engine}, budgets {cfg.min_budget:g}..{cfg.max_budget:g} s "
                   f"(eta {cfg.eta}).", ""]
        except UserError:
            pass
    progress = run_progress(cfg, rows) if cfg is not None else None
    if progress is not None and progress[0] < progress[1]:
        md += [f"**interrupted: {progress[0]} of {progress[1]} evaluations** (the run stopped before its "
               "schedule ended, or is still running; the same `hyperplan optimize` resumes it). Its best "
               "configuration below is the best so far.", ""]
    md += [f"{len(rows)} evaluations ({', '.join(f'{k} {v}' for k, v in sorted(statuses.items()))}) "
           f"at budgets {', '.join(f'{b:g}' for b in budgets)} s, over {max(r['time'] for r in rows):.0f} s "
           f"of wall-clock time; planned with {engines_used(rows)}.", ""]
    ok = [r for r in rows if r["loss"] is not None]
    if ok:
        # the store's incumbent rule, as best.yaml and evaluate use (optimizer.confirm counted)
        with open_store(run_dir) as store:
            best = store.best()
        largest = best["budget"]
        planner, params = split_config(dict(best["config"]))
        n = best.get("evaluations", 1)
        md += ["## Best configuration", "",
               f"At the largest budget reached ({largest:g} s): **{describe_config(best['config'])}**, "
               f"loss {best['loss']:.4g}{' (' + loss_name + ')' if loss_name else ''}"
               f"{f', the mean of {n} evaluations' if n > 1 else ''}, job {best['job_id']}.", ""]
        md += ["    planner: " + planner] + [f"    {k}: {_fmt(v)}" for k, v in params.items()] + [""]
        per_budget = []
        for b in budgets:
            at_b = [r for r in ok if r["budget"] == b]
            if at_b:
                r = min(at_b, key=lambda r: r["loss"])
                per_budget.append([f"{b:g}", len([x for x in rows if x["budget"] == b]), r["loss"],
                                   describe_config(r["config"])])
        md += ["## Best per budget", "", _md_table(["budget (s)", "evaluations", "best loss", "configuration"],
                                                   per_budget)]
    counts = planner_order(rows)
    md += ["## Planners sampled", "", _md_table(
        ["planner", "samples", "best loss", "at budget (s)"],
        [[p, n, *(lambda rs: [rs[0]["loss"], f"{rs[0]['budget']:g}"] if rs else ["–", "–"])(
            sorted([r for r in ok if r["planner"] == p], key=lambda r: (-r["budget"], r["loss"])))]
         for p, n in counts])]
    md += ["## Search (Fig. 2)", "", f"![Fig. 2]({fig2.name})", "",
           "Each dot is one sampled configuration: x = Hyperband round (its budget in seconds), "
           "y = loss (log scale), colour = planner; the legend is ordered by how often a planner "
           f"was sampled, planners past the {top} most sampled are grey.", "",
           f"![incumbent]({inc.name})", ""]
    table1 = run_dir / EVAL_DIR / "table1.md"
    if table1.is_file():
        md += ["## Table I (hyperplan evaluate)", "", table1.read_text().rstrip(), ""]
    portfolio = run_dir / "portfolio" / "portfolio.md"
    if portfolio.is_file():
        md += ["## Portfolio (hyperplan portfolio)", "", portfolio.read_text().rstrip(), ""]
    out.mkdir(parents=True, exist_ok=True)
    md_path = out / "report.md"
    text = "\n".join(md).rstrip() + "\n"
    md_path.write_text(text)
    html_path = out / "report.html"
    html_path.write_text(_md_to_html(text))
    return {"fig2": fig2, "incumbent": inc, "markdown": md_path, "html": html_path}
