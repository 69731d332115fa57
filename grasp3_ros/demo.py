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
``grasp3_demo``: the node on the embedded default part, planned through its service.

Starts the installed node (``<prefix>/lib/grasp3/grasp3_node``) as a separate process, calls
``plan_grasp`` with the default part, prints the three contact poses and rho_con, and stops
the node with SIGINT. Unless ``ROS_DOMAIN_ID`` is set, the demo picks a random domain and keeps
DDS on this machine, so it neither disturbs nor is disturbed by other ROS programs.
Exit status 0 on success; otherwise 1, with one line ``grasp3_demo: error: ...`` on stderr.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import random
import signal
import subprocess
import sys
import time

from grasp3.srv import PlanGrasp
from grasp3_core import ALGORITHMS, DEFAULT_PART
from grasp3_ros.conversions import polygon_msg_from_points
import rclpy
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

__all__ = ['DemoError', 'format_response', 'main', 'node_executable', 'plan_once']

PROG = 'grasp3_demo'


class DemoError(Exception):
    """The demo could not run (no node executable, the node died, no answer in time)."""


def node_executable() -> Path:
    """Find the installed ``grasp3_node``: this Python's prefix (venv), else the ament index."""
    local = Path(sys.prefix) / 'lib' / 'grasp3' / 'grasp3_node'
    if local.is_file():
        return local
    try:   # a colcon install space or /opt/ros: found through AMENT_PREFIX_PATH
        from ament_index_python.packages import get_package_prefix
        indexed = Path(get_package_prefix('grasp3')) / 'lib' / 'grasp3' / 'grasp3_node'
    except (ImportError, LookupError, OSError):
        indexed = None
    if indexed is not None and indexed.is_file():
        return indexed
    raise DemoError(f'grasp3_node is not installed (looked in {local.parent}); '
                    'run scripts/setup.sh')


def plan_once(node: Node, request: PlanGrasp.Request, *, timeout: float,
              process: subprocess.Popen | None = None) -> PlanGrasp.Response:
    """Wait for ``plan_grasp``, call it once, and return the response."""
    client = node.create_client(PlanGrasp, 'plan_grasp')
    deadline = time.monotonic() + timeout
    while not client.wait_for_service(timeout_sec=0.2):
        if process is not None and process.poll() is not None:
            raise DemoError(f'the node exited with status {process.returncode} before serving')
        if time.monotonic() > deadline:
            raise DemoError(f'no plan_grasp service within {timeout:g} s')
    future = client.call_async(request)
    rclpy.spin_until_future_complete(node, future,
                                     timeout_sec=max(0.1, deadline - time.monotonic()))
    if not future.done():
        raise DemoError(f'plan_grasp did not answer within {timeout:g} s')
    return future.result()


def format_response(response: PlanGrasp.Response, n_points: int) -> str:
    """Human-readable lines: the three contact poses, rho_con and the rest of the grasp."""
    g = response.grasp
    frame = g.header.frame_id or '(no frame)'
    lines = [f'default part: {n_points} vertices, frame {frame!r}']
    if not g.force_closure:
        lines.append('no force-closure three-finger grasp exists')
        return '\n'.join(lines)
    for i, (pose, edge) in enumerate(zip(g.contacts, g.edges), start=1):
        p, q = pose.position, pose.orientation
        lines.append(f'contact {i} on edge {edge}: position ({p.x:.6f}, {p.y:.6f}, {p.z:.6f}) m, '
                     f'orientation xyzw ({q.x:.6f}, {q.y:.6f}, {q.z:.6f}, {q.w:.6f})')
    c = g.center
    lines.append(f'rho_con = {g.rho_con:.6f}   rho_max = {g.rho_max:.6f}   '
                 f'alpha_max = {g.alpha_max:.6f} rad   tolerance = {g.tolerance:.6f} m')
    lines.append(f'centre ({c.x:.6f}, {c.y:.6f}, {c.z:.6f}) m, forces '
                 + ', '.join(f'{f:.6f}' for f in g.forces))
    return '\n'.join(lines)


def _stop(process: subprocess.Popen, timeout: float = 10.0) -> int:
    """SIGINT the node and wait; kill it if it does not stop in time."""
    if process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(timeout)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
    return process.returncode


def main(argv=None) -> int:
    """Run the demo; ``argv`` are its command-line arguments (default: ``sys.argv[1:]``)."""
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split('\n')[0])
    parser.add_argument('--algorithm', choices=ALGORITHMS, default='sweep')
    parser.add_argument('--timeout', type=float, default=30.0,
                        help='seconds to wait for the node and its answer (default 30)')
    args = parser.parse_args(argv)

    os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(1, 101)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    process = None
    context_ok = False
    try:
        exe = node_executable()
        process = subprocess.Popen(
            [sys.executable, str(exe), '--ros-args', '-p', f'algorithm:={args.algorithm}',
             '--log-level', 'warn'],
            stdin=subprocess.DEVNULL)
        rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
        context_ok = True
        node = rclpy.create_node('grasp3_demo')
        request = PlanGrasp.Request(polygon=polygon_msg_from_points(DEFAULT_PART, 'part'))
        start = time.perf_counter()
        response = plan_once(node, request, timeout=args.timeout, process=process)
        elapsed = time.perf_counter() - start
        if not response.success:
            raise DemoError(f'plan_grasp failed: {response.message}')
        print(format_response(response, len(DEFAULT_PART)))
        print(f'(node started and answered in {elapsed:.2f} s; algorithm {args.algorithm})')
        node.destroy_node()
    except DemoError as exc:
        print(f'{PROG}: error: {exc}', file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f'{PROG}: interrupted', file=sys.stderr)
        return 1
    finally:
        if context_ok:
            rclpy.try_shutdown()
        status = _stop(process) if process is not None else 0
    if status != 0:
        print(f'{PROG}: error: the node exited with status {status} on SIGINT', file=sys.stderr)
        return 1
    return 0
