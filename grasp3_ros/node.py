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
The grasp3 ROS 2 node: plans optimal three-finger grasps of polygons, bounded.

Interface (names relative to the node's namespace; docs/ros.md has all of it):

- subscribes ``polygon`` (``geometry_msgs/msg/PolygonStamped``; keep last 1, best effort, so
  reliable and best-effort publishers both reach it; overridable through the
  ``qos_overrides./<topic>.subscription.*`` parameters): the latest polygon is planned,
  stale ones still waiting are dropped; results go to ``grasp`` and ``grasp_markers``;
- publishes ``grasp`` and ``grasp_markers``: reliable, transient local, depth 1 (latched);
- with ``cloud_enabled``, subscribes ``cloud`` (``sensor_msgs/msg/PointCloud2``, QoS as
  ``polygon``): the outline is extracted and planned in one worker task, in the topic path's
  latest-only slot (shared with ``polygon``); it goes to ``outline`` (``PolygonStamped``,
  latched), the grasp to ``grasp`` and ``grasp_markers``, in the cloud's frame;
- serves ``plan_grasp`` (``grasp3/srv/PlanGrasp``) and the action ``plan_grasp``
  (``grasp3/action/PlanGrasp``: the same request as a goal, with feedback and cancel);
- serves ``plan_gripper_grasp`` (``grasp3/srv/PlanGripperGrasp``): a parallel-jaw or
  three-jaw gripper (:func:`grasp3_core.plan_gripper`), in the same workers and bounds;
- serves ``plan_fingers`` (``grasp3/srv/PlanFingers``: m = 4..6 frictionless fingers on
  candidate points, :mod:`grasp3_ros.fingers_service`);
- serves ``plan_fixture`` (``grasp3/srv/PlanFixture``: modular fixtures on a lattice plate,
  :mod:`grasp3_ros.fixture_service`);
- and the actions ``plan_gripper_grasp``, ``plan_fingers``, ``plan_fixture``
  (``grasp3/action/...``: each its service's request as a goal, with feedback and cancel),
  all three through one path (:meth:`Grasp3Node._execute_task_goal`).

Every plan runs in a worker process of :class:`grasp3_core.runner.Runner` (``workers`` of
them), under ``plan_timeout`` and ``worker_memory_mb``, listings cut at ``max_grasps``; the
node's own threads only convert messages and wait. ``workers`` service requests run at once,
more wait in DDS's queue; parameter services, the topic and the actions have their own
callback groups and threads, so they are answered meanwhile. SIGINT/SIGTERM answer every
request and goal in flight (``node shutting down``), kill the workers and exit 0.
"""

from __future__ import annotations

import functools
import math
import os
import select
import signal
import sys
import threading
import time
import traceback
from typing import Any, Callable
import warnings

from geometry_msgs.msg import PolygonStamped
from grasp3.action import (PlanFingers as PlanFingersAction, PlanFixture as PlanFixtureAction,
                           PlanGrasp as PlanGraspAction,
                           PlanGripperGrasp as PlanGripperGraspAction)
from grasp3.msg import Grasp
from grasp3.srv import PlanFingers, PlanFixture, PlanGrasp, PlanGripperGrasp
from grasp3_core import Grasp3Error, Plan, plan, PlanOptions
from grasp3_core.runner import Outcome, Runner, Task
from grasp3_core.runner.tasks import plan_points
from grasp3_ros import fingers_service, fixture_service, gripper_service
from grasp3_ros.cloud import read_xyz
from grasp3_ros.conversions import (failed_grasp, grasp_in_space, grasp_summary, grasp_to_msg,
                                    plan_options_from_request, planar_polygon_from_msg,
                                    polygon_msg_from_points)
from grasp3_ros.markers import grasp_markers
from grasp3_ros.params import declare_parameters, ParameterError, settings_of
import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import (CallbackGroup, MutuallyExclusiveCallbackGroup,
                                   ReentrantCallbackGroup)
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, qos_profile_services_default,
                       QoSProfile, ReliabilityPolicy)
from rclpy.qos_overriding_options import QoSOverridingOptions
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import PointCloud2
from visualization_msgs.msg import MarkerArray

__all__ = ['LATCHED_QOS', 'POLYGON_QOS', 'SHUTDOWN_MESSAGE', 'BoundedCallbackGroup',
           'Grasp3Node', 'main']

#: QoS of ``grasp`` and ``grasp_markers``: the last result stays available to late joiners
#: that subscribe with durability TRANSIENT_LOCAL (RViz: set the display's Durability Policy
#: to Transient Local, as rviz/grasp3.rviz does).
LATCHED_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
#: QoS of the ``polygon`` subscription: only the latest polygon matters (keep last 1), and
#: best effort is what both reliable and best-effort publishers can reach.
POLYGON_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                         reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)
#: The service's request queue: requests beyond ``workers`` wait there, not in a thread.
SERVICE_QOS = QoSProfile(depth=100, history=HistoryPolicy.KEEP_LAST,
                         reliability=qos_profile_services_default.reliability,
                         durability=qos_profile_services_default.durability)
#: The message of every request and goal answered because the node stops.
SHUTDOWN_MESSAGE = 'node shutting down'
#: Goals accepted at once, per worker (more are rejected: each waits in a thread).
GOALS_PER_WORKER = 2
#: The core-task actions: name (also their service's), action type and service module
#: (``prepare``/``finish``/``failed``/``markers``, :meth:`Grasp3Node._serve_task`).
TASK_ACTIONS = (('plan_gripper_grasp', PlanGripperGraspAction, gripper_service),
                ('plan_fingers', PlanFingersAction, fingers_service),
                ('plan_fixture', PlanFixtureAction, fixture_service))
#: Seconds between two warnings about bad polygons on the topic (a 100 Hz stream of them
#: would flood the log): at most one a second is logged.
TOPIC_WARNING_PERIOD = 1.0
#: Seconds between two feedback messages of a goal.
FEEDBACK_PERIOD = 0.25
#: Seconds the node waits at most, after SIGINT/SIGTERM, for its answers to go out.
SHUTDOWN_GRACE = 0.6
#: Seconds with nothing in flight after which the answers are out: a request still in DDS's
#: queue when the last one ended is taken by the executor well within it (docs/ros.md).
SHUTDOWN_QUIET = 0.05


class BoundedCallbackGroup(CallbackGroup):
    """A reentrant callback group that runs at most ``limit`` callbacks at once."""

    def __init__(self, limit: int) -> None:
        super().__init__()
        self.limit = limit
        self._running = 0
        self._lock = threading.Lock()

    def can_execute(self, entity: Any) -> bool:
        """Tell whether one more callback may start."""
        with self._lock:
            return self._running < self.limit

    def beginning_execution(self, entity: Any) -> bool:
        """Take a place, if there is one."""
        with self._lock:
            if self._running >= self.limit:
                return False
            self._running += 1
            return True

    def ending_execution(self, entity: Any) -> None:
        """Give the place back."""
        with self._lock:
            self._running -= 1

    @property
    def running(self) -> int:
        """Callbacks running now (a service's until its response is sent)."""
        with self._lock:
            return self._running


class _Refused(Exception):
    """A request the node refuses before planning (the message is the answer)."""


class _Job:
    """One plan: its polygon's plane, options, keep-outs, settings and task."""

    def __init__(self, polygon: PolygonStamped, plane: Any, options: Any, keep_out: list,
                 settings: Any) -> None:
        self.header = polygon.header
        self.plane, self.options, self.keep_out, self.settings = (plane, options, keep_out,
                                                                  settings)
        self.task: Task[Plan] | None = None


class _CloudJob:
    """One cloud: its points, extraction and plan options; the plane once extracted."""

    def __init__(self, cloud: PointCloud2, points: Any, extract: dict, options: Any,
                 settings: Any) -> None:
        self.header = cloud.header
        self.points, self.extract, self.options, self.settings = (points, extract, options,
                                                                  settings)
        self.plane: Any = None
        self.keep_out: list = []
        self.task: Task[Any] | None = None


def _check_frame(what: str, frame_id: str) -> None:
    """Refuse an empty or white-space ``frame_id``: tf and RViz could not place a result."""
    if not frame_id.strip():
        blank = ' (only white space)' if frame_id else ''
        raise _Refused(f'{what} header.frame_id is empty{blank}: say which frame its points are '
                       'in (tf and RViz cannot place a result without one)')


class Grasp3Node(Node):
    """Thin node: convert, plan in a worker process (:mod:`grasp3_core.runner`), convert back."""

    def __init__(self, *, node_name: str = 'grasp3', **kwargs: Any) -> None:
        super().__init__(node_name, **kwargs)
        settings = declare_parameters(self)
        self.workers = settings.workers
        self._runner = Runner(settings.workers)
        self._closing = threading.Event()
        self._publish_lock = threading.Lock()
        self._published_closed = False
        self._latest: PolygonStamped | None = None
        self._latest_lock = threading.Lock()
        self._topic_lock = threading.Lock()
        self._topic_next: PolygonStamped | None = None
        self._topic_busy = False
        self.dropped = 0
        self._inflight_lock = threading.Lock()
        self._inflight = 0
        self._goal_tasks: dict[bytes, Task[Plan]] = {}
        self._goals = 0
        self._grasp_pub = self.create_publisher(Grasp, 'grasp', LATCHED_QOS)
        self._marker_pub = self.create_publisher(MarkerArray, 'grasp_markers', LATCHED_QOS)
        self.create_subscription(
            PolygonStamped, 'polygon', self._on_polygon, POLYGON_QOS,
            callback_group=MutuallyExclusiveCallbackGroup(),
            qos_overriding_options=QoSOverridingOptions.with_default_policies())
        self._outline_pub = None
        if settings.cloud_enabled:
            self._outline_pub = self.create_publisher(PolygonStamped, 'outline', LATCHED_QOS)
            self.create_subscription(
                PointCloud2, 'cloud', self._topic_offer, POLYGON_QOS,
                callback_group=MutuallyExclusiveCallbackGroup(),
                qos_overriding_options=QoSOverridingOptions.with_default_policies())
        self._service_group = BoundedCallbackGroup(settings.workers)
        self.create_service(
            PlanGrasp, 'plan_grasp', self._on_plan_grasp, qos_profile=SERVICE_QOS,
            callback_group=self._service_group)
        self.create_service(
            PlanFixture, 'plan_fixture', self._on_plan_fixture, qos_profile=SERVICE_QOS,
            callback_group=self._service_group)
        self.create_service(
            PlanGripperGrasp, 'plan_gripper_grasp', self._on_plan_gripper_grasp,
            qos_profile=SERVICE_QOS, callback_group=self._service_group)
        self.create_service(
            PlanFingers, 'plan_fingers', self._on_plan_fingers, qos_profile=SERVICE_QOS,
            callback_group=self._service_group)
        self.max_goals = GOALS_PER_WORKER * settings.workers
        goal_group = ReentrantCallbackGroup()
        self._actions = [ActionServer(
            self, PlanGraspAction, 'plan_grasp', execute_callback=self._execute_goal,
            goal_callback=self._on_goal, cancel_callback=self._on_cancel,
            callback_group=goal_group)]
        for name, action, service in TASK_ACTIONS:
            self._actions.append(ActionServer(
                self, action, name, goal_callback=self._on_goal,
                execute_callback=functools.partial(self._execute_task_goal, name, service,
                                                   action),
                cancel_callback=self._on_cancel, callback_group=goal_group))
        clouds = (' and clouds from ' + self.resolve_topic_name('cloud')
                  if settings.cloud_enabled else '')
        names = ', '.join(self.resolve_service_name(name) for name in (
            'plan_grasp', 'plan_gripper_grasp', 'plan_fingers', 'plan_fixture'))
        self.get_logger().info(
            'ready: planning polygons from %s%s, services and actions %s, %d workers'
            % (self.resolve_topic_name('polygon'), clouds, names, settings.workers))

    @property
    def executor_threads(self) -> int:
        """Threads the node's executor needs: services, goals, topic, parameters, action."""
        return self.workers + self.max_goals + 3

    # -- planning, shared by the topic, the service and the action
    def _polygon_of(self, request: Any) -> PolygonStamped:
        """Give a request's polygon; none (no points): the latest on ``polygon``. Or refuse."""
        if self._closing.is_set():
            raise _Refused(SHUTDOWN_MESSAGE)
        if request.polygon.polygon.points:
            return request.polygon
        with self._latest_lock:
            latest = self._latest
        if latest is None:
            raise _Refused('empty request polygon and no polygon received yet on '
                           + self.resolve_topic_name('polygon'))
        return latest

    def _fit(self, polygon: PolygonStamped) -> _Job:
        """Check the frame, read the settings once and fit the polygon's plane (no options)."""
        _check_frame('polygon', polygon.header.frame_id)
        settings = settings_of(self)
        plane = planar_polygon_from_msg(polygon, settings.planarity_tolerance)
        return _Job(polygon, plane, None, [], settings)

    def _prepare(self, polygon: PolygonStamped, request: Any) -> _Job:
        """Fit a three-finger request's polygon (:meth:`_fit`) and read its options."""
        job = self._fit(polygon)
        job.options, job.keep_out = plan_options_from_request(
            request, job.plane, algorithm=job.settings.algorithm,
            max_vertices=job.settings.max_vertices, tolerance=job.settings.planarity_tolerance,
            max_grasps=job.settings.max_grasps)
        return job

    def _prepare_cloud(self, cloud: PointCloud2) -> _CloudJob:
        """Read a cloud's points (the extraction and the plan run in the worker)."""
        _check_frame('cloud', cloud.header.frame_id)
        settings = settings_of(self)
        points = read_xyz(cloud, settings.cloud_point_limit)
        if len(points) < 3:
            raise _Refused(f'cloud has {len(points)} finite points of '
                           f'{cloud.width * cloud.height} (an outline needs 3)')
        extract = {'plane': list(settings.cloud_plane) if any(settings.cloud_plane) else None,
                   'noise': settings.cloud_noise or None, 'hull': settings.cloud_hull,
                   'max_points': settings.cloud_max_points,
                   'max_vertices': settings.max_vertices}
        options = PlanOptions(algorithm=settings.algorithm, max_vertices=settings.max_vertices,
                              max_grasps=settings.max_grasps)
        return _CloudJob(cloud, points, extract, options, settings)

    def _submit(self, job: Any) -> Task[Any]:
        if isinstance(job, _CloudJob):
            fn: Callable[..., Any] = plan_points
            args: tuple = (job.points, job.extract, job.options)
        else:
            fn, args = plan, (job.plane.xy, job.options)
        job.task = self._runner.submit(fn, *args, timeout=job.settings.plan_timeout,
                                       memory_mb=job.settings.worker_memory_mb)
        return job.task

    def _messages(self, job: _Job, result: Plan, markers: bool):
        friction = result.friction or (None,) * (1 + len(result.grasps))
        best = grasp_in_space(result.best, job.plane)
        grasp = grasp_to_msg(best, job.header, friction[0])
        grasps = [grasp_to_msg(grasp_in_space(g, job.plane), job.header, f)
                  for g, f in zip(result.grasps, friction[1:])]
        array = (grasp_markers(best, job.header, scale=job.settings.marker_scale,
                               keep_out=[job.plane.to_space(k) for k in job.keep_out])
                 if markers and job.settings.publish_markers else None)
        return grasp, grasps, array

    def _failure_message(self, outcome: Outcome[Plan], job: _Job) -> str:
        if outcome.status == 'shutdown' or self._closing.is_set():
            return SHUTDOWN_MESSAGE
        if outcome.status == 'error':
            if isinstance(outcome.error, Grasp3Error):
                return outcome.message
            self.get_logger().error('plan internal error:\n' + outcome.traceback)
            return f'internal error: {outcome.message}'
        if outcome.status == 'timeout':
            return (f'plan timed out after {job.settings.plan_timeout:g} s (plan_timeout) '
                    'and was stopped')
        if outcome.status == 'memory':
            return f'{outcome.message}; worker_memory_mb is {job.settings.worker_memory_mb}'
        return outcome.message

    def _log_warnings(self, outcome: Outcome[Plan]) -> None:
        """Log the warnings a worker sent back with its outcome (debug: never raw stderr)."""
        for note in outcome.warnings:
            self.get_logger().debug(f'plan warning: {note}')

    def _publish(self, grasp: Grasp | None, markers: MarkerArray | None,
                 outline: PolygonStamped | None = None) -> None:
        with self._publish_lock:
            if self._published_closed:
                return
            if outline is not None and self._outline_pub is not None:
                self._outline_pub.publish(outline)
            if grasp is not None:
                self._grasp_pub.publish(grasp)
            if markers is not None:
                self._marker_pub.publish(markers)

    # -- the topics: the latest polygon or cloud only
    def _on_polygon(self, polygon: PolygonStamped) -> None:
        with self._latest_lock:
            self._latest = polygon
        self._topic_offer(polygon)

    def _topic_offer(self, message: PolygonStamped | PointCloud2) -> None:
        """Make ``message`` (polygon or cloud) the next one planned; start if idle."""
        with self._topic_lock:
            if self._topic_next is not None:
                self.dropped += 1
            self._topic_next = message
            if self._topic_busy:
                return
            self._topic_busy = True
        self._topic_start()

    def _topic_start(self) -> None:
        """Plan the pending topic polygon or cloud, if any (else the topic path goes idle)."""
        while True:
            with self._topic_lock:
                polygon, self._topic_next = self._topic_next, None
                if polygon is None or self._closing.is_set():
                    self._topic_busy = False
                    return
            cloud = isinstance(polygon, PointCloud2)
            what = 'cloud' if cloud else 'polygon'
            try:
                job = self._prepare_cloud(polygon) if cloud else self._prepare(polygon, None)
            except (Grasp3Error, _Refused) as exc:
                self.get_logger().warning(f'{what} not planned: {exc}',
                                          throttle_duration_sec=TOPIC_WARNING_PERIOD)
                continue
            except Exception:   # noqa: BLE001 -- a bug must not take the node down
                self.get_logger().error(f'{what} not planned, internal error:\n'
                                        + traceback.format_exc())
                continue

            def done(task: Task[Any], job: Any = job) -> None:
                self._topic_done(job)
            self._submit(job).add_done_callback(done)
            return

    def _topic_done(self, job: Any) -> None:
        """Publish a topic plan's result (in a runner thread), then plan the next message."""
        what = 'cloud' if isinstance(job, _CloudJob) else 'polygon'
        try:
            assert job.task is not None and job.task.outcome is not None
            outcome = job.task.outcome
            self._log_warnings(outcome)
            if outcome.ok and not self._closing.is_set():
                assert outcome.value is not None
                result, outline = outcome.value, None
                if isinstance(job, _CloudJob):
                    extracted, result = result
                    job.plane = extracted.plane
                    outline = polygon_msg_from_points(extracted.plane.points)
                    outline.header = job.header
                grasp, _, markers = self._messages(job, result, True)
                self._publish(grasp, markers, outline)
            elif not self._closing.is_set():
                self.get_logger().warning(
                    f'{what} not planned: {self._failure_message(outcome, job)}',
                    throttle_duration_sec=TOPIC_WARNING_PERIOD)
        except Exception:   # noqa: BLE001
            self.get_logger().error(f'{what} not planned, internal error:\n'
                                    + traceback.format_exc())
        finally:
            self._topic_start()

    # -- the service and the action
    def _serve(self, request: Any, *, feedback: Callable[[Task[Plan]], None] | None = None,
               accepted: Callable[[Task[Plan]], None] | None = None):
        """Plan a request or goal; return ``(success, message, grasp, grasps)``."""
        with self._inflight_lock:
            self._inflight += 1
        try:
            return self._serve_inner(request, feedback, accepted)
        finally:
            with self._inflight_lock:
                self._inflight -= 1

    def _serve_inner(self, request, feedback, accepted):
        try:
            polygon = self._polygon_of(request)
        except _Refused as exc:
            return False, str(exc), failed_grasp(request.polygon.header), []
        try:
            job = self._prepare(polygon, request)
        except (Grasp3Error, _Refused) as exc:
            return False, str(exc), failed_grasp(polygon.header), []
        except Exception as exc:   # noqa: BLE001 -- answered and logged, never fatal
            self.get_logger().error('plan_grasp internal error:\n' + traceback.format_exc())
            return (False, f'internal error: {type(exc).__name__}: {exc}',
                    failed_grasp(polygon.header), [])
        task = self._submit(job)
        if accepted is not None:
            accepted(task)
        while not task.wait(FEEDBACK_PERIOD if feedback is not None else None):
            if feedback is not None:
                feedback(task)
        outcome = task.outcome
        assert outcome is not None
        self._log_warnings(outcome)
        if not outcome.ok or self._closing.is_set():
            return False, self._failure_message(outcome, job), failed_grasp(job.header), []
        assert outcome.value is not None
        if feedback is not None:
            feedback(task)
        try:
            grasp, grasps, markers = self._messages(job, outcome.value, bool(request.publish))
        except Exception as exc:   # noqa: BLE001
            self.get_logger().error('plan_grasp internal error:\n' + traceback.format_exc())
            return (False, f'internal error: {type(exc).__name__}: {exc}',
                    failed_grasp(job.header), [])
        if request.publish:
            self._publish(grasp, markers)
        return True, grasp_summary(request, grasp, grasps, outcome.value), grasp, grasps

    def _on_plan_grasp(self, request: PlanGrasp.Request,
                       response: PlanGrasp.Response) -> PlanGrasp.Response:
        response.success, response.message, response.grasp, response.grasps = \
            self._serve(request)
        return response

    def _on_plan_fixture(self, request: PlanFixture.Request,
                         response: PlanFixture.Response) -> PlanFixture.Response:
        return self._serve_task('plan_fixture', fixture_service, request, response)

    def _on_plan_gripper_grasp(self, request: PlanGripperGrasp.Request,
                               response: PlanGripperGrasp.Response) -> PlanGripperGrasp.Response:
        return self._serve_task('plan_gripper_grasp', gripper_service, request, response)

    def _on_plan_fingers(self, request: PlanFingers.Request,
                         response: PlanFingers.Response) -> PlanFingers.Response:
        return self._serve_task('plan_fingers', fingers_service, request, response)

    def _serve_task(self, name: str, service: Any, request: Any, response: Any, *,
                    feedback: Callable[[Task[Any]], None] | None = None,
                    accepted: Callable[[Task[Any]], None] | None = None) -> Any:
        """
        Answer a request or goal of a core-task service module (gripper_, fingers_, fixture_).

        Counted in flight; the polygon as everywhere (:meth:`_polygon_of`, :meth:`_fit`);
        ``service.prepare(request, plane, settings) -> (fn, args, context)``; ``fn(*args)`` in a
        worker; ``service.finish(value, context, response, header) -> message``; with
        ``publish``, ``service.markers(value, context, header, scale)``. Failures: ``success``
        false, one line, ``service.failed(response, header)``. Never raises. A goal (its
        ``response`` is the action's result, the same fields) passes ``accepted(task)``, called
        once the worker task exists (cancel goes through it), and ``feedback(task)``, called
        at once and then every ``FEEDBACK_PERIOD`` s until the task ends.
        """
        with self._inflight_lock:
            self._inflight += 1
        response.success = False
        service.failed(response, request.polygon.header)
        try:
            polygon = self._polygon_of(request)
            service.failed(response, polygon.header)
            job = self._fit(polygon)
            fn, args, context = service.prepare(request, job.plane, job.settings)
            task: Task[Any] = self._runner.submit(
                fn, *args, timeout=job.settings.plan_timeout,
                memory_mb=job.settings.worker_memory_mb)
            if accepted is not None:
                accepted(task)
            if feedback is not None:
                feedback(task)
                while not task.wait(FEEDBACK_PERIOD):
                    feedback(task)
            outcome: Outcome[Any] = task.result()
            self._log_warnings(outcome)
            if not outcome.ok or self._closing.is_set():
                raise _Refused(self._failure_message(outcome, job))
            markers = (service.markers(outcome.value, context, job.header,
                                       job.settings.marker_scale)
                       if request.publish and job.settings.publish_markers else None)
            response.message = service.finish(outcome.value, context, response, job.header)
            response.success = True
            if markers is not None:
                self._publish(None, markers)
        except (Grasp3Error, _Refused) as exc:
            response.message = str(exc)
        except Exception as exc:   # noqa: BLE001 -- answered and logged, never fatal
            self.get_logger().error(f'{name} internal error:\n' + traceback.format_exc())
            response.success = False
            response.message = f'internal error: {type(exc).__name__}: {exc}'
        finally:
            with self._inflight_lock:
                self._inflight -= 1
        return response

    def _on_goal(self, goal: Any) -> GoalResponse:
        with self._inflight_lock:
            if self._closing.is_set() or self._goals >= self.max_goals:
                return GoalResponse.REJECT
            self._goals += 1
        return GoalResponse.ACCEPT

    def _on_cancel(self, goal_handle: Any) -> CancelResponse:
        task = self._goal_tasks.get(bytes(goal_handle.goal_id.uuid))
        if task is not None:
            task.cancel()       # kills its worker now; the goal ends as canceled
        return CancelResponse.ACCEPT

    def _execute_goal(self, goal_handle: Any) -> PlanGraspAction.Result:
        """Run a ``plan_grasp`` goal: :meth:`_serve`, through :meth:`_run_goal`."""
        def serve(feedback: Callable[[Task[Any]], None],
                  accepted: Callable[[Task[Any]], None]) -> tuple[bool, Any]:
            success, message, grasp, grasps = self._serve(
                goal_handle.request, feedback=feedback, accepted=accepted)
            return success, PlanGraspAction.Result(success=success, message=message,
                                                   grasp=grasp, grasps=grasps)
        return self._run_goal(goal_handle, serve, _plan_grasp_feedback)

    def _execute_task_goal(self, name: str, service: Any, action: Any, goal_handle: Any) -> Any:
        """
        Run a goal of a core-task action (:data:`TASK_ACTIONS`): :meth:`_serve_task`.

        The goal is the service's request and the result its response, field for field, so
        the service module fills the result as it fills a response; feedback: ``queued`` or
        ``running``, ``elapsed``, ``time_left`` (:func:`_task_feedback`).
        """
        def serve(feedback: Callable[[Task[Any]], None],
                  accepted: Callable[[Task[Any]], None]) -> tuple[bool, Any]:
            result = self._serve_task(name, service, goal_handle.request, action.Result(),
                                      feedback=feedback, accepted=accepted)
            return bool(result.success), result
        return self._run_goal(goal_handle, serve, functools.partial(_task_feedback, action))

    def _run_goal(self, goal_handle: Any, serve: Callable[..., tuple[bool, Any]],
                  feedback_of: Callable[[Task[Any], float, float], Any]) -> Any:
        """
        Run one accepted goal of any action; return its result.

        ``serve(feedback, accepted) -> (success, result)`` plans it; ``accepted(task)``
        records the worker task, so that :meth:`_on_cancel` cancels it (its worker is killed),
        and ``feedback(task)`` publishes ``feedback_of(task, start, plan_timeout)``. The goal
        ends CANCELED when its task was cancelled on the client's request, SUCCEEDED on
        success, ABORTED otherwise (a bad goal, a time-out, ``node shutting down``). It was
        counted in :meth:`_on_goal`; it is uncounted here, whatever happens.
        """
        key = bytes(goal_handle.goal_id.uuid)
        start = time.monotonic()
        timeout = settings_of(self).plan_timeout

        def accepted(task: Task[Any]) -> None:
            self._goal_tasks[key] = task
            if goal_handle.is_cancel_requested:
                task.cancel()

        def feedback(task: Task[Any]) -> None:
            try:
                goal_handle.publish_feedback(feedback_of(task, start, timeout))
            except Exception:   # noqa: BLE001 -- the goal may be gone (shutdown): no feedback
                pass

        try:
            success, result = serve(feedback, accepted)
            task = self._goal_tasks.get(key)
            cancelled = (task is not None and task.outcome is not None
                         and task.outcome.status == 'cancelled')
            end = time.monotonic() + 1.0
            while cancelled and not goal_handle.is_cancel_requested and time.monotonic() < end:
                time.sleep(0.005)      # the cancel request's state change is on its way
            if cancelled and goal_handle.is_cancel_requested:
                goal_handle.canceled()
            elif success:
                goal_handle.succeed()
            else:
                goal_handle.abort()
            return result
        finally:
            self._goal_tasks.pop(key, None)
            with self._inflight_lock:
                self._goals -= 1

    # -- shutdown
    def stop_planning(self) -> None:
        """Answer everything in flight with ``node shutting down`` and kill the workers."""
        self._closing.set()
        self._runner.shutdown(timeout=0.5)

    def busy(self) -> bool:
        """Tell whether a request or goal is still being answered (or its answer sent)."""
        with self._inflight_lock:
            if self._inflight > 0 or self._goals > 0:
                return True
        return self._service_group.running > 0

    def destroy_node(self) -> None:
        """Stop planning, then destroy the action server and the node."""
        self.stop_planning()
        with self._publish_lock:
            self._published_closed = True
        for action in self._actions:
            action.destroy()
        super().destroy_node()


def _plan_grasp_feedback(task: Task[Any], start: float, timeout: float) -> Any:
    """Give a ``plan_grasp`` goal's feedback: ``queued``, ``planning`` or ``converting``."""
    fb = PlanGraspAction.Feedback(elapsed=time.monotonic() - start)
    phase = task.phase
    if phase == 'queued':
        fb.phase, fb.progress, fb.time_left = 'queued', 0.0, math.nan
    elif phase == 'running':
        ran = time.monotonic() - (task.started or start)
        fb.phase, fb.progress, fb.time_left = 'planning', math.nan, max(0.0, timeout - ran)
    else:
        fb.phase, fb.progress, fb.time_left = 'converting', 1.0, math.nan
    return fb


def _task_feedback(action: Any, task: Task[Any], start: float, timeout: float) -> Any:
    """
    Give a core-task goal's feedback: phase ``queued`` or ``running``, seconds elapsed.

    ``elapsed`` counts from the goal's start; ``time_left`` is what ``plan_timeout`` leaves
    the running plan (NaN while queued). A task that just ended still reads ``running``.
    """
    fb = action.Feedback(elapsed=time.monotonic() - start)
    if task.phase == 'queued':
        fb.phase, fb.time_left = 'queued', math.nan
    else:
        ran = time.monotonic() - (task.started or start)
        fb.phase, fb.time_left = 'running', max(0.0, timeout - ran)
    return fb


def _warnings_to_log(logger: Any) -> None:
    """Send Python warnings (numpy's RuntimeWarnings) to the node's log, never raw stderr."""
    def show(message, category, filename, lineno, file=None, line=None):
        logger.debug(f'{category.__name__}: {message} ({filename}:{lineno})')
    warnings.showwarning = show


def main(args: list[str] | None = None) -> int:
    """
    Run the node until SIGINT/SIGTERM; exit status 0, or 2 on a bad start-up parameter.

    The signals set a flag and wake the main thread at once (``signal.set_wakeup_fd``; the
    executor spins in a thread of its own), not rclpy's handlers: with those, rclpy 7.1.6 now
    and then missed a signal. Then every request and goal in flight is answered ``node
    shutting down``, the workers are killed, the answers go out (:func:`_drain`: nothing in
    flight for ``SHUTDOWN_QUIET`` s, at most ``SHUTDOWN_GRACE`` s), a guard condition ends the
    spinner's wait at once, and the node exits (measured: docs/ros.md).
    """
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop: list[int] = []     # a handler only appends: no lock it could deadlock on
    wake_read, wake_write = os.pipe()
    for fd in (wake_read, wake_write):
        os.set_blocking(fd, False)
    previous_fd = signal.set_wakeup_fd(wake_write, warn_on_full_buffer=False)
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, _: stop.append(signum))
    _warnings_to_log(rclpy.logging.get_logger('grasp3'))
    node: Grasp3Node | None = None
    executor: MultiThreadedExecutor | None = None
    status = 0
    try:
        try:
            node = Grasp3Node()
        except ParameterError as exc:
            print(f'grasp3_node: error: {exc}', file=sys.stderr)
            status = 2
        else:
            spinning = threading.Event()
            spinning.set()
            # Triggered, it is work for the executor: the spinner's wait ends at once.
            wake = node.create_guard_condition(lambda: None)
            executor = MultiThreadedExecutor(num_threads=node.executor_threads)
            executor.add_node(node)
            spinner = threading.Thread(target=_spin, args=(executor, spinning), daemon=True)
            spinner.start()
            while not stop and rclpy.ok():
                select.select([wake_read], [], [], 0.5)     # a signal's byte wakes it
            node.stop_planning()
            _drain(node)
            spinning.clear()
            wake.trigger()
            spinner.join(0.5)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if executor is not None:
            _shutdown_executor(executor)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
        signal.set_wakeup_fd(previous_fd)
        os.close(wake_read)
        os.close(wake_write)
    return status


def _drain(node: Grasp3Node, grace: float = SHUTDOWN_GRACE,
           quiet: float = SHUTDOWN_QUIET) -> bool:
    """
    Wait until nothing was in flight for ``quiet`` seconds, at most ``grace``; say whether.

    In flight: a request or goal being answered, or a service response not yet sent
    (:meth:`Grasp3Node.busy`); a request still waiting in DDS's queue when the last one ends
    is taken by the executor within ``quiet`` and answered ``node shutting down`` at once.
    """
    end = time.monotonic() + grace
    idle_since: float | None = None
    while True:
        now = time.monotonic()
        if node.busy():
            idle_since = None
        elif idle_since is None:
            idle_since = now
        elif now - idle_since >= quiet:
            return True
        if now >= end:
            return False
        time.sleep(0.005)


def _spin(executor: MultiThreadedExecutor, spinning: threading.Event) -> None:
    while spinning.is_set():
        try:
            executor.spin_once(timeout_sec=0.5)
        except Exception:   # noqa: BLE001 -- a failing callback must not stop the node
            traceback.print_exc()


def _shutdown_executor(executor: MultiThreadedExecutor) -> None:
    """
    Shut the executor down, its worker threads included.

    Up to rclpy 7.1.6 (Jazzy), ``MultiThreadedExecutor.shutdown`` leaves its thread pool
    running (ros2/rclpy#893, fixed by #1309/#1670), and the interpreter's exit may then wait
    for an idle thread forever. Closing the pool lets idle threads go.
    """
    executor.shutdown(timeout_sec=0)
    pool = getattr(executor, '_executor', None)
    if pool is not None:
        pool.shutdown(wait=False, cancel_futures=True)


if __name__ == '__main__':
    sys.exit(main())
