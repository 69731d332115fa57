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
The action plan_grasp (grasp3/action/PlanGrasp), against the node as a process.

Its goal and result are the service's request and response field for field; it plans like the
service, sends feedback while it plans, and a cancel stops the plan's worker at once.
"""

import math
import os
import time

from grasp3_core import DEFAULT_PART
from plans_support import request_of, star
import pytest
import ros_support
from ros_support import call, FEEDBACK_FIELDS, HANG, plan_client, set_parameter, spin_until

ros_support.require_ros()

from action_msgs.msg import GoalStatus  # noqa: E402, I100
from grasp3.action import PlanGrasp as PlanGraspAction  # noqa: E402
from grasp3.srv import PlanGrasp  # noqa: E402
from rclpy.action import ActionClient  # noqa: E402


def test_goal_and_result_are_the_service_request_and_response():
    assert (PlanGraspAction.Goal.get_fields_and_field_types()
            == PlanGrasp.Request.get_fields_and_field_types())
    assert (PlanGraspAction.Result.get_fields_and_field_types()
            == PlanGrasp.Response.get_fields_and_field_types())
    assert PlanGraspAction.Feedback.get_fields_and_field_types() == FEEDBACK_FIELDS


@pytest.fixture(scope='module')
def actions(client_node, grasp3_node):  # noqa: F811
    a = ActionClient(client_node, PlanGraspAction, grasp3_node.name('plan_grasp'))
    assert a.wait_for_server(timeout_sec=20)
    yield a
    a.destroy()


def send(client_node, actions, goal, feedback=None):  # noqa: F811
    future = actions.send_goal_async(goal, feedback_callback=feedback)
    assert spin_until(client_node, future.done, timeout=HANG)
    handle = future.result()
    assert handle.accepted
    return handle


def test_a_goal_plans_as_the_service_does(client_node, actions, grasp3_node):  # noqa: F811
    fields = {'top_k': 3, 'mu': 0.3}
    handle = send(client_node, actions,
                  PlanGraspAction.Goal(polygon=request_of(DEFAULT_PART).polygon, **fields))
    result = handle.get_result_async()
    assert spin_until(client_node, result.done, timeout=HANG)
    assert result.result().status == GoalStatus.STATUS_SUCCEEDED
    got = result.result().result
    want = call(client_node, plan_client(client_node, grasp3_node),
                request_of(DEFAULT_PART, **fields))
    assert got.success and want.success
    assert got.message == want.message
    assert list(got.grasp.edges) == list(want.grasp.edges)
    assert got.grasp.rho_con == want.grasp.rho_con
    assert got.grasp.friction_quality == want.grasp.friction_quality
    assert [list(g.edges) for g in got.grasps] == [list(g.edges) for g in want.grasps]


def test_feedback_while_planning_and_cancel_stops_the_plan(  # noqa: F811
        client_node, actions, grasp3_node):  # noqa: F811
    assert set_parameter(client_node, grasp3_node, 'algorithm', 'brute').successful
    try:
        feedback = []
        handle = send(client_node, actions,
                      PlanGraspAction.Goal(polygon=request_of(star(600)).polygon),
                      feedback=lambda m: feedback.append(m.feedback))
        assert spin_until(client_node, lambda: any(f.phase == 'running' for f in feedback),
                          timeout=HANG)
        running = [f for f in feedback if f.phase == 'running'][-1]
        assert math.isnan(running.progress)            # brute reports no progress
        assert math.isnan(running.best) and math.isnan(running.gap)
        assert running.elapsed > 0 and 0 < running.time_left <= 10.0
        assert running.queue_position == 0 and running.waited <= running.elapsed
        elapsed = [f.elapsed for f in feedback]
        assert elapsed == sorted(elapsed)
        worker = [int(line.split()[0]) for line in os.popen(
            f'ps -ww -o pid=,%cpu=,args= --ppid {grasp3_node.process.pid}').read().splitlines()
            if 'grasp3_core.runner._worker' in line]
        cancel = handle.cancel_goal_async()
        asked = time.monotonic()
        result = handle.get_result_async()
        assert spin_until(client_node, lambda: cancel.done() and result.done(), timeout=HANG)
        assert time.monotonic() - asked < HANG
        assert result.result().status == GoalStatus.STATUS_CANCELED
        assert not result.result().result.success
        assert result.result().result.message == 'cancelled'
        alive = [p for p in worker if os.path.exists(f'/proc/{p}')]
        assert len(alive) < len(worker)      # the planning worker was killed
    finally:
        assert set_parameter(client_node, grasp3_node, 'algorithm', 'sweep').successful
    again = send(client_node, actions,
                 PlanGraspAction.Goal(polygon=request_of(DEFAULT_PART).polygon))
    result = again.get_result_async()
    assert spin_until(client_node, result.done, timeout=HANG)
    assert result.result().result.success


def test_a_bad_goal_is_aborted_with_the_reason(client_node, actions):  # noqa: F811
    handle = send(client_node, actions, PlanGraspAction.Goal(
        polygon=request_of([[0, 0], [1, 1], [1, 0], [0, 1]]).polygon))
    result = handle.get_result_async()
    assert spin_until(client_node, result.done, timeout=HANG)
    assert result.result().status == GoalStatus.STATUS_ABORTED
    assert result.result().result.message == 'edges 0 and 2 cross'
