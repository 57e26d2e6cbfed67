"""Every page under docs/ is reachable: listed in the index (docs/README.md) and in mkdocs.yml's nav.

`mkdocs build --strict` (CI) checks links and anchors too; this runs without the docs extra.
"""

import re

import yaml

from tests.conftest import ROOT

DOCS = ROOT / "docs"


def pages() -> set[str]:
    return {p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md")}


def nav_pages(node) -> set[str]:
    if isinstance(node, str):
        return {node}
    if isinstance(node, list):
        return set().union(*(nav_pages(n) for n in node)) if node else set()
    if isinstance(node, dict):
        return set().union(*(nav_pages(v) for v in node.values()))
    return set()


def test_every_page_is_in_the_nav():
    nav = nav_pages(yaml.safe_load((ROOT / "mkdocs.yml").read_text())["nav"])
    assert pages() - nav == set(), "pages missing from mkdocs.yml's nav"
    assert nav - pages() == set(), "mkdocs.yml's nav names pages that do not exist"


def test_every_page_is_in_the_index():
    linked = set(re.findall(r"\]\(([^)#\s]+\.md)", (DOCS / "README.md").read_text()))
    assert pages() - {"README.md"} - linked == set(), "pages missing from docs/README.md"
    assert linked - pages() == set(), "docs/README.md links to pages that do not exist"
