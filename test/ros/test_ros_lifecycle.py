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
The node process: starts from its installed executable, stops cleanly on a signal.

SIGINT and SIGTERM stop it with exit status 0 and no traceback, also in the middle of a plan.
A fresh node's first request is sent again when its answer is lost (``tries``): Fast DDS drops
a response whose client it has not matched within 100 ms, as happened once here under load
("plan_grasp did not answer within 20 s"; docs/ros.md).
"""

import os
import signal

from grasp3.srv import PlanGrasp
from grasp3_core import DEFAULT_PART
from grasp3_ros.conversions import polygon_msg_from_points
import numpy as np
from processes import catches, children, state
import pytest
import ros_support
from ros_support import NodeProcess, plan, plan_client, serving, wait_for


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_signal_stops_the_node_cleanly(client_node, sig):
    node = NodeProcess()
    assert plan(client_node, plan_client(client_node, node), DEFAULT_PART, tries=3).success
    status = node.stop(sig)
    assert status == 0, node.stderr
    assert 'Traceback' not in node.stderr, node.stderr


@pytest.mark.parametrize('after', [0.05, 0.2, 0.4])
@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_a_stop_while_the_node_starts_is_quiet(sig, after):
    """
    A signal while rclpy and the node import (before their handlers): no traceback.

    From the moment the script's first lines put in its start-up handler (SIGTERM caught):
    before that the interpreter itself is starting (its own KeyboardInterrupt; docs/ros.md,
    "Signals"), which a loaded machine stretches past 50 ms.
    """
    node = NodeProcess()
    wait_for(lambda: catches(node.process.pid, signal.SIGTERM) or not node.alive())
    wait_for(lambda: not node.alive(), after)         # rclpy and the node are importing
    status = node.stop(sig)
    assert 'Traceback' not in node.stderr, node.stderr
    # stopped while importing (128 + signal), killed before Python took the signal, or up
    assert status in (0, 128 + sig, -sig), (status, node.stderr)


def test_sigint_during_a_long_plan_exits_cleanly(client_node):
    node = NodeProcess('-p', 'algorithm:=brute')
    client = plan_client(client_node, node)
    assert serving(client_node, client)                           # up and serving
    t = np.linspace(0, 2 * np.pi, 300, endpoint=False)
    r = 1 + 0.3 * np.cos(7 * t)
    slow = polygon_msg_from_points(np.c_[r * np.cos(t), r * np.sin(t)], 'slow')
    client.call_async(PlanGrasp.Request(polygon=slow))             # not waited for
    assert node.wait_busy(), 'the node did not start the long plan'
    status = node.stop(signal.SIGINT, timeout=30)
    assert status == 0, node.stderr
    assert 'Traceback' not in node.stderr, node.stderr


def test_node_logs_where_it_listens(client_node):
    node = NodeProcess()
    assert plan(client_node, plan_client(client_node, node), DEFAULT_PART, tries=3).success
    assert node.stop() == 0
    assert f'planning polygons from {node.name("polygon")}' in node.stderr + node.stdout


def test_a_node_left_running_by_a_test_is_killed_with_its_workers():
    started = len(ros_support.STARTED)
    node = NodeProcess()
    assert wait_for(lambda: len(children(node.process.pid)) >= 1, timeout=30)
    workers = children(node.process.pid)
    assert ros_support.reap(started) == 1
    assert not node.alive()
    assert wait_for(lambda: not any(os.path.exists(f'/proc/{pid}') and
                                    'Z' not in state(pid) for pid in workers), timeout=10)
