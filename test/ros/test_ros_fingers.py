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
The plan_fingers service, against the node running as its own process.

Results equal the core's plan_fingers on the same (float32) points, contact poses point x
along the push direction and z along the plane normal, a tilted plane is planned in that
plane, and bad requests, long plans (an anytime answer) and infeasible candidates are
answered, never fatal.
"""

import math

from geometry_msgs.msg import Point, Point32, Polygon
from grasp3_core import FingerOptions, plan_fingers
import numpy as np
import pytest
from ros_support import (call, matrix_of_quaternion, NodeProcess, published_markers,
                         set_parameter, spin_until)

L_SHAPE = np.array([[0, 0], [0.2, 0], [0.2, 0.1], [0.1, 0.1], [0.1, 0.2], [0, 0.2]])


@pytest.fixture(scope='module')
def client(client_node, grasp3_node):
    from grasp3.srv import PlanFingers
    return client_node.create_client(PlanFingers, grasp3_node.name('plan_fingers'))


def _request(points, frame_id='part', **fields):
    from grasp3.srv import PlanFingers
    from grasp3_ros.conversions import polygon_msg_from_points
    return PlanFingers.Request(polygon=polygon_msg_from_points(points, frame_id), **fields)


def _f32(V):
    return np.asarray(V, dtype=np.float32).astype(np.float64)


def test_generated_candidates_equal_the_core(client_node, client):
    r = call(client_node, client, _request(L_SHAPE, m=5, spacing=0.025, top_k=3))
    assert r.success and r.form_closure, r.message
    core = plan_fingers(_f32(L_SHAPE), FingerOptions(m=5, spacing=0.025, top=3))
    assert r.epsilon == pytest.approx(core.best.epsilon, abs=1e-9)
    assert list(r.edges) == list(core.best.edges)
    assert list(r.candidates) == list(core.best.candidates)
    assert r.certified and r.n_candidates == core.n_candidates
    assert np.all(np.asarray(r.forces) >= 0) and len(r.forces) == 5
    assert list(r.listed_epsilon) == pytest.approx([g.epsilon for g in core.grasps], abs=1e-9)
    assert len(r.listed_candidates) == 15 and not r.truncated
    for pose, p, n in zip(r.contacts, core.best.contacts, core.best.normals):
        assert [pose.position.x, pose.position.y, pose.position.z] == pytest.approx(
            [*p, 0.0], abs=1e-9)
        R = matrix_of_quaternion(pose.orientation)
        np.testing.assert_allclose(R[:, 0], [*n, 0.0], atol=1e-9)       # x: push direction
        np.testing.assert_allclose(R[:, 2], [0.0, 0.0, 1.0], atol=1e-9)  # z: plane normal


def test_explicit_candidates_are_snapped_and_planned(client_node, client):
    pts = [(0, (0.03, 0)), (0, (0.17, 0)), (1, (0.2, 0.05)), (2, (0.15, 0.1)),
           (3, (0.1, 0.15)), (4, (0.05, 0.2)), (5, (0, 0.1)), (5, (0, 0.02))]
    req = _request(L_SHAPE, m=4, candidate_edges=[e for e, _ in pts],
                   candidate_points=[Point(x=x, y=y, z=0.0) for _, (x, y) in pts])
    r = call(client_node, client, req)
    assert r.success and r.form_closure, r.message
    core = plan_fingers(L_SHAPE, FingerOptions(m=4, candidates=pts))
    assert r.epsilon == pytest.approx(core.best.epsilon, abs=1e-6)
    assert list(r.candidates) == list(core.best.candidates)


def test_a_tilted_plane_is_planned_in_that_plane(client_node, client):
    a = 0.6
    R = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    V3 = np.column_stack((L_SHAPE, np.zeros(len(L_SHAPE)))) @ R.T + [1.0, 2.0, 3.0]
    r = call(client_node, client, _request(V3, m=4, spacing=0.05))
    flat = plan_fingers(L_SHAPE, FingerOptions(m=4, spacing=0.05))
    assert r.success and r.epsilon == pytest.approx(flat.best.epsilon, abs=1e-6)
    for pose in r.contacts:
        Rq = matrix_of_quaternion(pose.orientation)
        assert abs(abs(Rq[:, 2] @ R[:, 2]) - 1) < 1e-6                # z: the tilted normal
        p = np.array([pose.position.x, pose.position.y, pose.position.z])
        assert abs((p - [1.0, 2.0, 3.0]) @ R[:, 2]) < 1e-5             # on the plane


def test_candidates_without_form_closure_succeed_with_form_closure_false(client_node, client):
    pts = [(0, (x, 0.0)) for x in (0.03, 0.08, 0.13, 0.18)] + [(1, (0.2, 0.05))]
    req = _request(L_SHAPE, m=4, candidate_edges=[e for e, _ in pts],
                   candidate_points=[Point(x=x, y=y) for _, (x, y) in pts])
    r = call(client_node, client, req)
    assert r.success and not r.form_closure and len(r.contacts) == 0
    assert 'no 4 of the 5 candidates' in r.message


@pytest.mark.parametrize('fields, message', [
    ({'m': 3, 'spacing': 0.05}, 'm must be 4, 5 or 6'),
    ({'m': 4}, 'exactly one of spacing'),
    ({'spacing': -1.0}, 'spacing must be'),
    ({'spacing': 1e-9}, 'more than max_candidates'),
    ({'spacing': 0.05, 'finger_radius': float('nan')}, 'finger_radius'),
    ({'candidate_points': [Point(x=0.1, y=0.0)], 'candidate_edges': [0, 1]},
     '1 candidate_points but 2 candidate_edges'),
    ({'candidate_points': [Point(x=0.1, y=0.05)], 'candidate_edges': [0]}, 'is not on edge 0'),
    ({'candidate_points': [Point(x=0.1, y=0.0)], 'candidate_edges': [7]}, 'does not exist'),
    ({'spacing': 0.05, 'keep_out': [Polygon(points=[Point32(x=0.0, y=0.0, z=1.0)])]},
     'keep-out polygon 0'),
])
def test_bad_requests_are_answered_not_fatal(client_node, client, fields, message):
    r = call(client_node, client, _request(L_SHAPE, **fields))
    assert not r.success and message in r.message
    assert '\n' not in r.message and 'np.' not in r.message


@pytest.mark.parametrize('frame_id', ['', ' \t'])
def test_empty_or_blank_frame_is_refused(client_node, client, frame_id):
    r = call(client_node, client, _request(L_SHAPE, frame_id=frame_id, spacing=0.05))
    assert not r.success and 'polygon header.frame_id is empty' in r.message


def test_zero_fields_take_the_fingers_parameters(client_node, client, grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'fingers_m', 5).successful
    assert set_parameter(client_node, grasp3_node, 'fingers_spacing', 0.025).successful
    try:
        r = call(client_node, client, _request(L_SHAPE))
    finally:
        assert set_parameter(client_node, grasp3_node, 'fingers_m', 4).successful
        assert set_parameter(client_node, grasp3_node, 'fingers_spacing', 0.0).successful
    core = plan_fingers(_f32(L_SHAPE), FingerOptions(m=5, spacing=0.025))
    assert r.success and len(r.contacts) == 5, r.message
    assert r.epsilon == pytest.approx(core.best.epsilon, abs=1e-9)


def test_publish_sends_the_finger_markers(client_node, client, grasp3_node):
    r, markers = published_markers(
        client_node, grasp3_node.name('grasp_markers'),
        lambda: call(client_node, client, _request(L_SHAPE, m=4, spacing=0.05, publish=True)),
        'finger_contacts')
    assert r.success, r.message
    assert [m.ns for m in markers] == ['', 'polygon', 'finger_candidates'] + [
        'finger_contacts'] * 4 + ['text']
    assert all(m.header.frame_id == 'part' for m in markers)
    assert len(markers[2].points) == r.n_candidates
    for arrow, pose in zip(markers[3:7], r.contacts):
        tip = arrow.points[1]
        assert (tip.x, tip.y) == pytest.approx((pose.position.x, pose.position.y), abs=1e-12)


def _assert_bounds(r, full):
    """Check an anytime answer: uncertified, stopped by its time limit, its gap a true bound."""
    assert r.success, r.message
    assert not r.certified and r.timed_out and 0.0 < r.gap < math.inf
    assert 'not certified' in r.message and 'time limit' in r.message
    best = r.epsilon if r.form_closure else 0.0
    assert best <= full.best.epsilon + 1e-9 <= best + r.gap + 2e-9


def test_a_tiny_time_limit_answers_uncertified_with_its_gap(client_node, client):
    full = plan_fingers(_f32(L_SHAPE), FingerOptions(m=4, spacing=0.05))
    _assert_bounds(call(client_node, client, _request(L_SHAPE, m=4, spacing=0.05,
                                                      time_limit=1e-6)), full)
    normal = call(client_node, client, _request(L_SHAPE, m=4, spacing=0.05))
    assert normal.success and normal.certified and normal.gap == 0.0 and not normal.timed_out
    assert normal.epsilon == pytest.approx(full.best.epsilon, abs=1e-9)
    bad = call(client_node, client, _request(L_SHAPE, m=4, spacing=0.05, time_limit=-1.0))
    assert not bad.success and bad.message.startswith('time_limit must be')


def test_a_long_plan_is_an_anytime_answer_and_the_node_goes_on(client_node, client,
                                                               grasp3_node):
    """plan_timeout 1 s: m = 6 on 400 candidates stops at 0.5 s with its best so far."""
    assert set_parameter(client_node, grasp3_node, 'plan_timeout', 1.0).successful
    try:
        r = call(client_node, client, _request(L_SHAPE, m=6, spacing=0.002))
    finally:
        assert set_parameter(client_node, grasp3_node, 'plan_timeout', 10.0).successful
    assert r.success and not r.certified and r.timed_out and r.gap > 0, r.message
    r = call(client_node, client, _request(L_SHAPE, m=4, spacing=0.05))
    assert r.success and r.form_closure and r.certified


def test_listing_is_cut_at_max_grasps(client_node, client, grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'max_grasps', 2).successful
    try:
        r = call(client_node, client, _request(L_SHAPE, m=4, spacing=0.05, top_k=5))
    finally:
        assert set_parameter(client_node, grasp3_node, 'max_grasps', 1000).successful
    assert r.success and r.truncated and len(r.listed_epsilon) == 2 and 'truncated' in r.message


@pytest.mark.slow       # a node of its own: plan_fingers now counts in flight as plan_grasp does
def test_a_signal_mid_plan_answers_node_shutting_down(client_node):
    from grasp3.srv import PlanFingers
    import signal
    node = NodeProcess()
    try:
        client = client_node.create_client(PlanFingers, node.name('plan_fingers'))
        assert client.wait_for_service(timeout_sec=60)
        future = client.call_async(_request(L_SHAPE, m=6, spacing=0.002))
        assert node.wait_busy(0.1)
        node.process.send_signal(signal.SIGINT)
        assert spin_until(client_node, future.done, timeout=60)
    finally:
        status = node.stop()
    r = future.result()
    assert not r.success and r.message == 'node shutting down'
    assert status == 0 and 'Traceback' not in node.stderr, node.stderr
