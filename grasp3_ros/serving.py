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
The node's one serving path: every service, action and topic plan goes through :class:`Server`.

:meth:`Server.serve` admits a request into its kind's bounded queue (or answers ``busy`` at
once), lets its task (:mod:`grasp3_ros.tasks`) prepare a job, runs it in a worker of
:class:`grasp3_core.runner.Runner` (the quick lane for quick jobs), streams a goal's feedback,
and answers: the task's finish, or one line for every failure; then it publishes, counts the
result for ``/diagnostics``, and lets the request go. Never raises. docs/ros.md, "Serving".
"""

from __future__ import annotations

import threading
import time
import traceback
from typing import Any, Protocol

from geometry_msgs.msg import PolygonStamped
from grasp3_core import Grasp3Error
from grasp3_core.runner import Outcome, Runner, Task
from grasp3_core.split import SPLIT_KINDS, SplitRun, worth_splitting
from grasp3_ros.diagnostics import PlanStats
from grasp3_ros.params import Settings, settings_of
from grasp3_ros.tasks import (Answer, CloudOutline, Job, PlanTask, Progress, Refused,
                              WORKER_MODULES)
from grasp3_ros.tasks.quick import QUICK_TIME

__all__ = ['DEACTIVATING_MESSAGE', 'FEEDBACK_PERIOD', 'GoalHooks', 'MAX_HELD', 'Run',
           'SHUTDOWN_MESSAGE', 'Server', 'WARM_UP']

#: A plan handed to the runner: one task, or a split plan's pieces seen as one.
Run = Task[Any] | SplitRun

#: The message of every request and goal answered because the node stops.
SHUTDOWN_MESSAGE = 'node shutting down'
#: The message of every request and goal answered because the node is deactivated.
DEACTIVATING_MESSAGE = 'node deactivating'
#: Most requests and goals the node holds at once, waiting or running, over all kinds: each
#: holds an executor thread (the executor has MAX_HELD + SPARE_THREADS).
MAX_HELD = 48
#: Seconds between two feedback messages of a goal.
FEEDBACK_PERIOD = 0.25
#: The runner's kind of the tasks of :meth:`Server.warm` (shown so in ``/diagnostics``).
WARM_UP = 'warm-up'
#: The outcome statuses of the runner as :data:`grasp3_ros.diagnostics.RESULTS`.
_RESULT = {'ok': 'done', 'timeout': 'timed out', 'memory': 'out of memory',
           'crashed': 'failed', 'cancelled': 'cancelled'}


class Busy(Refused):
    """A request answered at once because its kind's queue, or the node, is full."""


class _Failed(Refused):
    """A plan that ran and failed (already counted)."""


class GoalHooks(Protocol):
    """What :meth:`Server.serve` tells a goal: its worker task, and its feedback."""

    #: When the goal was accepted (``time.monotonic()``).
    accepted_at: float

    def accepted(self, run: Run) -> None:
        """Note the goal's worker task (a cancel goes through it)."""

    def feedback(self, fields: dict[str, Any]) -> None:
        """Publish one feedback message with these fields."""


class _Ticket:
    """One request held by the node: its kind, and its worker task once submitted."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self.run: Run | None = None


class _Inputs:
    """What a task's ``prepare`` asks of the node: settings, and the latest polygon."""

    def __init__(self, server: Server, settings: Settings, topic: bool) -> None:
        self.settings = settings
        self._server, self._topic = server, topic

    def polygon(self, requested: PolygonStamped) -> PolygonStamped:
        if self._topic or requested.polygon.points:
            return requested
        return self._server.latest_polygon()

    def outline(self) -> CloudOutline:
        return self._server.latest_outline()


class Server:
    """
    Serve plans for a node: bounded queues, a worker pool, one way to answer, the counts.

    Parameters
    ----------
    node : rclpy.node.Node
        The node: its parameters (read once per request), its logger and names.
    settings : Settings
        The start-up parameters (``workers``, ``quick_workers``).
    publish : callable
        ``publish({topic: message})``: what a ``publish`` request publishes.

    """

    def __init__(self, node: Any, settings: Settings, publish: Any) -> None:
        self._node = node
        self._publish = publish
        self.runner = Runner(settings.workers, quick_workers=settings.quick_workers,
                             preload=WORKER_MODULES)
        self.stats = PlanStats()
        self._lock = threading.Lock()
        self._held: list[_Ticket] = []
        self._closing: str | None = None
        self._latest: PolygonStamped | None = None
        self._noted: dict[str, Any] = {}

    # -- the node's state
    @property
    def closing(self) -> str | None:
        """Give the message every request is answered with now (shutting down, deactivating)."""
        return self._closing

    def note_polygon(self, polygon: PolygonStamped) -> None:
        """Keep the latest polygon of the topic: an empty request polygon plans it."""
        with self._lock:
            self._latest = polygon

    def latest_polygon(self) -> PolygonStamped:
        """Give the latest polygon received on the topic, or refuse: there is none."""
        with self._lock:
            latest = self._latest
        if latest is None:
            raise Refused('empty request polygon and no polygon received yet on '
                          + self._node.resolve_topic_name('polygon'))
        return latest

    def latest_outline(self) -> CloudOutline:
        """Give the latest outline extracted from a cloud, or refuse: there is none."""
        with self._lock:
            latest = self._noted.get('outline')
        if latest is None:
            raise Refused('empty request polygon and no cloud outline yet from '
                          + self._node.resolve_topic_name('cloud')
                          + ' (with cloud_enabled an empty polygon is the latest cloud)')
        return latest

    def warm(self, fn: Any, *args: Any) -> None:
        """
        Have each worker of the fair lane run ``fn(*args)`` once, now (what it keeps: a file).

        Best effort, for a cache a worker keeps (the catalogue): the tasks (kind ``warm-up``)
        run under ``plan_timeout`` and ``worker_memory_mb``, nobody waits for their outcome,
        and at most one per worker waits at a time (a burst of calls queues no more).
        """
        s = settings_of(self._node)
        for _ in range(self.runner.workers - self.runner.queued(WARM_UP)):
            self.runner.submit(fn, *args, timeout=s.plan_timeout, memory_mb=s.worker_memory_mb,
                               kind=WARM_UP)

    def held(self) -> int:
        """Count the requests and goals held now (being prepared, waiting or running)."""
        with self._lock:
            return len(self._held)

    def close(self, message: str, *, stop_workers: bool) -> None:
        """
        Answer every request and goal held with ``message``, and take no more.

        ``stop_workers``: also shut the runner down (its workers are killed); otherwise the
        plans held are cancelled and the workers stay for :meth:`reopen`.
        """
        with self._lock:
            self._closing = message
            runs = [t.run for t in self._held if t.run is not None]
        if stop_workers:
            self.runner.shutdown(timeout=0.5)
        else:
            for run in runs:
                run.cancel()

    def reopen(self) -> None:
        """Take requests again (after :meth:`close` without ``stop_workers``)."""
        with self._lock:
            self._closing = None

    # -- the one path
    def serve(self, task: PlanTask, request: Any, response: Any, *, kind: str | None = None,
              goal: GoalHooks | None = None, topic: bool = False) -> Any:
        """
        Answer one request or goal of ``task``: fill ``response`` (also a failure's) and return it.

        ``kind`` names its queue (default: the task's name); ``goal`` gets the worker task and
        the feedback; ``topic``: a topic's message, planned as it is (an empty polygon is not
        replaced by the latest).
        """
        kind = kind or task.name
        response.success = False
        ticket = None
        try:
            task.failed(response, task.header_of(request))
            ticket = self._admit(kind)
            job = task.prepare(request, _Inputs(self, settings_of(self._node), topic))
            task.failed(response, job.header)
            answer = self._run(task, kind, job, request, response, ticket, goal)
            response.message, response.success = answer.message, True
        except (Grasp3Error, Refused) as exc:
            response.message = str(exc)
            if isinstance(exc, Busy):
                self.stats.record(kind, 'busy')
            elif not isinstance(exc, _Failed) and self._closing is None:
                self.stats.record(kind, 'refused')
        except Exception as exc:   # noqa: BLE001 -- answered and logged, never fatal
            self._node.get_logger().error(f'{kind} internal error:\n' + traceback.format_exc())
            response.success = False
            response.message = f'internal error: {type(exc).__name__}: {exc}'
            self.stats.record(kind, 'failed')
        finally:
            if ticket is not None:
                with self._lock:
                    self._held.remove(ticket)
        return response

    def _admit(self, kind: str) -> _Ticket:
        """Hold a request of ``kind``; or refuse it: the node closes, or holds all it can."""
        with self._lock:
            if self._closing is not None:
                raise Refused(self._closing)
            if len(self._held) >= MAX_HELD:
                raise Busy(f'busy: {self.runner.queued()} plans queued (the node holds at most '
                           f'{MAX_HELD} requests at once); try again later')
            ticket = _Ticket(kind)
            self._held.append(ticket)
            return ticket

    def _submit(self, kind: str, job: Job) -> Run:
        """
        Queue ``job`` in the runner; or refuse it: its kind's queue is full.

        A large job that may be split (``job.split``, ``split_plans``) runs as pieces on the
        idle workers when there are two or more and nothing waits (docs/anytime.md, "Split
        plans in the node"); its pieces are then one request's share of the queue.
        """
        s = job.settings
        large = (job.split is not None and s.split_plans and s.workers > 1
                 and worth_splitting(*job.split, dict(zip(SPLIT_KINDS, s.split_min_size))))
        with self._lock:
            queued = self.runner.waiting(kind)
            if queued >= s.queue_limit:
                raise Busy(f'busy: {queued} plans queued for {kind} (queue_limit '
                           f'{s.queue_limit}); try again later')
            idle = self.runner.idle() if large else 0
            if idle > 1:
                assert job.split is not None
                self._node.get_logger().info(f'{kind}: split into {idle} pieces on idle workers')
                return SplitRun(self.runner, *job.split, idle, timeout=s.plan_timeout,
                                memory_mb=s.worker_memory_mb, kind=kind)
            return self.runner.submit(job.fn, *job.args, timeout=s.plan_timeout,
                                      memory_mb=s.worker_memory_mb, kind=kind,
                                      quick=QUICK_TIME if job.quick else None,
                                      report='report' if job.report else None)

    def _run(self, task: PlanTask, kind: str, job: Job, request: Any, response: Any,
             ticket: _Ticket, goal: GoalHooks | None) -> Answer:
        """Run ``job`` in a worker and answer from its outcome (raise :class:`_Failed`)."""
        s = job.settings
        run = ticket.run = self._submit(kind, job)
        if goal is not None:
            goal.accepted(run)
            goal.feedback(self._feedback(task, kind, job, run, goal.accepted_at))
            while not run.wait(FEEDBACK_PERIOD):
                goal.feedback(self._feedback(task, kind, job, run, goal.accepted_at))
        outcome = run.result()
        for note in outcome.warnings:
            self._node.get_logger().debug(f'plan warning: {note}')
        if self._closing is not None or outcome.status == 'shutdown':
            raise Refused(self._closing or SHUTDOWN_MESSAGE)
        self.stats.record(kind, self._result_of(outcome), outcome.elapsed)
        if not outcome.ok:
            partial = (task.partial(outcome.report, job, response)
                       if outcome.status == 'timeout' and outcome.report is not None else None)
            if partial is None:
                raise _Failed(self._failure_message(outcome, s, kind))
            return partial
        if goal is not None:
            goal.feedback(self._feedback(task, kind, job, run, goal.accepted_at, 'converting'))
        answer = task.finish(outcome.value, job, response)
        noted = task.noted(outcome.value, job)
        if noted:
            with self._lock:
                self._noted.update(noted)
        if request.publish:
            self._publish(task.messages(outcome.value, job, markers=s.publish_markers))
        return answer

    @staticmethod
    def _result_of(outcome: Outcome[Any]) -> str:
        if outcome.status == 'error':
            return 'refused' if isinstance(outcome.error, Grasp3Error) else 'failed'
        return _RESULT[outcome.status]

    def _failure_message(self, outcome: Outcome[Any], s: Settings, kind: str) -> str:
        if outcome.status == 'error':
            if isinstance(outcome.error, Grasp3Error):
                return outcome.message
            self._node.get_logger().error(f'{kind} internal error:\n' + outcome.traceback)
            return f'internal error: {outcome.message}'
        if outcome.status == 'timeout':
            return f'plan timed out after {s.plan_timeout:g} s (plan_timeout) and was stopped'
        if outcome.status == 'memory':
            return f'{outcome.message}; worker_memory_mb is {s.worker_memory_mb}'
        return outcome.message

    def _feedback(self, task: PlanTask, kind: str, job: Job, run: Run, accepted_at: float,
                  phase: str | None = None) -> dict[str, Any]:
        """
        Give a goal's feedback fields, the same for every action (docs/ros.md, "Feedback").

        ``progress`` is 0 while queued and 1 once converting; while running, what the plan's
        report says (NaN when the planner reports none), as ``best`` and ``gap``.
        """
        if phase is None:
            phase = 'queued' if run.phase == 'queued' else 'running'
        ran = run.running_time()
        report = task.progress(run.report, job) if run.report is not None else Progress()
        progress = {'queued': 0.0, 'converting': 1.0}.get(phase, report.progress)
        position = run.position()
        return {'phase': phase, 'elapsed': time.monotonic() - accepted_at,
                'waited': max(0.0, run.elapsed() - ran),
                'time_left': max(0.0, job.settings.plan_timeout - ran),
                'queue_position': 0 if position is None else position,
                'queue_length': self.runner.queued(kind),
                'progress': progress,
                'best': report.best,
                'gap': report.gap}
