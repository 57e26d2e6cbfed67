"""The planner configuration file: what ``optimize`` writes as its best, ``plan``/``evaluate`` read.

::

    planner: BKPIECE1
    params: {range: 1.17, projection: shoulder}
    # optional, informative: loss, budget, source run

A flat mapping with ``planner`` and the other keys as parameters (the form
the search space decodes to) is accepted too.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .errors import UserError
from .yamlio import Fields, load_yaml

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


def write_planner_config(path: str | Path, config: dict[str, Any], **info: Any) -> None:
    planner, params = split_config(config)
    doc = {"planner": planner, "params": params, **{k: v for k, v in info.items() if v is not None}}
    Path(path).write_text(yaml.safe_dump(doc, sort_keys=False))
