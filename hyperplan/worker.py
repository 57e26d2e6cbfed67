"""The worker process: planning jobs in, run records out, one engine per process.

Run as ``python -m hyperplan.worker --engine python``. It reads one JSON job
per line on stdin and answers on its own copy of stdout, one JSON message
per line:

- ``{"type": "ready", "pid": ..., "engine": ...}`` once, after start-up;
- per job: ``{"type": "started", "id": ...}`` once its problems are loaded
  (the caller's planning deadline starts here), one ``{"type": "record",
  "id": ..., "record": {...}}`` per planning run as it finishes, then
  ``{"type": "done", "id": ..., "timings": {"load": s, "plan": s}}``;
- ``{"type": "error", "id": ..., "message": ..., "kind": "user"|"memout"|"bug"}``
  when a job cannot run (a bad problem file, an unknown parameter).

The process's file descriptor 1 is pointed at stderr before any engine
loads (importing :mod:`hyperplan.engines` loads none; :func:`get_engine` does), so whatever OMPL prints cannot corrupt the message stream. Loaded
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

from .engines import ENGINES, get_engine
from .errors import UserError
from .job import PlanningJob


def _protocol_stream():
    out = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    return out


def serve(engine_name: str, memory_limit_mb: int | None) -> int:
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
    send({"type": "ready", "pid": os.getpid(), "engine": engine.name})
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
            for path in job.problems:
                engine.prepare(path, job.representation, job.octomap_resolution)
            t1 = time.perf_counter()
            send({"type": "started", "id": job_id})
            for record in engine.run(job):
                send({"type": "record", "id": job_id, "record": record.to_dict()})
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m hyperplan.worker")
    parser.add_argument("--engine", default="auto", choices=list(ENGINES))
    parser.add_argument("--memory-limit", type=int, default=None, metavar="MB",
                        help="address-space limit of this process")
    args = parser.parse_args(argv)
    return serve(args.engine, args.memory_limit)


if __name__ == "__main__":
    sys.exit(main())
