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
The polygon topic: each message is planned and its grasp and markers are published.

Both go out on grasp and grasp_markers (latched, so late subscribers get the last result); an
empty service request then plans the latest polygon; a long plan on the service does not hold
up the subscription.
"""

import threading
import time

from geometry_msgs.msg import PolygonStamped
from grasp3.msg import Grasp
from grasp3.srv import PlanGrasp
from grasp3_core import DEFAULT_PART, solve
from grasp3_ros.conversions import polygon_msg_from_points
from grasp3_ros.qos import LATCHED_QOS
import numpy as np
import pytest
from rcl_interfaces.msg import ParameterType
from ros_support import call, plan, plan_client, set_parameter, spin_until
from visualization_msgs.msg import Marker, MarkerArray

TRIANGLE = [[0.0, 0.0], [0.2, 0.0], [0.1, 0.1 * 3 ** 0.5]]   # equilateral: rho_con = cos 60°


class Inbox:
    """Messages received by a subscription."""

    def __init__(self, node, msg_type, topic, qos=LATCHED_QOS):
        self.messages = []
        self.subscription = node.create_subscription(msg_type, topic, self.messages.append, qos)

    def close(self, node):
        node.destroy_subscription(self.subscription)


@pytest.fixture(scope='module')
def publisher(client_node, grasp3_node):
    pub = client_node.create_publisher(PolygonStamped, grasp3_node.name('polygon'), 10)
    # Publish only once the node's subscription is matched, or the first message is lost.
    assert spin_until(client_node, lambda: pub.get_subscription_count() > 0, timeout=15)
    yield pub
    client_node.destroy_publisher(pub)


def publish_and_wait(node, publisher, grasp3, points, frame_id):
    """Publish a polygon; return the (Grasp, MarkerArray) published for it."""
    grasps = Inbox(node, Grasp, grasp3.name('grasp'))
    markers = Inbox(node, MarkerArray, grasp3.name('grasp_markers'))
    try:
        # The latched topics may first hand us the previous result: wait for this frame's.
        spin_until(node, lambda: publisher.get_subscription_count() > 0)
        msg = polygon_msg_from_points(points, frame_id)

        def answered():
            return (any(g.header.frame_id == frame_id for g in grasps.messages)
                    and any(m.markers and m.markers[0].header.frame_id == frame_id
                            for m in markers.messages))
        # The subscription is best effort: a message sent before the node's side has matched
        # the publisher is lost, as it would be from a sensor; publish again until answered.
        ok = False
        for _ in range(30):
            publisher.publish(msg)
            if spin_until(node, answered, timeout=0.5):
                ok = True
                break
        assert ok, f'no grasp/markers for frame {frame_id!r}'
        return ([g for g in grasps.messages if g.header.frame_id == frame_id][-1],
                [m for m in markers.messages if m.markers[0].header.frame_id == frame_id][-1])
    finally:
        grasps.close(node)
        markers.close(node)


def test_polygon_message_publishes_grasp_and_markers(client_node, publisher,
                                                     grasp3_node):
    grasp, markers = publish_and_wait(client_node, publisher, grasp3_node, DEFAULT_PART, 'cell')
    core = solve(DEFAULT_PART.astype(np.float32).astype(np.float64))
    assert grasp.force_closure
    assert list(grasp.edges) == list(core.edges)
    assert grasp.rho_con == pytest.approx(core.rho_con, abs=1e-12)
    first = markers.markers[0]
    assert first.action == Marker.DELETEALL and first.ns == ''
    assert all(m.header.frame_id == 'cell' for m in markers.markers)
    assert all(m.color.a == 1.0 for m in markers.markers[1:])
    arrows = [m for m in markers.markers if m.ns == 'contacts']
    assert all(m.type == Marker.ARROW and m.action == Marker.ADD for m in arrows)
    assert len(arrows) == 3
    for arrow, pose in zip(arrows, grasp.contacts):
        tip = arrow.points[1]
        assert (tip.x, tip.y) == pytest.approx((pose.position.x, pose.position.y), abs=1e-12)


def test_late_subscriber_gets_the_last_markers(client_node, publisher,
                                               grasp3_node):
    publish_and_wait(client_node, publisher, grasp3_node, TRIANGLE, 'late')
    late = Inbox(client_node, MarkerArray, grasp3_node.name('grasp_markers'))
    late_grasp = Inbox(client_node, Grasp, grasp3_node.name('grasp'))
    try:
        assert spin_until(client_node, lambda: late.messages and late_grasp.messages, timeout=10)
        assert late.messages[-1].markers[0].header.frame_id == 'late'
        texts = [m.text for m in late.messages[-1].markers if m.type == Marker.TEXT_VIEW_FACING]
        assert texts == ['rho_con = 0.5000']
        assert late_grasp.messages[-1].header.frame_id == 'late'
    finally:
        late.close(client_node)
        late_grasp.close(client_node)


def test_empty_request_plans_the_latest_polygon(client_node, publisher,
                                                grasp3_node):
    publish_and_wait(client_node, publisher, grasp3_node, DEFAULT_PART, 'latest')
    response = plan(client_node, plan_client(client_node, grasp3_node), [], tries=3)
    assert response.success, response.message
    assert response.grasp.header.frame_id == 'latest'
    assert response.grasp.rho_con == pytest.approx(solve(DEFAULT_PART).rho_con, abs=1e-9)


def test_bad_polygon_on_the_topic_publishes_nothing_and_is_not_fatal(
        client_node, publisher, grasp3_node):
    grasps = Inbox(client_node, Grasp, grasp3_node.name('grasp'))
    try:
        publisher.publish(polygon_msg_from_points([[0, 0], [1, 1], [1, 0], [0, 1]], 'bowtie'))
        # The node plans the topic's messages in order and its publisher delivers in order:
        # once the next polygon's grasp is here, a grasp of the bowtie would be here too.
        publish_and_wait(client_node, publisher, grasp3_node, TRIANGLE, 'after-bowtie')
        assert spin_until(client_node, lambda: any(
            g.header.frame_id == 'after-bowtie' for g in grasps.messages))
        assert not any(g.header.frame_id == 'bowtie' for g in grasps.messages)
    finally:
        grasps.close(client_node)
    assert grasp3_node.alive()


def slow_polygon(n=450):
    """Make a wavy n-gon on which the O(n^3) brute solver takes seconds."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 1 + 0.3 * np.cos(7 * t)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def test_long_service_plan_does_not_stall_the_subscription(client_node, publisher,
                                                           grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'algorithm', 'brute',
                         ParameterType.PARAMETER_STRING).successful
    assert set_parameter(client_node, grasp3_node, 'plan_timeout', 120.0,
                         ParameterType.PARAMETER_DOUBLE).successful
    try:
        slow = slow_polygon()

        # The service call runs in a thread of the test process, with a client node of its own.
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        service_node = rclpy.create_node('grasp3_test_slow_client')
        executor = SingleThreadedExecutor()
        executor.add_node(service_node)
        client = service_node.create_client(PlanGrasp, grasp3_node.name('plan_grasp'))
        done = {}

        def call_slow():
            request = PlanGrasp.Request(polygon=polygon_msg_from_points(slow, 'slow'))
            done['response'] = call(service_node, client, request, timeout=60,
                                    executor=executor)
            done['at'] = time.perf_counter()

        caller = threading.Thread(target=call_slow)
        started = time.perf_counter()
        caller.start()
        assert grasp3_node.wait_busy(), 'the slow plan did not start'
        grasp, _ = publish_and_wait(client_node, publisher, grasp3_node, TRIANGLE, 'fast')
        fast_at = time.perf_counter()
        caller.join(60)
        executor.shutdown()
        service_node.destroy_node()
        assert done['response'].success, done['response'].message
        if done['at'] - started < 1.0:
            pytest.skip(f"the slow plan took only {done['at'] - started:.2f} s here")
        assert fast_at < done['at'], 'the topic plan waited for the service plan'
        assert grasp.force_closure
    finally:
        assert set_parameter(client_node, grasp3_node, 'algorithm', 'sweep',
                             ParameterType.PARAMETER_STRING).successful
        assert set_parameter(client_node, grasp3_node, 'plan_timeout', 10.0,
                             ParameterType.PARAMETER_DOUBLE).successful
