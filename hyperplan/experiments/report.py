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
and ``report.html`` (same content: first tuned vs default on the same
problems with the ratio and solved counts (:func:`tuned_vs_default`), then the
run summary, the best configuration by the incumbent rule best.yaml uses
(:func:`hyperplan.optimizers.incumbent.incumbent_of_rows`), planners sampled, best per
budget, Table I if ``hyperplan evaluate`` has made one, and the portfolio if
``hyperplan portfolio`` has).
"""

from __future__ import annotations

import html
import json
import re
from collections import Counter
from pathlib import Path
from typing import Any

from ..errors import UserError
from ..fsio import writable_dir
from ..optimizers.base import is_repeat
from ..optimizers.incumbent import incumbent_of_rows
from ..storage.store import open_store
from ..study.best_config import describe_config, split_config
from ..study.comparison import read_comparison
from ..study.config import RUN_CONFIG, load_run
from ..study.optimize import make_optimizer
from ..study.reproduce import plan_command
from .evaluate import EVAL_DIR

GREY = "#9a9a9a"
#: planners past this rank in the legend are grey
TOP_PLANNERS = 7


def matplotlib_figure():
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


def run_warnings(run_dir: str | Path) -> list[str]:
    """What the run said first about its engine (planners it lacks, C_q on Python), as stored."""
    with open_store(Path(run_dir)) as store:
        return list(store.config.get("warnings") or [])


def run_progress(cfg, rows) -> tuple[int, int] | None:
    """(evaluations done, evaluations the schedule has), confirmation repeats left out of both."""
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
    Figure = matplotlib_figure()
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
    Figure = matplotlib_figure()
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


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return text in ("–", "N/A", "")
    return True


def _md_table(header: list[str], rows: list[list[Any]]) -> str:
    """A Markdown table; columns whose every cell is a number are right-aligned (``---:``), text left."""
    cells = [[_fmt(c) for c in r] for r in rows]
    align = ["---:" if cells and all(_is_number(r[i]) for r in cells) else "---" for i in range(len(header))]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(align) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in cells]
    return "\n".join(lines) + "\n"


_INLINE = [(re.compile(r"\*\*(.+?)\*\*"), r"<strong>\1</strong>"), (re.compile(r"`([^`]+)`"), r"<code>\1</code>")]


def _inline(text: str) -> str:
    """Escaped text with **bold** and `code` turned into tags."""
    out = html.escape(text, quote=False)
    for pattern, repl in _INLINE:
        out = pattern.sub(repl, out)
    return out


def _md_to_html(md: str) -> str:
    """Enough Markdown for this report: headings, tables (with their column alignment), images,
    lists, paragraphs, **bold**, `code`, and code blocks (fenced or indented) each as one <pre>."""
    out: list[str] = []
    lines = md.splitlines()
    i = 0
    while i < len(lines):
        line, s = lines[i], lines[i].strip()
        if s.startswith("```"):
            body = []
            i += 1
            while i < len(lines) and not lines[i].strip().startswith("```"):
                body.append(lines[i])
                i += 1
            out.append("<pre>" + html.escape("\n".join(body), quote=False) + "</pre>")
            i += 1
            continue
        if line.startswith("    "):
            body = []
            while i < len(lines) and lines[i].startswith("    "):
                body.append(lines[i][4:])
                i += 1
            out.append("<pre>" + html.escape("\n".join(body), quote=False) + "</pre>")
            continue
        if s.startswith("|"):
            rows = []
            while i < len(lines) and lines[i].strip().startswith("|"):
                rows.append([c.strip() for c in lines[i].strip().strip("|").split("|")])
                i += 1
            out.append(_html_table(rows))
            continue
        if s.startswith("- "):
            out.append("<ul>")
            while i < len(lines) and lines[i].strip().startswith("- "):
                out.append(f"<li>{_inline(lines[i].strip()[2:])}</li>")
                i += 1
            out.append("</ul>")
            continue
        if s.startswith("!["):
            alt, src = s[2:].split("](", 1)
            out.append(f'<p><img src="{html.escape(src.rstrip(")"))}" alt="{html.escape(alt)}"></p>')
        elif s.startswith("#"):
            level = len(s) - len(s.lstrip("#"))
            out.append(f"<h{level}>{_inline(s[level:].strip())}</h{level}>")
        elif s:
            out.append(f"<p>{_inline(s)}</p>")
        i += 1
    style = ("body{font-family:sans-serif;max-width:60em;margin:2em auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}td.num,th.num{text-align:right}"
             "pre{background:#f6f6f6;padding:0.5em;white-space:pre-wrap}img{max-width:100%}")
    return f"<!doctype html>\n<html><head><meta charset='utf-8'><title>HyperPlan report</title>" \
           f"<style>{style}</style></head><body>\n" + "\n".join(out) + "\n</body></html>\n"


def _html_table(rows: list[list[str]]) -> str:
    """A Markdown table's rows as HTML: the separator row gives each column's alignment."""
    if len(rows) >= 2 and all(set(c) <= set("-: ") and c for c in rows[1]):
        header, sep, body = rows[0], rows[1], rows[2:]
    else:
        header, sep, body = rows[0], [], rows[1:]
    num = [c.endswith(":") and not c.startswith(":") for c in sep] + [False] * len(header)

    right = ' class="num"'

    def row(cells, tag):
        return "<tr>" + "".join(f"<{tag}{right if num[k] else ''}>{_inline(c)}</{tag}>"
                                for k, c in enumerate(cells)) + "</tr>"
    return "<table>\n" + "\n".join([row(header, "th")] + [row(r, "td") for r in body]) + "\n</table>"


def tuned_vs_default(run_dir: Path) -> list[str]:
    """The report's first lines: tuned against default on the same problems, from optimize's
    comparison and from evaluate's Table I when there is one; what to run when neither exists."""
    lines = []
    cmp = read_comparison(run_dir)
    if cmp:
        lines.append(f"**Tuned vs default**: {cmp['headline']}.")
        if cmp.get("too_easy"):
            lines.append(f"**Warning**: {cmp['too_easy']}")
    table = run_dir / EVAL_DIR / "table1.json"
    if table.is_file():
        try:
            ev = json.loads(table.read_text())[0]
        except (OSError, ValueError, IndexError, KeyError):
            ev = None
        if ev and {"optimized", "baseline"} <= set(ev.get("columns", {})):
            lines.append("**Tuned vs default, hyperplan evaluate**: " + _evaluate_line(ev) + ".")
    if not lines:
        lines.append("**Tuned vs default**: not measured yet (optimize ran with --no-baseline, or before it kept "
                     f"its comparison); run `hyperplan evaluate {run_dir}` for Table I's optimized and baseline "
                     "columns on the same problems.")
    return lines


def _evaluate_line(ev: dict) -> str:
    opt, base = ev["columns"]["optimized"], ev["columns"]["baseline"]
    lo, lb = opt.get("loss"), base.get("loss")
    numbers = isinstance(lo, (int, float)) and isinstance(lb, (int, float))
    ratio = f"baseline / optimized = {lb / lo:.2f}" if numbers and lo > 0 else "no ratio"

    def solved(c):
        n = len(c.get("problems", []))
        return f"{c.get('problems_solved', '?')}/{n} problems ({c.get('runs_solved', '?')}/{c.get('runs', '?')} runs)"
    return (f"optimized {_fmt(lo) if numbers else lo} vs baseline {_fmt(lb) if numbers else lb} "
            f"({ev.get('loss')} at the test budget t = {_fmt(float(ev.get('budget', 0)))} s, the training problems): "
            f"{ratio}; solved: optimized {solved(opt)}, baseline {solved(base)}")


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

    md = [f"# HyperPlan report: {name}", ""]
    warnings = run_warnings(run_dir)
    md += [f"- {w}" for w in warnings] + ([""] if warnings else [])
    for line in tuned_vs_default(run_dir):
        md += [line, ""]
    cfg, setup = _run_setup(run_dir)
    md += setup
    md += _run_summary(cfg, rows)
    md += _best_sections(run_dir, cfg, rows)
    md += _planners_section(rows)
    md += ["## Search (Fig. 2)", "", f"![Fig. 2]({fig2.name})", "",
           "Each dot is one sampled configuration: x = Hyperband round (its budget in seconds), "
           "y = loss (log scale), colour = planner; the legend is ordered by how often a planner "
           f"was sampled, planners past the {top} most sampled are grey.", "",
           f"![incumbent]({inc.name})", ""]
    for heading, file in (("## Table I (hyperplan evaluate)", run_dir / EVAL_DIR / "table1.md"),
                          ("## Portfolio (hyperplan portfolio)", run_dir / "portfolio" / "portfolio.md")):
        if file.is_file():
            md += [heading, "", file.read_text().rstrip(), ""]
    out.mkdir(parents=True, exist_ok=True)
    md_path = out / "report.md"
    text = "\n".join(md).rstrip() + "\n"
    md_path.write_text(text)
    html_path = out / "report.html"
    html_path.write_text(_md_to_html(text))
    return {"fig2": fig2, "incumbent": inc, "markdown": md_path, "html": html_path}


def _run_setup(run_dir: Path):
    """(the run's config or None, the report's line on its problems, loss, optimizer and budgets)."""
    if not (run_dir / RUN_CONFIG).is_file():
        return None, []
    try:
        cfg = load_run(run_dir)
    except UserError:
        return None, []
    lp = ", ".join(f"{k}={_fmt(v)}" for k, v in cfg.loss.params().items() if k != "name")
    probs = ", ".join(Path(p).stem for p in cfg.problems[:6]) + (", ..." if len(cfg.problems) > 6 else "")
    return cfg, [f"{len(cfg.problems)} problem(s) ({probs}), loss {cfg.loss.name} ({lp}), optimizer "
                 f"{cfg.optimizer} (seed {cfg.seed}), engine {cfg.engine}, budgets "
                 f"{cfg.min_budget:g}..{cfg.max_budget:g} s (eta {cfg.eta}).", ""]


def _run_summary(cfg, rows: list[dict]) -> list[str]:
    """Whether the run was cut off, and its evaluations by status, budget and engine."""
    md = []
    progress = run_progress(cfg, rows) if cfg is not None else None
    if progress is not None and progress[0] < progress[1]:
        md += [f"**interrupted: {progress[0]} of {progress[1]} evaluations** (the run stopped before its "
               "schedule ended, or is still running; the same `hyperplan optimize` resumes it). Its best "
               "configuration below is the best so far.", ""]
    statuses = Counter(r["status"] for r in rows)
    budgets = sorted({r["budget"] for r in rows})
    md += [f"{len(rows)} evaluations ({', '.join(f'{k} {v}' for k, v in sorted(statuses.items()))}) "
           f"at budgets {', '.join(f'{b:g}' for b in budgets)} s, over {max(r['time'] for r in rows):.0f} s "
           f"of wall-clock time; planned with {engines_used(rows)}.", ""]
    return md


def _best_sections(run_dir: Path, cfg, rows: list[dict]) -> list[str]:
    """"Best configuration" (the rule best.yaml is written by) and "Best per budget"."""
    # the very rule best.yaml is written by (Store.best), so the two never disagree
    with open_store(run_dir) as store:
        best = store.best()
        confirm = int(store.config.get("optimizer", {}).get("confirm", 1))
    if best is None:
        return []
    loss_name = cfg.loss.name if cfg is not None else ""
    planner, params = split_config(dict(best["config"]))
    n = best.get("evaluations", 1)
    over = f"mean of {n} evaluations" if n > 1 else "one evaluation"
    md = ["## Best configuration", "",
          f"At the largest budget reached ({best['budget']:g} s), chosen by the incumbent rule that best.yaml "
          f"and evaluate use (lowest mean loss among the configurations evaluated there "
          f"{confirm} time(s) or more): **{describe_config(best['config'])}**, loss {best['loss']:.4g}"
          f"{' (' + loss_name + ')' if loss_name else ''}, {over}, job {best['job_id']}.", ""]
    # full precision: this block is for copying
    md += ["```", "planner: " + planner] + [f"{k}: {v}" for k, v in params.items()] + ["```", ""]
    if cfg is not None and (run_dir / "best.yaml").is_file():
        md += ["To plan with it as the run did (same settings and seeds):", "",
               "```", plan_command(cfg, run_dir / "best.yaml", best["budget"], job_id=best["job_id"], absolute=True),
               "```", ""]
    by_job = {r["job_id"]: r for r in rows}
    per_budget = []
    for b in sorted({r["budget"] for r in rows}):
        got = incumbent_of_rows(rows, confirm, budget=b)
        if got is not None:
            per_budget.append([f"{b:g}", len([x for x in rows if x["budget"] == b]), got[1], got[2],
                               describe_config(by_job[got[0]]["config"])])
    return md + ["## Best per budget", "", _md_table(["budget (s)", "evaluations", "best loss", "over evaluations",
                                                      "configuration"], per_budget)]


def _planners_section(rows: list[dict]) -> list[str]:
    """"Planners sampled": how often each was sampled and its best single loss at the largest budget."""
    ok = [r for r in rows if r["loss"] is not None]
    table = []
    for p, n in planner_order(rows):
        mine = sorted([r for r in ok if r["planner"] == p], key=lambda r: (-r["budget"], r["loss"]))
        table.append([p, n, *([mine[0]["loss"], f"{mine[0]['budget']:g}"] if mine else ["–", "–"])])
    return ["## Planners sampled", "", _md_table(["planner", "samples", "best single loss", "at budget (s)"], table)]


