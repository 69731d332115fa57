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
Split plans in the node, measured: a large request as pieces on 2 idle workers vs unsplit.

Starts the installed node twice (``workers`` 2, ``split_plans`` true, then false) and sends
each the same requests one at a time (nothing else queued, so the first node splits the large
ones): a parallel-jaw ``plan_gripper_grasp`` of a star, a 5-finger ``plan_fingers`` and a
``plan_fixture``, each ``--runs`` times. Prints, per request and node, the median wall time of
the call and the median CPU time of the node and its workers (``/proc``: utime + stime), and
checks that both nodes give the same answer (epsilon, listing, certificate).

Run: ``.venv/bin/python bench/ros_split.py [--runs 3] [--ros-args -p plan_timeout:=60.0]``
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

from grasp3.srv import PlanFingers, PlanFixture, PlanGripperGrasp  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
import numpy as np  # noqa: E402
import rclpy  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402

_TICK = os.sysconf('SC_CLK_TCK')


def cpu_s(pid: int) -> float:
    """Give the CPU seconds (user + system) of process ``pid`` and its live children."""
    pids = [pid] + [int(p) for p in subprocess.run(
        ['ps', '-o', 'pid=', '--ppid', str(pid)], capture_output=True, text=True).stdout.split()]
    total = 0.0
    for p in pids:
        try:
            fields = Path(f'/proc/{p}/stat').read_text().rsplit(')', 1)[1].split()
        except OSError:
            continue
        total += (int(fields[11]) + int(fields[12])) / _TICK
    return total


def star(n: int, seed: int = 3) -> list[list[float]]:
    """Give the random star of test/polygons.py (``default_rng(seed)``), 10 cm across [m]."""
    rng = np.random.default_rng(seed)
    t = (np.arange(n) + rng.uniform(0.15, 0.85, n)) * 2 * np.pi / n
    r = rng.uniform(0.25, 1.0, n) * 0.05
    return np.c_[r * np.cos(t), r * np.sin(t)].tolist()


def requests(vertices: int) -> dict[str, tuple]:
    """Give the requests: (service type, name, request, the answer's signature)."""
    gripper = PlanGripperGrasp.Request(polygon=polygon_msg_from_points(star(vertices), 'part'),
                                       hand='parallel', max_opening=0.25, top_k=3)
    fingers = PlanFingers.Request(polygon=polygon_msg_from_points(star(20), 'part'), m=5,
                                  spacing=0.0025, top_k=3)
    square = [[0.0, 0.0], [0.06, 0.0], [0.06, 0.05], [0.03, 0.07], [0.0, 0.05]]
    fixture = PlanFixture.Request(polygon=polygon_msg_from_points(square, 'part'), top_k=3)
    return {
        f'plan_gripper_grasp, parallel, {vertices}-vertex star': (
            PlanGripperGrasp, 'plan_gripper_grasp', gripper,
            lambda r: (r.success, round(r.grasp.epsilon, 12), r.grasp.certified,
                       [round(g.epsilon, 12) for g in r.grasps])),
        'plan_fingers, m 5, 20-vertex star, 156 candidates': (
            PlanFingers, 'plan_fingers', fingers,
            lambda r: (r.success, round(r.epsilon, 12), r.certified,
                       list(r.listed_candidates))),
        'plan_fixture, 5-vertex part, 20 x 20 plate': (
            PlanFixture, 'plan_fixture', fixture,
            lambda r: (r.success, r.count, r.certified, [round(e, 12) for e in r.epsilons])),
    }


def call(node, client, request, timeout=600.0):
    future = client.call_async(request)
    rclpy.spin_until_future_complete(node, future, timeout_sec=timeout)
    return future.result() if future.done() else None


def measure(node, exe: Path, split: bool, cases: dict, runs: int, ros_args: list[str]):
    namespace = f'/split{int(split)}'
    cmd = [sys.executable, str(exe), '--ros-args', '-r', f'__ns:={namespace}',
           '-p', 'workers:=2', '-p', f'split_plans:={str(split).lower()}',
           '-p', 'split_min_size:=[3, 100, 1]', '-p', 'plan_timeout:=120.0',
           '--log-level', 'error', *ros_args]
    proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL)
    out = {}
    try:
        for label, (srv, name, request, signature) in cases.items():
            client = node.create_client(srv, f'{namespace}/{name}')
            assert client.wait_for_service(timeout_sec=60), f'no {name} service'
            walls, cpus, answers = [], [], []
            for _ in range(runs):
                c0, t0 = cpu_s(proc.pid), time.perf_counter()
                reply = call(node, client, request)
                walls.append(time.perf_counter() - t0)
                time.sleep(0.3)           # the workers' last CPU reaches /proc
                cpus.append(cpu_s(proc.pid) - c0)
                assert reply is not None and reply.success, reply
                answers.append(signature(reply))
            node.destroy_client(client)
            out[label] = (statistics.median(walls), statistics.median(cpus), answers[0],
                          reply.message)
    finally:
        proc.terminate()
        proc.wait(30)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--runs', type=int, default=3)
    parser.add_argument('--vertices', type=int, default=60)
    args, ros_args = parser.parse_known_args(argv)
    ros_args = [a for a in ros_args if a != '--ros-args']
    exe = Path(sys.prefix) / 'lib' / 'grasp3' / 'grasp3_node'
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node('grasp3_split_bench')
    cases = requests(args.vertices)
    try:
        split = measure(node, exe, True, cases, args.runs, ros_args)
        whole = measure(node, exe, False, cases, args.runs, ros_args)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    print(f'median of {args.runs}, workers 2, {os.cpu_count()} cores '
          f'(wall s / CPU s of node + workers):')
    print('| request | unsplit wall | unsplit CPU | split wall | split CPU | same answer |')
    print('| --- | --- | --- | --- | --- | --- |')
    same = True
    for label in cases:
        (sw, sc, sa, sm), (ww, wc, wa, wm) = split[label], whole[label]
        same &= sa == wa
        print(f'| {label} | {ww:.2f} | {wc:.2f} | {sw:.2f} | {sc:.2f} | {sa == wa} |')
        if sa != wa:
            print(f'    split: {sm}\n    unsplit: {wm}')
    return 0 if same else 1


if __name__ == '__main__':
    sys.exit(main())
