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

"""locate_part's conversions and markers: charts, poses in space, messages, lines (no node)."""

import math

from geometry_msgs.msg import Vector3
from grasp3_core.catalogue import Pose
from grasp3_core.errors import InvalidParameterError
from grasp3_ros.conversions import plane_of_points
from grasp3_ros.known_parts import locate_part
from grasp3_ros.location_conversions import (failed_location, located_chart, location_summary,
                                             location_to_msg, location_view, pose_in_space)
from grasp3_ros.markers import CATALOGUE_NAMESPACE, location_markers
import locate_support
import numpy as np
import pytest
from ros_support import matrix_of_quaternion
from std_msgs.msg import Header
from visualization_msgs.msg import Marker

#: Options of a locate as the task sends them (the node's defaults).
OPTIONS = {'noise': None, 'min_noise': 0.0, 'max_noise': None, 'min_inliers': 0.85,
           'min_coverage': 0.85, 'plan_unknown': False, 'max_vertices': 1000}


def rotation(seed):
    """Draw a random proper rotation matrix."""
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def xyz(points):
    return np.array([[p.x, p.y, p.z] for p in points])


def placed(pose_msg, model_xy):
    """Map model points (x, y, 0) by a ``geometry_msgs/Pose``."""
    R = matrix_of_quaternion(pose_msg.orientation)
    p = pose_msg.position
    return np.c_[model_xy, np.zeros(len(model_xy))] @ R.T + [p.x, p.y, p.z]


@pytest.fixture(scope='module')
def catalogue_file(tmp_path_factory):
    path = tmp_path_factory.mktemp('known') / 'parts.json'
    locate_support.build(path)
    return str(path)


def test_a_flat_polygon_is_located_in_the_frames_own_xy():
    seen = locate_support.observed('tab', 0.3, -0.2, 1.0)
    pts = np.c_[seen, np.full(len(seen), 0.25)]
    chart = located_chart(plane_of_points(pts, 1e-9))
    np.testing.assert_array_equal(chart.axes, np.eye(3))
    np.testing.assert_allclose(chart.xy, pts[:, :2], atol=1e-15)
    np.testing.assert_allclose(chart.to_space(chart.xy), pts, atol=1e-15)
    # a zero up is the default; +z too
    for up in (Vector3(), Vector3(z=2.0)):
        np.testing.assert_array_equal(located_chart(plane_of_points(pts, 1e-9), up).xy,
                                      chart.xy)


def test_up_turns_the_chart_over_and_keeps_it_right_handed():
    seen = locate_support.observed('tab', 0.3, -0.2, 1.0)
    pts = np.c_[seen, np.zeros(len(seen))]
    chart = located_chart(plane_of_points(pts, 1e-9), Vector3(x=0.1, z=-1.0))
    np.testing.assert_allclose(chart.xy, pts[:, :2] * [1.0, -1.0], atol=1e-15)
    np.testing.assert_allclose(chart.normal, [0.0, 0.0, -1.0])
    assert np.linalg.det(chart.axes) == pytest.approx(1.0)
    np.testing.assert_allclose(chart.to_space(chart.xy), pts, atol=1e-15)


@pytest.mark.parametrize('up, message', [
    (Vector3(x=1.0), 'lies in the polygon'), (Vector3(x=1.0, z=1e-9), 'lies in the polygon'),
    (Vector3(z=math.nan), 'non-finite'), (Vector3(y=math.inf), 'non-finite')])
def test_an_up_in_the_plane_or_not_finite_is_refused(up, message):
    model = locate_support.models()['tab']
    plane = plane_of_points(np.c_[model, np.zeros(len(model))], 1e-9)
    with pytest.raises(InvalidParameterError, match=message) as info:
        located_chart(plane, up)
    assert '\n' not in str(info.value) and 'np.' not in str(info.value)


@pytest.mark.parametrize('seed', range(8))
def test_a_pose_in_space_maps_the_model_onto_the_part(seed):
    rng = np.random.default_rng(seed)
    model = locate_support.models()['bracket']
    R, t = rotation(seed), rng.normal(size=3)
    plane = plane_of_points(np.c_[model, np.zeros(len(model))] @ R.T + t, 1e-9)
    chart = located_chart(plane, Vector3(x=rng.normal(), y=rng.normal(), z=rng.normal()))
    pose = Pose(*rng.uniform(-0.5, 0.5, 2), rng.uniform(-math.pi, math.pi),
                bool(seed % 2))
    msg = pose_in_space(pose.to_dict(), chart)
    q = msg.orientation
    assert math.hypot(q.x, q.y, q.z, q.w) == pytest.approx(1.0)
    assert np.linalg.det(matrix_of_quaternion(q)) == pytest.approx(1.0)
    np.testing.assert_allclose(placed(msg, model), chart.to_space(pose.apply(model)),
                               atol=1e-12)


def _located(catalogue_file, points, up=None, **options):
    chart = located_chart(plane_of_points(points, 1e-6), up)
    value = locate_part(catalogue_file, chart.xy, {**OPTIONS, **options})
    return location_view(value, chart)


def test_a_located_part_in_a_tilted_plane_becomes_its_message(catalogue_file):
    truth = Pose(0.05, -0.02, 2.2)
    model = locate_support.models()['tab_notched']
    R, t = rotation(3), np.array([0.4, -0.1, 0.9])
    seen = np.c_[truth.apply(model), np.zeros(len(model))] @ R.T + t
    # the part's top looks along R's z: seen from the other side it would be its mirror image
    assert location_to_msg(_located(catalogue_file, seen, Vector3(x=-R[0, 2], y=-R[1, 2],
                                                                  z=-R[2, 2])),
                           Header()).part == ''
    view = _located(catalogue_file, seen, Vector3(x=R[0, 2], y=R[1, 2], z=R[2, 2]))
    header = Header(frame_id='cell')
    msg = location_to_msg(view, header)
    assert msg.part == view.part == 'tab_notched' and msg.header.frame_id == 'cell'
    assert msg.candidates == ['tab'] and len(msg.candidate_costs) == 1
    assert msg.score.cost < msg.candidate_costs[0] and msg.score.margin > 0
    # the pose maps the model onto what was seen, in the frame
    np.testing.assert_allclose(placed(msg.pose, model), seen, atol=1e-9)
    np.testing.assert_allclose(xyz(msg.model_outline.points), seen, atol=1e-9)
    assert not msg.flipped and msg.planned_on == 'model' and msg.n_models == 5
    assert [c.hand for c in msg.checks] == list(locate_support.HANDS)
    assert all(c.checked and c.within_tolerance and c.observed for c in msg.checks)
    assert all(c.max_distance < 1e-9 for c in msg.checks)
    # the moved three-finger grasp: contacts on the part, in the frame
    stored = view.located.location['grasps']['three-finger']
    assert msg.three_finger.force_closure == stored['feasible'] is True
    contacts = xyz([c.position for c in msg.three_finger.contacts])
    np.testing.assert_allclose(contacts, view.chart.to_space(stored['contacts']), atol=1e-12)
    assert [g.hand_name for g in msg.grippers] == ['parallel'] and msg.grippers[0].feasible
    jaw, moved = msg.grippers[0], view.located.location['grasps']['parallel']
    np.testing.assert_allclose(xyz([jaw.gripper_pose.position]),
                               view.chart.to_space(moved['gripper_pose']['position']),
                               atol=1e-12)
    np.testing.assert_allclose(xyz([c.position for c in jaw.contacts]),
                               view.chart.to_space(moved['contacts']), atol=1e-12)
    assert 'part tab_notched at (' in location_summary(view)
    assert msg.location_json.startswith('{"part": "tab_notched"')


def test_the_square_has_its_symmetry_as_equivalent_poses(catalogue_file):
    model = locate_support.models()['square']
    seen = np.c_[Pose(0.2, 0.1, 0.3).apply(model), np.zeros(len(model))]
    msg = location_to_msg(_located(catalogue_file, seen), Header(frame_id='f'))
    assert msg.part == 'square' and len(msg.equivalent_poses) == 3
    assert msg.equivalent_flipped == [False] * 3
    # a square has no frictionless three-finger grasp: nothing to move or check
    assert [(c.hand, c.checked) for c in msg.checks] == [('three-finger', False),
                                                         ('parallel', True)]
    assert not msg.three_finger.force_closure and msg.grippers[0].feasible
    for pose in [msg.pose, *msg.equivalent_poses]:
        # each maps the square onto itself as seen (up to its vertex order)
        got = placed(pose, model)
        d = np.linalg.norm(got[:, None, :] - seen[None, :, :], axis=2).min(axis=1)
        assert d.max() < 1e-9


def test_an_unknown_outline_is_no_part_with_the_candidates(catalogue_file):
    blob = np.c_[0.05 * np.array([[math.cos(a), math.sin(a)] for a in
                                  np.linspace(0, 2 * math.pi, 7)[:-1]]), np.zeros(6)]
    blob[0, 0] += 0.03
    view = _located(catalogue_file, blob)
    msg = location_to_msg(view, Header(frame_id='f'))
    assert msg.part == '' and msg.planned_on == '' and not msg.model_outline.points
    assert len(msg.candidates) >= 1 and msg.candidates[0] == view.located.location[
        'candidates'][0]['part']
    assert not (msg.score.inliers >= 0.85 and msg.score.coverage >= 0.85)
    assert not any(c.checked for c in msg.checks) and not msg.grippers
    assert not msg.three_finger.force_closure and math.isnan(msg.three_finger.rho_con)
    assert location_summary(view).startswith('no model of 5 fits (best: ')
    planned = _located(catalogue_file, blob, plan_unknown=True)
    msg = location_to_msg(planned, Header(frame_id='f'))
    assert msg.part == '' and msg.planned_on == 'observation'
    assert location_summary(planned).endswith('; planned on the observed outline')
    assert msg.three_finger.force_closure and not any(c.checked for c in msg.checks)
    contacts = xyz([c.position for c in msg.three_finger.contacts])
    assert np.abs(contacts[:, 2]).max() < 1e-12     # on the observed outline's plane


def test_a_failed_location_is_nan_and_empty():
    msg = failed_location(Header(frame_id='f'))
    assert msg.part == '' and msg.header.frame_id == 'f' and not msg.candidates
    for name in msg.score.get_fields_and_field_types():
        assert math.isnan(getattr(msg.score, name)), name
    p, q = msg.pose.position, msg.plane_pose
    assert all(math.isnan(v) for v in (p.x, p.y, p.z, q.x, q.y, q.theta))
    assert not msg.three_finger.force_closure and math.isnan(msg.three_finger.rho_con)


def test_markers_draw_the_model_over_the_observation(catalogue_file):
    model = locate_support.models()['tab']
    seen = np.c_[Pose(0.1, 0.2, -1.0).apply(model), np.full(len(model), 0.5)]
    view = _located(catalogue_file, seen)
    markers = location_markers(view, Header(frame_id='cell'), scale=0.004).markers
    assert markers[0].action == Marker.DELETEALL and markers[1].ns == 'polygon'
    assert all(m.header.frame_id == 'cell' for m in markers)
    ours = [m for m in markers if m.ns == CATALOGUE_NAMESPACE]
    assert [m.id for m in ours] == [0, 1, 2]
    outline, axis, text = ours
    assert outline.type == Marker.LINE_STRIP and len(outline.points) == len(model) + 1
    np.testing.assert_allclose(xyz(outline.points[:-1]), seen, atol=1e-9)
    assert (outline.color.g, outline.color.r) == pytest.approx((0.85, 0.1))
    assert axis.type == Marker.ARROW
    start, end = xyz(axis.points)
    np.testing.assert_allclose(start, [0.1, 0.2, 0.5], atol=1e-9)
    np.testing.assert_allclose(end - start, 0.04 * np.array([math.cos(-1), math.sin(-1), 0]),
                               atol=1e-9)
    assert text.type == Marker.TEXT_VIEW_FACING and text.text.startswith('tab: cost ')
    hands = {m.ns.split('/')[0] for m in markers if '/' in m.ns}
    assert hands == set(locate_support.HANDS)
    assert any(m.ns == 'three-finger/contacts' for m in markers)
    assert any(m.ns.startswith('parallel/') for m in markers)


def test_markers_of_no_part_draw_the_best_candidate_grey(catalogue_file):
    model = locate_support.models()['tab'] * 1.3         # the shape, but too large
    view = _located(catalogue_file, np.c_[model, np.zeros(len(model))])
    assert view.part == ''
    markers = location_markers(view, Header(frame_id='cell')).markers
    ours = [m for m in markers if m.ns == CATALOGUE_NAMESPACE]
    assert [m.id for m in ours] == [0, 2]           # no axis: nothing located
    assert ours[0].color.r == ours[0].color.g == 0.5
    assert ours[1].text.startswith('no part fits (best: ')
    assert not any('/' in m.ns for m in markers)


def test_seen_from_below_a_part_is_its_mirror_twin_unless_up_says_so(catalogue_file):
    # a camera above the table, its optical z into the scene: (x, y, z) -> (x, -y, h - z)
    model = locate_support.models()['bracket']
    on_table = Pose(0.1, -0.05, 0.7).apply(model)
    in_camera = np.c_[on_table[:, 0], -on_table[:, 1], np.full(len(model), 0.6)]
    assert _located(catalogue_file, in_camera).part == 'bracket_mirror'
    view = _located(catalogue_file, in_camera, Vector3(z=-1.0))
    msg = location_to_msg(view, Header(frame_id='camera_optical'))
    assert msg.part == 'bracket' and not msg.flipped
    np.testing.assert_allclose(placed(msg.pose, model), in_camera, atol=1e-9)
    # the part's normal (its top, the table's up) points at the camera: -z of the camera
    np.testing.assert_allclose(matrix_of_quaternion(msg.pose.orientation)[:, 2], [0, 0, -1],
                               atol=1e-12)
