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
Fairness of the node's queues, measured: a quick request behind long goals, a flood of them.

Starts the installed node (``workers`` 2 unless given) and, for each count K of ``--long``
(default 0 2 4), sends K long ``plan_fixture`` goals (a 200-vertex star, 4 cm, on the default
plate: 13 s of CPU alone, so each runs until ``plan_timeout``), waits until they run, times one
quick ``plan_grasp`` request (a 60-vertex star, a few ms in the core) and cancels the goals.
Then ``--flood`` concurrent long ``plan_fixture`` requests: how many were answered at once
(``busy``) and how long the last one took. Prints wall time and the CPU time (user + system)
of the node and its workers over each measurement.

Run: ``.venv/bin/python bench/ros_fairness.py [--long 0 2 4] [--calls 1] [--flood 20]
[--ros-args ...]``
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import random
import statistics
import subprocess
import sys
import time

os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(1, 101)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from grasp3.action import PlanFixture as PlanFixtureAction  # noqa: E402
from grasp3.srv import PlanFixture, PlanGrasp  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
import numpy as np  # noqa: E402
import rclpy  # noqa: E402
from rclpy.action import ActionClient  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402


def star(n: int, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def tree_cpu(pid: int) -> float:
    """
    CPU seconds (user + system) of a process, its reaped children and its live ones (/proc).

    Workers killed at a deadline or a cancel are reaped by the node: their time is in its
    ``cutime``/``cstime``.
    """
    total = 0
    pids = [pid]
    for task in Path(f'/proc/{pid}/task').glob('*/children'):
        pids += [int(p) for p in task.read_text().split()]
    for p in pids:
        try:
            fields = Path(f'/proc/{p}/stat').read_text().rsplit(')', 1)[1].split()
        except OSError:
            continue
        total += int(fields[11]) + int(fields[12])
        if p == pid:
            total += int(fields[13]) + int(fields[14])
    return total / os.sysconf('SC_CLK_TCK')


def spin_until(node, predicate, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while not predicate() and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
    return predicate()


def quick_behind(node, proc, client, action, k: int, calls: int) -> tuple[list, float, str]:
    """Run k long goals, then time quick requests; return (wall s of each, node CPU s, message)."""
    long = PlanFixtureAction.Goal(polygon=polygon_msg_from_points(star(200) * 0.04, 'plate'))
    sent = [action.send_goal_async(long) for _ in range(k)]
    assert spin_until(node, lambda: all(f.done() for f in sent), 30), 'goals not answered'
    handles = [f.result() for f in sent]
    assert all(h.accepted for h in handles), 'a long goal was rejected'
    cpu = tree_cpu(proc.pid)
    spin_until(node, lambda: tree_cpu(proc.pid) - cpu > 0.5 * min(k, 2), 30)   # they run
    quick = PlanGrasp.Request(polygon=polygon_msg_from_points(star(60), 'part'))
    walls, message = [], 'no answer'
    cpu = tree_cpu(proc.pid)
    for _ in range(calls):
        start = time.perf_counter()
        future = client.call_async(quick)
        spin_until(node, future.done, 120)
        walls.append(time.perf_counter() - start)
        message = future.result().message if future.done() else 'no answer'
    used = tree_cpu(proc.pid) - cpu
    results = [h.get_result_async() for h in handles]
    for h in handles:
        h.cancel_goal_async()
    spin_until(node, lambda: all(r.done() for r in results), 60)
    return walls, used, message


def flood(node, proc, fixture, count: int) -> tuple[int, int, float, float]:
    """Send count long plan_fixture requests at once; return (busy, other, last s, CPU s)."""
    request = PlanFixture.Request(polygon=polygon_msg_from_points(star(200) * 0.04, 'plate'))
    cpu, start = tree_cpu(proc.pid), time.perf_counter()
    futures = [fixture.call_async(request) for _ in range(count)]
    done_at: dict[int, float] = {}

    def all_done() -> bool:
        for i, f in enumerate(futures):
            if f.done() and i not in done_at:
                done_at[i] = time.perf_counter() - start
        return len(done_at) == count
    spin_until(node, all_done, 600)
    busy = sum(1 for f in futures if f.done() and f.result().message.startswith('busy'))
    first_busy = min((done_at[i] for i, f in enumerate(futures)
                      if f.done() and f.result().message.startswith('busy')), default=float('nan'))
    print(f'    first busy answer after {first_busy:.3f} s')
    return busy, len(done_at) - busy, max(done_at.values(), default=float('nan')), \
        tree_cpu(proc.pid) - cpu


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--long', type=int, nargs='*', default=[0, 2, 4])
    parser.add_argument('--flood', type=int, default=20)
    parser.add_argument('--calls', type=int, default=1, help='quick requests behind each K')
    args, ros_args = parser.parse_known_args(argv)
    ros_args = [a for a in ros_args if a != '--ros-args']
    exe = Path(sys.prefix) / 'lib' / 'grasp3' / 'grasp3_node'
    cmd = [sys.executable, str(exe), '--ros-args', '--log-level', 'error', *ros_args]
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node('grasp3_fairness')
    client = node.create_client(PlanGrasp, 'plan_grasp')
    fixture = node.create_client(PlanFixture, 'plan_fixture')
    action = ActionClient(node, PlanFixtureAction, 'plan_fixture')
    proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL)
    try:
        assert client.wait_for_service(timeout_sec=30) and action.wait_for_server(timeout_sec=30)
        warm = client.call_async(PlanGrasp.Request(polygon=polygon_msg_from_points(
            star(12), 'part')))
        assert spin_until(node, warm.done, 30)
        print(f'grasp3 node fairness ({" ".join(cmd[2:])}):')
        for k in args.long:
            walls, used, message = quick_behind(node, proc, client, action, k, args.calls)
            print(f'  quick plan_grasp behind {k} long goals ({len(walls)} calls): median '
                  f'{statistics.median(walls):.3f} s, largest {max(walls):.3f} s wall, node and '
                  f'workers CPU {used:.2f} s meanwhile ({message})')
        if args.flood:
            busy, other, last, used = flood(node, proc, fixture, args.flood)
            print(f'  {args.flood} concurrent long plan_fixture requests: {busy} answered busy, '
                  f'{other} planned or timed out, the last answer after {last:.2f} s wall '
                  f'(node CPU {used:.1f} s)')
    finally:
        proc.send_signal(2)
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            proc.kill()
        action.destroy()
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
