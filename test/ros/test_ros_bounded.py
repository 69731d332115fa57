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
Bounded plans, across real processes.

A plan past plan_timeout is answered 'timed out', one past worker_memory_mb 'ran out of
memory', a long listing is cut at max_grasps ('truncated'); a small request and the parameter
services are answered while long plans hold every worker.
"""

import math

from grasp3_core import DEFAULT_PART
from plans_support import request_of, star
import pytest
import ros_support
from ros_support import call, HANG, NodeProcess, plan, plan_client, set_parameter, spin_until

ros_support.require_ros()

from grasp3_ros.params import LIMITS, MIN_WORKER_MEMORY_MB  # noqa: E402, I100


def friction_fields(g):
    return [g.mu, g.friction_quality, g.friction_lower_bound, g.friction_paper_bound,
            g.torque_length]


@pytest.fixture(scope='module')
def node():
    proc = NodeProcess('-p', 'algorithm:=brute', '-p', 'workers:=2', '-p', 'max_vertices:=5000',
                       '-p', f'worker_memory_mb:={MIN_WORKER_MEMORY_MB}')
    yield proc
    status = proc.stop()
    assert status == 0, proc.stderr
    assert 'Traceback' not in proc.stderr, proc.stderr


@pytest.fixture(scope='module')
def client(client_node, node):  # noqa: F811
    c = plan_client(client_node, node)
    assert plan(client_node, c, DEFAULT_PART).success      # up, workers warm
    return c


def test_a_plan_past_plan_timeout_is_answered_timed_out_and_the_node_goes_on(
        client_node, client, node):  # noqa: F811
    assert set_parameter(client_node, node, 'plan_timeout', 1.0).successful
    try:
        long = client.call_async(request_of(star(600)))
        small = client.call_async(request_of(DEFAULT_PART))
        # The small request is answered while the long plan still runs in the other worker.
        assert spin_until(client_node, small.done, timeout=HANG)
        assert small.result().success and not long.done()
        assert spin_until(client_node, long.done, timeout=HANG)
    finally:
        assert set_parameter(client_node, node, 'plan_timeout', 10.0).successful
    response = long.result()
    assert not response.success
    assert response.message == 'plan timed out after 1 s (plan_timeout) and was stopped'
    assert all(math.isnan(v) for v in friction_fields(response.grasp))
    assert math.isnan(response.grasp.rho_con)
    assert plan(client_node, client, DEFAULT_PART).success


def test_a_plan_past_worker_memory_is_answered_ran_out_of_memory(client_node, client):  # noqa
    response = call(client_node, client, request_of(star(3000)), timeout=HANG)
    assert not response.success
    assert response.message == (f'ran out of memory (worker limit {MIN_WORKER_MEMORY_MB} MB); '
                                f'worker_memory_mb is {MIN_WORKER_MEMORY_MB}')
    assert plan(client_node, client, DEFAULT_PART).success


def test_a_listing_longer_than_max_grasps_is_cut_and_says_truncated(client_node, client,  # noqa
                                                                    node):
    full = call(client_node, client, request_of(DEFAULT_PART, top_k=50))
    assert full.success and 'truncated' not in full.message
    assert set_parameter(client_node, node, 'max_grasps', 5).successful
    try:
        cut = call(client_node, client, request_of(DEFAULT_PART, top_k=4294967295))
    finally:
        assert set_parameter(client_node, node, 'max_grasps', 1000).successful
    assert cut.success
    assert cut.message.endswith('; 5 grasps listed (truncated at max_grasps 5)')
    # The true best five: the first five of the longer listing.
    assert [list(g.edges) for g in cut.grasps] == [list(g.edges) for g in full.grasps[:5]]
    assert [g.rho_con for g in cut.grasps] == [g.rho_con for g in full.grasps[:5]]


def test_everything_else_is_answered_while_every_worker_is_busy(client_node, client,  # noqa
                                                                node):
    from rcl_interfaces.srv import GetParameters
    assert set_parameter(client_node, node, 'plan_timeout', 2.0).successful
    try:
        longs = [client.call_async(request_of(star(600, seed))) for seed in (2, 3, 4)]
        params = client_node.create_client(GetParameters, node.name('grasp3/get_parameters'))
        got = call(client_node, params, GetParameters.Request(names=['workers', 'max_grasps']))
        assert [v.integer_value for v in got.values] == [2, 1000]
        assert not any(f.done() for f in longs)     # answered while the plans held both workers
        client_node.destroy_client(params)
        assert spin_until(client_node, lambda: all(f.done() for f in longs), timeout=HANG)
    finally:
        assert set_parameter(client_node, node, 'plan_timeout', 10.0).successful
    assert all('timed out' in f.result().message for f in longs)


def test_an_empty_frame_id_is_refused_with_a_reason(client_node, client):  # noqa: F811
    response = plan(client_node, client, DEFAULT_PART, frame_id='')
    assert not response.success
    assert response.message.startswith('polygon header.frame_id is empty')
    assert all(math.isnan(v) for v in friction_fields(response.grasp))


def test_new_parameters_have_descriptors_with_their_ranges(client_node, node):  # noqa: F811
    from rcl_interfaces.srv import DescribeParameters
    names = ['workers', 'plan_timeout', 'worker_memory_mb', 'max_grasps']
    describe = client_node.create_client(DescribeParameters,
                                         node.name('grasp3/describe_parameters'))
    got = call(client_node, describe, DescribeParameters.Request(names=names)).descriptors
    client_node.destroy_client(describe)
    ranges = {}
    for d in got:
        r = (d.integer_range or d.floating_point_range)[0]
        ranges[d.name] = (r.from_value, r.to_value)
        assert d.description
    assert ranges == {name: LIMITS[name] for name in names}
    assert [d.read_only for d in got] == [True, False, False, False]


@pytest.mark.parametrize('name, value', [
    ('plan_timeout', 0.0), ('plan_timeout', 1e9), ('worker_memory_mb', MIN_WORKER_MEMORY_MB - 1),
    ('max_grasps', 0), ('max_grasps', 10**6), ('workers', 3), ('plan_timeout', 5),
])
def test_out_of_range_wrong_type_or_read_only_values_are_refused(client_node, node,  # noqa
                                                                 name, value):
    result = set_parameter(client_node, node, name, value)
    assert not result.successful and result.reason


def test_the_node_and_its_workers_are_separate_processes(node):
    import subprocess
    out = subprocess.run(['ps', '-ww', '-o', 'pid=,pgid=,args=', '--ppid', str(node.process.pid)],
                         capture_output=True, text=True, check=True).stdout
    workers = [line for line in out.splitlines() if 'grasp3_core.runner._worker' in line]
    assert len(workers) == 3, out          # 2 workers and 1 quick worker
    for line in workers:
        pid, pgid = line.split()[:2]
        assert pid == pgid      # a process group of its own: a terminal's Ctrl-C misses it


def test_a_worker_killed_while_idle_is_reaped_and_replaced(client_node, client, node):  # noqa
    import os
    import signal
    from processes import children, state, wait_for
    assert wait_for(lambda: len(children(node.process.pid)) == 3)
    workers = children(node.process.pid)
    os.kill(workers[0], signal.SIGKILL)
    # no <defunct> worker stays behind, and a fresh one takes its place
    assert wait_for(lambda: state(workers[0]) == 'gone')
    assert wait_for(lambda: len(children(node.process.pid)) == 3)
    assert plan(client_node, client, DEFAULT_PART).success
