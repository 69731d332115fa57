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

"""The grasp3 ROS 2 node: plans optimal three-finger grasps of polygons.

Interface (names relative to the node's namespace):

- subscribes ``polygon`` (``geometry_msgs/msg/PolygonStamped``): every message is planned;
  results go to ``grasp`` and ``grasp_markers``; a bad polygon is logged and publishes nothing;
- publishes ``grasp`` (``grasp3/msg/Grasp``) and ``grasp_markers``
  (``visualization_msgs/msg/MarkerArray``), both reliable, transient local, depth 1, so a
  subscriber that joins late still gets the last result;
- serves ``plan_grasp`` (``grasp3/srv/PlanGrasp``): plans the request's polygon (an empty one:
  the latest received on ``polygon``) with the request's variants (keep-out polygons, finger
  radius, fixed centre, all optimal / epsilon band / top k, friction report) through
  :func:`grasp3_core.plan`, and answers with the best grasp and the listed ones; a bad request
  answers ``success: false`` with the core's message, and the node goes on. The service
  publishes nothing unless the request sets ``publish``: then its result also goes to
  ``grasp`` and ``grasp_markers`` (with the keep-out outlines), for RViz.

The subscription and the service live in separate callback groups on a multi-threaded
executor, so a long plan on one does not hold up the other. Parameters: :mod:`grasp3_ros.params`.
"""

from __future__ import annotations

import signal
import sys
import threading
import traceback

import rclpy
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.exceptions import InvalidParameterValueException
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions

from geometry_msgs.msg import PolygonStamped
from visualization_msgs.msg import MarkerArray

from grasp3.msg import Grasp
from grasp3.srv import PlanGrasp
from grasp3_core import Grasp3Error, plan
from grasp3_ros.conversions import (grasp_in_space, grasp_to_msg, plan_options_from_request,
                                    planar_polygon_from_msg)
from grasp3_ros.markers import grasp_markers
from grasp3_ros.params import declare_parameters, settings_of

__all__ = ['LATCHED_QOS', 'Grasp3Node', 'main']

#: QoS of ``grasp`` and ``grasp_markers``: the last result stays available to late joiners.
LATCHED_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)


class Grasp3Node(Node):
    """Thin node: convert the polygon and request, call :func:`grasp3_core.plan`, convert back."""

    def __init__(self, *, node_name: str = 'grasp3', **kwargs) -> None:
        super().__init__(node_name, **kwargs)
        declare_parameters(self)
        self._latest: PolygonStamped | None = None
        self._latest_lock = threading.Lock()
        self._grasp_pub = self.create_publisher(Grasp, 'grasp', LATCHED_QOS)
        self._marker_pub = self.create_publisher(MarkerArray, 'grasp_markers', LATCHED_QOS)
        self.create_subscription(
            PolygonStamped, 'polygon', self._on_polygon, 10,
            callback_group=MutuallyExclusiveCallbackGroup())
        self.create_service(
            PlanGrasp, 'plan_grasp', self._on_plan_grasp,
            callback_group=MutuallyExclusiveCallbackGroup())
        self.get_logger().info('ready: planning polygons from %s, service %s' % (
            self.resolve_topic_name('polygon'), self.resolve_service_name('plan_grasp')))

    def plan(self, polygon: PolygonStamped, request: PlanGrasp.Request | None = None, *,
             markers: bool = True):
        """Plan one polygon with the current parameters and the request's variants.

        Parameters
        ----------
        polygon : PolygonStamped
            The part.
        request : PlanGrasp.Request or None
            Its keep-out polygons, finger radius, centre, listing and friction fields (the
            polygon field is not read); None: the plain optimal grasp (the topic path).
        markers : bool
            Build the marker array (also needs the parameter ``publish_markers``).

        Returns
        -------
        (grasp3.msg.Grasp, list of grasp3.msg.Grasp, visualization_msgs.msg.MarkerArray or None)
            The best grasp; the listed grasps, best first (empty unless the request asked for
            ``all_optimal`` or ``top_k``); the markers of the best grasp, or None when
            ``markers`` or ``publish_markers`` is false.

        Raises
        ------
        grasp3_core.Grasp3Error
            The request cannot be planned (the message says why and where).
        """
        settings = settings_of(self)
        plane = planar_polygon_from_msg(polygon, settings.planarity_tolerance)
        options, keep_out = plan_options_from_request(
            request, plane, algorithm=settings.algorithm, max_vertices=settings.max_vertices,
            tolerance=settings.planarity_tolerance)
        result = plan(plane.xy, options)
        friction = result.friction or (None,) * (1 + len(result.grasps))
        header = polygon.header
        best = grasp_in_space(result.best, plane)
        grasp = grasp_to_msg(best, header, friction[0])
        grasps = [grasp_to_msg(grasp_in_space(g, plane), header, f)
                  for g, f in zip(result.grasps, friction[1:])]
        array = (grasp_markers(best, header, scale=settings.marker_scale,
                               keep_out=[plane.to_space(k) for k in keep_out])
                 if markers and settings.publish_markers else None)
        return grasp, grasps, array

    def _on_polygon(self, polygon: PolygonStamped) -> None:
        with self._latest_lock:
            self._latest = polygon
        try:
            grasp, _, markers = self.plan(polygon)
        except Grasp3Error as exc:
            self.get_logger().warning(f'polygon not planned: {exc}')
            return
        except Exception:   # a bug must not take the node down; say where it is
            self.get_logger().error('polygon not planned, internal error:\n'
                                    + traceback.format_exc())
            return
        self._grasp_pub.publish(grasp)
        if markers is not None:
            self._marker_pub.publish(markers)

    def _on_plan_grasp(self, request: PlanGrasp.Request,
                       response: PlanGrasp.Response) -> PlanGrasp.Response:
        polygon = request.polygon
        if not polygon.polygon.points:
            with self._latest_lock:
                polygon = self._latest
            if polygon is None:
                response.success = False
                response.message = ('empty request polygon and no polygon received yet on '
                                    + self.resolve_topic_name('polygon'))
                return response
        try:
            grasp, grasps, markers = self.plan(polygon, request, markers=request.publish)
        except Grasp3Error as exc:
            response.success = False
            response.message = str(exc)
            return response
        except Exception as exc:   # noqa: BLE001 -- answered and logged, never fatal
            self.get_logger().error('plan_grasp internal error:\n' + traceback.format_exc())
            response.success = False
            response.message = f'internal error: {type(exc).__name__}: {exc}'
            return response
        if request.publish:
            self._grasp_pub.publish(grasp)
            if markers is not None:
                self._marker_pub.publish(markers)
        response.success = True
        response.grasp = grasp
        response.grasps = grasps
        if grasp.force_closure:
            response.message = (f'force-closure grasp on edges {list(grasp.edges)}, '
                                f'rho_con {grasp.rho_con:.6f}')
        elif request.keep_out or request.finger_radius or request.use_center:
            response.message = ('no force-closure three-finger grasp exists for this polygon '
                                'with these keep-out polygons, finger radius or centre')
        else:
            response.message = 'no force-closure three-finger grasp exists for this polygon'
        if request.all_optimal or request.top_k:
            response.message += f'; {len(grasps)} grasps listed'
        return response


def main(args=None) -> int:
    """Run the node until SIGINT/SIGTERM; exit status 0, or 1 on a bad start-up parameter.

    The signals set a flag that the spin loop polls (every 0.25 s) instead of going through
    rclpy's signal handlers: with those, rclpy 7.1.6 now and then missed a SIGINT/SIGTERM and
    its executor went on waiting forever (a few stops in a hundred, here).
    """
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    node = executor = None
    status = 0
    try:
        try:
            node = Grasp3Node()
        except (InvalidParameterValueException, ValueError) as exc:
            print(f'grasp3_node: error: {exc}', file=sys.stderr)
            status = 1
        else:
            executor = MultiThreadedExecutor(num_threads=3)
            executor.add_node(node)
            while not stop.is_set() and rclpy.ok():
                executor.spin_once(timeout_sec=0.25)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if executor is not None:
            _shutdown_executor(executor)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return status


def _shutdown_executor(executor: MultiThreadedExecutor) -> None:
    """Shut the executor down, its worker threads included.

    Up to rclpy 7.1.6 (Jazzy), ``MultiThreadedExecutor.shutdown`` leaves its thread pool
    running (ros2/rclpy#893, fixed by #1309/#1670), and the interpreter's exit may then wait
    for an idle worker forever: the node would not end on SIGINT. Closing the pool lets idle
    workers go; a plan still running finishes first.
    """
    executor.shutdown(timeout_sec=0)
    pool = getattr(executor, '_executor', None)
    if pool is not None:
        pool.shutdown(wait=False, cancel_futures=True)


if __name__ == '__main__':
    sys.exit(main())
