"""What ``plan --validate`` says about its own cost: re-validation is not planning time.

Every exact solution is re-checked at a finer resolution by the other
engine's checker (:mod:`hyperplan.planning.validation`), after it was found and
outside the budget t; on easy problems speed mode finds hundreds of
solutions per budget, so re-validation can take minutes for a plan of
seconds. Past :data:`QUIET` seconds of it, a line every :data:`EVERY`
seconds tells how far it is; at the end, its total time.
"""

from __future__ import annotations

import sys
import time

#: seconds of re-validation before the first progress line
QUIET = 3.0
EVERY = 5.0


class ValidationProgress:
    def __init__(self, stream=None):
        self.stream = stream if stream is not None else sys.stderr
        self.solutions = 0
        self.seconds = 0.0
        self._said = 0.0
        self._last = time.monotonic()

    def __call__(self, record, verdicts) -> None:
        if not verdicts:
            return
        self.solutions += 1
        self.seconds += sum(v["seconds"] for v in verdicts)
        now = time.monotonic()
        if self.seconds >= QUIET and now - self._last >= EVERY or (self.seconds >= QUIET and not self._said):
            self._said = self.seconds
            self._last = now
            print(f"re-validating: {self.solutions} solutions so far, {self.seconds:.1f} s (outside the budget)",
                  file=self.stream, flush=True)

    def summary(self, budget: float, problems: int) -> str:
        return (f"re-validation: {self.solutions} solution(s) in {self.seconds:.1f} s, outside the budget "
                f"(t = {budget:g} s per problem x {problems} problem(s) of planning); speed mode re-plans "
                "until t is used, so easy problems give many solutions to re-check (--once gives one)")
