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
The actions plan_fingers, plan_fixture and plan_gripper_grasp, against the node as a process.

Each goal and result is its service's request and response field for field; a goal is planned
as the service plans the request (the results are equal, field for field), feedback says the
phase (``queued``, ``running``) and the seconds elapsed, a cancel during a long plan kills its
worker and ends the goal CANCELED (the worker is replaced: the next goal is planned), a bad
goal is ABORTED with the service's message, a goal past its time limit streams its best so
far and its gap and ends with an anytime answer (certified false), and a signal aborts a
goal in flight with ``node shutting down``.
"""

import math
import os
import signal
import time

import numpy as np
from plans_support import star
from polygons import random_star
import pytest
import ros_support
from ros_support import call, FEEDBACK_FIELDS, HANG, NodeProcess, set_parameter, spin_until

ros_support.require_ros()

from action_msgs.msg import GoalStatus  # noqa: E402, I100
from grasp3.action import PlanFingers as PlanFingersAction  # noqa: E402
from grasp3.action import PlanFixture as PlanFixtureAction  # noqa: E402
from grasp3.action import PlanGripperGrasp as PlanGripperGraspAction  # noqa: E402
from grasp3.srv import PlanFingers, PlanFixture, PlanGripperGrasp  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
from rclpy.action import ActionClient  # noqa: E402

#: The actions: name -> (action type, service type).
ACTIONS = {'plan_fingers': (PlanFingersAction, PlanFingers),
           'plan_fixture': (PlanFixtureAction, PlanFixture),
           'plan_gripper_grasp': (PlanGripperGraspAction, PlanGripperGrasp)}
L_SHAPE = [[0, 0], [0.2, 0], [0.2, 0.1], [0.1, 0.1], [0.1, 0.2], [0, 0.2]]
RECT = [[0.2, 0.1], [0.3, 0.1], [0.3, 0.15], [0.2, 0.15]]
#: A pentagon whose gripper plans take about 0.1-0.2 s (test_ros_gripper.py's).
PENT = [[0.0, 0.0], [0.05, 0.004], [0.06, 0.04], [0.025, 0.06], [-0.01, 0.035]]
#: Long plans (far past the default plan_timeout of 10 s here): m = 6 on 400 candidates, and
#: the complete fixture search of a 200-vertex part (about 4 cm) on the default 20 x 20 plate.
LONG = {'plan_fingers': (L_SHAPE, {'m': 6, 'spacing': 0.002}),
        'plan_fixture': (star(200) * 0.04, {})}
#: A plan_timeout long enough that only the cancel can stop them.
LONG_TIMEOUT = 600.0


def _goal(name, points, frame_id='part', **fields):
    return ACTIONS[name][0].Goal(polygon=polygon_msg_from_points(points, frame_id), **fields)


def _request(name, points, frame_id='part', **fields):
    return ACTIONS[name][1].Request(polygon=polygon_msg_from_points(points, frame_id), **fields)


def _plain(value):
    """Give a message as nested lists and dicts, NaN as the string 'nan' (NaN != NaN)."""
    if hasattr(value, 'get_fields_and_field_types'):
        return {f: _plain(getattr(value, f)) for f in value.get_fields_and_field_types()}
    if isinstance(value, (list, tuple)) or type(value).__name__ in ('array', 'ndarray'):
        return [_plain(v) for v in value]
    if isinstance(value, float) and math.isnan(value):
        return 'nan'
    return value


def _workers(node):
    """Give the pids of the node's worker processes."""
    return [int(line.split()[0]) for line in os.popen(
        f'ps -ww -o pid=,args= --ppid {node.process.pid}').read().splitlines()
        if 'grasp3_core.runner._worker' in line]


@pytest.mark.parametrize('name', sorted(ACTIONS))
def test_goal_and_result_are_the_service_request_and_response(name):
    action, service = ACTIONS[name]
    assert (action.Goal.get_fields_and_field_types()
            == service.Request.get_fields_and_field_types())
    assert (action.Result.get_fields_and_field_types()
            == service.Response.get_fields_and_field_types())
    assert action.Feedback.get_fields_and_field_types() == FEEDBACK_FIELDS


@pytest.fixture(scope='module')
def clients(client_node, grasp3_node):
    made = {}
    for name, (action, service) in ACTIONS.items():
        made[name] = (ActionClient(client_node, action, grasp3_node.name(name)),
                      client_node.create_client(service, grasp3_node.name(name)))
        assert made[name][0].wait_for_server(timeout_sec=20), name
    yield made
    for a, _ in made.values():
        a.destroy()


def send(client_node, action, goal, feedback=None):
    future = action.send_goal_async(goal, feedback_callback=feedback)
    assert spin_until(client_node, future.done, timeout=HANG)
    handle = future.result()
    assert handle.accepted
    return handle


def result_of(client_node, handle):
    future = handle.get_result_async()
    assert spin_until(client_node, future.done, timeout=HANG)
    return future.result().status, future.result().result


@pytest.mark.parametrize('name, points, fields', [
    ('plan_fingers', L_SHAPE, {'m': 5, 'spacing': 0.025, 'top_k': 3}),
    ('plan_fixture', RECT, {'plate_width': 6, 'plate_height': 3, 'top_k': 3}),
    ('plan_gripper_grasp', PENT, {'hand': 'three-jaw', 'top_k': 3}),
])
def test_a_goal_plans_as_the_service_does(client_node, clients, name, points, fields):
    action, service = clients[name]
    feedback = []
    handle = send(client_node, action, _goal(name, points, **fields),
                  feedback=lambda m: feedback.append(m.feedback))
    status, got = result_of(client_node, handle)
    assert status == GoalStatus.STATUS_SUCCEEDED, got.message
    want = call(client_node, service, _request(name, points, **fields))
    assert got.success and want.success, want.message
    assert _plain(got) == _plain(want)
    # feedback goes out at once when the goal starts: at least one, even for a short plan
    assert spin_until(client_node, lambda: feedback, timeout=HANG)
    assert {f.phase for f in feedback} <= {'queued', 'running', 'converting'}
    elapsed = [f.elapsed for f in feedback]
    assert elapsed == sorted(elapsed) and elapsed[0] >= 0


@pytest.mark.parametrize('name', sorted(LONG))
def test_cancel_during_a_long_plan_stops_its_worker(client_node, clients, grasp3_node, name):
    action, service = clients[name]
    points, fields = LONG[name]
    assert set_parameter(client_node, grasp3_node, 'plan_timeout', LONG_TIMEOUT).successful
    try:
        feedback = []
        handle = send(client_node, action, _goal(name, points, **fields),
                      feedback=lambda m: feedback.append(m.feedback))
        assert spin_until(client_node, lambda: any(f.phase == 'running' for f in feedback),
                          timeout=HANG)
        assert grasp3_node.wait_busy(0.2)       # it really plans
        running = [f for f in feedback if f.phase == 'running'][-1]
        assert running.elapsed >= 0 and 0 < running.time_left <= LONG_TIMEOUT
        worker = _workers(grasp3_node)
        cancel = handle.cancel_goal_async()
        asked = time.monotonic()
        status, result = result_of(client_node, handle)
        assert spin_until(client_node, cancel.done, timeout=HANG)
        took = time.monotonic() - asked
        assert status == GoalStatus.STATUS_CANCELED, result.message
        assert not result.success and result.message == 'cancelled'
        assert took < HANG
        alive = [p for p in worker if os.path.exists(f'/proc/{p}')]
        assert len(alive) < len(worker)         # the planning worker was killed
    finally:
        assert set_parameter(client_node, grasp3_node, 'plan_timeout', 10.0).successful
    # the worker is replaced: a next goal and a next request are planned
    small = {'plan_fingers': (L_SHAPE, {'m': 4, 'spacing': 0.05}),
             'plan_fixture': (RECT, {'plate_width': 6, 'plate_height': 3})}[name]
    status, result = result_of(client_node, send(client_node, action, _goal(name, small[0],
                                                                            **small[1])))
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    assert call(client_node, service, _request(name, small[0], **small[1])).success


#: Anytime goals, each several times ANYTIME_LIMIT of CPU to certify: m = 6 on 400
#: candidates, a 200-vertex star of 6 cm on the default plate (3.5 s, 161 classes), and a
#: spiky 1000-vertex gripper part with disk tips of 0.5 mm (minutes; point tips: about 1 s).
ANYTIME = {'plan_fingers': LONG['plan_fingers'],
           'plan_fixture': (star(200) * 0.06, {}),
           'plan_gripper_grasp': (random_star(np.random.default_rng(1007), 1000) * 0.025,
                                  {'finger_radius': 0.0005})}
#: Seconds: the goals' time limit (feedback every 0.25 s: a few while they run).
ANYTIME_LIMIT = 0.8


def _certified_best(name, result):
    """Give a result's certified flag and best epsilon (NaN: none found)."""
    if name == 'plan_gripper_grasp':
        g = result.grasp
        return g.certified, g.epsilon if g.feasible else math.nan
    best = result.epsilon if name == 'plan_fingers' else (
        result.epsilons[0] if result.count else math.nan)
    return result.certified, best


@pytest.mark.parametrize('name', sorted(ANYTIME))
def test_a_goal_streams_its_best_and_gap_and_ends_at_its_time_limit(client_node, clients,
                                                                    name):
    action, _ = clients[name]
    points, fields = ANYTIME[name]
    feedback = []
    handle = send(client_node, action, _goal(name, points, time_limit=ANYTIME_LIMIT, **fields),
                  feedback=lambda m: feedback.append(m.feedback))
    status, result = result_of(client_node, handle)
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    certified, best = _certified_best(name, result)
    assert not certified and result.timed_out
    running = [f for f in feedback if f.phase == 'running']
    reported = [f for f in running if not math.isnan(f.gap)]
    assert reported, [(f.phase, f.best, f.gap) for f in feedback]
    bests = [f.best for f in reported if not math.isnan(f.best)]
    assert bests == sorted(bests)              # the best so far only improves
    assert all(b <= best + 1e-9 for b in bests)
    assert all(f.gap >= 0 for f in reported)


@pytest.mark.parametrize('name, points, fields, message', [
    ('plan_fingers', L_SHAPE, {'m': 3, 'spacing': 0.05}, 'm must be 4, 5 or 6'),
    ('plan_fixture', RECT, {'pin_radius': 0.02}, 'half the pitch'),
    ('plan_gripper_grasp', PENT, {'hand': 'four-jaw'}, 'four-jaw'),
    ('plan_fixture', [[0, 0], [1, 1], [1, 0], [0, 1]], {}, 'edges 0 and 2 cross'),
])
def test_a_bad_goal_is_aborted_with_the_services_message(client_node, clients, name, points,
                                                         fields, message):
    action, service = clients[name]
    status, result = result_of(client_node, send(client_node, action,
                                                 _goal(name, points, **fields)))
    assert status == GoalStatus.STATUS_ABORTED
    assert not result.success and message in result.message
    assert '\n' not in result.message and 'np.' not in result.message
    want = call(client_node, service, _request(name, points, **fields))
    assert _plain(result) == _plain(want)


@pytest.mark.slow       # a node of its own
def test_a_signal_aborts_a_goal_in_flight_with_node_shutting_down(client_node):
    node = NodeProcess('-p', f'plan_timeout:={LONG_TIMEOUT}')
    try:
        action = ActionClient(client_node, PlanFixtureAction, node.name('plan_fixture'))
        assert action.wait_for_server(timeout_sec=HANG)
        points, fields = LONG['plan_fixture']
        handle = send(client_node, action, _goal('plan_fixture', points, **fields))
        assert node.wait_busy(0.2)
        node.process.send_signal(signal.SIGINT)
        status, result = result_of(client_node, handle)
    finally:
        code = node.stop()
    assert status == GoalStatus.STATUS_ABORTED
    assert not result.success and result.message == 'node shutting down'
    assert code == 0 and 'Traceback' not in node.stderr, node.stderr
