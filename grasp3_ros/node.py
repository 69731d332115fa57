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
The grasp3 ROS 2 node: its wiring (parameters, topics, services, actions) and ``main``.

:class:`Grasp3Wiring` makes the node's parts on configure and serves on activate, for the
plain :class:`Grasp3Node` (both at once) and the managed
:class:`grasp3_ros.lifecycle.Grasp3LifecycleNode` (``grasp3_node --lifecycle``). Every plan
goes through :class:`grasp3_ros.serving.Server`; each task's specifics are in
:mod:`grasp3_ros.tasks`. docs/ros.md has the interface.
"""

from __future__ import annotations

import functools
import sys
import threading
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PolygonStamped
from grasp3.msg import Grasp
from grasp3_core import Grasp3Error
from grasp3_ros.diagnostics import diagnostics_of, DIAGNOSTICS_PERIOD
from grasp3_ros.goals import Goals
from grasp3_ros.known_parts import catalogue_info, keep_catalogue
from grasp3_ros.params import catalogue_path, declare_parameters, settings_of
from grasp3_ros.qos import DIAGNOSTICS_QOS, LATCHED_QOS, POLYGON_QOS, SERVICE_QOS
from grasp3_ros.serving import DEACTIVATING_MESSAGE, Server, SHUTDOWN_MESSAGE
from grasp3_ros.signals import die_with_parent, StopSignals
from grasp3_ros.spin import drain, spin_until_stopped
from grasp3_ros.startup import init, node_options, StartupError, unknown_parameters
from grasp3_ros.tasks import SERVED
from grasp3_ros.topics import TopicPlanner
import rclpy
from rclpy.action import ActionServer
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos_overriding_options import QoSOverridingOptions
from sensor_msgs.msg import PointCloud2
from visualization_msgs.msg import MarkerArray

__all__ = ['Grasp3Node', 'Grasp3Wiring', 'main']

_OVERRIDABLE = QoSOverridingOptions.with_default_policies


class _CountingGroup(ReentrantCallbackGroup):
    """A reentrant callback group that counts its callbacks running (a service's until sent)."""

    def __init__(self) -> None:
        super().__init__()
        self._lock = threading.Lock()
        self.running = 0

    def beginning_execution(self, entity: Any) -> bool:
        began = super().beginning_execution(entity)
        if began:
            with self._lock:
                self.running += 1
        return began

    def ending_execution(self, entity: Any) -> None:
        super().ending_execution(entity)
        with self._lock:
            self.running -= 1


class Grasp3Wiring:
    """
    The node's parts, mixed into an rclpy ``Node``.

    Made by :meth:`configure`, serving between :meth:`activate` and :meth:`deactivate`, gone
    after :meth:`cleanup`.
    """

    def _wiring_init(self: Any) -> None:
        declare_parameters(self)
        self.add_post_set_parameters_callback(self._on_parameters_set)
        self.server: Server | None = None
        self._outputs: dict[str, Any] = {}
        self._publish_lock = threading.Lock()
        self._serving: list[Any] = []        # services, actions, subscriptions
        self._topics: TopicPlanner | None = None
        self._group = _CountingGroup()
        self._checked_parameters = False

    # -- the lifecycle's steps
    def configure(self: Any) -> None:
        """Start the workers; make the publishers and the ``/diagnostics`` timer."""
        settings = settings_of(self)
        self.server = Server(self, settings, self._publish)
        self._outputs = {
            'grasp': self._make_publisher(Grasp, 'grasp', LATCHED_QOS),
            'grasp_markers': self._make_publisher(MarkerArray, 'grasp_markers', LATCHED_QOS),
            '/diagnostics': self.create_publisher(
                DiagnosticArray, '/diagnostics', DIAGNOSTICS_QOS,
                qos_overriding_options=_OVERRIDABLE())}
        if settings.cloud_enabled:
            self._outputs['outline'] = self._make_publisher(
                PolygonStamped, 'outline', LATCHED_QOS)
        self._diagnostics_timer = self.create_timer(
            DIAGNOSTICS_PERIOD, self._publish_diagnostics,
            callback_group=MutuallyExclusiveCallbackGroup())
        self._warm_catalogue(settings.catalogue)

    def activate(self: Any) -> None:
        """Subscribe to the topics, offer the services and actions; warn of unknown names."""
        assert self.server is not None
        self.server.reopen()
        self._topics = TopicPlanner(self.server, self.get_logger())
        self._serving = [self.create_subscription(
            PolygonStamped, 'polygon', self._on_polygon, POLYGON_QOS,
            callback_group=MutuallyExclusiveCallbackGroup(),
            qos_overriding_options=_OVERRIDABLE())]
        if settings_of(self).cloud_enabled:
            self._serving.append(self.create_subscription(
                PointCloud2, 'cloud', self._topics.offer, POLYGON_QOS,
                callback_group=MutuallyExclusiveCallbackGroup(),
                qos_overriding_options=_OVERRIDABLE()))
        goals, goal_group = Goals(self.server), ReentrantCallbackGroup()
        for task in SERVED:
            self._serving.append(self.create_service(
                task.service, task.name, functools.partial(self.server.serve, task),
                qos_profile=SERVICE_QOS, callback_group=self._group))
            self._serving.append(ActionServer(
                self, task.action, task.name, execute_callback=functools.partial(
                    goals.execute, task), goal_callback=goals.on_goal,
                cancel_callback=goals.on_cancel, callback_group=goal_group))
        self._log_ready()

    def deactivate(self: Any, message: str = DEACTIVATING_MESSAGE) -> None:
        """Answer everything in flight with ``message``; stop serving (the workers stay)."""
        if self.server is not None:
            self.server.close(message, stop_workers=False)
        if self._topics is not None:
            self._topics.stop()
        drain(self)
        self._stop_serving()

    def _stop_serving(self: Any) -> None:
        serving, self._serving = self._serving, []
        for entity in serving:
            if isinstance(entity, ActionServer):
                entity.destroy()
            elif hasattr(entity, 'srv_type'):
                self.destroy_service(entity)
            else:
                self.destroy_subscription(entity)

    def cleanup(self: Any) -> None:
        """Kill the workers; remove the publishers and the timer."""
        self.stop_planning()
        with self._publish_lock:
            publishers, self._outputs = self._outputs, {}
        for publisher in publishers.values():
            self.destroy_publisher(publisher)
        if getattr(self, '_diagnostics_timer', None) is not None:
            self.destroy_timer(self._diagnostics_timer)
            self._diagnostics_timer = None
        self.server = None

    # -- stopping
    def stop_planning(self: Any) -> None:
        """Answer everything in flight with ``node shutting down``; kill the workers."""
        if self.server is not None:
            self.server.close(SHUTDOWN_MESSAGE, stop_workers=True)
        if self._topics is not None:
            self._topics.stop(timeout=0.0)

    def busy(self: Any) -> bool:
        """Tell whether a request or goal is being answered (or a response not yet sent)."""
        held = self.server.held() if self.server is not None else 0
        return held > 0 or self._group.running > 0

    # -- callbacks and helpers
    def _make_publisher(self: Any, msg_type: Any, topic: str, qos: Any) -> Any:
        make = getattr(self, 'create_lifecycle_publisher', self.create_publisher)
        return make(msg_type, topic, qos, qos_overriding_options=_OVERRIDABLE())

    def _warm_catalogue(self: Any, value: str) -> None:
        """Have the workers read the catalogue now, not at the first locate (checked before)."""
        if value and self.server is not None:
            self.server.warm(keep_catalogue, catalogue_path(value))

    def _on_parameters_set(self: Any, parameters: list[Any]) -> None:
        for p in parameters:
            if p.name == 'catalogue':
                self._warm_catalogue(p.value)

    def _on_polygon(self: Any, polygon: PolygonStamped) -> None:
        assert self.server is not None and self._topics is not None
        self.server.note_polygon(polygon)
        self._topics.offer(polygon)

    def _publish(self: Any, messages: dict[str, Any]) -> None:
        with self._publish_lock:
            for topic, message in messages.items():
                publisher = self._outputs.get(topic)
                if publisher is not None:
                    publisher.publish(message)

    def _publish_diagnostics(self: Any) -> None:
        server = self.server
        if server is None:
            return
        array = diagnostics_of(
            self.get_fully_qualified_name(), server.runner.state(), server.stats,
            queue_limit=settings_of(self).queue_limit, stamp=self.get_clock().now().to_msg())
        self._publish({'/diagnostics': array})

    def _log_ready(self: Any) -> None:
        settings = settings_of(self)
        clouds = (' and clouds from ' + self.resolve_topic_name('cloud')
                  if settings.cloud_enabled else '')
        names = ', '.join(self.resolve_service_name(task.name) for task in SERVED)
        catalogue = 'no catalogue'
        if settings.catalogue:
            try:
                info = catalogue_info(catalogue_path(settings.catalogue))
                catalogue = 'catalogue ' + info.summary()
            except Grasp3Error as exc:          # changed since it was checked: locates say so
                catalogue = f'catalogue {settings.catalogue} ({exc})'
        self.get_logger().info(
            f"ready: planning polygons from {self.resolve_topic_name('polygon')}{clouds}, "
            f'services and actions {names}, {settings.workers} workers and '
            f'{settings.quick_workers} quick, {catalogue}')
        if not self._checked_parameters:
            self._checked_parameters = True
            problem = unknown_parameters(self)
            if problem is not None:
                self.get_logger().warning(problem)


class Grasp3Node(Grasp3Wiring, Node):
    """The plain node: configured and active from its construction until it is destroyed."""

    def __init__(self, *, node_name: str = 'grasp3', **kwargs: Any) -> None:
        Node.__init__(self, node_name, **kwargs)
        self._wiring_init()
        self.configure()
        self.activate()

    def destroy_node(self) -> None:
        """Stop planning, remove the publishers, the services and actions, then the node."""
        self.stop_planning()
        self._stop_serving()
        self.cleanup()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    """Run the node until SIGINT, SIGTERM or its parent's end; 0, or 2 on a bad start-up."""
    args = list(sys.argv if args is None else args)
    with StopSignals() as signals:
        die_with_parent()
        try:
            init(args)
            node = _make_node(args)
        except StartupError as exc:
            print(f'grasp3_node: error: {exc}', file=sys.stderr)
            rclpy.try_shutdown()
            return 2
        try:
            spin_until_stopped(node, signals)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        finally:
            node.destroy_node()
            rclpy.try_shutdown()
    return 0


def _make_node(args: list[str]) -> Any:
    """Make the plain node, or with ``--lifecycle`` the managed one (bad parameters: one line)."""
    from grasp3_ros.lifecycle import Grasp3LifecycleNode
    from grasp3_ros.params import ParameterError
    try:
        return (Grasp3LifecycleNode() if node_options(args)['lifecycle'] else Grasp3Node())
    except ParameterError as exc:
        raise StartupError(str(exc)) from None


if __name__ == '__main__':
    sys.exit(main())
