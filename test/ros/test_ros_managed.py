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
The managed node (``grasp3_node --lifecycle``), driven with ``ros2 lifecycle set/get``.

Unconfigured at start (no workers, no services); configure starts the workers and
``/diagnostics``; activate offers the services and actions; deactivate answers a goal in
flight ``node deactivating`` and withdraws them; cleanup kills the workers; shutdown ends it.
"""

import os
import subprocess

from grasp3_core import DEFAULT_PART
from plans_support import request_of, star
import pytest
import ros_support
from ros_support import (call, HANG, NodeProcess, plan_client, require_ros2_tools,
                         ros2_environment, serving, spin_until, wait_for)

ros_support.require_ros()

from action_msgs.msg import GoalStatus  # noqa: E402, I100
from grasp3.action import PlanGrasp as PlanGraspAction  # noqa: E402
from rclpy.action import ActionClient  # noqa: E402


@pytest.fixture(scope='module', autouse=True)
def ros2_daemon():
    """
    Stop the ``ros2`` daemon of this domain after the module.

    ``ros2 lifecycle`` with ``--no-daemon`` missed the node now and then here (discovery in
    its short spin); with the daemon it finds it, and the daemon must not outlive the tests.
    """
    yield
    ros2 = require_ros2_tools()
    subprocess.run([str(ros2), 'daemon', 'stop'], env=ros2_environment(), capture_output=True,
                   timeout=HANG, stdin=subprocess.DEVNULL)


def workers_of(node):
    out = subprocess.run(['ps', '-ww', '-o', 'pid=,args=', '--ppid', str(node.process.pid)],
                         capture_output=True, text=True).stdout
    return [int(line.split()[0]) for line in out.splitlines() if 'runner._worker' in line]


def lifecycle(*args):
    """Run ``ros2 lifecycle ARGS`` until it finds the node; give its stdout."""
    ros2 = require_ros2_tools()

    def run():
        return subprocess.run([str(ros2), 'lifecycle', *args], env=ros2_environment(),
                              capture_output=True, text=True, timeout=HANG,
                              stdin=subprocess.DEVNULL)
    out = wait_for(lambda: (lambda o: o if 'Node not found' not in o.stderr else None)(run()),
                   timeout=HANG)
    assert out and out.returncode == 0, out and out.stdout + out.stderr
    return out.stdout.strip()


def state_of(node):
    """Give the node's lifecycle state label, once ``ros2 lifecycle get`` finds it."""
    found = wait_for(lambda: _state(node), timeout=HANG)
    assert found, f'ros2 lifecycle get found no {node.node_name}'
    return found


def _state(node):
    ros2 = require_ros2_tools()
    out = subprocess.run([str(ros2), 'lifecycle', 'get', node.node_name],
                         env=ros2_environment(), capture_output=True, text=True, timeout=HANG,
                         stdin=subprocess.DEVNULL).stdout.strip()
    return out.split()[0] if out and out.split()[-1].strip('[]').isdigit() else None


def services_of(client_node, node):
    """Give the node's plan services (its own, not the test's clients of them)."""
    try:
        names = {n for n, _ in client_node.get_service_names_and_types_by_node(
            'grasp3', node.namespace)}
    except Exception:   # noqa: BLE001 -- the node is not discovered yet (or gone)
        return set()
    return {n for n in names if n.startswith(node.namespace + '/plan_') and '/_action/' not in n}


def change_state(client_node, node, label):
    """Ask the node's ``change_state`` service for a transition by label (rclpy, no CLI)."""
    from lifecycle_msgs.msg import Transition
    from lifecycle_msgs.srv import ChangeState
    client = client_node.create_client(ChangeState, node.name('grasp3/change_state'))
    try:
        return call(client_node, client, ChangeState.Request(
            transition=Transition(label=label))).success
    finally:
        client_node.destroy_client(client)


def current_state(client_node, node):
    """Ask the node's ``get_state`` service for its state label (rclpy, no CLI)."""
    from lifecycle_msgs.srv import GetState
    client = client_node.create_client(GetState, node.name('grasp3/get_state'))
    try:
        return call(client_node, client, GetState.Request()).current_state.label
    finally:
        client_node.destroy_client(client)


@pytest.fixture
def managed():
    require_ros2_tools()        # skipped before the node starts (a node stopped mid-start: 130)
    node = NodeProcess('-p', 'algorithm:=brute', '-p', 'plan_timeout:=600.0',
                       options=('--lifecycle',))
    yield node
    assert node.stop() == 0, node.stderr
    assert 'Traceback' not in node.stderr, node.stderr


def test_configure_activate_deactivate_cleanup_shutdown(client_node, managed):
    assert state_of(managed) == 'unconfigured'
    assert workers_of(managed) == [] and services_of(client_node, managed) == set()
    assert lifecycle('set', managed.node_name, 'configure') == 'Transitioning successful'
    assert wait_for(lambda: len(workers_of(managed)) == 3)          # 2 workers and 1 quick
    assert services_of(client_node, managed) == set()
    assert lifecycle('set', managed.node_name, 'activate') == 'Transitioning successful'
    assert current_state(client_node, managed) == 'active'
    client = plan_client(client_node, managed)
    assert serving(client_node, client)
    assert call(client_node, client, request_of(DEFAULT_PART)).success
    assert spin_until(client_node, lambda: len(services_of(client_node, managed)) == 4,
                      timeout=HANG)
    # deactivate with a goal in flight: answered, withdrawn, the workers stay
    actions = ActionClient(client_node, PlanGraspAction, managed.name('plan_grasp'))
    assert actions.wait_for_server(timeout_sec=HANG)
    sent = actions.send_goal_async(PlanGraspAction.Goal(polygon=request_of(star(600)).polygon))
    assert spin_until(client_node, sent.done, timeout=HANG) and sent.result().accepted
    result = sent.result().get_result_async()
    assert managed.wait_busy(0.2)                                   # brute on 600: seconds
    workers = workers_of(managed)
    assert lifecycle('set', managed.node_name, 'deactivate') == 'Transitioning successful'
    assert spin_until(client_node, result.done, timeout=HANG)
    assert result.result().status == GoalStatus.STATUS_ABORTED
    assert result.result().result.message == 'node deactivating'
    assert current_state(client_node, managed) == 'inactive'
    assert spin_until(client_node, lambda: not services_of(client_node, managed), timeout=HANG)
    assert len(workers_of(managed)) == 3
    actions.destroy()
    # activate again: serving again; then cleanup and shutdown
    assert change_state(client_node, managed, 'activate')
    assert serving(client_node, plan_client(client_node, managed))
    assert change_state(client_node, managed, 'deactivate')
    assert change_state(client_node, managed, 'cleanup')
    assert wait_for(lambda: not any(os.path.exists(f'/proc/{p}') for p in workers))
    assert workers_of(managed) == []
    assert lifecycle('get', managed.node_name).startswith('unconfigured')
    assert change_state(client_node, managed, 'shutdown')
    assert managed.wait_exit(timeout=HANG) == 0                   # finalized: the process ends


def test_sigint_stops_an_active_managed_node_cleanly(client_node, managed):
    assert change_state(client_node, managed, 'configure')
    assert change_state(client_node, managed, 'activate')
    assert serving(client_node, plan_client(client_node, managed))
    workers = workers_of(managed)
    assert len(workers) == 3
    assert managed.stop() == 0, managed.stderr
    assert wait_for(lambda: not any(os.path.exists(f'/proc/{p}') for p in workers))
