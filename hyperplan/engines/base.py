"""The engine contract: a job in, run records out.

An engine plans with one library build (the ``ompl`` wheel, or our native
extension). One worker process loads one engine, never two: their OMPL
builds share symbol names.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Iterator

from ..job import Job
from ..planners import Registry
from ..records import RunRecord


class Engine(ABC):
    """Runs planning jobs.

    :meth:`run` yields one :class:`RunRecord` per planning run as soon as it
    is finished, so a caller that is killed keeps every finished run. It
    raises :class:`~hyperplan.errors.UserError` for a bad planner or
    parameter before any planning starts, and never for a planner that
    merely fails: that is a record with status ``timeout``/``crash``.
    """

    name: str = ""

    @abstractmethod
    def registry(self) -> Registry:
        """The planners and parameters this engine offers."""

    @abstractmethod
    def prepare(self, path: str, representation: str = "mesh", resolution: float = 0.02):
        """Load a problem (robot, scene, checker) and keep it for later jobs."""

    @abstractmethod
    def run(self, job: Job) -> Iterator[RunRecord]:
        """Plan ``job`` and yield its run records in order."""
