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
The grasp3 node's bounds, measured: memory of the node with its workers, and shutdown time.

Starts the installed node as its own process (``max_vertices`` raised to 100000, other
parameters at their defaults unless given) and prints:

1. the RSS of the node and of its worker processes at start;
2. the same after ``--fuzz`` (10^4) fuzzed ``PolygonStamped`` messages on ``polygon`` (random
   sizes 0-60, NaN/inf/huge/tiny coordinates, empty and long frame ids);
3. the peak (sampled every 20 ms) during one 20,000-vertex ``plan_grasp`` request, and its
   answer (bounded by ``worker_memory_mb`` and ``plan_timeout``);
4. the time from SIGINT to the node's exit while a long plan runs (brute on 600 vertices, one
   worker), over ``--sigint`` fresh nodes: median and largest, the exit status, how soon the
   request was answered and what.

Run: ``.venv/bin/python bench/ros_bounds.py [--fuzz 10000] [--sigint 5]
[--ros-args -p worker_memory_mb:=2048]``
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import random
import signal
import subprocess
import sys
import threading
import time

os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(1, 101)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from geometry_msgs.msg import Point32, PolygonStamped  # noqa: E402
from grasp3.srv import PlanGrasp  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
import numpy as np  # noqa: E402
import rclpy  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402


def rss_mb(pid: int) -> float:
    """Return the VmRSS of one process [MiB] (0 when gone)."""
    try:
        for line in Path(f'/proc/{pid}/status').read_text().splitlines():
            if line.startswith('VmRSS:'):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0.0


def tree(pid: int) -> tuple[float, list[float]]:
    """Return the RSS of the node and of each of its children [MiB]."""
    out = subprocess.run(['ps', '-o', 'pid=', '--ppid', str(pid)], capture_output=True,
                         text=True).stdout
    return rss_mb(pid), [rss_mb(int(p)) for p in out.split()]


def show(label: str, sample: tuple[float, list[float]]) -> None:
    node, workers = sample
    print(f'  {label}: node {node:.0f} MiB + workers '
          + ' + '.join(f'{w:.0f}' for w in workers) + f' = {node + sum(workers):.0f} MiB')


def fuzzed(rng: np.random.Generator) -> PolygonStamped:
    n = int(rng.integers(0, 61))
    pts = rng.normal(size=(n, 3)) * 10.0 ** rng.integers(-30, 30)
    if n and rng.random() < 0.3:
        pts[rng.integers(n), rng.integers(3)] = rng.choice([np.nan, np.inf, -np.inf, 3e38])
    msg = PolygonStamped()
    msg.header.frame_id = rng.choice(['', 'part', 'x' * 300])
    msg.polygon.points = [Point32(x=float(np.float32(p[0])), y=float(np.float32(p[1])),
                                  z=float(np.float32(p[2]))) for p in np.nan_to_num(
                                      pts, nan=np.nan, posinf=3e38, neginf=-3e38)]
    return msg


def star(n: int, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def call(node, client, request, timeout=600.0):
    future = client.call_async(request)
    rclpy.spin_until_future_complete(node, future, timeout_sec=timeout)
    return future.result() if future.done() else None


def sigint_mid_plan(node, exe: Path, k: int):
    """SIGINT a fresh node (brute, 1 worker) mid-plan; return (exit, answer [s], status, reply)."""
    namespace = f'/sigint{k}'
    proc = subprocess.Popen([sys.executable, str(exe), '--ros-args', '-r', f'__ns:={namespace}',
                             '-p', 'algorithm:=brute', '-p', 'workers:=1', '--log-level', 'error'],
                            stdin=subprocess.DEVNULL)
    client = node.create_client(PlanGrasp, f'{namespace}/plan_grasp')
    try:
        assert client.wait_for_service(timeout_sec=30), 'no plan_grasp service'
        assert call(node, client, PlanGrasp.Request(polygon=polygon_msg_from_points(
            star(12), 'part'))).success
        future = client.call_async(PlanGrasp.Request(polygon=polygon_msg_from_points(
            star(600), 'part')))
        rclpy.spin_until_future_complete(node, future, timeout_sec=1.0)
        assert not future.done(), 'the long plan ended within 1 s'
        signalled = time.perf_counter()
        proc.send_signal(signal.SIGINT)
        rclpy.spin_until_future_complete(node, future, timeout_sec=10)
        answered = time.perf_counter() - signalled
        status = proc.wait(30)
        exited = time.perf_counter() - signalled
        reply = future.result().message if future.done() else 'no answer'
        return exited, answered, status, reply
    finally:
        node.destroy_client(client)
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--fuzz', type=int, default=10_000)
    parser.add_argument('--vertices', type=int, default=20_000)
    parser.add_argument('--sigint', type=int, default=5, help='SIGINT runs (fresh nodes)')
    args, ros_args = parser.parse_known_args(argv)
    ros_args = [a for a in ros_args if a != '--ros-args']
    exe = Path(sys.prefix) / 'lib' / 'grasp3' / 'grasp3_node'
    cmd = [sys.executable, str(exe), '--ros-args', '-p', 'max_vertices:=100000',
           '--log-level', 'error', *ros_args]
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node('grasp3_bounds')
    client = node.create_client(PlanGrasp, 'plan_grasp')
    proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL)
    try:
        assert client.wait_for_service(timeout_sec=30), 'no plan_grasp service'
        warm = call(node, client, PlanGrasp.Request(polygon=polygon_msg_from_points(
            star(12), 'part')))
        assert warm is not None and warm.success
        print(f'grasp3 node bounds ({" ".join(cmd[2:])}):')
        show('RSS at start', tree(proc.pid))

        pub = node.create_publisher(PolygonStamped, 'polygon', 10)
        time.sleep(1.0)
        rng = np.random.default_rng(3)
        start = time.perf_counter()
        for _ in range(args.fuzz):
            pub.publish(fuzzed(rng))
        took = time.perf_counter() - start
        time.sleep(2.0)
        alive = proc.poll() is None
        show(f'RSS after {args.fuzz} fuzzed messages ({took:.1f} s; node alive: {alive})',
             tree(proc.pid))

        peak = [0.0, 0.0]
        done = threading.Event()

        def sample() -> None:
            while not done.is_set():
                n, w = tree(proc.pid)
                peak[0] = max(peak[0], n + sum(w))
                peak[1] = max(peak[1], max(w, default=0.0))
                time.sleep(0.02)
        sampler = threading.Thread(target=sample)
        sampler.start()
        start = time.perf_counter()
        big = call(node, client, PlanGrasp.Request(polygon=polygon_msg_from_points(
            star(args.vertices), 'part')))
        took = time.perf_counter() - start
        done.set()
        sampler.join()
        answer = 'no answer' if big is None else f'success {big.success}: {big.message}'
        print(f'  {args.vertices}-vertex request: answered in {took:.1f} s ({answer}); '
              f'peak RSS node + workers {peak[0]:.0f} MiB, largest worker {peak[1]:.0f} MiB')

        proc.send_signal(signal.SIGINT)
        proc.wait(30)
        exits, answers, statuses, replies = [], [], set(), set()
        for k in range(args.sigint):
            exited, answered, status, reply = sigint_mid_plan(node, exe, k)
            exits.append(exited)
            answers.append(answered)
            statuses.add(status)
            replies.add(reply)
        exits.sort()
        print(f'  SIGINT during a long plan (brute, 600 vertices), {args.sigint} fresh nodes: '
              f'exit after median {exits[len(exits) // 2] * 1e3:.0f} ms, largest '
              f'{exits[-1] * 1e3:.0f} ms; exit status {sorted(statuses)}; the request answered '
              f'after at most {max(answers) * 1e3:.0f} ms with {sorted(replies)}')
        return 0
    finally:
        if proc.poll() is None:
            proc.kill()
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
