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
The node's parameters: checked, applied on the next plan, and the params file's defaults.

Out-of-range or unknown values are refused and change nothing; valid changes take effect on the
next plan; the params file (config/grasp3.yaml) is what the node starts with.
"""

from geometry_msgs.msg import PolygonStamped
from grasp3_core import DEFAULT_PART
from grasp3_ros.conversions import polygon_msg_from_points
from grasp3_ros.qos import LATCHED_QOS
import numpy as np
import pytest
from ros_support import node_executable, NodeProcess, plan, plan_client, set_parameter, spin_until
from visualization_msgs.msg import Marker, MarkerArray

#: A unit square with one corner lifted 2 mm: 0.5 mm from its best plane.
WARPED = [[0, 0, 0], [1, 0, 0], [1, 1, 0.002], [0, 1, 0]]


@pytest.fixture(scope='module')
def client(client_node, grasp3_node):
    return plan_client(client_node, grasp3_node)


REFUSED = {
    'max_vertices below 3': ('max_vertices', 2),
    'max_vertices above its range': ('max_vertices', 10 ** 9),
    'negative planarity_tolerance': ('planarity_tolerance', -0.1),
    'marker_scale zero': ('marker_scale', 0.0),
    'unknown algorithm': ('algorithm', 'quick'),
    'wrong type': ('max_vertices', 'many'),
}


@pytest.mark.parametrize('name, value', REFUSED.values(), ids=REFUSED.keys())
def test_bad_value_is_refused_and_changes_nothing(client_node, client, grasp3_node,
                                                  name, value):
    result = set_parameter(client_node, grasp3_node, name, value)
    assert not result.successful
    assert result.reason
    response = plan(client_node, client, DEFAULT_PART)      # still planned with the defaults
    assert response.success and response.grasp.force_closure


#: One bad value per fingers_* / fixture_* parameter, and the reason's words (rclpy words the
#: out-of-range ones from the descriptor; the node the rest, start-up values as well).
BAD_SERVICE_DEFAULTS = {
    'fingers_m 3': ('fingers_m', 3, 'fingers_m out of range'),
    'fingers_spacing negative': ('fingers_spacing', -0.01, 'fingers_spacing out of range'),
    'fixture_pitch zero': ('fixture_pitch', 0.0, 'fixture_pitch out of range'),
    'fixture_pin_radius above half the pitch': ('fixture_pin_radius', 0.02,
                                                'pin_radius must be below half the pitch'),
    'fixture_plate of one hole': ('fixture_plate', [1, 20], 'fixture_plate must be 2 whole'),
    'fixture_plate of three numbers': ('fixture_plate', [5, 5, 5],
                                       'fixture_plate must be 2 whole'),
    'fixture_clamp_travel negative': ('fixture_clamp_travel', -0.1,
                                      'fixture_clamp_travel out of range'),
    'fixture_clamp_radius above pitch - pin_radius': ('fixture_clamp_radius', 0.03,
                                                      'clamp_radius must lie between'),
}


@pytest.mark.parametrize('name, value, reason', BAD_SERVICE_DEFAULTS.values(),
                         ids=BAD_SERVICE_DEFAULTS.keys())
def test_a_bad_service_default_is_refused_with_its_reason(client_node, grasp3_node, name, value,
                                                          reason):
    result = set_parameter(client_node, grasp3_node, name, value)
    assert not result.successful and reason in result.reason, result.reason
    assert '\n' not in result.reason


def test_unknown_algorithm_reason_names_the_choices(client_node, grasp3_node):
    result = set_parameter(client_node, grasp3_node, 'algorithm', 'quick')
    assert 'sweep' in result.reason and 'brute' in result.reason


def test_max_vertices_change_takes_effect_on_the_next_plan(client_node, client,
                                                           grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'max_vertices', 10).successful
    try:
        response = plan(client_node, client, DEFAULT_PART)          # 12 vertices
        assert not response.success
        assert 'more than the limit of 10' in response.message
    finally:
        assert set_parameter(client_node, grasp3_node, 'max_vertices', 1000).successful
    assert plan(client_node, client, DEFAULT_PART).success


def test_planarity_tolerance_change_takes_effect(client_node, client, grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'planarity_tolerance', 1e-4).successful
    refused = plan(client_node, client, WARPED)
    assert not refused.success and 'not planar' in refused.message
    assert set_parameter(client_node, grasp3_node, 'planarity_tolerance', 1e-3).successful
    accepted = plan(client_node, client, WARPED)
    assert accepted.success, accepted.message


def test_algorithm_change_gives_the_same_optimum(client_node, client, grasp3_node):
    sweep = plan(client_node, client, DEFAULT_PART).grasp
    assert set_parameter(client_node, grasp3_node, 'algorithm', 'brute').successful
    try:
        brute = plan(client_node, client, DEFAULT_PART).grasp
    finally:
        assert set_parameter(client_node, grasp3_node, 'algorithm', 'sweep').successful
    assert brute.rho_con == pytest.approx(sweep.rho_con, abs=1e-12)


def markers_after(node, grasp3, frame_id):
    """Publish the default part on the node's topic; the marker array it publishes."""
    got = []
    sub = node.create_subscription(MarkerArray, grasp3.name('grasp_markers'),
                                   lambda m: got.append(m), LATCHED_QOS)
    pub = node.create_publisher(PolygonStamped, grasp3.name('polygon'), 10)
    try:
        assert spin_until(node, lambda: pub.get_subscription_count() > 0, timeout=15)
        # Best-effort subscription: republish (a lost first message is no answer).
        for _ in range(6):
            pub.publish(polygon_msg_from_points(DEFAULT_PART, frame_id))
            if spin_until(node, lambda: any(m.markers[0].header.frame_id == frame_id
                                            for m in got), timeout=0.5):
                break
        return [m for m in got if m.markers[0].header.frame_id == frame_id]
    finally:
        node.destroy_subscription(sub)
        node.destroy_publisher(pub)


def test_marker_scale_and_publish_markers_take_effect(client_node, grasp3_node):
    assert set_parameter(client_node, grasp3_node, 'marker_scale', 0.02).successful
    arrays = markers_after(client_node, grasp3_node, 'scaled')
    assert arrays, 'no markers published'
    arrows = [m for m in arrays[-1].markers if m.ns == 'contacts']
    assert [a.scale.x for a in arrows] == pytest.approx([0.02] * 3)
    assert all(a.type == Marker.ARROW for a in arrows)

    assert set_parameter(client_node, grasp3_node, 'publish_markers', False).successful
    try:
        assert markers_after(client_node, grasp3_node, 'silent') == []
    finally:
        assert set_parameter(client_node, grasp3_node, 'publish_markers', True).successful


def test_params_file_sets_the_start_values(client_node, tmp_path):
    params = tmp_path / 'grasp3.yaml'
    params.write_text('/**:\n  ros__parameters:\n    max_vertices: 8\n    algorithm: brute\n')
    node = NodeProcess('--params-file', str(params))
    try:
        response = plan(client_node, plan_client(client_node, node), DEFAULT_PART, tries=3)
        assert not response.success
        assert 'more than the limit of 8' in response.message
    finally:
        assert node.stop() == 0, node.stderr


def test_installed_params_file_matches_the_defaults(client_node):
    prefix = node_executable().parents[2]
    installed = prefix / 'share' / 'grasp3' / 'config' / 'grasp3.yaml'
    node = NodeProcess('--params-file', str(installed))
    try:
        response = plan(client_node, plan_client(client_node, node), DEFAULT_PART, tries=3)
        assert response.success and response.grasp.force_closure
        assert response.grasp.rho_con == pytest.approx(np.cos(np.radians(67.5)), abs=1e-9)
    finally:
        assert node.stop() == 0, node.stderr


@pytest.mark.parametrize('override, message', [
    ('max_vertices:=1', 'max_vertices'),
    ('algorithm:=quick', 'algorithm must be one of'),
    ('fixture_pin_radius:=0.02', 'parameters fixture_*: pin_radius must be below half'),
])
def test_bad_start_value_ends_the_node_with_one_line(override, message):
    node = NodeProcess('-p', override)
    status = node.wait_exit(timeout=20)
    assert status == 2
    assert message in node.stderr
    assert 'Traceback' not in node.stderr


def test_the_yaml_and_the_descriptor_name_every_algorithm():
    from grasp3_core import ALGORITHMS
    from grasp3_ros.params import _descriptor
    from ros_support import REPO
    text = (REPO / 'config' / 'grasp3.yaml').read_text()
    line = text[text.index('algorithm:'):text.index('max_vertices:')]     # with its comment
    descriptor = _descriptor('algorithm')
    for name in ALGORITHMS:
        assert f"'{name}'" in line, (name, line)
        assert f"'{name}'" in descriptor.description and name in descriptor.additional_constraints
