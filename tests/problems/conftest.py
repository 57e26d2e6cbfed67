"""Fixtures of the problem-set tests."""

import pytest

# A small, easy class: a can on a low table in front of Fetch, grasped from the front.
EASY = """
name: easy
objects:
  - {{name: top, box: [0.5, 0.8, 0.04], position: [0.95, 0, 0.6]}}
  - {{name: Can1, cylinder: {{radius: 0.03, length: 0.12}}, position: [0.8, 0, 0.68]}}
variation:
  scene: {{position: [0.05, 0.05, 0.05], rpy: [0, 0, 0.3]}}
  objects:
    - {{names: [Can1], position: [0.03, 0.1, 0]}}
grasp:
  objects: [Can1]
  offset: {{position: [-0.2, 0, 0.02]}}
robots:
  fetch: {{robot: {robot}}}
"""


@pytest.fixture()
def easy_class(tmp_path, root):
    p = tmp_path / "easy.yaml"
    p.write_text(EASY.format(robot=root / "robots" / "fetch.yaml"))
    return p
