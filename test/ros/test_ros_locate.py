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
The locate_part service and action, against the node as a process with a catalogue.

The right part and pose for moved, noisy outlines (in a plane of the frame, tilted, a cloud's);
the answer is ``grasp3 locate --json``'s on the same points; an unknown outline is ``part ''``
with the candidates, not a wrong part; bad requests, no or a bad catalogue, a locate past
``plan_timeout``: ``success`` false with one line; the markers; a goal answers as the service.
"""

import json
import math
import subprocess
import sys

from cloud_support import xyz_cloud
import clouds
import locate_support
import numpy as np
from plans_support import star
from polygons import random_star
import pytest
import ros_support
from ros_support import (call, FEEDBACK_FIELDS, HANG, matrix_of_quaternion, NodeProcess,
                         published_markers, set_parameter, spin_until)
from test_ros_cloud import publish_cloud

ros_support.require_ros()

from action_msgs.msg import GoalStatus  # noqa: E402, I100
from geometry_msgs.msg import Vector3  # noqa: E402
from grasp3.action import LocatePart as LocatePartAction  # noqa: E402
from grasp3.srv import LocatePart  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
from rclpy.action import ActionClient  # noqa: E402

#: Fields of the JSON that are times (they differ between two runs).
TIMES = ('time_s', 'load_s')
#: A spiky 1000-vertex part 5 cm across, unlike every model (test_ros_gripper's SLOW).
SPIKY = random_star(np.random.default_rng(1007), 1000) * 0.025


@pytest.fixture(scope='module')
def catalogue_file(tmp_path_factory):
    path = tmp_path_factory.mktemp('known') / 'parts.json'
    locate_support.build(path)
    return path


@pytest.fixture(scope='module')
def node(catalogue_file):
    """Run the node with the catalogue and the cloud path (one process for this module)."""
    proc = NodeProcess('-p', f'catalogue:={catalogue_file}', '-p', 'cloud_enabled:=true')
    yield proc
    status = proc.stop()
    assert status == 0, f'node exit status {status}; stderr:\n{proc.stderr}'
    assert 'Traceback' not in proc.stderr, proc.stderr
    assert f'catalogue {catalogue_file} (5 models; three-finger, parallel)' in proc.stderr


@pytest.fixture(scope='module')
def client(client_node, node):
    return client_node.create_client(LocatePart, node.name('locate_part'))


def request(points, frame_id='cell', **fields):
    return LocatePart.Request(polygon=polygon_msg_from_points(points, frame_id), **fields)


def placed(pose_msg, model_xy):
    """Map model points (x, y, 0) by a ``geometry_msgs/Pose``: (k, 3)."""
    R = matrix_of_quaternion(pose_msg.orientation)
    p = pose_msg.position
    return np.c_[model_xy, np.zeros(len(model_xy))] @ R.T + [p.x, p.y, p.z]


def without_times(location_json):
    d = json.loads(location_json)
    for key in TIMES:
        assert d.pop(key) >= 0
    return d


def test_goal_and_result_are_the_service_request_and_response():
    assert (LocatePartAction.Goal.get_fields_and_field_types()
            == LocatePart.Request.get_fields_and_field_types())
    assert (LocatePartAction.Result.get_fields_and_field_types()
            == LocatePart.Response.get_fields_and_field_types())
    assert LocatePartAction.Feedback.get_fields_and_field_types() == FEEDBACK_FIELDS


def test_interface_show_prints_the_locate_part_service():
    ros2 = ros_support.require_ros2_tools()
    p = subprocess.run([str(ros2), 'interface', 'show', 'grasp3/srv/LocatePart'],
                       env=ros_support.ros2_environment(), capture_output=True, text=True,
                       timeout=HANG, stdin=subprocess.DEVNULL)
    assert p.returncode == 0, p.stderr
    request_text, response_text = p.stdout.split('\n---\n')
    assert 'geometry_msgs/PolygonStamped polygon' in request_text and 'float64 noise' in (
        request_text)
    assert 'grasp3/PartLocation location' in response_text
    for line in ('grasp3/PartScore score', 'grasp3/GraspCheck[] checks', 'string part'):
        assert line in response_text


@pytest.mark.parametrize('name, pose', [('tab_notched', (0.3, -0.2, 2.5)),
                                        ('bracket_mirror', (-0.4, 0.1, -1.2)),
                                        ('square', (0.05, 0.6, 0.3))])
def test_a_moved_noisy_outline_is_its_part_where_it_lies(client_node, client, name, pose):
    seen = locate_support.observed(name, *pose, noise=0.001)
    response = call(client_node, client, request(np.c_[seen, np.full(len(seen), 0.7)]),
                    tries=2)
    assert response.success, response.message
    loc = response.location
    assert loc.part == name and loc.header.frame_id == 'cell', response.message
    assert response.message.startswith(f'part {name} at (')
    # the pose in the frame (metres, radians), up to the part's symmetry: within the noise
    poses = [loc.pose, *loc.equivalent_poses]
    errors = [(math.hypot(p.position.x - pose[0], p.position.y - pose[1]),
               locate_support.angle_error(
                   2 * math.atan2(p.orientation.z, p.orientation.w), pose[2])) for p in poses]
    assert min(e[0] for e in errors) < 1e-3 and min(e[1] for e in errors) < math.radians(0.5)
    assert all(abs(p.position.z - 0.7) < 1e-6 for p in poses)      # float32 in the message
    assert len(poses) == {'square': 4}.get(name, 1)
    assert loc.score.inliers >= 0.85 and loc.score.coverage >= 0.85
    assert loc.score.noise == pytest.approx(0.001, rel=0.5)
    assert loc.candidates and loc.candidates[0] != name and loc.score.margin > 0
    # every stored grasp moved there and checked on what was seen
    assert [c.hand for c in loc.checks] == list(locate_support.HANDS)
    assert all(c.checked and c.within_tolerance for c in loc.checks if c.hand == 'parallel')
    model = locate_support.models()[name]
    outline = [[p.x, p.y, p.z] for p in loc.model_outline.points]
    np.testing.assert_allclose(placed(loc.pose, model), outline, atol=1e-6)


def test_the_answer_is_grasp3_locate_json_on_the_same_points(client_node, client,
                                                             catalogue_file, tmp_path):
    seen = locate_support.observed('tab', 0.1, 0.2, -2.0, noise=0.0005, seed=5)
    response = call(client_node, client, request(seen), tries=2)
    assert response.success and response.location.part == 'tab', response.message
    points = np.asarray(seen, np.float32).astype(float)     # what the message carries
    obs = tmp_path / 'seen.json'
    obs.write_text(json.dumps({'vertices': points.tolist()}))
    cli = subprocess.run([sys.executable, '-m', 'grasp3_cli', 'locate', str(catalogue_file),
                          str(obs), '--json'], capture_output=True, text=True, timeout=HANG)
    assert cli.returncode == 0, cli.stderr
    assert without_times(response.location.location_json) == without_times(cli.stdout)


def test_an_unknown_outline_is_no_part_not_a_wrong_one(client_node, client):
    for points in (star(40) * 0.05, locate_support.models()['tab'] * 1.15):
        response = call(client_node, client, request(points), tries=2)
        assert response.success, response.message
        loc = response.location
        assert loc.part == '' and loc.planned_on == '' and loc.candidates
        assert response.message.startswith(f'no model of 5 fits (best: {loc.candidates[0]}, ')
        assert not (loc.score.inliers >= 0.85 and loc.score.coverage >= 0.85)
        assert not loc.equivalent_poses and not loc.model_outline.points and not loc.grippers
        assert not any(c.checked for c in loc.checks) and not loc.three_finger.force_closure
        assert (loc.pose.position.x, loc.pose.orientation.w) == (0.0, 1.0)


@pytest.mark.parametrize('fields, message', [
    ({'frame_id': ''}, 'polygon header.frame_id is empty'),
    ({'points': [[0, 0], [1, 0]]}, 'at least 3 vertices'),
    ({'points': [[0, 0], [1, 1], [1, 0], [0, 1]]}, 'cross'),
    ({'noise': -0.001}, 'noise'),
    ({'noise': math.nan}, 'noise'),
    ({'up': Vector3(x=1.0)}, "lies in the polygon's plane"),
    ({'up': Vector3(z=math.inf)}, 'up has a non-finite coordinate (0, 0, inf)'),
    ({'points': [[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0.05], [0, 0.1, 0]]}, 'points are not planar'),
])
def test_a_bad_request_is_success_false_with_one_line(client_node, client, fields, message):
    points = fields.pop('points', locate_support.models()['tab'])
    response = call(client_node, client, request(points, **fields), tries=2)
    assert not response.success and message in response.message, response.message
    assert '\n' not in response.message and 'np.' not in response.message
    loc = response.location
    assert loc.part == '' and math.isnan(loc.score.cost) and math.isnan(loc.pose.position.x)


def test_no_catalogue_or_a_bad_one(client_node, client, node, catalogue_file, tmp_path):
    bad = tmp_path / 'bad.json'
    bad.write_text('{"format": "grasp3-catalogue", "version": 99}')
    result = set_parameter(client_node, node, 'catalogue', str(bad))
    assert not result.successful and result.reason.startswith('parameter catalogue: ')
    assert 'newer than this grasp3 reads' in result.reason
    assert not set_parameter(client_node, node, 'catalogue', str(tmp_path / 'none')).successful
    gone = tmp_path / 'gone.json'
    gone.write_bytes(catalogue_file.read_bytes())
    assert set_parameter(client_node, node, 'catalogue', str(gone)).successful
    gone.unlink()
    response = call(client_node, client, request(locate_support.models()['tab']), tries=2)
    assert not response.success
    assert response.message == (f'cannot read the catalogue file {gone}: No such file or '
                                'directory')
    assert set_parameter(client_node, node, 'catalogue', '').successful
    try:
        response = call(client_node, client, request(locate_support.models()['tab']), tries=2)
    finally:
        assert set_parameter(client_node, node, 'catalogue', str(catalogue_file)).successful
    assert not response.success
    assert response.message.startswith("no catalogue: set the node's parameter catalogue")


def test_another_catalogue_is_read_when_set(client_node, client, node, catalogue_file,
                                            tmp_path):
    from grasp3_core import Catalogue
    small = tmp_path / 'square.json'
    small.write_text(json.dumps(Catalogue.build(
        {'square': locate_support.models()['square']}).to_dict()))
    assert set_parameter(client_node, node, 'catalogue', str(small)).successful
    try:
        response = call(client_node, client, request(locate_support.models()['tab']), tries=2)
        square = call(client_node, client, request(locate_support.models()['square']), tries=2)
    finally:
        assert set_parameter(client_node, node, 'catalogue', str(catalogue_file)).successful
    assert response.success and response.location.part == '', response.message
    assert response.message.startswith('no model of 1 fits')
    assert square.location.part == 'square' and not square.location.checks
    back = call(client_node, client, request(locate_support.models()['tab']), tries=2)
    assert back.location.part == 'tab', back.message


def test_warm_ups_queue_at_most_one_per_worker(monkeypatch):
    # (no node) however often the catalogue is set, the workers get at most one read each
    from types import SimpleNamespace

    from grasp3_ros import serving

    class Runner:
        workers = 2
        kinds: list = []

        def queued(self, kind):
            return self.kinds.count(kind)         # none of them runs here

        def submit(self, fn, *args, kind, **limits):
            assert limits == {'timeout': 7.0, 'memory_mb': 300}
            self.kinds.append(kind)

    monkeypatch.setattr(serving, 'settings_of',
                        lambda node: SimpleNamespace(plan_timeout=7.0, worker_memory_mb=300))
    server = SimpleNamespace(_node=None, runner=Runner())
    for _ in range(10):
        serving.Server.warm(server, print, 'parts.json')
    assert server.runner.kinds == [serving.WARM_UP] * 2


def test_a_locate_is_bounded_by_plan_timeout(client_node, client, node):
    # planning an unknown spiky 1000-vertex part for the parallel jaw takes about 1 s of CPU
    assert set_parameter(client_node, node, 'plan_timeout', 0.3).successful
    try:
        response = call(client_node, client, request(SPIKY, plan_unknown=True), timeout=HANG)
    finally:
        assert set_parameter(client_node, node, 'plan_timeout', 10.0).successful
    assert not response.success and 'timed out' in response.message, response.message
    assert call(client_node, client, request(locate_support.models()['tab']),
                tries=2).location.part == 'tab'


def test_publish_sends_the_markers_of_the_located_model(client_node, client, node):
    seen = locate_support.observed('tab_notched', 0.2, 0.1, 0.5)
    response, markers = published_markers(
        client_node, node.name('grasp_markers'),
        lambda: call(client_node, client, request(seen, frame_id='table', publish=True),
                     tries=2),
        'catalogue')
    assert response.success and response.location.part == 'tab_notched', response.message
    assert [m.ns for m in markers[:5]] == ['', 'polygon', 'catalogue', 'catalogue', 'catalogue']
    assert all(m.header.frame_id == 'table' for m in markers)
    model = markers[2]
    np.testing.assert_allclose([[p.x, p.y] for p in model.points[:-1]], seen, atol=1e-6)
    assert markers[4].text.startswith('tab_notched: cost ')
    assert {m.ns.split('/')[0] for m in markers[5:]} == set(locate_support.HANDS)


def test_a_goal_locates_as_the_service(client_node, client, node):
    action = ActionClient(client_node, LocatePartAction, node.name('locate_part'))
    try:
        assert action.wait_for_server(timeout_sec=HANG)
        seen = locate_support.observed('bracket', 0.0, 0.0, 1.0, noise=0.001)
        feedback = []
        goal = LocatePartAction.Goal(polygon=polygon_msg_from_points(seen, 'cell'))
        future = action.send_goal_async(goal, feedback_callback=lambda m: feedback.append(
            m.feedback))
        assert spin_until(client_node, future.done, timeout=HANG) and future.result().accepted
        result = future.result().get_result_async()
        assert spin_until(client_node, result.done, timeout=HANG)
        assert result.result().status == GoalStatus.STATUS_SUCCEEDED
        got = result.result().result
        bad = action.send_goal_async(LocatePartAction.Goal(
            polygon=polygon_msg_from_points([[0, 0], [1, 0]], 'cell')))
        assert spin_until(client_node, bad.done, timeout=HANG)
        aborted = bad.result().get_result_async()
        assert spin_until(client_node, aborted.done, timeout=HANG)
    finally:
        action.destroy()
    want = call(client_node, client, request(seen), tries=2)
    assert got.success and got.location.part == want.location.part == 'bracket'
    assert got.message == want.message
    assert without_times(got.location.location_json) == without_times(
        want.location.location_json)
    assert spin_until(client_node, lambda: feedback, timeout=HANG)
    assert {f.phase for f in feedback} <= {'queued', 'running', 'converting'}
    assert aborted.result().status == GoalStatus.STATUS_ABORTED
    assert not aborted.result().result.success
    assert 'at least 3 vertices' in aborted.result().result.message


def test_an_empty_polygon_locates_the_latest_cloud_outline(client_node, client, node):
    rotation, shift = clouds.pose(angle=0.4, tilt=0.3, shift=(0.05, -0.1, 0.8))
    # one of a mirror pair: the cloud's outline is seen from the right side
    model = locate_support.models()['bracket']
    points = clouds.top_face_cloud(model, n=5000, noise=0.0005, table=True, height=0.02,
                                   rotation=rotation, shift=shift, seed=2)
    publish_cloud(client_node, node, xyz_cloud(points, frame_id='camera'))
    response = call(client_node, client, request([], frame_id=''), tries=2)
    assert response.success, response.message
    loc = response.location
    assert loc.part == 'bracket' and loc.header.frame_id == 'camera', response.message
    # the model placed by the pose lies where the part is, in the outline's plane (half the
    # part's height above the table, docs/inputs.md), as the camera sees it
    middle = np.c_[model, np.full(len(model), 0.01)] @ rotation.T + shift
    assert np.abs(placed(loc.pose, model) - middle).max() < 0.003
    z = matrix_of_quaternion(loc.pose.orientation)[:, 2]
    assert z @ rotation[:, 2] > 0.999
