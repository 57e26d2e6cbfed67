"""The report as a person sees it: report.html opened in headless Chromium (Debian's chromium), its
rendered text read back from the DOM: tuned vs default first, no literal Markdown, one <pre> per
configuration, text columns left-aligned and numbers right-aligned."""

import json
import re
import shutil
import subprocess

import pytest

from hyperplan.cli import main

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

#: appended to a copy of the report: writes what the browser rendered into the DOM for --dump-dom
PROBE = """<script>
const cells = [...document.querySelectorAll('table')].map(t => [...t.rows].map(r => [...r.cells].map(
  c => [c.innerText, getComputedStyle(c).textAlign])));
const out = document.createElement('textarea');
out.id = 'probe';
out.textContent = JSON.stringify({text: document.body.innerText, pres: [...document.querySelectorAll('pre')].map(
  p => p.innerText), tables: cells});
document.body.appendChild(out);
</script>"""


@pytest.fixture(scope="module")
def report(easy_run, tmp_path_factory):
    out = tmp_path_factory.mktemp("html-report")
    assert main(["report", str(easy_run[0]), "--output", str(out), "--title", "out"]) == 0
    return out


def rendered(html_file, tmp_path):
    probe = tmp_path / "probe.html"
    probe.write_text(html_file.read_text().replace("</body>", PROBE + "</body>"))
    for name in ("fig2.png", "incumbent.png"):
        shutil.copy(html_file.parent / name, tmp_path / name)
    run = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--dump-dom",
                          probe.as_uri()], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    m = re.search(r'<textarea id="probe">(.*?)</textarea>', run.stdout, re.S)
    assert m, run.stdout[-2000:]
    import html
    return json.loads(html.unescape(m.group(1)))


@pytest.mark.skipif(CHROMIUM is None, reason="needs Debian's chromium (apt-get install chromium)")
def test_report_renders_in_chromium(report, tmp_path):
    page = rendered(report / "report.html", tmp_path)
    lines = [line for line in page["text"].splitlines() if line.strip()]
    assert lines[0] == "HyperPlan report: out"
    assert lines[1].startswith("Tuned vs default: tuned ") and "default / tuned = " in lines[1]
    assert "solved: tuned 3/3 problems" in lines[1] and "no evidence that tuning helped" in lines[1]
    assert lines[2].startswith("Warning: too easy to tune")
    assert "**" not in page["text"] and "`" not in page["text"]
    configs = [p for p in page["pres"] if p.startswith("planner: ")]
    assert len(configs) == 1 and len(configs[0].splitlines()) >= 2       # the whole configuration, one block
    assert any(p.startswith("hyperplan plan ") for p in page["pres"])
    for table in page["tables"]:
        header, *body = table
        for k, (title, align) in enumerate(header):
            column = [row[k] for row in body]
            numeric = all(re.fullmatch(r"[-+0-9.e]+|–|N/A", text) for text, _ in column)
            want = "right" if numeric else "left"
            assert align in (want, "start" if want == "left" else want), (title, align)
            assert all(a in (want, "start" if want == "left" else want) for _, a in column), title
    planners = next(t for t in page["tables"] if t[0][0][0] == "planner")
    assert planners[0][0][1] in ("left", "start") and planners[0][1][1] == "right"


def test_report_best_loss_is_best_yaml_loss(easy_run, report):
    import yaml
    best = yaml.safe_load((easy_run[0] / "best.yaml").read_text())
    md = (report / "report.md").read_text()
    assert f"loss {best['loss']:.4g} (L_q), mean of 2 evaluations, job {best['job_id']}." in md
