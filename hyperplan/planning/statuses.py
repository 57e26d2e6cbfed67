"""How an evaluation ended (:class:`Status`), and how it differs from how a planning run ended.

Two vocabularies, on two levels:

* A **run status** (lower case, :data:`hyperplan.planning.records.STATUSES`: ``exact``,
  ``approximate``, ``timeout``, ``crash``, ``invalid_start``,
  ``invalid_goal``) is what one planning run inside a job produced. The
  worker and the planner were fine; the planner may simply not have solved
  the problem in time. The loss functions read run statuses.
* An **evaluation status** (upper case, :class:`Status`) is how a whole job
  (one configuration at one budget on some problems) ended for the
  optimizer. Only ``SUCCESS`` has a loss; the others mean the worker could
  not deliver the job's records:

  ============  ======================================================  ============
  status        when                                                    cost (loss)
  ============  ======================================================  ============
  SUCCESS       the worker finished the job                             the loss function
  TIMEOUT       the job ran past its wall limit; the worker was killed  +inf (worst)
  CRASHED       the worker died (signal, exit), hit a bug, a problem    +inf (worst)
                got no record, or it never started (3 tries)
  MEMOUT        the worker ran out of its memory limit (also at start)  +inf (worst)
  ============  ======================================================  ============

So a run that ``timeout``-ed is part of a ``SUCCESS`` evaluation; a
``TIMEOUT`` evaluation is a worker that was killed. The store keeps
non-SUCCESS evaluations with a NULL loss and the records that arrived.

Stored values keep these cases. Printed for a user, both are upper case
(:func:`hyperplan.planning.records.shown`), one casing per output; a run's status
is printed on its problem's line, a job's on the job's own line.
"""

from __future__ import annotations

from enum import Enum


class Status(str, Enum):
    """How an evaluation ended. Anything but SUCCESS counts as loss +inf."""

    SUCCESS = "SUCCESS"
    CRASHED = "CRASHED"
    TIMEOUT = "TIMEOUT"
    MEMOUT = "MEMOUT"
