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
The plan_grasp service, against the node running as its own process.

Results equal the core's, bad requests are answered (never fatal), 3-D polygons in a tilted
plane are planned in that plane.
"""

from grasp3_core import DEFAULT_PART, solve
from matplotlib.path import Path
import numpy as np
import pytest
from ros_support import matrix_of_quaternion, plan, plan_client

#: A square with a bowtie's vertex order: edges 0 and 2 cross.
BOWTIE = [[0, 0], [1, 1], [1, 0], [0, 1]]


@pytest.fixture(scope='module')
def client(client_node, grasp3_node):
    return plan_client(client_node, grasp3_node)


def test_empty_request_before_any_polygon_is_refused(client_node, client):
    # First in the module: this node has not received anything on its topic.
    response = plan(client_node, client, [])
    assert not response.success
    assert 'no polygon received yet' in response.message


def test_default_part_equals_the_core(client_node, client):
    response = plan(client_node, client, DEFAULT_PART, frame_id='part')
    assert response.success, response.message
    g = response.grasp
    # Point32 is float32 on the wire: the core's answer for exactly those points, equal up to
    # float64 rounding (the node solves them about a local origin).
    core = solve(DEFAULT_PART.astype(np.float32).astype(np.float64))
    eps = 1e-12
    assert g.header.frame_id == 'part'
    assert g.force_closure and core.feasible
    assert list(g.edges) == list(core.edges)
    assert g.rho_con == pytest.approx(core.rho_con, abs=eps)
    assert g.rho_max == pytest.approx(core.rho_max, abs=eps)
    assert g.alpha_max == pytest.approx(core.alpha_max, abs=eps)
    assert g.tolerance == pytest.approx(core.tolerance, abs=eps)
    np.testing.assert_allclose(g.forces, core.forces, atol=eps)
    assert [g.center.x, g.center.y, g.center.z] == pytest.approx([*core.center, 0.0], abs=eps)
    assert len(g.contacts) == 3
    for pose, contact, normal in zip(g.contacts, core.contacts, core.normals):
        p = pose.position
        assert [p.x, p.y, p.z] == pytest.approx([*contact, 0.0], abs=eps)
        R = matrix_of_quaternion(pose.orientation)
        np.testing.assert_allclose(R[:, 0], [*normal, 0.0], atol=eps)   # x: inward normal
        np.testing.assert_allclose(R[:, 2], [0.0, 0.0, 1.0], atol=eps)  # z: plane normal


def test_default_part_is_the_known_optimum(client_node, client):
    # rho_con = cos(67.5°): normals 135°, 90° and 135° apart on the bracket's edges 2, 4, 9.
    g = plan(client_node, client, DEFAULT_PART).grasp
    assert g.rho_con == pytest.approx(np.cos(np.radians(67.5)), abs=1e-9)
    assert sum(g.forces) == pytest.approx(1.0)


def test_polygon_without_force_closure_is_success_with_no_grasp(client_node, client):
    response = plan(client_node, client, [[0, 0], [2, 0], [2, 1], [0, 1]])
    assert response.success, response.message
    assert not response.grasp.force_closure
    assert list(response.grasp.contacts) == [] and list(response.grasp.edges) == []
    assert 'no force-closure' in response.message


BAD_REQUESTS = {
    'two points': ([[0, 0], [1, 0]], 'at least 3 vertices'),
    'bowtie': (BOWTIE, 'edges 0 and 2 cross'),
    'NaN': ([[0, 0], [1, 0], [float('nan'), 1]], 'point 2 has a non-finite coordinate'),
    'repeated vertex': ([[0, 0], [1, 0], [1, 0], [0, 1]], 'coincide'),
    'zero area': ([[0, 0], [1, 0], [2, 0]], 'zero area'),
    'more than max_vertices': (
        np.c_[np.cos(np.linspace(0, 2 * np.pi, 1001, endpoint=False)),
              np.sin(np.linspace(0, 2 * np.pi, 1001, endpoint=False))],
        'more than the limit of 1000'),
    'non-planar': ([[0, 0, 0], [1, 0, 0], [1, 1, 0.05], [0, 1, 0]],
                   'points are not planar: point'),
}


@pytest.mark.parametrize('frame_id, message', [
    ('', 'polygon header.frame_id is empty: '),
    (' \t', 'polygon header.frame_id is empty (only white space): '),
])
def test_an_empty_or_blank_frame_id_is_refused(client_node, client, frame_id, message):
    response = plan(client_node, client, DEFAULT_PART, frame_id=frame_id)
    assert not response.success and response.message.startswith(message), response.message


@pytest.mark.parametrize('points, message', BAD_REQUESTS.values(), ids=BAD_REQUESTS.keys())
def test_bad_request_is_answered_and_the_node_goes_on(
        client_node, client, grasp3_node, points, message):
    response = plan(client_node, client, points)
    assert not response.success
    assert message in response.message
    assert grasp3_node.alive()
    good = plan(client_node, client, DEFAULT_PART)
    assert good.success and good.grasp.force_closure


def test_tilted_plane_contacts_lie_on_the_plane(client_node, client):
    # The default part rotated 30° about x then 20° about z, and moved away from the origin.
    a, b = np.radians(30), np.radians(20)
    Rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    Rz = np.array([[np.cos(b), -np.sin(b), 0], [np.sin(b), np.cos(b), 0], [0, 0, 1]])
    R = Rz @ Rx
    offset = np.array([0.4, -0.2, 0.8])
    points3 = np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))] @ R.T + offset
    response = plan(client_node, client, points3, frame_id='table')
    assert response.success, response.message
    g = response.grasp
    normal = R[:, 2]
    assert g.header.frame_id == 'table'
    # The optimum value is the flat part's (an isometry); the bracket has several optimal
    # triples, so float32 rounding may pick another one: check each contact on its own edge.
    assert g.rho_con == pytest.approx(solve(DEFAULT_PART).rho_con, abs=1e-6)
    n = len(DEFAULT_PART)
    for pose, edge in zip(g.contacts, g.edges):
        p = np.array([pose.position.x, pose.position.y, pose.position.z])
        assert abs(np.dot(p - offset, normal)) < 1e-6                   # on the tilted plane
        a, b = points3[edge], points3[(edge + 1) % n]
        t = np.dot(p - a, b - a) / np.dot(b - a, b - a)
        assert 0 < t < 1 and np.linalg.norm(a + t * (b - a) - p) < 1e-6  # inside its edge
        axes = matrix_of_quaternion(pose.orientation)
        assert abs(abs(np.dot(axes[:, 2], normal)) - 1) < 1e-9          # z: the plane normal
        assert abs(np.dot(axes[:, 0], b - a)) < 1e-6                    # x: normal to the edge,
        inward = R.T @ (p + 1e-4 * axes[:, 0] - offset)                  # pointing inside
        assert Path(DEFAULT_PART).contains_point(inward[:2])
    c = np.array([g.center.x, g.center.y, g.center.z])
    assert abs(np.dot(c - offset, normal)) < 1e-6


def test_flat_polygon_above_the_xy_plane_keeps_its_z(client_node, client):
    points3 = np.c_[DEFAULT_PART, np.full(len(DEFAULT_PART), 0.75)]
    g = plan(client_node, client, points3).grasp
    assert g.force_closure
    assert all(pose.position.z == pytest.approx(0.75, abs=1e-12) for pose in g.contacts)
    assert g.center.z == pytest.approx(0.75, abs=1e-12)
