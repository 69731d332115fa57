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
Split plans through the node (``split_plans``): the same answers, bounded, cancelled, fair.

One node with ``split_plans`` and small ``split_min_size`` (every request of the three kinds
splits when the 2 workers are idle): each kind's answer equals the same node's with
``split_plans`` false; the node's log says it split. A time limit during pieces is an
anytime answer; a cancel kills the pieces' workers; a quick request is answered while the
pieces run; SIGINT mid-split leaves no worker.
"""

import signal

from processes import children, HANG, wait_gone
import pytest
from ros_support import call, NodeProcess, plan, plan_client, set_parameter, spin_until

STAR = [[0.05 * x, 0.05 * y] for x, y in (
    (0.72, 0.13), (0.46, 0.52), (0.12, 0.63), (-0.28, 0.78), (-0.41, 0.31), (-0.86, 0.05),
    (-0.55, -0.33), (-0.2, -0.44), (0.08, -0.91), (0.45, -0.38), (0.93, -0.31))]
SPLIT = ('-p', 'workers:=2', '-p', 'split_plans:=true', '-p', 'split_min_size:=[3, 4, 1]',
         '-p', 'plan_timeout:=60.0')


@pytest.fixture(scope='module')
def split_node():
    node = NodeProcess(*SPLIT)
    yield node
    node.stop()


def _requests():
    from grasp3.srv import PlanFingers, PlanFixture, PlanGripperGrasp
    from grasp3_ros.conversions import polygon_msg_from_points
    poly = polygon_msg_from_points(STAR, 'part')
    return {
        'plan_gripper_grasp': (PlanGripperGrasp, PlanGripperGrasp.Request(
            polygon=poly, hand='parallel', max_opening=0.2, top_k=3),
            lambda r: (r.grasp.epsilon, r.grasp.certified, [g.epsilon for g in r.grasps],
                       [list(g.edges) for g in r.grasps])),
        'plan_fingers': (PlanFingers, PlanFingers.Request(polygon=poly, m=4, spacing=0.01,
                                                          top_k=3),
                         lambda r: (r.epsilon, r.certified, list(r.listed_epsilon),
                                    list(r.listed_candidates))),
        'plan_fixture': (PlanFixture, PlanFixture.Request(polygon=poly, top_k=3),
                         lambda r: (r.count, r.certified, list(r.epsilons),
                                    list(r.locator_edges))),
    }


@pytest.mark.parametrize('name', ['plan_gripper_grasp', 'plan_fingers', 'plan_fixture'])
def test_a_split_answer_is_the_unsplit_answer(client_node, split_node, name):
    srv, request, signature = _requests()[name]
    client = client_node.create_client(srv, split_node.name(name))
    answers = {}
    for split in (True, False):
        assert set_parameter(client_node, split_node, 'split_plans', split).successful
        response = call(client_node, client, request, timeout=HANG)
        assert response.success, response.message
        answers[split] = (response.message, signature(response))
    assert answers[True] == answers[False]
    assert set_parameter(client_node, split_node, 'split_plans', True).successful


def test_the_node_says_it_split_each_kind():
    node = NodeProcess(*SPLIT)
    from rclpy import create_node
    client_node = create_node('grasp3_split_log')
    try:
        for name, (srv, request, _) in _requests().items():
            client = client_node.create_client(srv, node.name(name))
            assert call(client_node, client, request, timeout=HANG).success
    finally:
        client_node.destroy_node()
        assert node.stop() == 0
    for name in _requests():
        assert f'{name}: split into 2 pieces' in node.stderr + node.stdout
    assert 'Traceback' not in node.stderr


def test_a_time_limit_during_pieces_is_an_anytime_answer(client_node, split_node):
    srv, request, _ = _requests()['plan_fingers']
    request.time_limit = 1e-6
    client = client_node.create_client(srv, split_node.name('plan_fingers'))
    response = call(client_node, client, request, timeout=HANG)
    assert response.success, response.message
    assert not response.certified and response.timed_out and response.gap > 0


def _long_fingers_goal():
    from grasp3.action import PlanFingers
    from grasp3_ros.conversions import polygon_msg_from_points
    return PlanFingers.Goal(polygon=polygon_msg_from_points(STAR, 'part'), m=6, spacing=0.002)


def test_a_cancel_kills_the_pieces_workers_and_a_quick_plan_is_served(client_node):
    from grasp3.action import PlanFingers
    from rclpy.action import ActionClient
    node = NodeProcess(*SPLIT)
    try:
        quick = plan_client(client_node, node)
        assert plan(client_node, quick, STAR, timeout=HANG, tries=3).success
        workers = children(node.process.pid)
        actions = ActionClient(client_node, PlanFingers, node.name('plan_fingers'))
        assert actions.wait_for_server(timeout_sec=HANG)
        sent = actions.send_goal_async(_long_fingers_goal())
        assert spin_until(client_node, sent.done, timeout=HANG) and sent.result().accepted
        handle = sent.result()
        result = handle.get_result_async()
        assert node.wait_busy(1.0, timeout=HANG)
        answer = plan(client_node, quick, STAR, timeout=HANG)
        assert answer.success and not result.done()         # served while the pieces run
        cancel = handle.cancel_goal_async()
        assert spin_until(client_node, result.done, timeout=HANG)
        assert spin_until(client_node, cancel.done, timeout=HANG)
        assert result.result().result.message == 'cancelled'
        gone = [pid for pid in workers if wait_gone(pid, timeout=5.0)]
        assert len(gone) >= 2, f'workers {workers}, killed {gone}'
    finally:
        assert node.stop() == 0
    assert 'plan_fingers: split into 2 pieces' in node.stderr + node.stdout


def test_sigint_during_pieces_leaves_no_worker(client_node):
    from grasp3.action import PlanFingers
    from rclpy.action import ActionClient
    node = NodeProcess(*SPLIT)
    quick = plan_client(client_node, node)
    assert plan(client_node, quick, STAR, timeout=HANG, tries=3).success
    actions = ActionClient(client_node, PlanFingers, node.name('plan_fingers'))
    assert actions.wait_for_server(timeout_sec=HANG)
    sent = actions.send_goal_async(_long_fingers_goal())
    assert spin_until(client_node, sent.done, timeout=HANG) and sent.result().accepted
    assert node.wait_busy(1.0, timeout=HANG)
    workers = children(node.process.pid)
    assert len(workers) >= 3
    assert node.stop(signal.SIGINT) == 0
    assert all(wait_gone(pid) for pid in workers)
    assert 'plan_fingers: split into 2 pieces' in node.stderr + node.stdout
