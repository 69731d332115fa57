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

"""The plan_fixture service, against the node running as its own process: equals the core."""

import math

from grasp3_core import FixtureOptions, plan_fixture
import numpy as np
import pytest
from ros_support import call, published_markers, set_parameter

RECT = [[0.2, 0.1], [0.3, 0.1], [0.3, 0.15], [0.2, 0.15]]
TINY = [[0, 0], [0.006, 0], [0.002, 0.005]]


@pytest.fixture(scope='module')
def client(client_node, grasp3_node):
    from grasp3.srv import PlanFixture
    return client_node.create_client(PlanFixture, grasp3_node.name('plan_fixture'))


def _request(points, frame_id='plate', **kw):
    from grasp3.srv import PlanFixture
    from grasp3_ros.conversions import polygon_msg_from_points
    return PlanFixture.Request(polygon=polygon_msg_from_points(points, frame_id), **kw)


def test_fixture_service_equals_the_core(client_node, client):
    response = call(client_node, client, _request(RECT, plate_width=6, plate_height=3,
                                                  top_k=3))
    assert response.success, response.message
    core = plan_fixture(np.asarray(RECT, np.float32).astype(float),
                        FixtureOptions(plate=(6, 3), top=3))
    assert response.count == core.count and response.complete
    assert len(response.poses) == len(response.epsilons) == 3
    assert len(response.locator_i) == 9 and len(response.contacts) == 12
    np.testing.assert_allclose(response.epsilons, [f.epsilon for f in core.fixtures],
                               atol=1e-9)
    f = core.fixtures[0]
    p = response.poses[0]
    np.testing.assert_allclose([p.x, p.y, p.theta], f.pose, atol=1e-6)
    assert list(response.locator_i[:3]) == f.locator_holes[:, 0].tolist()
    assert response.clamp_directions[0] == f.direction_name
    # the pose maps the request's own (x, y) onto the plate: the contacts come out right
    c = np.cos(p.theta), np.sin(p.theta)
    placed = np.asarray(RECT) @ np.array([[c[0], -c[1]], [c[1], c[0]]]).T + [p.x, p.y]
    np.testing.assert_allclose(placed, f.vertices, atol=1e-6)


def test_fixture_service_no_fixture_and_bad_requests(client_node, client):
    response = call(client_node, client, _request(TINY, plate_width=5, plate_height=5))
    assert response.success and response.count == 0 and response.complete
    assert response.message.startswith('no fixture') and not response.poses
    response = call(client_node, client, _request(RECT, pin_radius=0.02))
    assert not response.success and 'half the pitch' in response.message
    for blank in ('', '  '):
        response = call(client_node, client, _request(RECT, frame_id=blank))
        assert not response.success, blank
        assert response.message.startswith('polygon header.frame_id is empty')
    response = call(client_node, client, _request([[0, 0], [1, 0]]))
    assert not response.success and response.message


def test_zero_fields_take_the_fixture_parameters(client_node, client, grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'fixture_plate', [6, 3]).successful
    try:
        response = call(client_node, client, _request(RECT))
    finally:
        assert set_parameter(client_node, grasp3_node, 'fixture_plate', [20, 20]).successful
    core = plan_fixture(np.asarray(RECT, np.float32).astype(float),
                        FixtureOptions(plate=(6, 3)))
    assert response.success and response.count == core.count, response.message


def test_publish_sends_the_fixture_markers(client_node, client, grasp3_node):
    response, markers = published_markers(
        client_node, grasp3_node.name('grasp_markers'),
        lambda: call(client_node, client, _request(RECT, plate_width=6, plate_height=3,
                                                   publish=True)),
        'fixture_pins')
    assert response.success, response.message
    assert [m.ns for m in markers] == ['', 'fixture_holes'] + ['fixture_pins'] * 3 + [
        'fixture_clamp'] * 2 + ['fixture_part'] + ['fixture_normals'] * 4 + ['text']
    assert all(m.header.frame_id == 'plate' for m in markers) and len(markers[1].points) == 18
    for arrow, c in zip(markers[-5:-1], response.contacts):
        assert (arrow.points[1].x, arrow.points[1].y) == pytest.approx((c.x, c.y), abs=1e-9)


def test_a_tiny_time_limit_answers_uncertified_with_its_gap(client_node, client):
    full = plan_fixture(np.asarray(RECT, np.float32).astype(float), FixtureOptions(plate=(6, 3)))
    cut = call(client_node, client, _request(RECT, plate_width=6, plate_height=3,
                                             time_limit=1e-6))
    assert cut.success, cut.message
    assert not cut.certified and not cut.complete and cut.timed_out
    assert 0.0 < cut.gap < math.inf and 'time limit' in cut.message
    best = cut.epsilons[0] if cut.count else 0.0
    assert best <= full.best.epsilon + 1e-9 <= best + cut.gap + 2e-9
    normal = call(client_node, client, _request(RECT, plate_width=6, plate_height=3))
    assert normal.success and normal.certified and normal.complete and normal.gap == 0.0
    assert not normal.timed_out and normal.count == full.count
