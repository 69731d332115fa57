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
The ``plan_gripper_grasp`` service: gripper grasps equal :func:`grasp3_core.plan_gripper`'s.

One node for the module (``grasp3_node``): parallel and three-jaw requests against the core run
directly (pose, opening, edges, epsilon within 1e-9), frames (a tilted plane), defaults and
parameters, every bad request, the timeout, ``top_k`` and ``truncated``, markers; start-up
parameter checks and a signal mid-plan in processes of their own; the interface through the
real ``ros2`` command when the kit is installed.
"""

import math
import subprocess

from geometry_msgs.msg import PolygonStamped
from grasp3_core import GripperOptions, plan_gripper
from grasp3_ros.conversions import planar_polygon_from_msg, polygon_msg_from_points
from grasp3_ros.gripper_conversions import gripper_in_space
from grasp3_ros.markers import gripper_markers, GRIPPER_NAMESPACES
import numpy as np
from polygons import random_star
import pytest
from ros_support import (call, HANG, matrix_of_quaternion, NodeProcess, published_markers,
                         require_ros2_tools, ros2_environment, set_parameter, spin_until)
from visualization_msgs.msg import Marker

#: A pentagon (metres): its optima are unique, found in ~0.2 s (parallel) and ~0.1 s.
PENT = [[0.0, 0.0], [0.05, 0.004], [0.06, 0.04], [0.025, 0.06], [-0.01, 0.035]]
#: A spiky part of 1000 vertices (the node's max_vertices), 5 cm across: what the timeout, the
#: crash and the signal tests stop.  Its parallel-jaw search at mu 0.2 (SLOW_MU) takes 2-3 s
#: of CPU, with disk tips of 0.5 mm (SLOW_TIPS) minutes (docs/grippers.md, "Timings"); at the
#: default mu 0.5 and point tips it takes about 1 s, too close to a 0.5 s cut.
SLOW = (random_star(np.random.default_rng(1007), 1000) * 0.025).tolist()
SLOW_MU = {'mu': 0.2}
SLOW_TIPS = {'finger_radius': 0.0005}
#: What the request fields mean when left at zero: the node's defaults (config/grasp3.yaml).
DEFAULT_OPTIONS = GripperOptions()


def rounded(points):
    """Round points as the node sees them: float32 in the message, widened to float64."""
    return np.asarray(points, dtype=np.float32).astype(np.float64)


def request(points, frame_id='part', **fields):
    from grasp3.srv import PlanGripperGrasp
    return PlanGripperGrasp.Request(polygon=polygon_msg_from_points(points, frame_id), **fields)


@pytest.fixture(scope='module')
def client(client_node, grasp3_node):
    from grasp3.srv import PlanGripperGrasp
    return client_node.create_client(PlanGripperGrasp, grasp3_node.name('plan_gripper_grasp'))


def ask(client_node, client, points, **fields):
    return call(client_node, client, request(points, **fields), timeout=HANG)


def axes_of(pose):
    """Give the position (3,) and the rotation (columns x, y, z) of a Pose."""
    p = pose.position
    return np.array([p.x, p.y, p.z]), matrix_of_quaternion(pose.orientation)


def assert_equals_core(msg, grasp, plan, z=0.0):
    """Every field of a GripperGrasp message against the core's grasp of the same points."""
    def at(xy):
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        return np.c_[xy, np.full(len(xy), z)]

    def along(d):
        return np.c_[np.asarray(d).reshape(-1, 2), np.zeros(len(np.asarray(d).reshape(-1, 2)))]
    normal = np.array([0.0, 0.0, 1.0])
    assert msg.feasible and msg.hand_name == plan.options.hand
    assert msg.hand == {'parallel': msg.HAND_PARALLEL, 'three-jaw': msg.HAND_THREE_JAW}[
        plan.options.hand]
    assert list(msg.edges) == list(grasp.edges)
    assert msg.epsilon == pytest.approx(grasp.epsilon, abs=1e-9)
    assert msg.opening == pytest.approx(grasp.opening, abs=1e-9)
    assert msg.robustness == pytest.approx(grasp.robustness, abs=1e-9)
    assert msg.mu == plan.options.mu and msg.certified == plan.certified
    assert msg.gap == pytest.approx(plan.gap, abs=1e-12)
    np.testing.assert_allclose(msg.margins, grasp.margins, atol=1e-9)
    position, R = axes_of(msg.gripper_pose)
    np.testing.assert_allclose(position, at(grasp.position)[0], atol=1e-9)
    np.testing.assert_allclose(R[:, 0], [math.cos(grasp.yaw), math.sin(grasp.yaw), 0.0],
                               atol=1e-9)
    np.testing.assert_allclose(R[:, 2], normal, atol=1e-9)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert len(msg.contacts) == len(grasp.edges)
    for pose, c, d in zip(msg.contacts, at(grasp.contacts), along(grasp.closing)):
        p, Rc = axes_of(pose)
        np.testing.assert_allclose(p, c, atol=1e-9)
        np.testing.assert_allclose(Rc[:, 0], d, atol=1e-9)
        np.testing.assert_allclose(Rc[:, 2], normal, atol=1e-9)
    ends = np.array([[q.x, q.y, q.z] for q in msg.intervals])
    np.testing.assert_allclose(ends, at(grasp.intervals), atol=1e-9)
    assert ends.shape == (2 * len(grasp.edges), 3)
    if grasp.hand == 'three-jaw':
        width = float(grasp.theta_arc[1] - grasp.theta_arc[0])
        assert msg.theta_arc[1] - msg.theta_arc[0] == pytest.approx(width, abs=1e-9)
        turn = math.remainder(float(grasp.theta_arc[0]) - grasp.yaw, 2 * math.pi)
        assert msg.theta_arc[0] == pytest.approx(turn, abs=1e-9)
        assert msg.theta_arc[0] <= 1e-9 and msg.theta_arc[1] >= -1e-9     # the pose is inside
        assert msg.center_shift == pytest.approx(grasp.center_shift, abs=1e-9)
        assert (math.isnan(msg.rho_con) if grasp.rho_con is None
                else msg.rho_con == pytest.approx(grasp.rho_con, abs=1e-12))
    else:
        assert all(math.isnan(v) for v in [*msg.theta_arc, msg.center_shift, msg.rho_con])


@pytest.mark.parametrize('fields, options', [
    ({}, DEFAULT_OPTIONS),
    ({'hand': 'parallel', 'mu': 0.6, 'finger_radius': 0.002, 'max_opening': 0.07},
     GripperOptions(hand='parallel', mu=0.6, finger_radius=0.002, max_opening=0.07)),
    ({'hand': 'three-jaw', 'mu': 0.4, 'finger_radius': 0.001},
     GripperOptions(hand='three-jaw', mu=0.4, finger_radius=0.001)),
    ({'hand': 'three-jaw', 'min_radius': 0.005, 'max_radius': 0.05},
     GripperOptions(hand='three-jaw', min_radius=0.005, max_radius=0.05)),
], ids=['defaults', 'parallel', 'three-jaw', 'three-jaw-radii'])
def test_a_request_equals_plan_gripper_run_directly(client_node, client, fields, options):
    points = np.c_[rounded(PENT), np.full(len(PENT), 0.25)]    # a flat polygon at z = 0.25
    response = ask(client_node, client, points, **fields)
    assert response.success, response.message
    direct = plan_gripper(rounded(PENT), options)      # the core on the 2-D points themselves
    assert direct.best is not None
    assert response.grasp.header.frame_id == 'part'
    assert_equals_core(response.grasp, direct.best, direct, z=0.25)
    assert response.grasp.gripper_pose.position.z == 0.25
    assert response.message.startswith(f'{options.hand} grasp on edges {list(direct.best.edges)}')
    assert response.grasps == [] and not response.truncated
    # what `ros2 service call` prints (the message's repr): plain lists, no numpy reprs
    assert 'array(' not in repr(response) and 'theta_arc=[' in repr(response)


def tilt():
    """Give a rotation taking the xy-plane to a tilted plane (normal with +z), an offset."""
    a, b = 0.7, -0.4
    Rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    Rz = np.array([[math.cos(b), -math.sin(b), 0], [math.sin(b), math.cos(b), 0], [0, 0, 1]])
    return Rz @ Rx, np.array([0.3, -0.2, 0.8])


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_a_tilted_polygon_is_planned_in_its_plane_and_answered_in_its_frame(
        client_node, client, hand):
    R, t = tilt()
    flat = np.c_[np.asarray(PENT), np.zeros(len(PENT))]
    points = flat @ R.T + t
    response = ask(client_node, client, points, frame_id='camera_optical', hand=hand)
    assert response.success, response.message
    g = response.grasp
    assert g.header.frame_id == 'camera_optical'
    direct = plan_gripper(PENT, GripperOptions(hand=hand)).best
    assert list(g.edges) == list(direct.edges)
    assert g.epsilon == pytest.approx(direct.epsilon, abs=1e-6)     # float32 points in 3-D
    assert g.opening == pytest.approx(direct.opening, abs=1e-6)
    position, axes = axes_of(g.gripper_pose)
    # Back in the part's own plane: the flat plan's pose, contacts and closing directions.
    np.testing.assert_allclose(axes[:, 2], R[:, 2], atol=1e-6)       # the tilted plane normal
    np.testing.assert_allclose(R.T @ (position - t), [*direct.position, 0.0], atol=1e-6)
    np.testing.assert_allclose(R.T @ axes[:, 0], [*direct.x_axis, 0.0], atol=1e-6)
    for pose, c, d in zip(g.contacts, direct.contacts, direct.closing):
        p, Rc = axes_of(pose)
        np.testing.assert_allclose(R.T @ (p - t), [*c, 0.0], atol=1e-6)
        np.testing.assert_allclose(R.T @ Rc[:, 0], [*d, 0.0], atol=1e-6)
    ends = np.array([[q.x, q.y, q.z] for q in g.intervals])
    np.testing.assert_allclose((ends - t) @ R, np.c_[direct.intervals.reshape(-1, 2),
                                                     np.zeros(len(ends))], atol=1e-6)


def assert_failed(response, message):
    assert not response.success
    assert response.message == message or response.message.startswith(message), \
        response.message
    assert '\n' not in response.message and 'np.' not in response.message
    g = response.grasp
    assert not g.feasible and list(g.contacts) == [] and response.grasps == []
    assert all(math.isnan(v) for v in [g.epsilon, g.opening, g.robustness, g.mu, g.gap,
                                       g.gripper_pose.position.x, *g.theta_arc])
    assert not response.truncated


BAD = {
    'negative mu': ({'mu': -0.5}, 'mu must be finite and > 0, got -0.5'),
    'nan mu': ({'mu': math.nan}, 'mu must be finite and > 0, got nan'),
    'unknown hand': ({'hand': 'vacuum'}, "unknown hand 'vacuum'; choose one of parallel, "
                                         'three-jaw'),
    'min above max opening': ({'min_opening': 0.05, 'max_opening': 0.04},
                              'min_opening 0.05 is larger than max_opening 0.04'),
    'min above the default max opening': ({'min_opening': 0.09},
                                          'min_opening 0.09 is larger than max_opening 0.085'),
    'min above max radius': ({'hand': 'three-jaw', 'min_radius': 0.2},
                             'min_radius 0.2 is larger than max_radius 0.1'),
    'negative finger radius': ({'finger_radius': -0.001}, 'finger_radius must be'),
    'negative max opening': ({'max_opening': -0.01}, 'max_opening must be'),
    'infinite max radius': ({'max_radius': math.inf}, 'max_radius must be'),
}


@pytest.mark.parametrize('fields, message', BAD.values(), ids=BAD.keys())
def test_a_bad_request_is_answered_false_with_its_reason(client_node, client, fields, message):
    assert_failed(ask(client_node, client, PENT, **fields), message)


BAD_POLYGONS = {
    'empty frame_id': (PENT, '', 'polygon header.frame_id is empty'),
    'blank frame_id': (PENT, ' ', 'polygon header.frame_id is empty (only white space)'),
    'two points': (PENT[:2], 'part', 'a polygon needs at least 3 vertices, got 2'),
    'crossing edges': ([[0, 0], [0.04, 0.04], [0.04, 0], [0, 0.04]], 'part', 'edges '),
    'not planar': ([[0, 0, 0], [0.05, 0, 0], [0.05, 0.05, 0.01], [0, 0.05, 0]], 'part',
                   'points are not planar'),
    'nan point': ([[0, 0], [0.05, math.nan], [0, 0.05]], 'part',
                  'point 1 has a non-finite coordinate'),
}


@pytest.mark.parametrize('points, frame_id, message', BAD_POLYGONS.values(),
                         ids=BAD_POLYGONS.keys())
def test_a_bad_polygon_is_answered_false_with_its_reason(client_node, client, points, frame_id,
                                                         message):
    response = call(client_node, client, request(points, frame_id=frame_id), timeout=HANG)
    assert_failed(response, message)


def test_an_empty_polygon_plans_the_latest_on_the_topic(client_node, client, grasp3_node):
    from grasp3.srv import PlanGripperGrasp
    empty = PlanGripperGrasp.Request(hand='three-jaw')
    assert_failed(call(client_node, client, empty),
                  'empty request polygon and no polygon received yet on '
                  + grasp3_node.name('polygon'))
    pub = client_node.create_publisher(PolygonStamped, grasp3_node.name('polygon'), 10)
    try:
        assert spin_until(client_node, lambda: pub.get_subscription_count() > 0, timeout=15)
        pub.publish(polygon_msg_from_points(PENT, 'table'))
        # Best effort: republish until the node has it (its answer says so).

        def planned():
            pub.publish(polygon_msg_from_points(PENT, 'table'))
            return call(client_node, client, empty).success
        assert spin_until(client_node, planned, timeout=15)
    finally:
        client_node.destroy_publisher(pub)
    response = call(client_node, client, empty)
    assert response.grasp.header.frame_id == 'table'
    direct = plan_gripper(rounded(PENT), GripperOptions(hand='three-jaw')).best
    assert list(response.grasp.edges) == list(direct.edges)
    assert response.grasp.epsilon == pytest.approx(direct.epsilon, abs=1e-9)


def test_top_k_lists_the_core_grasps_and_max_grasps_truncates(client_node, client,
                                                              grasp3_node):
    direct = plan_gripper(rounded(PENT), GripperOptions(top=3))
    assert len(direct.grasps) >= 2
    response = ask(client_node, client, PENT, top_k=3)
    assert response.success and not response.truncated
    assert response.message.endswith(f'; {len(direct.grasps)} grasps listed')
    assert len(response.grasps) == len(direct.grasps)
    for msg, grasp in zip(response.grasps, direct.grasps):
        assert_equals_core(msg, grasp, direct)
    assert list(response.grasps[0].edges) == list(response.grasp.edges)
    assert set_parameter(client_node, grasp3_node, 'max_grasps', 1).successful
    try:
        cut = ask(client_node, client, PENT, top_k=3)
    finally:
        assert set_parameter(client_node, grasp3_node, 'max_grasps', 1000).successful
    assert cut.success and cut.truncated and len(cut.grasps) == 1
    assert cut.message.endswith('; 1 grasp listed (truncated at max_grasps 1)')   # singular
    assert list(cut.grasps[0].edges) == list(direct.grasps[0].edges)


def assert_bounds(response, certified):
    """Check that an anytime answer's best and gap bound ``certified`` (a GripperPlan)."""
    g = response.grasp
    assert response.success, response.message
    assert not g.certified and response.timed_out and 0.0 < g.gap < math.inf
    assert 'not certified (time limit, gap ' in response.message
    best = g.epsilon if g.feasible else 0.0
    assert best <= certified.best.epsilon + 1e-9
    assert certified.best.epsilon <= best + g.gap + 1e-9       # nothing better is hidden


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_a_tiny_time_limit_answers_uncertified_with_its_gap(client_node, client, hand):
    full = plan_gripper(rounded(PENT), GripperOptions(hand=hand))
    cut = ask(client_node, client, PENT, hand=hand, time_limit=1e-6)
    assert_bounds(cut, full)
    normal = ask(client_node, client, PENT, hand=hand)
    assert normal.success and normal.grasp.certified and normal.grasp.gap == 0.0
    assert not normal.timed_out and 'not certified' not in normal.message
    assert normal.grasp.epsilon == pytest.approx(full.best.epsilon, abs=1e-9)


@pytest.mark.parametrize('bad', [-1.0, math.nan, math.inf])
def test_a_bad_time_limit_is_refused(client_node, client, bad):
    response = ask(client_node, client, PENT, time_limit=bad)
    assert not response.success and response.message.startswith('time_limit must be')


def test_a_plan_past_plan_timeout_is_an_anytime_answer_and_the_node_goes_on(
        client_node, client, grasp3_node):
    """plan_timeout 1 s, time_limit 0: the search stops at 0.5 s and answers its best so far."""
    assert set_parameter(client_node, grasp3_node, 'plan_timeout', 1.0).successful
    try:
        response = ask(client_node, client, SLOW, **SLOW_MU)
    finally:
        assert set_parameter(client_node, grasp3_node, 'plan_timeout', 10.0).successful
    assert_bounds(response, plan_gripper(rounded(SLOW), GripperOptions(**SLOW_MU)))
    assert ask(client_node, client, PENT, hand='three-jaw').success


def test_gripper_parameters_are_the_defaults_and_are_checked(client_node, client,
                                                             grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'gripper_hand', 'three-jaw').successful
    try:
        response = ask(client_node, client, PENT)
    finally:
        assert set_parameter(client_node, grasp3_node, 'gripper_hand', 'parallel').successful
    assert response.success and response.grasp.hand == response.grasp.HAND_THREE_JAW
    refused = set_parameter(client_node, grasp3_node, 'gripper_min_opening', 0.09)
    assert not refused.successful
    assert refused.reason == ('parameter gripper_min_opening (0.09) must not exceed '
                              'gripper_max_opening (0.085)')
    for name, value in [('gripper_hand', 'vacuum'), ('gripper_mu', 0.0),
                        ('gripper_max_radius', 0.0), ('gripper_finger_radius', -1.0)]:
        assert not set_parameter(client_node, grasp3_node, name, value).successful, name
    assert ask(client_node, client, PENT).grasp.hand_name == 'parallel'


def test_publish_sends_the_gripper_markers(client_node, client, grasp3_node):
    response, markers = published_markers(
        client_node, grasp3_node.name('grasp_markers'),
        lambda: ask(client_node, client, PENT, hand='three-jaw', publish=True), 'gripper_tips')
    assert response.success
    assert markers[0].action == Marker.DELETEALL
    assert [m.ns for m in markers[1:]] == ['polygon'] + ['gripper_tips'] * 3 + [
        'gripper_open'] * 3 + ['gripper_approach'] + ['gripper_axes'] * 3 + ['text']
    assert all(m.header.frame_id == 'part' for m in markers)
    tips = [m for m in markers if m.ns == 'gripper_tips']
    for tip, pose in zip(tips, response.grasp.contacts):      # finger_radius 0: at contacts
        assert (tip.pose.position.x, tip.pose.position.y) == pytest.approx(
            (pose.position.x, pose.position.y), abs=1e-12)


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_gripper_markers_draw_the_tips_closed_and_open_the_approach_and_the_axes(hand):
    from std_msgs.msg import Header
    radius, scale = 0.003, 0.004
    options = GripperOptions(hand=hand, finger_radius=radius)
    points = np.c_[np.asarray(PENT), np.full(len(PENT), 0.1)]
    plane = planar_polygon_from_msg(polygon_msg_from_points(points, 'part'), 1e-3)
    grasp = gripper_in_space(plan_gripper(plane.xy, options).best, plane)
    header = Header(frame_id='part')
    markers = gripper_markers(grasp, plane, options, header, scale=scale).markers
    k = 2 if hand == 'parallel' else 3
    assert [m.ns for m in markers[1:]] == ['polygon'] + ['gripper_tips'] * k + [
        'gripper_open'] * k + ['gripper_approach'] + ['gripper_axes'] * 3 + ['text']
    assert tuple(dict.fromkeys(m.ns for m in markers[1:])) == GRIPPER_NAMESPACES
    start = options.max_opening / 2 if hand == 'parallel' else options.max_radius

    def where(m):
        return np.array([m.pose.position.x, m.pose.position.y, m.pose.position.z])
    tips = [m for m in markers if m.ns == 'gripper_tips']
    opened = [m for m in markers if m.ns == 'gripper_open']
    for j, (tip, far) in enumerate(zip(tips, opened)):
        c, d = grasp.contacts[j], grasp.closing[j]
        assert tip.type == far.type == Marker.CYLINDER and tip.id == far.id == j
        np.testing.assert_allclose(where(tip), c - radius * d, atol=1e-12)   # touches at c
        np.testing.assert_allclose(where(far), grasp.position - (start + radius) * d,
                                   atol=1e-12)
        assert tip.scale.x == tip.scale.y == pytest.approx(2 * radius)
        R = matrix_of_quaternion(tip.pose.orientation)
        np.testing.assert_allclose(R[:, 2], plane.normal, atol=1e-12)      # disk in the plane
    (approach,) = [m for m in markers if m.ns == 'gripper_approach']
    path = np.array([[p.x, p.y, p.z] for p in approach.points]).reshape(k, 2, 3)
    np.testing.assert_allclose(path[:, 0], [where(m) for m in opened], atol=1e-12)
    np.testing.assert_allclose(path[:, 1], [where(m) for m in tips], atol=1e-12)
    axes = [m for m in markers if m.ns == 'gripper_axes']
    for m, axis in zip(axes, (grasp.x_axis, np.cross(plane.normal, grasp.x_axis),
                              plane.normal)):
        a, b = (np.array([p.x, p.y, p.z]) for p in m.points)
        np.testing.assert_allclose(a, grasp.position, atol=1e-12)
        np.testing.assert_allclose((b - a) / np.linalg.norm(b - a), axis, atol=1e-12)
    assert markers[-1].text == f'{hand}: epsilon = {grasp.result.epsilon:.4f}'
    assert all(m.header.frame_id == 'part' for m in markers)


def test_no_feasible_grasp_is_success_with_feasible_false(client_node, client):
    response = ask(client_node, client, PENT, max_opening=0.01)      # the part is wider
    assert response.success, response.message
    assert not response.grasp.feasible and list(response.grasp.contacts) == []
    assert response.grasp.epsilon == 0.0
    assert response.message == ('no feasible parallel grasp exists for this polygon with mu '
                                '0.5, finger radius 0 m and opening in [0, 0.01] m')


#: Bad start-up values and the node's one line for each (a node start each: the types and
#: ranges are the generic checks of test_ros_shutdown.py, so two of them run with -m slow).
BAD_START = {
    'mu-zero': ('gripper_mu:=0.0', 'parameter gripper_mu must be in [0.001, 10], got 0'),
    'min-above-max': ('gripper_min_radius:=0.2', 'parameter gripper_min_radius (0.2) must not '
                                                 'exceed gripper_max_radius (0.1)'),
    'unknown-hand': ('gripper_hand:=vacuum',
                     "parameter gripper_hand must be one of parallel, three-jaw, got 'vacuum'"),
    'int-for-double': ('gripper_max_opening:=1',
                       'parameter gripper_max_opening must be a double, got integer 1'),
}


@pytest.mark.parametrize('cases', [
    ['mu-zero', 'min-above-max'],
    pytest.param(['unknown-hand', 'int-for-double'], marks=pytest.mark.slow),
], ids=['default', 'more'])
def test_a_bad_gripper_parameter_at_start_up_is_one_line_and_exit_2(cases):
    nodes = [NodeProcess('-p', BAD_START[c][0]) for c in cases]     # at once: one wait
    for node, case in zip(nodes, cases):
        assert node.wait_exit(timeout=HANG) == 2, case
        assert node.stderr.strip() == f'grasp3_node: error: {BAD_START[case][1]}'
        assert node.stdout == ''


def workers_of(node):
    """List the pids of the node's worker processes."""
    out = subprocess.run(['ps', '-ww', '-o', 'pid=,args=', '--ppid', str(node.process.pid)],
                         capture_output=True, text=True, check=True).stdout
    return [int(line.split()[0]) for line in out.splitlines()
            if 'grasp3_core.runner._worker' in line]


def test_a_crashed_worker_is_answered_and_the_node_goes_on(client_node, client, grasp3_node):
    import os
    import signal
    future = client.call_async(request(SLOW, **SLOW_TIPS))
    assert grasp3_node.wait_busy(0.1)
    for pid in workers_of(grasp3_node):      # the busy one among them
        os.kill(pid, signal.SIGTERM)
    assert spin_until(client_node, future.done, timeout=HANG)
    assert_failed(future.result(), 'the worker process died (signal SIGTERM)')
    assert ask(client_node, client, PENT).success


@pytest.mark.slow       # a node of its own (the shutdown path is plan_grasp's: test_ros_shutdown)
def test_a_signal_mid_plan_answers_node_shutting_down(client_node):
    from grasp3.srv import PlanGripperGrasp
    import signal
    node = NodeProcess()
    try:
        client = client_node.create_client(PlanGripperGrasp, node.name('plan_gripper_grasp'))
        assert client.wait_for_service(timeout_sec=HANG)
        future = client.call_async(request(SLOW, **SLOW_TIPS))
        assert node.wait_busy(0.1)
        node.process.send_signal(signal.SIGINT)
        assert spin_until(client_node, future.done, timeout=HANG)
    finally:
        status = node.stop()
    assert_failed(future.result(), 'node shutting down')
    assert status == 0 and 'Traceback' not in node.stderr, node.stderr


def test_the_new_interfaces_have_the_documented_fields():
    from grasp3.msg import GripperGrasp
    from grasp3.srv import PlanGripperGrasp
    assert (GripperGrasp.HAND_PARALLEL, GripperGrasp.HAND_THREE_JAW) == (0, 1)
    assert GripperGrasp.get_fields_and_field_types() == {
        'header': 'std_msgs/Header', 'hand': 'uint8', 'hand_name': 'string',
        'feasible': 'boolean', 'gripper_pose': 'geometry_msgs/Pose', 'opening': 'double',
        'contacts': 'sequence<geometry_msgs/Pose>', 'edges': 'sequence<uint32>',
        'epsilon': 'double', 'mu': 'double', 'margins': 'sequence<double>',
        'intervals': 'sequence<geometry_msgs/Point>', 'robustness': 'double',
        'certified': 'boolean', 'gap': 'double', 'theta_arc': 'sequence<double, 2>',
        'center_shift': 'double', 'rho_con': 'double'}
    assert PlanGripperGrasp.Request.get_fields_and_field_types() == {
        'polygon': 'geometry_msgs/PolygonStamped', 'hand': 'string', 'mu': 'double',
        'finger_radius': 'double', 'min_opening': 'double', 'max_opening': 'double',
        'min_radius': 'double', 'max_radius': 'double', 'top_k': 'uint32',
        'time_limit': 'double', 'publish': 'boolean'}
    assert PlanGripperGrasp.Response.get_fields_and_field_types() == {
        'success': 'boolean', 'message': 'string', 'grasp': 'grasp3/GripperGrasp',
        'grasps': 'sequence<grasp3/GripperGrasp>', 'truncated': 'boolean',
        'timed_out': 'boolean'}


def test_ros2_interface_show_prints_the_gripper_service():
    ros2 = require_ros2_tools()
    out = subprocess.run([str(ros2), 'interface', 'show', 'grasp3/srv/PlanGripperGrasp'],
                         env=ros2_environment(), capture_output=True, text=True, timeout=HANG,
                         stdin=subprocess.DEVNULL)
    assert out.returncode == 0, out.stderr
    req, res = out.stdout.split('\n---\n')
    assert 'geometry_msgs/PolygonStamped polygon' in req and 'string hand' in req
    assert 'float64 max_opening' in req and 'uint32 top_k' in req
    assert 'bool truncated' in res and 'GripperGrasp[] grasps' in res
    assert 'float64 time_limit' in req and 'bool timed_out' in res
    assert 'uint8 HAND_THREE_JAW=1' in res and 'float64[<=2] theta_arc' in res
