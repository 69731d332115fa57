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

"""grasp3_ros.markers: the marker array's layout, frame, colours and sizes (no node)."""

from grasp3_core import DEFAULT_PART, solve
from grasp3_ros.conversions import grasp_in_space, plane_of_points
from grasp3_ros.markers import (grasp_markers, keep_out_markers, KEEP_OUT_NAMESPACE,
                                MARKER_NAMESPACES)
import numpy as np
import pytest
from std_msgs.msg import Header
from visualization_msgs.msg import Marker


def markers_of(points, scale=0.005, frame='part'):
    pp = plane_of_points(np.c_[points, np.zeros(len(points))], 1e-9)
    grasp = grasp_in_space(solve(pp.xy), pp)
    return grasp, grasp_markers(grasp, Header(frame_id=frame), scale=scale).markers


def test_first_marker_deletes_all_with_empty_namespace():
    _, markers = markers_of(DEFAULT_PART)
    assert markers[0].action == Marker.DELETEALL and markers[0].ns == ''


def test_namespaces_in_order_and_every_marker_in_the_input_frame():
    _, markers = markers_of(DEFAULT_PART, frame='cell/part')
    seen = []
    for m in markers[1:]:
        if m.ns not in seen:
            seen.append(m.ns)
    assert tuple(seen) == MARKER_NAMESPACES
    assert all(m.header.frame_id == 'cell/part' for m in markers)


def test_colours_are_opaque():
    _, markers = markers_of(DEFAULT_PART)
    assert all(m.color.a == 1.0 for m in markers[1:])


def test_outline_is_closed():
    _, markers = markers_of(DEFAULT_PART)
    outline = next(m for m in markers if m.ns == 'polygon')
    assert outline.type == Marker.LINE_STRIP
    assert len(outline.points) == len(DEFAULT_PART) + 1
    assert outline.points[0] == outline.points[-1]


def test_arrows_end_at_the_contacts_along_the_inward_normals():
    grasp, markers = markers_of(DEFAULT_PART)
    arrows = [m for m in markers if m.ns == 'contacts']
    assert [a.type for a in arrows] == [Marker.ARROW] * 3
    assert sorted(a.id for a in arrows) == [0, 1, 2]
    for arrow, contact, normal in zip(arrows, grasp.contacts, grasp.normals):
        tail, tip = (np.array([p.x, p.y, p.z]) for p in arrow.points)
        np.testing.assert_allclose(tip, contact, atol=1e-15)
        direction = (tip - tail) / np.linalg.norm(tip - tail)
        np.testing.assert_allclose(direction, normal, atol=1e-12)


def test_normal_lines_meet_at_the_sphere_in_the_centre():
    grasp, markers = markers_of(DEFAULT_PART)
    lines = next(m for m in markers if m.ns == 'normals')
    sphere = next(m for m in markers if m.ns == 'center')
    assert lines.type == Marker.LINE_LIST and len(lines.points) == 6
    ends = np.array([[p.x, p.y, p.z] for p in lines.points[1::2]])
    np.testing.assert_allclose(ends, np.tile(grasp.center, (3, 1)), atol=1e-15)
    assert sphere.type == Marker.SPHERE
    p = sphere.pose.position
    np.testing.assert_allclose([p.x, p.y, p.z], grasp.center, atol=1e-15)


def test_text_shows_rho_con():
    grasp, markers = markers_of(DEFAULT_PART)
    text = next(m for m in markers if m.ns == 'text')
    assert text.type == Marker.TEXT_VIEW_FACING
    assert text.text == f'rho_con = {grasp.result.rho_con:.4f}'


@pytest.mark.parametrize('scale', [0.001, 0.01, 0.1])
def test_sizes_follow_the_scale(scale):
    _, markers = markers_of(DEFAULT_PART, scale=scale)
    arrows = [m for m in markers if m.ns == 'contacts']
    assert all(a.scale.x == pytest.approx(scale) for a in arrows)
    text = next(m for m in markers if m.ns == 'text')
    assert text.scale.z == pytest.approx(3 * scale)


def test_no_force_closure_shows_outline_and_text_only():
    _, markers = markers_of([[0, 0], [2, 0], [2, 1], [0, 1]])
    assert [m.ns for m in markers] == ['', 'polygon', 'text']
    assert markers[-1].text == 'no force-closure grasp'


KEEP = [np.array([[0.09, 0.02, 0.0], [0.11, 0.02, 0.0], [0.11, 0.04, 0.0]]),
        np.array([[0.02, 0.04, 0.0], [0.04, 0.04, 0.0], [0.04, 0.06, 0.0], [0.02, 0.06, 0.0]])]


def test_keep_out_markers_are_closed_red_line_strips_one_per_polygon():
    markers = keep_out_markers(KEEP, Header(frame_id='cell'), scale=0.01)
    assert [m.ns for m in markers] == [KEEP_OUT_NAMESPACE] * 2 == ['keep_out'] * 2
    assert [m.id for m in markers] == [0, 1]
    for m, k in zip(markers, KEEP):
        assert m.type == Marker.LINE_STRIP and m.action == Marker.ADD
        assert (m.color.r, m.color.g, m.color.b, m.color.a) == (1.0, 0.0, 0.0, 1.0)
        assert m.header.frame_id == 'cell'
        assert m.scale.x == pytest.approx(0.004)
        pts = np.array([[p.x, p.y, p.z] for p in m.points])
        np.testing.assert_array_equal(pts, np.vstack([k, k[:1]]))


def test_no_keep_out_gives_no_markers():
    assert keep_out_markers([], Header()) == []


def test_grasp_markers_draw_keep_outs_right_after_the_outline():
    pp = plane_of_points(np.c_[DEFAULT_PART, np.zeros(len(DEFAULT_PART))], 1e-9)
    grasp = grasp_in_space(solve(pp.xy), pp)
    markers = grasp_markers(grasp, Header(frame_id='part'), keep_out=KEEP).markers
    assert [m.ns for m in markers[:4]] == ['', 'polygon', 'keep_out', 'keep_out']
    assert all(m.header.frame_id == 'part' for m in markers)
    rest = [m.ns for m in markers[4:]]
    assert KEEP_OUT_NAMESPACE not in rest and 'contacts' in rest
