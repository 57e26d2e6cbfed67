"""The worker process: planning jobs in, run records out, one engine per process.

Run as ``python -m hyperplan.executors.worker --engine python``. It reads one JSON job
per line on stdin and answers on its own copy of stdout, one JSON message
per line:

- ``{"type": "ready", "pid": ..., "engine": ..., "ompl_version": ...}`` once, after start-up;
- per job: ``{"type": "started", "id": ...}`` once its problems are loaded
  (the caller's planning deadline starts here), one ``{"type": "record",
  "id": ..., "record": {...}}`` per planning run as it finishes, then
  ``{"type": "done", "id": ..., "timings": {"load": s, "plan": s}}``;
  A job with ``paths`` adds ``"path": {"raw": [[...], ...], "simplified": ...}``
  to the record message of every exact run; a job with ``validate_paths``
  adds ``"validation": [verdict, ...]`` (see :mod:`hyperplan.planning.validation`;
  ``seconds`` in each verdict extend the caller's deadline) and sends an
  invalid solution's record with status ``invalid_path``;
- ``{"type": "error", "id": ..., "message": ..., "kind": "user"|"memout"|"bug"}``
  when a job cannot run (a bad problem file, an unknown parameter).

The process's file descriptor 1 is pointed at stderr before any engine
loads (importing :mod:`hyperplan.engines` loads none; :func:`get_engine` does), so whatever OMPL prints cannot corrupt the message stream. A worker
started by :class:`~hyperplan.executors.process.WorkerProcess` exits within
moments of its parent's death (:mod:`hyperplan.executors.lifeline`). Loaded
problems stay in memory between jobs: a persistent worker pays for robots,
meshes and scenes once.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import sys
import time
import traceback

from ..engines import ENGINES, get_engine
from ..engines.vamp import VampOptions
from ..errors import UserError
from ..planning.job import PlanningJob
from ..planning.validation import PathValidator, other_checker
from .lifeline import watch_parent


def _protocol_stream():
    out = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    return out


def serve(engine_name: str, memory_limit_mb: int | None) -> int:
    watch_parent()  # exit within moments of the parent's death
    out = _protocol_stream()

    def send(msg: dict) -> None:
        out.write(json.dumps(msg) + "\n")
        out.flush()

    if memory_limit_mb:
        limit = memory_limit_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


    try:
        engine = get_engine(engine_name)
    except UserError as exc:
        send({"type": "error", "id": None, "message": str(exc), "kind": "user"})
        out.flush()
        os._exit(2)
    send({"type": "ready", "pid": os.getpid(), "engine": engine.name, "ompl_version": engine.ompl_version})
    validators: dict = {}
    for line in sys.stdin:
        line = line.strip()
        if not line:
            continue
        job_id = None
        try:
            data = json.loads(line)
            job_id = data.get("id")
            job = PlanningJob.from_dict(data)
            t0 = time.perf_counter()
            files = {}
            for path in job.problems:
                prep = engine.prepare(path, job.representation, job.octomap_resolution, job.collision,
                                      VampOptions.of(job))
                files[prep.problem.id] = path
            t1 = time.perf_counter()
            send({"type": "started", "id": job_id})
            for planned in engine.planned_runs(job):
                msg = {"type": "record", "id": job_id}
                record = planned.record
                if planned.path is not None:
                    record = _with_path(msg, planned, engine, job, files, validators)
                msg["record"] = record.to_dict()
                send(msg)
            t2 = time.perf_counter()
            send({"type": "done", "id": job_id, "timings": {"load": t1 - t0, "plan": t2 - t1}})
        except UserError as exc:
            send({"type": "error", "id": job_id, "message": str(exc), "kind": "user"})
        except MemoryError:
            send({"type": "error", "id": job_id, "message": "out of memory", "kind": "memout"})
            return 3
        except Exception as exc:  # noqa: BLE001 - reported to the caller with its traceback, then we exit
            send({"type": "error", "id": job_id, "message": f"{type(exc).__name__}: {exc}",
                  "kind": "bug", "traceback": traceback.format_exc()})
            return 1
    out.flush()
    # nanobind reports "leaked instances" at interpreter exit; nothing is left to clean up
    os._exit(0)


def _with_path(msg: dict, planned, engine, job, files: dict[str, str], validators: dict):
    """Add the run's path to ``msg`` (when asked) and re-validate it (when asked); returns the record."""
    record, paths = planned.record, planned.path.by_kind()
    if job.paths:
        msg["path"] = {k: [[float(x) for x in row] for row in v] for k, v in paths.items()}
    if job.validate_paths and record.status == "exact":
        key = (other_checker(engine.name, job.collision), job.validation_factor, job.segment_fraction)
        if key not in validators:
            validators[key] = PathValidator(*key)
        verdicts = [validators[key].check(files[record.problem], states, representation=job.representation,
                                          resolution=job.octomap_resolution, path=kind)
                    for kind, states in paths.items()]
        msg["validation"] = [v.to_dict() for v in verdicts]
        if not all(v.valid for v in verdicts):
            return record.invalidated()
    return record


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m hyperplan.executors.worker")
    parser.add_argument("--engine", default="auto", choices=list(ENGINES))
    parser.add_argument("--memory-limit", type=int, default=None, metavar="MB",
                        help="address-space limit of this process")
    args = parser.parse_args(argv)
    return serve(args.engine, args.memory_limit)


if __name__ == "__main__":
    sys.exit(main())
