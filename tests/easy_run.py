"""A real optimization on problems far too easy to tune: the small arm of tests.robot.small_arm,
three reaches past a post that the straight line misses (RRTConnect: tens of microseconds)."""

from __future__ import annotations

from pathlib import Path

from tests.robot.small_arm import write_small_arm

GOALS = [[3.0, 0.8, 0.6, 0.0], [-2.5, 0.9, 0.4, 1.0], [2.0, -0.9, -0.5, 0.0]]


def write_easy_problems(folder: Path) -> Path:
    """Robot, scene, three problems and a run config (random search, 0.1 s) in ``folder``; the config's path."""
    folder = Path(folder)
    write_small_arm(folder, disabled=True)
    (folder / "scene.yaml").write_text(
        "objects:\n  - {name: post, box: {size: [0.08, 0.08, 0.5]}, position: [0.35, 0.0, 0.25]}\n")
    for i, goal in enumerate(GOALS, 1):
        (folder / f"reach{i}.yaml").write_text(f"id: reach{i}\nrobot: small_arm.yaml\nscene: scene.yaml\n"
                                               f"start: home\ngoal: {goal}\n")
    cfg = folder / "run.yaml"
    cfg.write_text('problems: ["reach*.yaml"]\nloss: L_q\nbudgets: {min: 0.1, max: 0.1}\n'
                   "optimizer: {name: random, n_configs: 3, seed: 0, confirm: 2}\nworkers: 2\noutput: out\n")
    return cfg
