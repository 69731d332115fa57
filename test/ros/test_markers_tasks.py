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

"""The markers of plan_fingers and plan_fixture: layout, frame, counts and positions (no node)."""

from grasp3_core import FingerOptions, FixtureOptions, plan_fingers, plan_fixture
from grasp3_ros.conversions import plane_of_points, points_in_plane
from grasp3_ros.markers import (finger_markers, FINGER_NAMESPACES, fixture_markers,
                                FIXTURE_NAMESPACES, MAX_HOLE_MARKERS)
import numpy as np
import pytest
from std_msgs.msg import Header
from visualization_msgs.msg import Marker

L_SHAPE = np.array([[0, 0], [0.2, 0], [0.2, 0.1], [0.1, 0.1], [0.1, 0.2], [0, 0.2]])
RECT = np.array([[0.2, 0.1], [0.3, 0.1], [0.3, 0.15], [0.2, 0.15]])


def xyz(points):
    return np.array([[p.x, p.y, p.z] for p in points])


def namespaces(markers):
    seen = []
    for m in markers[1:]:
        if m.ns not in seen:
            seen.append(m.ns)
    return tuple(seen)


@pytest.fixture(scope='module')
def tilted_fingers():
    """Plan an L-shape in a tilted plane (the plane -> frame mapping is exercised)."""
    a = 0.6
    R = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    plane = plane_of_points(np.c_[L_SHAPE, np.zeros(len(L_SHAPE))] @ R.T + [1, 2, 3], 1e-9)
    plan = plan_fingers(plane.xy, FingerOptions(m=4, spacing=0.05))
    markers = finger_markers(plan, plane, Header(frame_id='cell'), scale=0.004).markers
    return plane, plan, markers


def test_finger_markers_candidates_and_contact_arrows(tilted_fingers):
    plane, plan, markers = tilted_fingers
    assert markers[0].action == Marker.DELETEALL and markers[0].ns == ''
    assert namespaces(markers) == FINGER_NAMESPACES
    assert all(m.header.frame_id == 'cell' for m in markers)
    spheres = next(m for m in markers if m.ns == 'finger_candidates')
    assert spheres.type == Marker.SPHERE_LIST and len(spheres.points) == plan.n_candidates
    np.testing.assert_allclose(xyz(spheres.points), plane.to_space(plan.candidate_points),
                               atol=1e-12)
    assert spheres.scale.x == pytest.approx(1.5 * 0.004)
    arrows = [m for m in markers if m.ns == 'finger_contacts']
    assert [a.id for a in arrows] == [0, 1, 2, 3] and {a.type for a in arrows} == {Marker.ARROW}
    normals = plane.direction_to_space(plan.best.normals)
    for arrow, contact, n in zip(arrows, plane.to_space(plan.best.contacts), normals):
        tail, tip = xyz(arrow.points)
        np.testing.assert_allclose(tip, contact, atol=1e-12)       # ends at the contact
        push = (tip - tail) / np.linalg.norm(tip - tail)
        np.testing.assert_allclose(push, n / np.linalg.norm(n), atol=1e-9)
        assert abs((tail - [1, 2, 3]) @ plane.normal) < 1e-9       # in the part's plane
    assert markers[-1].text == f'4 fingers: epsilon = {plan.best.epsilon:.4f}'


def test_finger_markers_without_form_closure_keep_the_candidates():
    plane = plane_of_points(np.c_[L_SHAPE, np.zeros(len(L_SHAPE))], 1e-9)
    xy = points_in_plane(np.array([[x, 0, 0] for x in (0.03, 0.08, 0.13, 0.18)]
                                  + [[0.2, 0.05, 0]]), plane, 1e-9)
    pts = [(e, tuple(p)) for e, p in zip([0, 0, 0, 0, 1], xy)]
    plan = plan_fingers(plane.xy, FingerOptions(m=4, candidates=pts))
    assert plan.best is None
    markers = finger_markers(plan, plane, Header(frame_id='part')).markers
    assert [m.ns for m in markers] == ['', 'polygon', 'finger_candidates', 'text']
    assert len(markers[2].points) == 5 and markers[-1].text == 'no form closure'


@pytest.fixture(scope='module')
def fixture_plan():
    return plan_fixture(RECT, FixtureOptions(plate=(6, 3), top=1))


def test_fixture_markers_holes_pins_clamp_part_and_normals(fixture_plan):
    o, f = fixture_plan.options, fixture_plan.fixtures[0]
    markers = fixture_markers(fixture_plan, Header(frame_id='plate'), scale=0.002).markers
    assert markers[0].action == Marker.DELETEALL
    assert namespaces(markers) == FIXTURE_NAMESPACES
    assert all(m.header.frame_id == 'plate' for m in markers)
    holes = next(m for m in markers if m.ns == 'fixture_holes')
    assert holes.type == Marker.POINTS and len(holes.points) == 6 * 3
    assert {(round(p.x / o.pitch, 9), round(p.y / o.pitch, 9), p.z) for p in holes.points} == {
        (i, j, 0.0) for i in range(6) for j in range(3)}
    pins = [m for m in markers if m.ns == 'fixture_pins']
    assert [p.id for p in pins] == [0, 1, 2] and {p.type for p in pins} == {Marker.CYLINDER}
    np.testing.assert_allclose([[p.pose.position.x, p.pose.position.y] for p in pins],
                               f.locator_holes * o.pitch, atol=1e-12)
    assert all(p.scale.x == p.scale.y == pytest.approx(2 * o.pin_radius) for p in pins)
    body, tip = (m for m in markers if m.ns == 'fixture_clamp')
    assert (body.id, tip.id) == (0, 1) and body.type == tip.type == Marker.CYLINDER
    hole = np.asarray(f.clamp_hole) * o.pitch
    np.testing.assert_allclose([body.pose.position.x, body.pose.position.y], hole, atol=1e-12)
    assert body.scale.x == pytest.approx(2 * o.clamp_radius)
    np.testing.assert_allclose([tip.pose.position.x, tip.pose.position.y],
                               hole + f.travel * np.asarray(f.clamp_direction), atol=1e-12)
    part = next(m for m in markers if m.ns == 'fixture_part')
    assert part.type == Marker.LINE_STRIP and part.points[0] == part.points[-1]
    np.testing.assert_allclose(xyz(part.points[:-1])[:, :2], f.vertices, atol=1e-12)
    arrows = [m for m in markers if m.ns == 'fixture_normals']
    assert [a.id for a in arrows] == [0, 1, 2, 3]
    for arrow, c, n in zip(arrows, f.contacts, f.normals):
        tail, tip_ = xyz(arrow.points)
        np.testing.assert_allclose(tip_, [*c, 0.0], atol=1e-12)
        np.testing.assert_allclose((tip_ - tail) / np.linalg.norm(tip_ - tail), [*n, 0.0],
                                   atol=1e-12)
    assert markers[-1].text == f'{fixture_plan.count} fixtures: epsilon = {f.epsilon:.4f}'


def test_fixture_markers_without_a_fixture_draw_the_plate_only():
    plan = plan_fixture(np.array([[0, 0], [0.006, 0], [0.002, 0.005]]),
                        FixtureOptions(plate=(5, 4)))
    assert not plan.fixtures
    markers = fixture_markers(plan, Header(frame_id='plate')).markers
    assert [m.ns for m in markers] == ['', 'fixture_holes', 'text']
    assert len(markers[1].points) == 20 and markers[-1].text == 'no fixture'


def test_a_large_plate_draws_a_bounded_window_of_holes_around_the_part(fixture_plan):
    from dataclasses import replace
    big = replace(fixture_plan, options=replace(fixture_plan.options, plate=(1000, 1000)))
    holes = fixture_markers(big, Header(frame_id='plate')).markers[1]
    assert len(holes.points) == MAX_HOLE_MARKERS ** 2
    ij = np.array([[p.x, p.y] for p in holes.points]) / big.options.pitch
    centre = big.fixtures[0].vertices.mean(axis=0) / big.options.pitch
    assert np.all(ij.min(axis=0) <= centre) and np.all(centre <= ij.max(axis=0))
    assert ij.min() >= 0 and ij.max() <= 999
