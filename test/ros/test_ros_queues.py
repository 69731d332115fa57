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
Fair, bounded queues through the node: the quick lane, busy answers, positions, diagnostics.

One node for the module: 2 workers, 1 quick worker, ``queue_limit`` 2, and a plan_timeout so
long that only a cancel ends the long goals (six fingers on 400 candidates: minutes). Claims
are orderings (answered while the long goals still run), never wall times.
"""

import math

from grasp3_core import DEFAULT_PART
from plans_support import request_of, star
import pytest
import ros_support
from ros_support import call, HANG, NodeProcess, plan_client, serving, spin_until

ros_support.require_ros()

from action_msgs.msg import GoalStatus  # noqa: E402, I100
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus  # noqa: E402
from grasp3.action import PlanFingers as PlanFingersAction  # noqa: E402
from grasp3.action import PlanFixture as PlanFixtureAction  # noqa: E402
from grasp3.srv import PlanFingers  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
from rclpy.action import ActionClient  # noqa: E402

QUEUE_LIMIT = 2
L_SHAPE = [[0, 0], [0.2, 0], [0.2, 0.1], [0.1, 0.1], [0.1, 0.2], [0, 0.2]]
#: A plan_fingers goal that runs until cancelled (plan_timeout is LONG_TIMEOUT here).
LONG = {'polygon': polygon_msg_from_points(L_SHAPE, 'part'), 'm': 6, 'spacing': 0.002}
LONG_TIMEOUT = 600.0
#: A fixture plan of about a second (100-vertex star, 6 cm, 20 x 20 plate): it is still
#: running when its first feedback arrives, so the goals behind it are seen waiting.
SLOW_FIXTURE = {'polygon': polygon_msg_from_points(star(100) * 0.06, 'plate'),
                'plate_width': 20, 'plate_height': 20}


@pytest.fixture(scope='module')
def node():
    proc = NodeProcess('-p', 'workers:=2', '-p', 'quick_workers:=1',
                       '-p', f'queue_limit:={QUEUE_LIMIT}', '-p', f'plan_timeout:={LONG_TIMEOUT}')
    yield proc
    status = proc.stop()
    assert status == 0, proc.stderr
    assert 'Traceback' not in proc.stderr, proc.stderr


@pytest.fixture(scope='module')
def finger_goals(client_node, node):
    action = ActionClient(client_node, PlanFingersAction, node.name('plan_fingers'))
    assert action.wait_for_server(timeout_sec=HANG)
    yield action
    action.destroy()


class Goal:
    """One goal sent: its handle, its feedback as it comes, its result future."""

    def __init__(self, client_node, action, goal):
        self.feedback = []
        future = action.send_goal_async(goal, feedback_callback=lambda m: self.feedback.append(
            m.feedback))
        assert spin_until(client_node, future.done, timeout=HANG)
        self.handle = future.result()
        assert self.handle.accepted
        self.result = self.handle.get_result_async()

    def last(self):
        return self.feedback[-1] if self.feedback else None

    def phase(self):
        return self.feedback[-1].phase if self.feedback else None


def long_goals(client_node, action, k):
    """Send k long finger goals; wait until two run (both workers) and the rest are queued."""
    goals = [Goal(client_node, action, PlanFingersAction.Goal(**LONG)) for _ in range(k)]
    assert spin_until(client_node, lambda: sum(g.phase() == 'running' for g in goals) == min(
        k, 2) and sum(g.phase() == 'queued' for g in goals) == k - min(k, 2), timeout=HANG), \
        [g.phase() for g in goals]
    return goals


def cancel_all(client_node, goals):
    for g in goals:
        g.handle.cancel_goal_async()
    assert spin_until(client_node, lambda: all(g.result.done() for g in goals), timeout=HANG)
    assert [g.result.result().status for g in goals] == [GoalStatus.STATUS_CANCELED] * len(goals)


@pytest.mark.parametrize('k', [2, 4])
def test_a_quick_request_is_answered_while_long_goals_fill_the_workers(client_node, node,
                                                                       finger_goals, k):
    client = plan_client(client_node, node)
    assert serving(client_node, client)
    goals = long_goals(client_node, finger_goals, k)
    try:
        response = call(client_node, client, request_of(star(60)), timeout=HANG)
        assert response.success, response.message
        assert not any(g.result.done() for g in goals)       # the quick lane answered it
        assert [g.phase() for g in goals].count('running') == 2
    finally:
        cancel_all(client_node, goals)


def test_a_full_queue_is_answered_busy_at_once_and_other_kinds_still_queue(client_node, node,
                                                                           finger_goals):
    goals = long_goals(client_node, finger_goals, 2 + QUEUE_LIMIT)
    fingers = client_node.create_client(PlanFingers, node.name('plan_fingers'))
    fixtures = ActionClient(client_node, PlanFixtureAction, node.name('plan_fixture'))
    try:
        assert fixtures.wait_for_server(timeout_sec=HANG)
        queued = [g for g in goals if g.phase() == 'queued']
        assert spin_until(client_node, lambda: sorted(g.last().queue_position for g in queued)
                          == [0, 1] and all(g.last().queue_length == 2 for g in queued),
                          timeout=HANG)
        waited = [g.last() for g in queued]
        assert all(0 < f.waited <= f.elapsed and f.time_left == LONG_TIMEOUT for f in waited)
        assert all(f.progress == 0.0 and math.isnan(f.best) for f in waited)
        # a flood of the same kind: every request answered busy, while the goals still run
        flood = [fingers.call_async(PlanFingers.Request(**LONG)) for _ in range(20)]
        assert spin_until(client_node, lambda: all(f.done() for f in flood), timeout=HANG)
        busy = f'busy: {QUEUE_LIMIT} plans queued for plan_fingers (queue_limit {QUEUE_LIMIT})'
        assert all(f.result().message.startswith(busy) for f in flood), flood[0].result()
        assert all(not f.result().success for f in flood)
        extra = Goal(client_node, finger_goals, PlanFingersAction.Goal(**LONG))
        assert spin_until(client_node, extra.result.done, timeout=HANG)
        assert extra.result.result().status == GoalStatus.STATUS_ABORTED
        assert extra.result.result().result.message.startswith(busy)
        assert not any(g.result.done() for g in goals)
        # another kind has a queue of its own, and the fair lane takes the kinds in turn: the
        # fixture goal goes before the second waiting finger goal
        other = Goal(client_node, fixtures, PlanFixtureAction.Goal(**SLOW_FIXTURE))
        assert spin_until(client_node, lambda: other.last() is not None, timeout=HANG)
        assert other.phase() == 'queued' and other.last().queue_position == 1
        assert spin_until(client_node, lambda: sorted(g.last().queue_position for g in queued)
                          == [0, 2], timeout=HANG)
        second = max(queued, key=lambda g: g.last().queue_position)
        for g in goals:
            if g.phase() == 'running':
                g.handle.cancel_goal_async()           # both workers free: the next two run
        # the freed workers take the first finger goal and the fixture goal; the second
        # finger goal waits while the fixture runs (seen then: once the fixture ends, its
        # worker takes the second goal at once)
        assert spin_until(client_node, lambda: other.phase() == 'running'
                          or other.result.done(), timeout=HANG)
        assert other.phase() == 'running', 'the fixture plan ended before it was seen running'
        assert not second.result.done() and second.phase() == 'queued'
        assert spin_until(client_node, other.result.done, timeout=HANG)
        assert other.result.result().result.success
    finally:
        cancel_all(client_node, [g for g in goals if not g.result.done()])
        client_node.destroy_client(fingers)
        fixtures.destroy()


def diagnostics(client_node, node, predicate):
    """Give the first ``/diagnostics`` of ``node`` whose statuses (by name) satisfy predicate."""
    got = []
    sub = client_node.create_subscription(DiagnosticArray, '/diagnostics', got.append, 10)
    prefix = node.node_name + ': '
    try:
        def found():
            for array in got:
                mine = {s.name[len(prefix):]: s for s in array.status if s.name.startswith(prefix)}
                if mine and predicate(mine):
                    return mine
            got.clear()
            return None
        assert spin_until(client_node, lambda: found() is not None, timeout=HANG)
        return found()
    finally:
        client_node.destroy_subscription(sub)


def values(status):
    return {kv.key: kv.value for kv in status.values}


def test_diagnostics_report_workers_queues_and_the_last_minutes_plans(client_node, node,
                                                                      finger_goals):
    client = plan_client(client_node, node)
    assert serving(client_node, client)
    assert call(client_node, client, request_of(DEFAULT_PART)).success
    status = diagnostics(client_node, node, lambda s: 'plan_grasp done' in values(s['plans']))
    assert set(status) == {'workers', 'queues', 'plans'}
    assert status['workers'].level == DiagnosticStatus.OK
    assert values(status['workers']) == {'alive': '3', 'workers': '2', 'quick_workers': '1'}
    assert status['workers'].message == '3 of 3 workers alive'
    plans = values(status['plans'])
    assert int(plans['plan_grasp done']) >= 1 and float(plans['plan_grasp last plan [s]']) > 0
    done = sum(int(v) for k, v in plans.items() if k.endswith(' done'))
    assert status['plans'].message.startswith(f'{done} done, ')    # over every kind
    before = int(plans.get('plan_fingers cancelled', 0))
    goals = long_goals(client_node, finger_goals, 2 + QUEUE_LIMIT)
    try:
        full = diagnostics(client_node, node, lambda s: s['queues'].level == DiagnosticStatus.WARN)
        q = values(full['queues'])
        assert q['plan_fingers queued'] == str(QUEUE_LIMIT)
        assert q['plan_fingers running'] == '2' and q['queue_limit'] == str(QUEUE_LIMIT)
        assert 'full (the next is answered busy): plan_fingers' in full['queues'].message
        busy = call(client_node, plan_client(client_node, node), request_of(DEFAULT_PART))
        assert busy.success                                  # plan_grasp: a queue of its own
    finally:
        cancel_all(client_node, goals)
    cancelled = diagnostics(client_node, node, lambda s: int(values(s['plans']).get(
        'plan_fingers cancelled', 0)) >= before + len(goals))
    assert cancelled['queues'].level == DiagnosticStatus.OK
