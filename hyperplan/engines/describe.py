"""``python -m hyperplan.engines.describe ENGINE``: an engine's planner registry as JSON.

The optimizing process asks this in a child process, so it never loads an
engine (and its OMPL build) itself.
"""

from __future__ import annotations

import functools
import json
import os
import subprocess
import sys
from ..errors import UserError
from ..planning.registry import registry_from_dict, registry_to_dict
from . import get_engine


@functools.lru_cache(maxsize=None)
def _describe(engine: str) -> dict:
    """What a child process says about ``engine``: its registry as JSON, and its OMPL version."""
    proc = subprocess.run([sys.executable, "-m", "hyperplan.engines.describe", engine],
                          capture_output=True, text=True, timeout=300)
    lines = [line for line in proc.stdout.splitlines() if line.startswith("{")]
    if proc.returncode != 0 or not lines:
        raise RuntimeError(f"could not list the {engine} engine's planners: {proc.stderr.strip()[-500:]}")
    data = json.loads(lines[-1])
    if "error" in data:
        raise UserError(data["error"])
    return data


def engine_registry(engine: str):
    """The planners ``engine`` offers, asked of a child process, so the caller loads no engine."""
    return registry_from_dict(_describe(engine))


def engine_info(engine: str) -> dict[str, str]:
    """``{"engine_resolved": "native", "ompl_version": "1.5.2"}``: what ``engine`` plans with here."""
    data = _describe(engine)
    return {"engine_resolved": data["engine"], "ompl_version": data.get("ompl_version", "")}


def engine_vamp(engine: str) -> tuple[str, dict | None]:
    """``(resolved engine, what it says about collision: vamp)``: None for an engine without VAMP,
    else ``{"built", "cpu", "robots": [{name, joints, resolution, spheres}]}``."""
    data = _describe(engine)
    return data["engine"], data.get("vamp")


def resolve_engine(engine: str) -> str:
    """``auto`` as the workers will see it (``native`` when the extension is built, else ``python``).

    Runs, evaluations and races name the engine they ran with, so numbers made
    with different engines are never mixed."""
    return engine if engine != "auto" else engine_registry(engine).engine


def main() -> None:
    name = sys.argv[1] if len(sys.argv) > 1 else "auto"
    try:
        engine = get_engine(name)
        data = {**registry_to_dict(engine.described_registry()), "ompl_version": engine.ompl_version}
        vamp = getattr(engine, "vamp_info", None)
        if vamp is not None:
            data["vamp"] = vamp()
    except UserError as exc:
        data = {"error": str(exc)}
    sys.stdout.write(json.dumps(data) + "\n")
    sys.stdout.flush()
    os._exit(0)  # skip interpreter teardown of the bindings


if __name__ == "__main__":
    main()
