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
Round-trip latency of the grasp3 node's plan_grasp service on the default part.

Starts the installed node (``<venv>/lib/grasp3/grasp3_node``) as its own process, on a private
DDS domain kept on this machine, calls ``plan_grasp`` with the embedded default part ``--calls``
times (after ``--warmup`` calls), and prints the median (p50), p99, quartiles and extremes of
the round-trip time, next to the time the core alone takes to solve the same polygon and (without
``--flood``) the round trip of an empty rclpy service with the same interface and client (the
floor of the client, rclpy and DDS). ``--client`` picks how the client waits for a response:
``once`` (``executor.spin_once`` until the future is done, the default), ``until``
(``executor.spin_until_future_complete``, which adds 0-5 ms per call with rclpy 7.1.6 here) or
``module`` (``rclpy.spin_until_future_complete(node, ...)``). With
``--flood HZ`` a thread publishes random 200-vertex polygons on the node's ``polygon`` topic at
HZ meanwhile (the node plans the latest of them in one of its workers).

Run: ``.venv/bin/python bench/ros_latency.py [--calls 100] [--algorithm sweep] [--flood 100]``
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import random
import signal
import statistics
import subprocess
import sys
import threading
import time

os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(1, 101)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from grasp3.srv import PlanGrasp  # noqa: E402
from grasp3_core import ALGORITHMS, DEFAULT_PART, solve  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
import rclpy  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402


def quantiles(samples_ms):
    q1, median, q3 = statistics.quantiles(samples_ms, n=4, method='inclusive')
    p99 = statistics.quantiles(samples_ms, n=100, method='inclusive')[98]
    return {'min': min(samples_ms), 'q1': q1, 'median': median, 'q3': q3, 'p99': p99,
            'max': max(samples_ms)}


def random_star(rng, n=200):
    import numpy as np
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def flood(hz: float, stop: threading.Event, counter: list) -> None:
    """Publish random 200-vertex polygons on ``polygon`` at ``hz`` until ``stop``."""
    import numpy as np
    from geometry_msgs.msg import PolygonStamped
    node = rclpy.create_node('grasp3_flood')
    pub = node.create_publisher(PolygonStamped, 'polygon', 10)
    rng = np.random.default_rng(7)
    msgs = [polygon_msg_from_points(random_star(rng), 'flood') for _ in range(50)]
    period = 1.0 / hz
    next_at = time.perf_counter()
    while not stop.is_set():
        pub.publish(msgs[counter[0] % len(msgs)])
        counter[0] += 1
        next_at += period
        time.sleep(max(0.0, next_at - time.perf_counter()))
    node.destroy_node()


#: An rclpy node answering PlanGrasp on ``grasp3_latency_echo`` at once, with an empty
#: response (success true): the floor of the client, rclpy and DDS on this machine.
ECHO_SERVER = """
import rclpy
from rclpy.executors import ExternalShutdownException
from grasp3.srv import PlanGrasp
def answer(request, response):
    response.success = True
    return response
rclpy.init()
node = rclpy.create_node('grasp3_latency_echo')
node.create_service(PlanGrasp, 'grasp3_latency_echo', answer)
try:
    rclpy.spin(node)
except (KeyboardInterrupt, ExternalShutdownException):
    pass
"""


def timed_calls(node, executor, client, request, args):
    """Call ``client`` warmup + calls times, the client waiting as ``args.client`` says; ms."""
    samples = []
    for i in range(args.warmup + args.calls):
        start = time.perf_counter()
        future = client.call_async(request)
        if args.client == 'once':
            while not future.done() and time.perf_counter() - start < 30:
                executor.spin_once(timeout_sec=1.0)
        elif args.client == 'until':
            executor.spin_until_future_complete(future, timeout_sec=30)
        else:
            executor.remove_node(node)
            rclpy.spin_until_future_complete(node, future, timeout_sec=30)
            executor.add_node(node)
        elapsed = time.perf_counter() - start
        if not future.done() or not future.result().success:
            print('ros_latency: error: a call failed', file=sys.stderr)
            return None
        if i >= args.warmup:
            samples.append(elapsed * 1e3)
    return samples


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--calls', type=int, default=100)
    parser.add_argument('--warmup', type=int, default=5)
    parser.add_argument('--algorithm', choices=ALGORITHMS, default='sweep')
    parser.add_argument('--client', choices=('once', 'until', 'module'), default='once',
                        help='how the client waits for each response: spin_once until the '
                             'future is done (default), executor.spin_until_future_complete, '
                             'or rclpy.spin_until_future_complete(node, ...) (see docs/ros.md)')
    parser.add_argument('--flood', type=float, default=0.0,
                        help='also publish 200-vertex polygons on polygon at this rate [Hz]')
    args = parser.parse_args(argv)

    exe = Path(sys.prefix) / 'lib' / 'grasp3' / 'grasp3_node'
    node_proc = subprocess.Popen(
        [sys.executable, str(exe), '--ros-args', '-p', f'algorithm:={args.algorithm}',
         '--log-level', 'warn'], stdin=subprocess.DEVNULL)
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = rclpy.create_node('grasp3_latency')
        client = node.create_client(PlanGrasp, 'plan_grasp')
        if not client.wait_for_service(timeout_sec=30):
            print('ros_latency: error: no plan_grasp service within 30 s', file=sys.stderr)
            return 1
        request = PlanGrasp.Request(polygon=polygon_msg_from_points(DEFAULT_PART, 'part'))
        stop, sent = threading.Event(), [0]
        flooder = None
        if args.flood > 0:
            flooder = threading.Thread(target=flood, args=(args.flood, stop, sent))
            flooder.start()
            time.sleep(2.0)     # discovery, and the flood under way
        # one executor for all calls, as a client node that spins would have
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        samples = timed_calls(node, executor, client, request, args)
        if samples is None:
            return 1
        echo_client = node.create_client(PlanGrasp, 'grasp3_latency_echo')
        echo = None
        if not args.flood:
            echo = subprocess.Popen([sys.executable, '-c', ECHO_SERVER],
                                    stdin=subprocess.DEVNULL)
            if echo_client.wait_for_service(timeout_sec=30):
                echo_samples = timed_calls(node, executor, echo_client, request, args)
            else:
                echo_samples = None
            echo.send_signal(signal.SIGINT)
            echo.wait(15)
        stop.set()
        if flooder is not None:
            flooder.join()
        core = []
        for _ in range(args.calls):
            start = time.perf_counter()
            solve(DEFAULT_PART, algorithm=args.algorithm)
            core.append((time.perf_counter() - start) * 1e3)
        ros_q, core_q = quantiles(samples), quantiles(core)
        print(f'plan_grasp round trip, default part ({len(DEFAULT_PART)} vertices), '
              f'algorithm {args.algorithm}, {args.calls} calls after {args.warmup} warm-up'
              + (f', flood {args.flood:g} Hz of 200-vertex polygons ({sent[0]} sent)'
                 if args.flood else ', no flood')
              + f', client waits with {args.client}:')
        print('  service [ms]: ' + '  '.join(f'{k} {v:.3f}' for k, v in ros_q.items()))
        print('  core solve alone [ms]: ' + '  '.join(f'{k} {v:.3f}' for k, v in core_q.items()))
        print(f'  ROS overhead (median difference): {ros_q["median"] - core_q["median"]:.3f} ms; '
              f'ratio service/core {ros_q["median"] / core_q["median"]:.2f}')
        if echo is not None and echo_samples:
            echo_q = quantiles(echo_samples)
            print('  empty echo service, same client [ms]: '
                  + '  '.join(f'{k} {v:.3f}' for k, v in echo_q.items()))
            print(f'  grasp3 node beyond the empty service (median difference): '
                  f'{ros_q["median"] - echo_q["median"]:.3f} ms')
        executor.shutdown()
        node.destroy_node()
        return 0
    finally:
        rclpy.try_shutdown()
        node_proc.send_signal(signal.SIGINT)
        node_proc.wait(15)


if __name__ == '__main__':
    sys.exit(main())
