# Copyright 2026 grasp3 maintainers
#
# Redistribution and use in source and binary forms, with or without
# modification, are permitted provided that the following conditions are met:
#
#    * Redistributions of source code must retain the above copyright
#      notice, this list of conditions and the following disclaimer.
#
#    * Redistributions in binary form must reproduce the above copyright
#      notice, this list of conditions and the following disclaimer in the
#      documentation and/or other materials provided with the distribution.
#
#    * Neither the name of the grasp3 maintainers nor the names of its
#      contributors may be used to endorse or promote products derived from
#      this software without specific prior written permission.
#
# THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
# AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
# IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
# ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
# LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
# CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
# SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
# INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
# CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
# ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
# POSSIBILITY OF SUCH DAMAGE.

"""
Anytime planning: a deadline beside each planner's work bound, and reports of the best so far.

A :class:`Budget` tells a running search when to stop (work bound or monotonic-clock deadline)
and forwards a :class:`Progress` report (best epsilon so far, an upper bound of what is left)
to a callback at most every :data:`~grasp3_core.tolerances.PROGRESS_INTERVAL` seconds.  A
stopped search answers its best so far with ``certified = False`` and its gap to the bound.
``docs/anytime.md`` has the contract and what a node streams.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
import time
from typing import Any, Callable

from .checks import check_real
from .errors import InvalidParameterError
from .tolerances import EPSILON_MAX, PROGRESS_INTERVAL

__all__ = ['Budget', 'Progress', 'ProgressCallback', 'check_time_limit', 'deadline_of',
           'reporting']


@dataclass(frozen=True)
class Progress:
    """
    One report of a running plan.

    Attributes
    ----------
    hand : 'parallel', 'three-jaw', 'fingers' or 'fixture'.
    best : epsilon of the best grasp (fixture) found so far, None before the first.
    bound : an upper bound of the epsilon of every grasp not yet ruled out (``-inf``: none
        is left, the search is done).
    work : work units spent so far (the hand's own count, as its work bound counts them).
    elapsed : seconds since the plan started (monotonic clock).

    """

    hand: str
    best: float | None
    bound: float
    work: int
    elapsed: float

    @property
    def gap(self) -> float:
        """Return how much better than ``best`` a grasp may still be (>= 0; inf: unknown)."""
        return max(self.bound - (0.0 if self.best is None else self.best), 0.0)


#: A progress callback: called in the planning thread, it must return quickly.
ProgressCallback = Callable[[Progress], None]


def reporting(planner: Callable[..., Any], *args: Any,
              report: ProgressCallback | None = None) -> Any:
    """
    Call ``planner(*args, progress=report)``: a planner under a runner's ``report=`` channel.

    :meth:`grasp3_core.runner.Runner.submit` gives a task its report callable as ``report``;
    the planners (:func:`~grasp3_core.plan_gripper`, ``plan_fingers``, ``plan_fixture``) take
    it as ``progress``.  Picklable: ``planner`` is a module-level function.
    """
    return planner(*args, progress=report)


def check_time_limit(value: object, name: str = 'time_limit') -> float | None:
    """Return a time limit in seconds (finite, > 0) or None, or raise InvalidParameterError."""
    if value is None:
        return None
    return check_real(value, name, minimum=0.0, exclusive=True, error=InvalidParameterError)


def deadline_of(time_limit: float | None, deadline: float | None,
                start: float | None = None) -> float | None:
    """
    Combine a time limit [s] (from ``start``, default now) and a monotonic deadline: the earlier.

    >>> deadline_of(None, None) is None
    True
    >>> deadline_of(2.0, 5.0, start=1.0)
    3.0
    """
    ends = [d for d in (deadline, None if time_limit is None else
                        (time.monotonic() if start is None else start) + time_limit)
            if d is not None]
    return min(ends) if ends else None


class Budget:
    """
    The work bound, the deadline and the progress callback of one search.

    Parameters
    ----------
    hand : str
        Named in the reports.
    max_work : int
        The search's own work bound (its units).
    deadline : float or None
        A ``time.monotonic()`` value past which the search stops; None: no deadline.
    progress : callable or None
        Called with a :class:`Progress` at once (nothing found yet, ``bound`` EPSILON_MAX: the
        stream starts before any costly preparation), then at most every ``interval``
        seconds, and at the end.
    interval : float
        Least time between two reports [s].

    """

    def __init__(self, hand: str, max_work: int, deadline: float | None = None,
                 progress: ProgressCallback | None = None,
                 interval: float = PROGRESS_INTERVAL) -> None:
        self.hand, self.max_work, self.deadline = hand, max_work, deadline
        self.progress, self.interval = progress, interval
        self.start = time.monotonic()
        self._last = -math.inf
        self.timed_out = False
        self.report(None, EPSILON_MAX, 0, force=True)

    def expired(self) -> bool:
        """Tell whether the deadline has passed (remembered in ``timed_out``)."""
        if self.deadline is not None and time.monotonic() >= self.deadline:
            self.timed_out = True
        return self.timed_out

    def spent(self, work: int) -> bool:
        """Tell whether the search must stop now: ``work`` past the bound or the deadline."""
        return work > self.max_work or self.expired()

    def due(self) -> bool:
        """Tell whether a report would be sent now (a callback is set and it is time)."""
        return self.progress is not None and time.monotonic() - self._last >= self.interval

    def report(self, best: float | None, bound: float, work: int, force: bool = False) -> None:
        """Send a :class:`Progress` report if one is due (or ``force``) and a callback is set."""
        if self.progress is None:
            return
        now = time.monotonic()
        if not force and now - self._last < self.interval:
            return
        self._last = now
        self.progress(Progress(hand=self.hand, best=best, bound=float(bound), work=int(work),
                               elapsed=now - self.start))
