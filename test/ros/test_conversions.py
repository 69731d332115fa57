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

"""grasp3_ros.conversions: message ↔ float64 arrays, the polygon's plane, poses (no node)."""

from geometry_msgs.msg import Point, Point32, Polygon
from grasp3_core import (DEFAULT_PART, InvalidCenterError, InvalidKeepOutError,
                         NonFiniteCoordinateError, NonPlanarError, plan, PlanOptions, solve)
from grasp3_ros.conversions import (grasp_in_space, grasp_to_msg, keep_out_in_plane,
                                    plan_options_from_request, plane_of_points, point_in_plane,
                                    points_from_msg, points_in_plane, polygon_msg_from_points,
                                    pose_from_contact, quaternion_from_matrix)
import numpy as np
import pytest
from ros_support import matrix_of_quaternion
from std_msgs.msg import Header


def rotation(seed):
    """Draw a random proper rotation matrix."""
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def test_points_become_float64_and_2d_points_get_z_zero():
    msg = polygon_msg_from_points([[0.1, 0.2], [0.3, 0.4], [0.5, 0.7]], 'f')
    P = points_from_msg(msg)
    assert P.dtype == np.float64 and P.shape == (3, 3)
    assert P[:, 2].tolist() == [0.0, 0.0, 0.0]
    assert msg.header.frame_id == 'f'


def test_empty_polygon_gives_no_points():
    assert points_from_msg(polygon_msg_from_points([])).shape == (0, 3)


def test_flat_polygon_uses_the_frame_axes_and_keeps_z():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.full(len(DEFAULT_PART), -2.5)], 1e-9)
    assert pp.axes.tolist() == np.eye(3).tolist()
    assert pp.deviation == 0.0
    np.testing.assert_allclose(pp.xy + pp.origin[:2], DEFAULT_PART, atol=1e-15)
    np.testing.assert_allclose(pp.to_space(pp.xy)[:, 2], -2.5)


@pytest.mark.parametrize('seed', range(5))
def test_tilted_plane_is_an_isometry_onto_the_plane(seed):
    R = rotation(seed)
    P = np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))] @ R.T + [1.0, -2.0, 3.0]
    pp = plane_of_points(P, 1e-9)
    assert abs(abs(np.dot(pp.normal, R[:, 2])) - 1) < 1e-12
    assert pp.normal[2] >= 0                                   # normal towards +z
    np.testing.assert_allclose(pp.axes @ pp.axes.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(pp.axes) == pytest.approx(1.0)        # right-handed u, v, n
    np.testing.assert_allclose(pp.to_space(pp.xy), P, atol=1e-12)
    # Distances are kept, so the optimum is the flat part's.
    d2 = np.linalg.norm(pp.xy[:, None] - pp.xy[None], axis=2)
    d0 = np.linalg.norm(DEFAULT_PART[:, None] - DEFAULT_PART[None], axis=2)
    np.testing.assert_allclose(d2, d0, atol=1e-12)


def test_vertical_plane_is_handled():
    P = np.c_[DEFAULT_PART[:, 0], np.zeros(len(DEFAULT_PART)), DEFAULT_PART[:, 1]]   # xz-plane
    pp = plane_of_points(P, 1e-9)
    assert abs(pp.normal[1]) == pytest.approx(1.0)
    res = solve(pp.xy)
    assert res.rho_con == pytest.approx(solve(DEFAULT_PART).rho_con, abs=1e-12)


def test_non_planar_points_name_the_farthest_point_and_its_distance():
    P = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 1.5, 0.3]], float)
    with pytest.raises(NonPlanarError, match=r'point 4 is 0\.\d+ m from the fitted plane'):
        plane_of_points(P, 1e-3)


def test_planarity_within_tolerance_is_accepted():
    P = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 2e-4], [0, 1, 0]], float)
    assert plane_of_points(P, 1e-3).deviation == pytest.approx(5e-5, rel=1e-3)


def test_non_finite_point_is_named():
    with pytest.raises(NonFiniteCoordinateError, match=r'point 1 has a non-finite coordinate'):
        plane_of_points([[0, 0, 0], [1, np.inf, 0], [0, 1, 0]], 1e-3)


@pytest.mark.parametrize('seed', range(20))
def test_quaternion_from_matrix_round_trips(seed):
    R = rotation(seed)
    q = quaternion_from_matrix(R)
    assert np.linalg.norm(q) == pytest.approx(1.0) and q[3] >= 0
    np.testing.assert_allclose(matrix_of_quaternion(q), R, atol=1e-12)


@pytest.mark.parametrize('angle', [0, 90, 180, 270, 45, -135])
def test_contact_pose_x_is_the_normal_and_z_the_plane_normal(angle):
    a = np.radians(angle)
    pose = pose_from_contact([1, 2, 3], [np.cos(a), np.sin(a), 0], [0, 0, 1])
    q = pose.orientation
    M = matrix_of_quaternion([q.x, q.y, q.z, q.w])
    np.testing.assert_allclose(M[:, 0], [np.cos(a), np.sin(a), 0], atol=1e-12)
    np.testing.assert_allclose(M[:, 2], [0, 0, 1], atol=1e-12)
    assert (pose.position.x, pose.position.y, pose.position.z) == (1.0, 2.0, 3.0)


def test_grasp_msg_carries_the_result_in_the_input_frame():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    res = solve(pp.xy)
    header = Header(frame_id='part')
    msg = grasp_to_msg(grasp_in_space(res, pp), header)
    core = solve(DEFAULT_PART)
    assert msg.header.frame_id == 'part' and msg.force_closure
    assert list(msg.edges) == list(core.edges)
    positions = [[c.position.x, c.position.y] for c in msg.contacts]
    np.testing.assert_allclose(positions, core.contacts, atol=1e-12)
    np.testing.assert_allclose(msg.forces, core.forces, atol=1e-12)
    assert (msg.center.x, msg.center.y) == pytest.approx(tuple(core.center), abs=1e-12)
    assert msg.rho_con == core.rho_con and msg.tolerance == pytest.approx(core.tolerance)


def test_no_force_closure_gives_empty_lists():
    pp = plane_of_points([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], 1e-9)
    msg = grasp_to_msg(grasp_in_space(solve(pp.xy), pp), Header(frame_id='r'))
    assert not msg.force_closure
    assert list(msg.contacts) == [] and list(msg.edges) == [] and list(msg.forces) == []
    assert msg.alpha_max == pytest.approx(np.pi) and msg.rho_con == 0.0


def test_far_from_the_origin_the_local_origin_keeps_float64_precision():
    # 1e6 m away in float64 (no float32 on this path): the same grasp as at the origin.
    offset = np.array([1e6, -1e6, 0.0])
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))] + offset, 1e-9)
    g = grasp_in_space(solve(pp.xy), pp)
    # float64 spacing at 1e6 m is 1e-10 m: on a 0.1 m part, angles move by about 1e-9.
    assert g.result.rho_con == pytest.approx(solve(DEFAULT_PART).rho_con, abs=1e-8)
    # The part has several optimal triples; whichever is found, each contact is on its edge.
    n = len(DEFAULT_PART)
    for c, e in zip(g.contacts, g.result.edges):
        a, b = pp.points[e], pp.points[(e + 1) % n]
        t = np.dot(c - a, b - a) / np.dot(b - a, b - a)
        assert 0 < t < 1 and np.linalg.norm(a + t * (b - a) - c) < 1e-9


def test_float32_rounding_is_what_the_message_costs():
    # What DESIGN warns about: Point32 rounds to float32 on the wire (~6e-8 relative).
    far = DEFAULT_PART + 2e7
    wire = far.astype(np.float32).astype(np.float64)
    assert np.abs(wire - far).max() > 0.1       # metres of blur 2e7 m from the origin


# --- request extras: keep-out polygons and the centre in the polygon's plane; PlanOptions

def polygon_msg(points):
    return Polygon(points=[Point32(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in points])


def tilted(seed=3, offset=(0.5, -0.2, 1.0)):
    """Give a rotation, an offset, and a function lifting 2-D points into that plane."""
    R = rotation(seed)
    off = np.asarray(offset, dtype=float)
    return R, off, lambda xy: np.c_[xy, np.zeros(len(xy))] @ R.T + off


def test_points_in_plane_use_the_polygons_local_frame():
    _, _, lift = tilted()
    pp = plane_of_points(lift(DEFAULT_PART), 1e-9)
    keep = np.array([[0.09, 0.02], [0.11, 0.02], [0.11, 0.04]])
    xy = points_in_plane(lift(keep), pp, 1e-9)
    # The polygon's own map (an isometry): distances between keep-out and polygon points kept.
    d = np.linalg.norm(xy[:, None] - pp.xy[None], axis=2)
    d0 = np.linalg.norm(keep[:, None] - DEFAULT_PART[None], axis=2)
    np.testing.assert_allclose(d, d0, atol=1e-12)
    np.testing.assert_allclose(pp.to_space(xy), lift(keep), atol=1e-12)


def test_flat_plane_keep_out_is_the_frame_xy_about_the_local_origin():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.full(len(DEFAULT_PART), 0.4)], 1e-9)
    [xy] = keep_out_in_plane([polygon_msg([[0, 0, 0.4], [0.01, 0, 0.4], [0, 0.01, 0.4]])],
                             pp, 1e-3)
    np.testing.assert_allclose(xy + pp.origin[:2], [[0, 0], [0.01, 0], [0, 0.01]], atol=1e-9)


def test_keep_out_point_off_the_plane_is_refused_by_name():
    _, _, lift = tilted()
    pp = plane_of_points(lift(DEFAULT_PART), 1e-9)
    good = lift(np.array([[0, 0], [0.01, 0], [0, 0.01]]))
    bad = good.copy()
    bad[2] += 0.02 * pp.normal
    with pytest.raises(InvalidKeepOutError,
                       match=r"keep-out polygon 1: point 2 is 0\.02 m from the polygon's plane "
                             r'\(planarity_tolerance is 0\.001 m\)'):
        keep_out_in_plane([polygon_msg(good), polygon_msg(bad)], pp, 1e-3)
    # Within the tolerance: accepted (projected).
    near = good.copy()
    near[1] += 5e-4 * pp.normal
    [xy] = keep_out_in_plane([polygon_msg(near)], pp, 1e-3)
    np.testing.assert_allclose(pp.to_space(xy), good, atol=1e-12)


def test_keep_out_non_finite_point_is_refused_by_name():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    with pytest.raises(InvalidKeepOutError,
                       match=r'keep-out polygon 0: point 1 has a non-finite coordinate'):
        keep_out_in_plane([polygon_msg([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0]])], pp, 1e-3)


def test_empty_keep_out_polygon_is_left_to_the_core():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    [xy] = keep_out_in_plane([Polygon()], pp, 1e-3)
    assert xy.shape == (0, 2)
    with pytest.raises(InvalidKeepOutError, match='keep-out polygon 0'):
        plan(pp.xy, PlanOptions(keep_out=[xy]))


def test_centre_is_projected_into_the_plane():
    _, _, lift = tilted()
    pp = plane_of_points(lift(DEFAULT_PART), 1e-9)
    c3 = lift(np.array([[0.06, 0.05]]))[0]
    c = point_in_plane(Point(x=c3[0], y=c3[1], z=c3[2]), pp)
    off = point_in_plane(c3 + 0.3 * pp.normal, pp)
    np.testing.assert_allclose(off, c, atol=1e-12)
    np.testing.assert_allclose(pp.to_space(c)[0], c3, atol=1e-12)
    with pytest.raises(InvalidCenterError, match='centre has a non-finite coordinate'):
        point_in_plane(Point(x=float('inf')), pp)


def test_no_request_gives_the_plain_options():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    options, keep = plan_options_from_request(None, pp, algorithm='brute', max_vertices=50,
                                              tolerance=1e-3)
    assert options == PlanOptions(algorithm='brute', max_vertices=50) and keep == []


def test_default_request_gives_the_plain_options():
    from grasp3.srv import PlanGrasp
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    options, keep = plan_options_from_request(PlanGrasp.Request(), pp, algorithm='sweep',
                                              max_vertices=1000, tolerance=1e-3)
    assert options == PlanOptions(algorithm='sweep', max_vertices=1000) and keep == []


def test_request_fields_map_to_the_options():
    from grasp3.srv import PlanGrasp
    _, _, lift = tilted()
    pp = plane_of_points(lift(DEFAULT_PART), 1e-9)
    keep = np.array([[0.09, 0.02], [0.11, 0.02], [0.11, 0.04]])
    c3 = lift(np.array([[0.06, 0.05]]))[0]
    req = PlanGrasp.Request(keep_out=[polygon_msg(lift(keep))], finger_radius=0.004,
                            use_center=True, center=Point(x=c3[0], y=c3[1], z=c3[2]),
                            all_optimal=True, eps=0.01, top_k=4, mu=0.25, torque_length=0.1)
    options, [xy] = plan_options_from_request(req, pp, algorithm='sweep', max_vertices=99,
                                              tolerance=1e-6)
    assert options.algorithm == 'sweep' and options.max_vertices == 99
    assert options.finger_radius == 0.004 and options.all_optimal and options.eps == 0.01
    assert options.top == 4 and isinstance(options.top, int)
    assert options.mu == 0.25 and options.torque_length == 0.1
    np.testing.assert_allclose(options.keep_out[0], xy)
    np.testing.assert_allclose(pp.to_space(options.center)[0], c3, atol=1e-12)


def test_zero_mu_means_no_friction_and_zero_torque_length_means_one():
    from grasp3.srv import PlanGrasp
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    options, _ = plan_options_from_request(PlanGrasp.Request(mu=0.0, torque_length=0.0), pp,
                                           algorithm='sweep', max_vertices=9, tolerance=1e-3)
    assert options.mu is None and options.torque_length == 1.0
    # Bad values pass through unchanged: the core names them.
    options, _ = plan_options_from_request(
        PlanGrasp.Request(mu=float('nan'), finger_radius=-1.0, torque_length=-2.0), pp,
        algorithm='sweep', max_vertices=9, tolerance=1e-3)
    assert np.isnan(options.mu) and options.finger_radius == -1.0
    assert options.torque_length == -2.0


def test_grasp_msg_friction_fields_nan_without_and_filled_with_friction():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    result = plan(pp.xy, PlanOptions(mu=0.3, torque_length=0.2))
    plain = grasp_to_msg(grasp_in_space(result.best, pp), Header())
    assert all(np.isnan(getattr(plain, f)) for f in (
        'mu', 'friction_quality', 'friction_lower_bound', 'friction_paper_bound',
        'torque_length'))
    fq = result.friction[0]
    msg = grasp_to_msg(grasp_in_space(result.best, pp), Header(), fq)
    assert (msg.mu, msg.friction_quality, msg.friction_lower_bound, msg.friction_paper_bound,
            msg.torque_length) == (fq.mu, fq.quality, fq.lower_bound, fq.paper_bound, 0.2)
    assert msg.friction_quality >= msg.friction_lower_bound > 0


def test_spatial_grasp_is_a_value_with_read_only_copies():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.full(len(DEFAULT_PART), 0.5)], 1e-9)
    result = solve(pp.xy)
    a, b = grasp_in_space(result, pp), grasp_in_space(result, pp)
    assert a == b and a is not b
    assert a.contacts is not b.contacts
    for name in ('contacts', 'normals', 'center'):
        array = getattr(a, name)
        assert not array.flags.writeable, name
        with pytest.raises(ValueError):
            array[0] = 1.0
    with pytest.raises(TypeError):
        hash(a)


def test_spatial_grasp_copies_the_callers_arrays_and_compares_by_value():
    from grasp3_ros.conversions import SpatialGrasp
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    result = solve(pp.xy)
    contacts, normals = np.zeros((3, 3)), np.eye(3)
    center = np.array([np.nan, 0.0, 1.0])
    g = SpatialGrasp(result, pp, contacts, normals, center)
    contacts[0, 0] = 7.0                     # the caller's array stays the caller's
    assert contacts.flags.writeable and g.contacts[0, 0] == 0.0
    assert g == SpatialGrasp(result, pp, np.zeros((3, 3)), np.eye(3), center.copy())  # NaN == NaN
    assert g != SpatialGrasp(result, pp, np.zeros((3, 3)), np.eye(3), np.zeros(3))
    assert g != SpatialGrasp(result, pp, np.zeros((3, 3)), np.eye(3), None)
    infeasible = SpatialGrasp(result, pp, np.zeros((0, 3)), np.zeros((0, 3)), None)
    assert infeasible.center is None and infeasible == SpatialGrasp(
        result, pp, np.zeros((0, 3)), np.zeros((0, 3)), None)
