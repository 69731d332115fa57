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
The node's ``/diagnostics``: workers alive, queues, and what became of the last minute's plans.

:class:`PlanStats` counts each plan's result by kind (:data:`RESULTS`) over a sliding minute
and keeps each kind's last plan time; :func:`diagnostics_of` makes the
``diagnostic_msgs/DiagnosticArray`` the node publishes every second, with the usual levels
(when each is OK, WARN or ERROR: docs/ros.md, "Diagnostics").
"""

from __future__ import annotations

from collections import deque
import threading
import time
from typing import Callable

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from grasp3_core.runner import RunnerState

__all__ = ['DIAGNOSTICS_PERIOD', 'PlanStats', 'RESULTS', 'STATS_WINDOW', 'diagnostics_of']

#: Seconds between two ``/diagnostics`` messages (1 Hz, as diagnostic_updater publishes).
DIAGNOSTICS_PERIOD = 1.0
#: Seconds of plans the counts cover.
STATS_WINDOW = 60.0
#: What became of a plan: planned, stopped at plan_timeout, out of worker memory, failed (an
#: internal error or a worker that crashed), refused (a bad request), answered busy, cancelled.
RESULTS = ('done', 'timed out', 'out of memory', 'failed', 'refused', 'busy', 'cancelled')
_WARN_RESULTS = ('timed out', 'out of memory', 'busy')


class PlanStats:
    """The results of the last :data:`STATS_WINDOW` seconds of plans, and each kind's last."""

    def __init__(self, clock: Callable[[], float] = time.monotonic) -> None:
        self._clock = clock
        self._lock = threading.Lock()
        self._events: deque[tuple[float, str, str]] = deque()
        self._last: dict[str, tuple[float, float]] = {}

    def record(self, kind: str, result: str, seconds: float | None = None) -> None:
        """Count one plan of ``kind`` that ended as ``result``, after ``seconds`` in a worker."""
        if result not in RESULTS:
            raise ValueError(f'unknown plan result {result!r} (one of {", ".join(RESULTS)})')
        now = self._clock()
        with self._lock:
            self._events.append((now, kind, result))
            if seconds is not None:
                self._last[kind] = (float(seconds), now)
            self._prune(now)

    def counts(self) -> dict[str, dict[str, int]]:
        """Give the last minute's results, kind -> result -> count (zeros left out)."""
        with self._lock:
            self._prune(self._clock())
            out: dict[str, dict[str, int]] = {}
            for _, kind, result in self._events:
                out.setdefault(kind, {}).setdefault(result, 0)
                out[kind][result] += 1
            return out

    def last(self) -> dict[str, tuple[float, float]]:
        """Give each kind's last plan: ``(seconds it ran, seconds ago)``."""
        now = self._clock()
        with self._lock:
            return {k: (s, now - at) for k, (s, at) in self._last.items()}

    def _prune(self, now: float) -> None:
        while self._events and self._events[0][0] < now - STATS_WINDOW:
            self._events.popleft()


def _status(name: str, level: bytes, message: str, values: dict[str, object]):
    return DiagnosticStatus(level=level, name=name, message=message, hardware_id='',
                            values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])


def _workers(prefix: str, state: RunnerState) -> DiagnosticStatus:
    total = state.workers + state.quick_workers
    level = (DiagnosticStatus.OK if state.alive >= total
             else DiagnosticStatus.ERROR if state.alive == 0 else DiagnosticStatus.WARN)
    return _status(f'{prefix}: workers', level, f'{state.alive} of {total} workers alive',
                   {'alive': state.alive, 'workers': state.workers,
                    'quick_workers': state.quick_workers})


def _queues(prefix: str, state: RunnerState, queue_limit: int) -> DiagnosticStatus:
    full = sorted(k for k, n in state.queued.items() if n >= queue_limit)
    values: dict[str, object] = {'queue_limit': queue_limit}
    for kind in sorted(set(state.queued) | set(state.running)):
        values[f'{kind} queued'] = state.queued.get(kind, 0)
        values[f'{kind} running'] = state.running.get(kind, 0)
    waiting, running = sum(state.queued.values()), sum(state.running.values())
    message = f'{waiting} queued, {running} running'
    if full:
        message += '; full (the next is answered busy): ' + ', '.join(full)
    return _status(f'{prefix}: queues', DiagnosticStatus.WARN if full else DiagnosticStatus.OK,
                   message, values)


def _plans(prefix: str, stats: PlanStats) -> DiagnosticStatus:
    counts = stats.counts()
    total = {r: sum(c.get(r, 0) for c in counts.values()) for r in RESULTS}
    values: dict[str, object] = {}
    for kind in sorted(counts):
        for result in RESULTS:
            values[f'{kind} {result}'] = counts[kind].get(result, 0)
    for kind, (seconds, ago) in sorted(stats.last().items()):
        values[f'{kind} last plan [s]'] = f'{seconds:.3f}'
        values[f'{kind} last plan ago [s]'] = f'{ago:.1f}'
    level = (DiagnosticStatus.ERROR if total['failed']
             else DiagnosticStatus.WARN if any(total[r] for r in _WARN_RESULTS)
             else DiagnosticStatus.OK)
    message = ', '.join(f'{total[r]} {r}' for r in RESULTS[:4]) + ' in the last minute'
    extra = [f'{total[r]} {r}' for r in RESULTS[4:] if total[r]]
    return _status(f'{prefix}: plans', level, message + ''.join(f', {e}' for e in extra),
                   values)


def diagnostics_of(prefix: str, state: RunnerState, stats: PlanStats, *, queue_limit: int,
                   stamp) -> DiagnosticArray:
    """
    Make the node's ``DiagnosticArray``: its ``workers``, ``queues`` and ``plans`` statuses.

    Parameters
    ----------
    prefix : str
        The statuses' name prefix: the node's fully qualified name (``/grasp3: workers``).
    state : RunnerState
        The runner's slots, live workers, and its tasks waiting and running by kind.
    stats : PlanStats
        The last minute's results.
    queue_limit : int
        The parameter: a kind with that many plans waiting is full.
    stamp : builtin_interfaces.msg.Time
        The header stamp.

    """
    array = DiagnosticArray()
    array.header.stamp = stamp
    array.status = [_workers(prefix, state), _queues(prefix, state, queue_limit),
                    _plans(prefix, stats)]
    return array
