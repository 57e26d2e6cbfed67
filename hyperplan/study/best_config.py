"""The planner configuration file: what ``optimize`` writes as its best, ``plan``/``evaluate`` read.

::

    planner: BKPIECE1
    params: {range: 1.17, projection: shoulder}
    # optional, informative: loss, budget, source run

A flat mapping with ``planner`` and the other keys as parameters (the form
the search space decodes to) is accepted too.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import yaml

from ..errors import UserError
from ..fsio import atomic_write_text
from ..storage.store import open_store
from ..yamlio import Fields, load_yaml

INFO_FIELDS = {"loss", "budget", "source", "per_problem", "job_id", "engine", "loss_name"}


def read_planner_config(path: str | Path) -> tuple[str, dict[str, Any]]:
    f = Fields(load_yaml(path), path)
    planner = f.str("planner")
    if f.has("params"):
        f.reject_unknown({"planner", "params", *INFO_FIELDS})
        params = f.get("params")
        if not isinstance(params, dict):
            raise f.error("params", "expected a mapping name -> value")
        return planner, dict(params)
    return planner, {k: v for k, v in f.data.items() if k != "planner" and k not in INFO_FIELDS}


def split_config(config: dict[str, Any]) -> tuple[str, dict[str, Any]]:
    """A decoded search-space configuration as (planner, parameters)."""
    params = {k: v for k, v in config.items() if k != "planner"}
    return str(config["planner"]), params


def planner_config_dict(config: dict[str, Any], **info: Any) -> dict[str, Any]:
    """A configuration in the file's form: ``planner``, ``params``, then the informative fields given."""
    planner, params = split_config(config)
    return {"planner": planner, "params": params, **{k: v for k, v in info.items() if v is not None}}


def write_planner_config(path: str | Path, config: dict[str, Any], **info: Any) -> None:
    atomic_write_text(path, yaml.safe_dump(planner_config_dict(config, **info), sort_keys=False))


def describe_config(config: dict[str, Any]) -> str:
    """``RRTConnect, range=96.1, intermediate_states=False``: the paper's second column."""
    planner, params = split_config(dict(config))
    parts = [planner]
    for k, v in params.items():
        if isinstance(v, float):
            v = f"{v:.3g}"
        parts.append(f"{k}={v}")
    return ", ".join(parts)


def config_hash(config: dict[str, Any]) -> str:
    text = json.dumps(config, sort_keys=True, default=str, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:10]


def best_of_run(run_dir: str | Path) -> dict[str, Any]:
    """The run's best configuration (``best.yaml``, else the store's best) as a flat config."""
    run_dir = Path(run_dir)
    best = run_dir / "best.yaml"
    if best.is_file():
        planner, params = read_planner_config(best)
        return {"planner": planner, **params}
    with open_store(run_dir) as store:
        row = store.best()
    if row is None:
        raise UserError("the run has no successful evaluation yet (no best configuration)", file=str(run_dir))
    return dict(row["config"])
