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
The variant fields of plan_grasp, against the node running as its own process.

Keep-out polygons, finger radius, fixed centre, top k, all optimal, friction, bad values, and
``publish``. Each answer equals :func:`grasp3_core.plan` with the same options on the float32
points the message carries.
"""

import math

from geometry_msgs.msg import Point, Point32, Polygon
from grasp3.msg import Grasp
from grasp3.srv import PlanGrasp
from grasp3_core import DEFAULT_PART, plan, PlanOptions
from grasp3_ros.conversions import polygon_msg_from_points
from grasp3_ros.markers import KEEP_OUT_NAMESPACE
from grasp3_ros.qos import LATCHED_QOS
import numpy as np
import pytest
from ros_support import call, plan_client, spin_until
import shapely
from visualization_msgs.msg import Marker, MarkerArray

F32 = 1e-6          # float32 tolerance on a 0.1 m part (Point32 rounding is ~1e-8 m here)
FIELDS = ('mu', 'friction_quality', 'friction_lower_bound', 'friction_paper_bound',
          'torque_length')


def wire(points):
    """Round the points as Point32 does: float32, widened back to float64."""
    return np.asarray(points, dtype=np.float64).astype(np.float32).astype(np.float64)


def square(center, half):
    cx, cy = center
    return [[cx - half, cy - half], [cx + half, cy - half], [cx + half, cy + half],
            [cx - half, cy + half]]


def polygon_msg(points):
    return Polygon(points=[Point32(x=float(p[0]), y=float(p[1]),
                                   z=float(p[2]) if len(p) > 2 else 0.0) for p in points])


def request(points=DEFAULT_PART, frame_id='part', **fields):
    req = PlanGrasp.Request(polygon=polygon_msg_from_points(points, frame_id))
    if 'keep_out' in fields:
        fields['keep_out'] = [polygon_msg(k) for k in fields['keep_out']]
    if 'center' in fields:
        c = fields['center']
        fields['center'] = Point(x=float(c[0]), y=float(c[1]),
                                 z=float(c[2]) if len(c) > 2 else 0.0)
    for name, value in fields.items():
        setattr(req, name, value)
    return req


@pytest.fixture(scope='module')
def client(client_node, grasp3_node):
    return plan_client(client_node, grasp3_node)


def ask(node, client, **fields):
    return call(node, client, request(**fields))


def contacts_of(g):
    return np.array([[c.position.x, c.position.y, c.position.z] for c in g.contacts])


def assert_equals_core(g, core, friction=None):
    """Assert that a Grasp message equals a core GraspResult (flat polygon at z = 0)."""
    assert g.force_closure == core.feasible
    if not core.feasible:
        return
    assert list(g.edges) == list(core.edges)
    assert g.rho_con == pytest.approx(core.rho_con, abs=F32)
    assert g.tolerance == pytest.approx(core.tolerance, abs=F32)
    np.testing.assert_allclose(contacts_of(g)[:, :2], core.contacts, atol=F32)
    np.testing.assert_allclose([g.center.x, g.center.y], core.center, atol=F32)
    np.testing.assert_allclose(g.forces, core.forces, atol=F32)
    if friction is None:
        assert all(math.isnan(getattr(g, f)) for f in FIELDS)
    else:
        assert g.mu == friction.mu and g.torque_length == friction.torque_length
        assert g.friction_quality == pytest.approx(friction.quality, rel=1e-5)
        assert g.friction_lower_bound == pytest.approx(friction.lower_bound, rel=1e-5)
        assert g.friction_paper_bound == pytest.approx(friction.paper_bound, rel=1e-5)


def test_plain_request_has_no_list_and_nan_friction(client_node, client):
    response = ask(client_node, client)
    assert response.success, response.message
    assert list(response.grasps) == []
    assert_equals_core(response.grasp, plan(wire(DEFAULT_PART)).best)


def test_keep_out_over_the_first_contact_is_avoided(client_node, client):
    first = plan(DEFAULT_PART).best.contacts[0]
    keep = square(first, 0.008)
    response = ask(client_node, client, keep_out=[keep])
    assert response.success, response.message
    g = response.grasp
    core = plan(wire(DEFAULT_PART), PlanOptions(keep_out=[wire(keep)]))
    assert g.force_closure and core.best.feasible
    assert_equals_core(g, core.best)
    region = shapely.Polygon(keep)
    for c in contacts_of(g):
        assert not region.covers(shapely.Point(c[:2])), f'contact {c} inside the keep-out'
    assert not np.allclose(contacts_of(g)[0, :2], first, atol=1e-3)


def test_keep_out_in_a_tilted_plane_is_mapped_with_the_polygon(client_node, client):
    a = np.radians(25)
    R = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    offset = np.array([0.3, 0.1, 0.5])

    def lift(points):
        return np.c_[points, np.zeros(len(points))] @ R.T + offset

    keep = square(plan(DEFAULT_PART).best.contacts[0], 0.008)
    response = ask(client_node, client, points=lift(DEFAULT_PART), frame_id='tilted',
                   keep_out=[lift(keep)])
    assert response.success, response.message
    flat = plan(DEFAULT_PART, PlanOptions(keep_out=[keep])).best
    assert response.grasp.rho_con == pytest.approx(flat.rho_con, abs=F32)
    region = shapely.Polygon(keep)
    for c in contacts_of(response.grasp):
        local = R.T @ (c - offset)
        assert abs(local[2]) < 1e-6
        assert not region.covers(shapely.Point(local[:2]))


def test_finger_radius_keeps_contacts_off_the_edge_ends(client_node, client):
    R = 0.012
    response = ask(client_node, client, finger_radius=R)
    assert response.success, response.message
    g = response.grasp
    assert_equals_core(g, plan(wire(DEFAULT_PART), PlanOptions(finger_radius=R)).best)
    n = len(DEFAULT_PART)
    for c, e in zip(contacts_of(g)[:, :2], g.edges):
        a, b = DEFAULT_PART[e], DEFAULT_PART[(e + 1) % n]
        assert min(np.linalg.norm(c - a), np.linalg.norm(c - b)) >= R - F32


def test_use_center_at_the_optimal_centre_gives_the_optimum(client_node, client):
    best = plan(wire(DEFAULT_PART)).best
    response = ask(client_node, client, use_center=True, center=[*best.center, 0.0])
    assert response.success, response.message
    g = response.grasp
    assert g.force_closure
    assert g.rho_con == pytest.approx(best.rho_con, abs=F32)
    assert [g.center.x, g.center.y, g.center.z] == pytest.approx([*best.center, 0.0], abs=F32)
    core = plan(wire(DEFAULT_PART), PlanOptions(center=best.center)).best
    assert_equals_core(g, core)


def test_center_off_the_plane_is_projected(client_node, client):
    best = plan(wire(DEFAULT_PART)).best
    response = ask(client_node, client, use_center=True, center=[*best.center, 0.3])
    assert response.success, response.message
    assert response.grasp.center.z == pytest.approx(0.0, abs=1e-12)
    assert response.grasp.rho_con == pytest.approx(best.rho_con, abs=F32)


def test_top_k_lists_three_grasps_best_first(client_node, client):
    response = ask(client_node, client, top_k=3)
    assert response.success, response.message
    grasps = list(response.grasps)
    assert len(grasps) == 3
    rhos = [g.rho_con for g in grasps]
    assert rhos == sorted(rhos, reverse=True)
    assert list(grasps[0].edges) == list(response.grasp.edges)
    np.testing.assert_allclose(contacts_of(grasps[0]), contacts_of(response.grasp), atol=1e-12)
    assert grasps[0].rho_con == response.grasp.rho_con
    assert all(g.header.frame_id == 'part' for g in grasps)
    core = plan(wire(DEFAULT_PART), PlanOptions(top=3))
    for g, c in zip(grasps, core.grasps):
        assert_equals_core(g, c)
    assert '3 grasps listed' in response.message


def test_all_optimal_on_a_regular_hexagon_gives_its_two_grasps(client_node, client):
    t = np.linspace(0, 2 * np.pi, 6, endpoint=False)
    hexagon = 0.05 * np.c_[np.cos(t), np.sin(t)]
    response = ask(client_node, client, points=hexagon, all_optimal=True)
    assert response.success, response.message
    grasps = list(response.grasps)
    assert sorted(tuple(g.edges) for g in grasps) == [(0, 2, 4), (1, 3, 5)]
    assert all(g.rho_con == pytest.approx(0.5, abs=F32) for g in grasps)
    assert list(grasps[0].edges) == list(response.grasp.edges)


def test_eps_band_lists_at_least_the_optimal_ones(client_node, client):
    exact = ask(client_node, client, all_optimal=True)
    band = ask(client_node, client, all_optimal=True, eps=0.05)
    assert exact.success and band.success, band.message
    core = plan(wire(DEFAULT_PART), PlanOptions(all_optimal=True, eps=0.05))
    assert len(band.grasps) == len(core.grasps) >= len(exact.grasps) >= 1
    rho = band.grasp.rho_con
    assert all(g.rho_con >= rho - 0.05 - 1e-9 for g in band.grasps)


def test_mu_fills_the_friction_fields(client_node, client):
    response = ask(client_node, client, mu=0.3, top_k=2)
    assert response.success, response.message
    g = response.grasp
    assert g.mu == pytest.approx(0.3) and g.torque_length == 1.0
    assert g.friction_quality >= g.friction_lower_bound > 0
    assert math.isfinite(g.friction_paper_bound)
    core = plan(wire(DEFAULT_PART), PlanOptions(mu=0.3, top=2))
    assert_equals_core(g, core.best, core.friction[0])
    for m, c, f in zip(response.grasps, core.grasps, core.friction[1:]):
        assert_equals_core(m, c, f)
        assert m.friction_quality >= m.friction_lower_bound > 0


def test_torque_length_is_passed_on(client_node, client):
    g = ask(client_node, client, mu=0.3, torque_length=0.05).grasp
    core = plan(wire(DEFAULT_PART), PlanOptions(mu=0.3, torque_length=0.05))
    assert_equals_core(g, core.best, core.friction[0])


def test_friction_without_a_grasp_is_nan(client_node, client):
    response = ask(client_node, client, points=[[0, 0], [0.2, 0], [0.2, 0.1], [0, 0.1]], mu=0.3)
    assert response.success and not response.grasp.force_closure
    assert all(math.isnan(getattr(response.grasp, f)) for f in FIELDS)


def test_keep_out_everywhere_is_success_without_a_grasp(client_node, client):
    response = ask(client_node, client, keep_out=[square((0.06, 0.055), 0.2)])
    assert response.success, response.message
    assert not response.grasp.force_closure
    assert 'keep-out' in response.message


BAD = {
    'negative finger radius': ({'finger_radius': -1.0},
                               'finger radius must be a finite number >= 0, got -1'),
    'NaN finger radius': ({'finger_radius': float('nan')}, 'finger radius must be a finite'),
    'NaN mu': ({'mu': float('nan')}, 'mu must be finite and > 0, got nan'),
    'negative mu': ({'mu': -0.2}, 'mu must be finite and > 0'),
    'negative eps': ({'all_optimal': True, 'eps': -0.1}, 'eps must be a finite number >= 0'),
    'negative torque length': ({'mu': 0.3, 'torque_length': -1.0},
                               'torque_length must be finite and > 0'),
    'keep-out bowtie': ({'keep_out': [[[0, 0], [0.01, 0.01], [0.01, 0], [0, 0.01]]]},
                        'keep-out polygon 0: edges 0 and 2 cross'),
    'keep-out with two points': ({'keep_out': [square((0, 0), 0.01), [[0, 0], [0.01, 0]]]},
                                 'keep-out polygon 1: a polygon needs at least 3 vertices'),
    'keep-out point off the plane': (
        {'keep_out': [[[0, 0, 0], [0.01, 0, 0], [0.01, 0.01, 0.05], [0, 0.01, 0]]]},
        "keep-out polygon 0: point 2 is 0.05 m from the polygon's plane"),
    'keep-out NaN point': ({'keep_out': [[[0, 0], [0.01, float('nan')], [0, 0.01]]]},
                           'keep-out polygon 0: point 1 has a non-finite coordinate'),
    'NaN centre': ({'use_center': True, 'center': [float('nan'), 0.0]},
                   'centre has a non-finite coordinate'),
}


@pytest.mark.parametrize('fields, message', BAD.values(), ids=BAD.keys())
def test_bad_values_are_answered_and_the_node_goes_on(
        client_node, client, grasp3_node, fields, message):
    response = ask(client_node, client, **fields)
    assert not response.success
    assert message in response.message
    assert grasp3_node.alive()
    good = ask(client_node, client, top_k=2)
    assert good.success and good.grasp.force_closure and len(good.grasps) == 2


def test_publish_sends_grasp_and_markers_with_keep_out(client_node, client,
                                                       grasp3_node):
    grasps, arrays = [], []
    subs = [client_node.create_subscription(Grasp, grasp3_node.name('grasp'), grasps.append,
                                            LATCHED_QOS),
            client_node.create_subscription(MarkerArray, grasp3_node.name('grasp_markers'),
                                            arrays.append, LATCHED_QOS)]
    try:
        # Without publish, nothing is published (this module never publishes on `polygon`):
        # the 'shown' results, published in order after the 'quiet' request, come alone.
        ask(client_node, client, frame_id='quiet', keep_out=[square((0.1, 0.03), 0.005)])
        keep = [square((0.1025, 0.03), 0.008), square((0.03, 0.05), 0.004)]
        response = ask(client_node, client, frame_id='shown', keep_out=keep, mu=0.3,
                       publish=True)
        assert response.success, response.message
        assert spin_until(client_node, lambda: grasps and arrays, timeout=10)
        assert [g.header.frame_id for g in grasps] == ['shown']
        assert [a.markers[0].header.frame_id for a in arrays] == ['shown']
        assert grasps[-1].header.frame_id == 'shown'
        assert list(grasps[-1].edges) == list(response.grasp.edges)
        assert grasps[-1].mu == pytest.approx(0.3)
        markers = arrays[-1].markers
        assert markers[0].action == Marker.DELETEALL
        outlines = [m for m in markers if m.ns == KEEP_OUT_NAMESPACE]
        assert [m.id for m in outlines] == [0, 1]
        assert all(m.type == Marker.LINE_STRIP and m.color.a == 1.0 and m.color.r == 1.0
                   and m.header.frame_id == 'shown' for m in outlines)
        for m, k in zip(outlines, keep):
            pts = np.array([[p.x, p.y] for p in m.points])
            np.testing.assert_allclose(pts, wire([*k, k[0]]), atol=1e-9)
        assert len([m for m in markers if m.ns == 'contacts']) == 3
    finally:
        for s in subs:
            client_node.destroy_subscription(s)
