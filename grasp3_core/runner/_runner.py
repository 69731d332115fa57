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
A bounded pool of worker processes: per-task deadline, memory limit, cancel, lanes, shutdown.

Each slot (:mod:`grasp3_core.runner._slot`) owns one thread here and one worker process
(:mod:`grasp3_core.runner._worker`, a fresh ``python -P`` that imports ``grasp3_core`` only).
Waiting tasks are in :class:`~grasp3_core.runner._queues.Lanes`: a quick lane served first by
``quick_workers`` slots of its own, and a fair lane shared round robin by kinds. A task past
its deadline, a cancelled running one and every task at :meth:`Runner.shutdown` get their
worker killed (SIGKILL); the slot starts a fresh one. Outcomes are values, never exceptions.
Processes, not threads: a process can be killed at any moment and its ``RLIMIT_DATA`` is the
kernel's to enforce. Bounds and measurements: docs/ros.md.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import logging
import sys
import threading
import time
from typing import Any, Callable, Generic, Literal, TypeVar

from ._queues import Lanes
from ._slot import CLOSED, Slot, WORKER_CHECK_PERIOD

__all__ = ['Outcome', 'Runner', 'RunnerState', 'Status', 'Task']

T = TypeVar('T')

Status = Literal['ok', 'error', 'timeout', 'memory', 'cancelled', 'crashed', 'shutdown']
_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Outcome(Generic[T]):
    """
    How one task ended.

    Attributes
    ----------
    status : Status
        ``ok`` (``value`` holds the return value), ``error`` (the function raised: ``error``
        is the exception, re-created in this process, or None when it did not pickle),
        ``timeout``, ``memory`` (the worker's memory limit was hit, or the worker was killed by
        SIGKILL from outside, as the kernel's OOM killer does), ``cancelled``, ``crashed``
        (the worker died otherwise) or ``shutdown`` (the runner was shut down first).
    value : T or None
        The function's return value (``ok`` only).
    error : BaseException or None
        The exception the function raised (``error`` only).
    message : str
        One line for a user: the exception's text, or what happened
        (``timed out after 2 s``, ``ran out of memory (worker limit 512 MB)``, ...).
    traceback : str
        The worker's traceback of ``error`` ('' otherwise).
    warnings : tuple of str
        Distinct warnings the task raised in the worker (``'RuntimeWarning: ...'``), at most 20.
    waited, elapsed : float
        Seconds waiting for a worker, and seconds running in one (0 if it never ran); a quick
        task moved to the fair lane counts both of its runs in ``elapsed``.
    report : object
        The last value the task reported while it ran (``submit(report=...)``), or None.

    """

    status: Status
    value: T | None = None
    error: BaseException | None = None
    message: str = ''
    traceback: str = ''
    warnings: tuple[str, ...] = ()
    waited: float = 0.0
    elapsed: float = 0.0
    report: Any = None

    @property
    def ok(self) -> bool:
        """Tell whether the function returned (``status == 'ok'``)."""
        return self.status == 'ok'


@dataclass(frozen=True)
class RunnerState:
    """
    A snapshot of a runner (:meth:`Runner.state`).

    Attributes
    ----------
    workers, quick_workers : int
        Slots of the fair lane, and slots reserved for the quick lane.
    alive : int
        Worker processes running now (a killed one is replaced within a second).
    queued, running : dict of str to int
        Tasks waiting for a worker and tasks running, by kind (kinds with none left out).

    """

    workers: int
    quick_workers: int
    alive: int
    queued: dict[str, int] = field(default_factory=dict)
    running: dict[str, int] = field(default_factory=dict)


class Task(Generic[T]):
    """
    One submitted call: its phase, place in line, last report, :class:`Outcome`, and cancel.

    Made by :meth:`Runner.submit`. Thread-safe.
    """

    def __init__(self, runner: Runner, fn: Callable[..., T], args: tuple[Any, ...],
                 kwargs: dict[str, Any], *, timeout: float | None, memory_mb: float | None,
                 kind: str = '', quick: float | None = None,
                 report: str | None = None) -> None:
        self._runner = runner
        self.fn, self.args, self.kwargs = fn, args, kwargs
        #: Deadline on running time [s], None: none.
        self.timeout = timeout
        #: Memory limit of the worker for this task [MiB], None: none.
        self.memory_mb = memory_mb
        #: The kind of task (a name); the fair lane takes the kinds in turn.
        self.kind = kind
        #: Seconds it may run in a quick slot before it moves to the fair lane; None: fair lane.
        self.quick = quick
        #: Keyword under which the function receives its ``report(value)`` callable, or None.
        self.report_keyword = report
        self.submitted = time.monotonic()
        self.started: float | None = None
        self.moved = False
        self._ran = 0.0
        self._report: Any = None
        self._slot: Slot | None = None
        self._cancel_requested = False
        self._outcome: Outcome[T] | None = None
        self._done = threading.Event()
        self._callbacks: list[Callable[[Task[T]], None]] = []

    @property
    def lane(self) -> Literal['quick', 'fair']:
        """``quick`` until a quick task outruns its quick slot's time; ``fair`` otherwise."""
        return 'quick' if self.quick is not None and not self.moved else 'fair'

    @property
    def phase(self) -> Literal['queued', 'running', 'done']:
        """``queued`` (waiting for a free worker), ``running`` or ``done``."""
        if self._done.is_set():
            return 'done'
        return 'queued' if self.started is None else 'running'

    @property
    def outcome(self) -> Outcome[T] | None:
        """Return the outcome, or None while not done."""
        return self._outcome

    @property
    def report(self) -> Any:
        """Return the last value the running task reported (None: none yet)."""
        return self._report

    def position(self) -> int | None:
        """Count the tasks of its lane that run before it; None once it runs or is done."""
        return self._runner._position(self)

    def elapsed(self) -> float:
        """Seconds since submission."""
        return time.monotonic() - self.submitted

    def running_time(self) -> float:
        """Seconds it has run in workers so far (0 while it waits for its first)."""
        started = self.started
        return self._ran + (0.0 if started is None else time.monotonic() - started)

    def done(self) -> bool:
        """Tell whether the task has an outcome."""
        return self._done.is_set()

    def wait(self, timeout: float | None = None) -> bool:
        """Block until done or ``timeout`` seconds passed; return :meth:`done`."""
        return self._done.wait(timeout)

    def result(self, timeout: float | None = None) -> Outcome[T]:
        """
        Return the outcome, waiting for it at most ``timeout`` seconds (None: as long as it takes).

        Raises
        ------
        TimeoutError
            Not done within ``timeout``.

        """
        if not self._done.wait(timeout):
            raise TimeoutError(f'task not done within {timeout} s')
        assert self._outcome is not None
        return self._outcome

    def cancel(self) -> bool:
        """
        Cancel: a queued task leaves the queue, a running one has its worker killed at once.

        Returns
        -------
        bool
            False when the task was already done (its outcome stands).

        """
        return self._runner._cancel(self)

    def add_done_callback(self, fn: Callable[[Task[T]], None]) -> None:
        """Call ``fn(task)`` once done (at once when done already), in the finishing thread."""
        with self._runner._cond:
            if not self._done.is_set():
                self._callbacks.append(fn)
                return
        self._call(fn)

    def _call(self, fn: Callable[[Task[T]], None]) -> None:
        try:
            fn(self)
        except Exception:   # noqa: BLE001 -- a callback's bug must not stop a slot
            _log.exception('grasp3_core.runner: a done callback raised')

    def _finish(self, status: Status, **fields: Any) -> bool:
        """Set the outcome once (later calls do nothing and return False)."""
        with self._runner._cond:
            if self._done.is_set():
                return False
            elapsed = self.running_time()
            self._outcome = Outcome(status=status, waited=self.elapsed() - elapsed,
                                    elapsed=elapsed, report=self._report, **fields)
            self._done.set()
            callbacks, self._callbacks = self._callbacks, []
            self._slot = None
            if self in self._runner._running:
                self._runner._running.remove(self)
        for fn in callbacks:
            self._call(fn)
        return True


class Runner:
    """
    A pool of worker processes that run picklable calls with bounds, in two lanes.

    Parameters
    ----------
    workers : int
        Worker processes of the fair lane (>= 1); they also take quick tasks when it is empty.
    quick_workers : int
        Worker processes reserved for quick tasks (>= 0), so that a quick task does not wait
        behind long ones.
    python : str
        Interpreter of the workers (default: this one). It must import ``grasp3_core``.
    preload : sequence of str
        Modules each worker imports before it takes a task (the tasks' modules), so that a
        task's deadline never counts a fresh worker's imports.

    Notes
    -----
    The function of a task and its arguments are pickled: the function must be importable in a
    fresh interpreter that has only ``grasp3_core`` and the standard library (``grasp3_core.plan``
    and its :class:`~grasp3_core.PlanOptions` are), and so must the return value.

    Examples
    --------
    >>> with Runner(1) as runner:
    ...     outcome = runner.run(pow, 2, 10, timeout=30)
    >>> outcome.status, outcome.value
    ('ok', 1024)

    """

    def __init__(self, workers: int = 2, *, quick_workers: int = 0,
                 python: str = sys.executable, preload: tuple[str, ...] = ()) -> None:
        for name, value, least in (('workers', workers, 1), ('quick_workers', quick_workers, 0)):
            if isinstance(value, bool) or not isinstance(value, int) or value < least:
                raise ValueError(f'{name} must be a whole number >= {least}, got {value!r}')
        self.python = python
        self.preload = tuple(preload)
        self._cond = threading.Condition()
        self._lanes = Lanes()
        self._running: list[Task[Any]] = []
        self._closing = False
        self._slots = ([Slot(self, i) for i in range(workers)]
                       + [Slot(self, workers + i, quick=True) for i in range(quick_workers)])
        for slot in self._slots:
            slot.thread.start()

    @property
    def workers(self) -> int:
        """Return the number of slots of the fair lane."""
        return sum(1 for s in self._slots if not s.quick)

    @property
    def quick_workers(self) -> int:
        """Return the number of slots reserved for quick tasks."""
        return sum(1 for s in self._slots if s.quick)

    def pids(self) -> list[int]:
        """Return the process ids of the live workers."""
        return [s.proc.pid for s in self._slots if s.proc is not None and s.alive()]

    def queued(self, kind: str | None = None) -> int:
        """Return the number of tasks (of ``kind``, or all) waiting for a free worker."""
        with self._cond:
            if kind is None:
                return len(self._lanes)
            return self._lanes.counts().get(kind, 0)

    def waiting(self, kind: str) -> int:
        """
        Count the tasks of ``kind`` that wait for a worker beyond the idle fair slots.

        A task just queued while a fair slot is idle runs at once: it does not wait. With
        several kinds queued this is a lower bound of what will wait.
        """
        with self._cond:
            busy = sum(1 for t in self._running if t._slot is not None and not t._slot.quick)
            return max(0, self._lanes.counts().get(kind, 0) - (self.workers - busy))

    def idle(self) -> int:
        """
        Count the idle workers of the fair lane when nothing waits (0 when anything does).

        What a split plan may take at once (:class:`grasp3_core.split.SplitRun`): its pieces
        then run without making anything else wait longer than one piece.
        """
        with self._cond:
            if len(self._lanes):
                return 0
            busy = sum(1 for t in self._running if t._slot is not None and not t._slot.quick)
            return max(0, self.workers - busy)

    def state(self) -> RunnerState:
        """Return a snapshot: slots, live workers, tasks waiting and running by kind."""
        with self._cond:
            queued = self._lanes.counts()
            running: dict[str, int] = {}
            for task in self._running:
                running[task.kind] = running.get(task.kind, 0) + 1
        return RunnerState(workers=self.workers, quick_workers=self.quick_workers,
                           alive=len(self.pids()), queued=queued, running=running)

    def submit(self, fn: Callable[..., T], /, *args: Any, timeout: float | None = None,
               memory_mb: float | None = None, kind: str = '', quick: float | None = None,
               report: str | None = None, **kwargs: Any) -> Task[T]:
        """
        Queue ``fn(*args, **kwargs)``; return its :class:`Task` at once.

        Parameters
        ----------
        fn : callable
            A picklable function (see the class notes).
        timeout : float or None
            Deadline on running time [s] (time in the queue does not count); None: none.
        memory_mb : float or None
            The worker's ``RLIMIT_DATA`` for this task [MiB]; None: unlimited.
        kind : str
            The task's kind: the fair lane takes the kinds in turn (first come, first served
            within one).
        quick : float or None
            A task expected to be quick: it waits in the quick lane and may run ``quick``
            seconds in a quick slot; past them it is stopped and moved to the head of its
            kind's line in the fair lane, where it runs again (``timeout`` counts both runs).
            None: the fair lane.
        report : str or None
            Give ``fn`` a callable ``report(value)`` under this keyword: each call sends the
            picklable ``value`` here at once, where :attr:`Task.report` holds the latest (an
            anytime planner's best so far). Call it when the value changes, not per step.

        After :meth:`shutdown` the task is done at once with status ``shutdown``.

        """
        task: Task[T] = Task(self, fn, args, kwargs, timeout=timeout, memory_mb=memory_mb,
                             kind=kind, quick=quick, report=report)
        with self._cond:
            if not self._closing:
                self._lanes.push(task)
                self._cond.notify_all()
                return task
        task._finish('shutdown', message='the runner is shutting down')
        return task

    def run(self, fn: Callable[..., T], /, *args: Any, timeout: float | None = None,
            memory_mb: float | None = None, **kwargs: Any) -> Outcome[T]:
        """:meth:`submit` and wait for the outcome."""
        return self.submit(fn, *args, timeout=timeout, memory_mb=memory_mb,
                           **kwargs).result()

    def _take(self, slot: Slot) -> Task[Any] | None:
        """Give ``slot`` its next task; None after ``WORKER_CHECK_PERIOD`` idle; ``CLOSED``."""
        with self._cond:
            if self._closing:
                return CLOSED      # type: ignore[no-any-return]
            task: Task[Any] | None = self._lanes.take(quick_slot=slot.quick)
            if task is None:
                self._cond.wait(WORKER_CHECK_PERIOD)
                if self._closing:
                    return CLOSED
                task = self._lanes.take(quick_slot=slot.quick)
                if task is None:
                    return None
            task.started = time.monotonic()
            task._slot = slot
            self._running.append(task)
            return task

    def _move(self, task: Task[Any]) -> None:
        """Move a quick task past its quick time to the head of its kind's fair line."""
        with self._cond:
            if task.done():
                return
            if task in self._running:
                self._running.remove(task)
            task._ran += time.monotonic() - (task.started or time.monotonic())
            task.started, task._slot, task.moved = None, None, True
            if not (task._cancel_requested or self._closing):
                self._lanes.push(task, front=True)
                self._cond.notify_all()
                return
        if task._cancel_requested:
            task._finish('cancelled', message='cancelled')
        else:
            task._finish('shutdown', message='the runner is shutting down')

    def _position(self, task: Task[Any]) -> int | None:
        with self._cond:
            return self._lanes.position(task)

    def _cancel(self, task: Task[Any]) -> bool:
        with self._cond:
            if task.done():
                return False
            task._cancel_requested = True
            slot = task._slot
            if slot is None:
                self._lanes.remove(task)
        if slot is None:
            return task._finish('cancelled', message='cancelled')
        slot.kill_worker()
        return True

    def shutdown(self, timeout: float = 1.0) -> None:
        """
        Answer every task (``shutdown``), kill every worker, and stop the slots' threads.

        Waits at most ``timeout`` seconds for the threads; idempotent.
        """
        with self._cond:
            already = self._closing
            self._closing = True
            queued = self._lanes.clear()
            self._cond.notify_all()
        for task in queued:
            task._finish('shutdown', message='the runner is shutting down')
        if already:
            return
        for slot in self._slots:
            slot.kill_worker()
        end = time.monotonic() + timeout
        for slot in self._slots:
            slot.thread.join(max(0.0, end - time.monotonic()))

    def __enter__(self) -> Runner:
        return self

    def __exit__(self, *exc: object) -> None:
        self.shutdown()
