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
The cloud path across real processes: PointCloud2 on ``cloud`` → ``outline`` and ``grasp``.

Clouds are generated from known polygons (test/clouds.py: the top face of an extruded part on
a table, noise, outliers, NaN rows, in a camera pose). The node's outline must be the core's
extraction of the same points (float32 in the message), within the documented Hausdorff
distance of the true polygon, and its grasp a force-closure grasp in the cloud's frame whose
centre also works on the true part. Off by default; a bad cloud is one throttled log line.
"""

from cloud_support import FLOAT64, xyz_cloud
import clouds
from geometry_msgs.msg import PolygonStamped
from grasp3.msg import Grasp
from grasp3_core import extract_outline, plan, PlanOptions
from grasp3_ros.cloud import read_xyz
from grasp3_ros.conversions import points_from_msg
from grasp3_ros.qos import LATCHED_QOS
import numpy as np
import pytest
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from ros_support import (call, matrix_of_quaternion, NodeProcess, plan as plan_service,
                         plan_client, spin_until)
from sensor_msgs.msg import PointCloud2
from visualization_msgs.msg import MarkerArray

NOISE = 0.001
#: The part's pose in the camera frame: tilted, turned and 0.8 m away.
ROTATION, SHIFT = clouds.pose(angle=0.4, tilt=0.3, shift=(0.05, -0.1, 0.8))
#: The node's extraction settings at its default parameters.
EXTRACT = {'plane': None, 'noise': None, 'hull': 'concave', 'max_points': 20000,
           'max_vertices': 1000}
BEST_EFFORT = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)


@pytest.fixture(scope='module')
def cloud_node():
    """Run the node with the cloud path on (one process for this module)."""
    proc = NodeProcess('-p', 'cloud_enabled:=true')
    yield proc
    status = proc.stop()
    assert status == 0, f'node exit status {status}; stderr:\n{proc.stderr}'
    assert 'Traceback' not in proc.stderr, proc.stderr


class Inbox:
    """Messages received on a topic."""

    def __init__(self, node, msg_type, topic, qos=LATCHED_QOS):
        self.messages = []
        self.subscription = node.create_subscription(msg_type, topic, self.messages.append, qos)

    def last(self, frame_id):
        found = [m for m in self.messages if _frame(m) == frame_id]
        return found[-1] if found else None

    def close(self, node):
        node.destroy_subscription(self.subscription)


def _frame(msg):
    if isinstance(msg, MarkerArray):
        return msg.markers[0].header.frame_id if msg.markers else None
    return msg.header.frame_id


def publish_cloud(node, grasp3, cloud, qos=10, attempts=20):
    """Publish ``cloud`` until its outline, grasp and markers come; return the three."""
    frame = cloud.header.frame_id
    publisher = node.create_publisher(PointCloud2, grasp3.name('cloud'), qos)
    inboxes = [Inbox(node, t, grasp3.name(topic)) for t, topic in
               ((PolygonStamped, 'outline'), (Grasp, 'grasp'), (MarkerArray, 'grasp_markers'))]
    try:
        assert spin_until(node, lambda: publisher.get_subscription_count() > 0, timeout=15)
        for _ in range(attempts):
            publisher.publish(cloud)        # best effort: publish until it is answered
            if spin_until(node, lambda: all(box.last(frame) for box in inboxes), timeout=2.0):
                return [box.last(frame) for box in inboxes]
        raise AssertionError(f'no outline/grasp/markers for the cloud in frame {frame!r}')
    finally:
        for box in inboxes:
            box.close(node)
        node.destroy_publisher(publisher)


def camera_cloud(part='pentagon', frame='camera', seed=0, **kwargs):
    """
    Make (n, 3) points of ``part``'s top face (and the table) in the camera frame.

    About 10,000 points, 240 KB in a message: the node's subscription is best effort, and
    DDS drops a large best-effort sample whenever one of its fragments is lost, which a busy
    machine does often with clouds of megabytes (docs/ros.md).
    """
    args = {'n': 5000, 'noise': NOISE, 'table': True, 'outliers': 50, 'nans': 200,
            'rotation': ROTATION, 'shift': SHIFT, 'seed': seed}
    args.update(kwargs)
    return clouds.top_face_cloud(clouds.PARTS[part], **args)


def in_part_frame(points):
    """Camera-frame points → the part's frame (the table is z = 0), x and y."""
    return ((np.asarray(points) - SHIFT) @ ROTATION)[:, :2]


def check_result(cloud, outline, grasp, markers, part, extract=EXTRACT):
    """Check the node's answer: the core's, close to the truth, a grasp of the true part."""
    frame = cloud.header.frame_id
    assert outline.header.frame_id == grasp.header.frame_id == frame
    assert all(m.header.frame_id == frame for m in markers.markers)
    # What the node computed is the core's extraction and plan of the message's points.
    local = extract_outline(read_xyz(cloud), **extract)
    published = points_from_msg(outline)
    np.testing.assert_allclose(published, local.plane.points, atol=1e-6)
    best = plan(local.vertices, PlanOptions()).best
    assert grasp.force_closure and best.feasible
    assert list(grasp.edges) == [int(e) for e in best.edges]
    assert grasp.rho_con == pytest.approx(best.rho_con, abs=1e-9)
    # The contacts lie on the published outline's edges, in 3-D in the camera frame.
    for pose, edge in zip(grasp.contacts, grasp.edges):
        a, b = published[edge], published[(edge + 1) % len(published)]
        p = np.array([pose.position.x, pose.position.y, pose.position.z])
        t = np.dot(p - a, b - a) / np.dot(b - a, b - a)
        assert 0 < t < 1 and np.linalg.norm(a + t * (b - a) - p) < 1e-5
        # z axis: the support's normal, away from the table (within the fit's tilt).
        z = matrix_of_quaternion(pose.orientation)[:, 2]
        assert np.dot(z, ROTATION[:, 2]) > 0.999
    # The claims of docs/inputs.md against the true part.
    truth = clouds.PARTS[part]
    assert clouds.hausdorff(truth, in_part_frame(published)) <= 4 * NOISE + 8 * local.spacing
    center = in_part_frame([[grasp.center.x, grasp.center.y, grasp.center.z]])[0]
    at_center = plan(truth, PlanOptions(center=(float(center[0]), float(center[1])))).best
    assert at_center.feasible


def test_a_cloud_on_the_table_yields_its_outline_and_a_grasp(client_node, cloud_node):
    cloud = xyz_cloud(camera_cloud(), frame_id='camera_a')
    outline, grasp, markers = publish_cloud(client_node, cloud_node, cloud)
    check_result(cloud, outline, grasp, markers, 'pentagon')


def test_an_organized_big_endian_cloud_with_nans_from_a_best_effort_publisher(
        client_node, cloud_node):
    P = camera_cloud('triangle', seed=1, nans=1000)
    height = 60
    P = P[:len(P) // height * height]
    cloud = xyz_cloud(P, frame_id='camera_b', height=height, datatype=FLOAT64, extra=False,
                      row_padding=8, big_endian=True)
    assert cloud.height == height and np.isnan(P).any()
    outline, grasp, markers = publish_cloud(client_node, cloud_node, cloud, qos=BEST_EFFORT)
    check_result(cloud, outline, grasp, markers, 'triangle')


def set_double_array(node, grasp3, name, values):
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import SetParameters
    client = node.create_client(SetParameters, grasp3.name('grasp3/set_parameters'))
    value = ParameterValue(type=ParameterType.PARAMETER_DOUBLE_ARRAY,
                           double_array_value=[float(v) for v in values])
    response = call(node, client, SetParameters.Request(
        parameters=[Parameter(name=name, value=value)]))
    node.destroy_client(client)
    return response.results[0]


def test_a_cloud_of_the_object_alone_on_a_given_plane(client_node, cloud_node):
    normal = ROTATION @ [0.0, 0.0, 1.0]
    plane = [*normal, -float(normal @ SHIFT)]           # the table, in the camera frame
    assert set_double_array(client_node, cloud_node, 'cloud_plane', plane).successful
    refused = set_double_array(client_node, cloud_node, 'cloud_plane', [0.0, 0.0, 0.0, 1.0])
    assert not refused.successful and 'cloud_plane must be 4 finite numbers' in refused.reason
    try:
        cloud = xyz_cloud(camera_cloud('hexagon_notch', seed=2, table=False, outliers=0),
                          frame_id='camera_c')
        outline, grasp, markers = publish_cloud(client_node, cloud_node, cloud)
        check_result(cloud, outline, grasp, markers, 'hexagon_notch',
                     {**EXTRACT, 'plane': plane})
    finally:
        assert set_double_array(client_node, cloud_node, 'cloud_plane', [0.0] * 4).successful


def test_bad_clouds_are_logged_and_the_node_keeps_serving(client_node, cloud_node):
    from rcl_interfaces.msg import Log
    from sensor_msgs.msg import PointField
    logs = Inbox(client_node, Log, '/rosout',
                 QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                            durability=DurabilityPolicy.TRANSIENT_LOCAL))
    publisher = client_node.create_publisher(PointCloud2, cloud_node.name('cloud'), 10)
    no_z = xyz_cloud(camera_cloud(n=1000), frame_id='bad')
    no_z.fields = [f for f in no_z.fields if f.name != 'z'] + [
        PointField(name='intensity', offset=8, datatype=7, count=1)]
    short = xyz_cloud(camera_cloud(n=1000), frame_id='bad')
    short.data = bytes(short.data)[:-1]
    huge = PointCloud2(height=2000, width=1000, point_step=16, row_step=16_000,
                       fields=list(short.fields))
    huge.header.frame_id = 'bad'
    table = xyz_cloud(clouds.top_face_cloud(clouds.PARTS['pentagon'], n=3000, height=0.0),
                      frame_id='bad')
    cases = [(no_z, 'cloud not planned: cloud has no field z (its fields: x, y, rgb, ring, '
                    'intensity)'),
             (short, 'cloud not planned: cloud data has '),
             (huge, 'cloud not planned: cloud has 2000000 points (1000 x 2000), more than the '
                    'limit of 1000000 (cloud_point_limit): downsample it first'),
             (table, 'cloud not planned: no object above the support plane')]
    ours = cloud_node.namespace.strip('/')
    try:
        assert spin_until(client_node, lambda: publisher.get_subscription_count() > 0, 15)
        for cloud, line in cases:
            def logged(line=line):
                return any(m.msg.startswith(line) and ours in m.name for m in logs.messages)
            for _ in range(30):       # a warning a second at most: publish until it shows
                publisher.publish(cloud)
                if spin_until(client_node, logged, timeout=0.5):
                    break
            assert logged(), f'no log line {line!r}'
        warnings = [m.msg for m in logs.messages if ours in m.name and 'not planned' in m.msg]
        assert all('\n' not in m and 'np.' not in m for m in warnings)
        response = plan_service(client_node, plan_client(client_node, cloud_node),
                                clouds.PARTS['triangle'])
        assert response.success and response.grasp.force_closure
        assert cloud_node.alive()
    finally:
        logs.close(client_node)
        client_node.destroy_publisher(publisher)


def test_the_cloud_path_is_off_by_default(client_node, grasp3_node):
    assert spin_until(client_node, lambda: client_node.count_subscribers(
        grasp3_node.name('polygon')) > 0, timeout=15)
    assert spin_until(client_node, lambda: client_node.count_publishers(
        grasp3_node.name('grasp')) > 0, timeout=15)
    assert client_node.count_subscribers(grasp3_node.name('cloud')) == 0
    assert client_node.count_publishers(grasp3_node.name('outline')) == 0
