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
Shutdown and start-up misuse, across real processes.

SIGINT/SIGTERM in the middle of plans answer every request and goal ('node shutting down'),
kill the workers and exit 0; a wrongly typed or out-of-range start-up parameter ends the node
with one line and exit status 2.
"""

import os
import signal
import time

from grasp3_core import ALGORITHMS
from plans_support import request_of, star
from processes import gone
import pytest
import ros_support
from ros_support import HANG, NodeProcess, plan_client, serving, spin_until

ros_support.require_ros()

from grasp3.action import PlanGrasp as PlanGraspAction  # noqa: E402, I100
from rclpy.action import ActionClient  # noqa: E402

#: Ceiling on the node's exit after the signal: catches a hang (measured: docs/ros.md).
EXIT_CEILING = 10.0


def _worker_pids(node) -> list[int]:
    out = os.popen(f'ps -ww -o pid=,args= --ppid {node.process.pid}').read()
    return [int(line.split()[0]) for line in out.splitlines()
            if 'grasp3_core.runner._worker' in line]


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_signal_mid_plan_answers_every_request_and_goal(client_node, sig):  # noqa: F811
    node = NodeProcess('-p', 'algorithm:=brute', '-p', 'workers:=1')
    client = plan_client(client_node, node)
    assert serving(client_node, client)                           # up and serving
    workers = _worker_pids(node)
    assert len(workers) == 2                                      # 1 worker and 1 quick one
    actions = ActionClient(client_node, PlanGraspAction, node.name('plan_grasp'))
    assert actions.wait_for_server(timeout_sec=HANG)
    feedback: list = []
    goal = actions.send_goal_async(PlanGraspAction.Goal(
        polygon=request_of(star(600, 3)).polygon), feedback_callback=feedback.append)
    assert spin_until(client_node, goal.done, timeout=HANG) and goal.result().accepted
    result = goal.result().get_result_async()
    assert spin_until(client_node, lambda: any(f.feedback.phase == 'running'
                                               for f in feedback), timeout=HANG)
    queued = [client.call_async(request_of(star(600, seed))) for seed in (1, 2)]
    # both wait behind the goal's plan (the fair lane's one worker): their feedback-free wait
    assert node.wait_busy(0.2)
    assert not result.done() and not any(f.done() for f in queued)
    node.process.send_signal(sig)
    signalled = time.monotonic()
    assert spin_until(client_node, lambda: result.done() and all(f.done() for f in queued),
                      timeout=EXIT_CEILING)
    status = node.wait_exit(timeout=EXIT_CEILING)
    took = time.monotonic() - signalled
    assert status == 0, node.stderr
    assert took < EXIT_CEILING
    for response in (*(f.result() for f in queued), result.result().result):
        assert not response.success
        assert response.message == 'node shutting down'
    assert 'Traceback' not in node.stderr and 'never retrieved' not in node.stderr, node.stderr
    assert 'never awaited' not in node.stderr, node.stderr
    assert all(gone(pid) for pid in workers)
    actions.destroy()


@pytest.mark.parametrize('args, line', [
    (['-p', 'planarity_tolerance:=1'],
     'grasp3_node: error: parameter planarity_tolerance must be a double, got integer 1'),
    (['-p', 'algorithm:=3'],
     'grasp3_node: error: parameter algorithm must be a string, got integer 3'),
    (['-p', 'workers:=0'], 'grasp3_node: error: parameter workers must be in [1, 16], got 0'),
    (['-p', 'plan_timeout:=fast'],
     "grasp3_node: error: parameter plan_timeout must be a double, got string 'fast'"),
    (['-p', 'algorithm:=quick'],
     'grasp3_node: error: parameter algorithm must be one of '
     f"{', '.join(ALGORITHMS)}, got 'quick'"),
], ids=['int-for-double', 'int-for-string', 'out-of-range', 'string-for-double', 'unknown'])
def test_a_bad_start_up_parameter_is_one_line_and_exit_2(args, line):
    node = NodeProcess(*args)
    assert node.wait_exit(timeout=20) == 2
    assert node.stderr.strip() == line
    assert node.stdout == ''


def test_a_wrongly_typed_params_file_value_is_one_line_and_exit_2(tmp_path):
    params = tmp_path / 'grasp3.yaml'
    params.write_text('/**:\n  ros__parameters:\n    planarity_tolerance: 1\n')
    node = NodeProcess('--params-file', str(params))
    assert node.wait_exit(timeout=20) == 2
    assert node.stderr.strip() == ('grasp3_node: error: parameter planarity_tolerance must be '
                                   'a double, got integer 1')
