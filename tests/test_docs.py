"""Every example in docs/ loads with the reader it documents, so the pages cannot drift from the code."""

import re
from pathlib import Path

import pytest

from tests.conftest import ROOT

DOCS = ROOT / "docs"
BLOCK = re.compile(r"```yaml\n# file: (?P<path>\S+)\n(?P<body>.*?)```", re.S)
#: page -> the format its examples are in
PAGES = {"robot.md": "robot", "scene.md": "scene", "class.md": "class", "problem.md": "problem",
         "run-config.md": "config", "search-space.md": "space"}


#: walkthroughs whose files and commands tests/test_own_robot.py runs as a whole
WALKTHROUGHS = {"own-robot.md"}


def examples() -> list[tuple[str, str, str]]:
    out = []
    for page in sorted(DOCS.glob("*.md")):
        if page.name in WALKTHROUGHS:
            continue
        for m in BLOCK.finditer(page.read_text()):
            out.append((page.name, m.group("path"), m.group("body")))
    return out


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """All examples written into one folder, at the paths they name (they refer to each other)."""
    root = tmp_path_factory.mktemp("docs")
    for _, rel, body in examples():
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(body)
    return root


def test_every_format_page_has_a_complete_example():
    pages = {page for page, _, _ in examples()}
    assert set(PAGES) <= pages


def load(kind: str, path: Path):
    if kind == "robot":
        from hyperplan.robot.description import load_robot
        from hyperplan.robot.links import link_geometries
        desc = load_robot(path)
        assert link_geometries(desc)            # its meshes resolve
        return desc
    if kind == "scene":
        from hyperplan.scene.scene import load_scene
        scene = load_scene(path)
        assert scene.obstacles
        return scene
    if kind == "class":
        from hyperplan.problems.classes import load_class
        return load_class(path)
    if kind == "problem":
        from hyperplan.experiments.benchmark import check_problem
        entry = check_problem(path)
        assert entry.invalid is None, entry.invalid   # loads, start and goal valid
        return entry
    if kind == "config":
        if "planner" in path.read_text().split("\n", 1)[0]:
            from hyperplan.study.best_config import read_planner_config
            return read_planner_config(path)
        from hyperplan.study.config import load_config
        return load_config(path)
    from hyperplan.optimizers.space import SearchSpace
    return SearchSpace.load(path)


@pytest.mark.parametrize("page,rel", [(p, r) for p, r, _ in examples()], ids=[r for _, r, _ in examples()])
def test_example_loads(tree, page, rel):
    assert load(PAGES[page], tree / rel) is not None


def test_primitive_forms_agree(tmp_path):
    """The one mapping form of every primitive and the older shorthand give the same shapes."""
    from hyperplan.scene.scene import load_scene
    new = tmp_path / "new.yaml"
    new.write_text("objects:\n  - {name: a, box: {size: [1, 2, 3]}}\n  - {name: b, sphere: {radius: 0.5}}\n")
    old = tmp_path / "old.yaml"
    old.write_text("objects:\n  - {name: a, box: [1, 2, 3]}\n  - {name: b, sphere: 0.5}\n")
    a, b = load_scene(new), load_scene(old)
    assert [(o.shape.kind, o.shape.size) for o in a.obstacles] == [(o.shape.kind, o.shape.size) for o in b.obstacles]
    assert a.to_dict()["objects"][1]["sphere"] == {"radius": 0.5}
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects:\n  - {name: a, sphere: {diameter: 1}}\n")
    from hyperplan.errors import UserError
    with pytest.raises(UserError, match=r"bad.yaml: objects\[0\].sphere: unknown field\(s\) diameter"):
        load_scene(bad)


def test_readme_worked_example_files_load():
    """examples/panda: the files of docs/own-robot.md (the robot is not one we ship)."""
    from hyperplan.problems.classes import load_class
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.links import link_geometries
    desc = load_robot(ROOT / "examples" / "panda" / "panda.yaml")
    assert desc.dof == 7 and len(desc.allowed_pairs) == 10 and link_geometries(desc)
    cls = load_class(ROOT / "examples" / "panda" / "tabletop.yaml")
    assert cls.placement("panda").robot == (ROOT / "examples" / "panda" / "panda.yaml").resolve()


def test_run_config_page_lists_every_field_the_loader_reads():
    """docs/run-config.md's table against the loader's own field lists (hyperplan.study.config)."""
    from hyperplan.study import config
    page = (DOCS / "run-config.md").read_text()
    table = page[page.index("| Field |"):page.index("\n\n", page.index("| Field |"))]
    named = set(re.findall(r"`([a-z_]+(?:\.[a-z_]+)?)`", "\n".join(row.split("|")[1] for row in table.splitlines()[2:])))
    wanted = set(config.TOP_FIELDS)
    wanted |= {f"loss.{k}" for k in config.LOSS_FIELDS} | {f"budgets.{k}" for k in config.BUDGET_FIELDS}
    wanted |= {f"optimizer.{k}" for k in config.OPTIMIZER_FIELDS | config.BOHB_FIELDS}
    wanted |= {f"executor.{k}" for k in config.EXECUTOR_FIELDS}
    assert sorted(wanted - named) == []
    assert sorted(named - wanted) == []      # and nothing the loader does not read
