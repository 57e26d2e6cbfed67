"""Progress people can watch: a live bar on a terminal, one line per result for logs.

:class:`LiveProgress` is what ``optimize``, ``evaluate`` and ``benchmark``
report through. On a TTY it keeps a `rich` progress bar at the bottom of
the screen (evaluations done and in flight, elapsed time, the ETA from the
remaining budget, the incumbent) and prints each result line above it.
Anywhere else (a pipe, a log file, CI) it prints only the result lines,
exactly as before, so logs stay one line per evaluation.

Work is counted in budget-seconds: a job of budget t adds t when it
finishes, and the total is the schedule's budget (Hyperband's brackets, or
jobs x time limit), so the ETA follows where the time really goes rather
than the job count.
"""

from __future__ import annotations

import sys
from typing import TextIO


class LiveProgress:
    """Reports results; a live bar when ``stream`` is a terminal (or ``live=True``).

    Use as a context manager. ``total`` and ``done`` are budget-seconds,
    ``jobs``/``jobs_done`` counts of evaluations (``jobs`` may be None when
    the schedule is open-ended).
    """

    def __init__(self, label: str, *, total: float | None, done: float = 0.0, jobs: int | None = None,
                 jobs_done: int = 0, stream: TextIO | None = None, live: bool | None = None):
        self.stream = stream if stream is not None else sys.stdout
        self.live = bool(self.stream.isatty()) if live is None else live
        self.label = label
        self.total = total
        self.done = done
        self.jobs = jobs
        self.jobs_done = jobs_done
        self.in_flight = 0
        self.incumbent = ""
        self._progress = None
        self._task = None

    # -- context --------------------------------------------------------------------
    def __enter__(self) -> "LiveProgress":
        if self.live:
            from rich.console import Console
            from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
            console = Console(file=self.stream, force_terminal=True)
            self._progress = Progress(
                TextColumn("[bold]{task.description}"), BarColumn(),
                TextColumn("{task.fields[jobs]}"), TextColumn("{task.fields[flight]} in flight"),
                TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
                TextColumn("{task.fields[incumbent]}"), console=console, transient=False,
                refresh_per_second=4)
            self._progress.start()
            self._task = self._progress.add_task(self.label, total=self.total, completed=self.done,
                                                 **self._fields())
        return self

    def __exit__(self, *exc) -> None:
        if self._progress is not None:
            self._update()
            self._progress.stop()
            self._progress = None

    # -- events ---------------------------------------------------------------------
    def submitted(self, n: int = 1) -> None:
        self.in_flight += n
        self._update()

    def finished(self, work: float, line: str | None = None, incumbent: str | None = None) -> None:
        """One job of ``work`` budget-seconds done; ``line`` is its log line."""
        self.in_flight = max(0, self.in_flight - 1)
        self.done += work
        self.jobs_done += 1
        if incumbent is not None:
            self.incumbent = incumbent
        if line is not None:
            self.say(line)
        self._update()

    def say(self, line: str) -> None:
        """A line for the log: above the bar on a terminal, else plainly."""
        if self._progress is not None:
            self._progress.console.print(line, markup=False, highlight=False, soft_wrap=True)
        else:
            print(line, file=self.stream, flush=True)

    # -- internals ------------------------------------------------------------------
    def _fields(self) -> dict:
        jobs = f"{self.jobs_done}/{self.jobs}" if self.jobs else f"{self.jobs_done}"
        return {"jobs": f"{jobs} done", "flight": self.in_flight,
                "incumbent": f"best {self.incumbent}" if self.incumbent else ""}

    def _update(self) -> None:
        if self._progress is not None:
            self._progress.update(self._task, completed=self.done, **self._fields())
