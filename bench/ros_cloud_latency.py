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
Cloud → grasp latency through the grasp3 node: PointCloud2 on ``cloud`` to ``grasp`` received.

Starts the installed node with ``cloud_enabled:=true`` (its own process, a private DDS domain
on this machine), publishes generated clouds (test/clouds.py: a pentagon's top face on a table,
1 mm noise, 50 outliers, half the points on the table, in a camera pose; x/y/z float32 plus
rgb and ring fields, 24 bytes a point) of each ``--sizes`` total, each under a frame of its
own, and times publish → ``grasp`` of that frame received (``--repeats`` times after
``--warmup``). Beside it: the same steps in this process, without ROS: reading the message
(``grasp3_ros.cloud.read_xyz``) and extraction + plan (``plan_points``).

Run: ``.venv/bin/python bench/ros_cloud_latency.py [--sizes 10000 100000] [--repeats 5]
[--best-effort]``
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
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))
sys.path.insert(0, os.path.join(HERE, '..', 'test', 'ros'))
os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(1, 101)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from cloud_support import xyz_cloud  # noqa: E402  (the ROS tests' cloud builder)
import clouds  # noqa: E402  (the test suite's generators)
from grasp3.msg import Grasp  # noqa: E402
from grasp3_core import PlanOptions  # noqa: E402
from grasp3_core.runner.tasks import plan_points  # noqa: E402
from grasp3_ros.cloud import read_xyz  # noqa: E402
from grasp3_ros.qos import LATCHED_QOS  # noqa: E402
import rclpy  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402
from sensor_msgs.msg import PointCloud2  # noqa: E402

EXTRACT = {'plane': None, 'noise': None, 'hull': 'concave', 'max_points': 20000,
           'max_vertices': 1000}


def camera_cloud(total: int, seed: int):
    R, t = clouds.pose(angle=0.4, tilt=0.3, shift=(0.05, -0.1, 0.8))
    P = clouds.top_face_cloud(clouds.PARTS['pentagon'], n=total // 2, noise=0.001, table=True,
                              outliers=50, rotation=R, shift=t, seed=seed)
    return P[:total]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--sizes', type=int, nargs='+', default=[10_000, 100_000])
    parser.add_argument('--repeats', type=int, default=5)
    parser.add_argument('--warmup', type=int, default=2)
    parser.add_argument('--best-effort', action='store_true',
                        help="keep the node's cloud subscription best effort (its default); "
                             'otherwise it is overridden to reliable')
    args = parser.parse_args(argv)
    qos = [] if args.best_effort else ['-p', 'qos_overrides./cloud.subscription.reliability:='
                                             'reliable']

    exe = Path(sys.prefix) / 'lib' / 'grasp3' / 'grasp3_node'
    node_proc = subprocess.Popen(
        [sys.executable, str(exe), '--ros-args', '-p', 'cloud_enabled:=true', *qos,
         '--log-level', 'warn'], stdin=subprocess.DEVNULL)
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = rclpy.create_node('grasp3_cloud_latency')
        pub = node.create_publisher(PointCloud2, 'cloud', 10)
        received: dict[str, float] = {}
        ok: dict[str, bool] = {}

        def on_grasp(msg):
            received.setdefault(msg.header.frame_id, time.perf_counter())
            ok[msg.header.frame_id] = msg.force_closure
        node.create_subscription(Grasp, 'grasp', on_grasp, LATCHED_QOS)
        deadline = time.monotonic() + 30
        while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
        if pub.get_subscription_count() == 0:
            print('ros_cloud_latency: error: the node did not subscribe within 30 s',
                  file=sys.stderr)
            return 1
        print(f'cloud -> grasp through the node, {args.repeats} clouds per size after '
              f'{args.warmup} warm-up, subscription '
              f"{'best effort' if args.best_effort else 'reliable'} (median, min-max) [ms]:")
        for total in args.sizes:
            through, reading, core = [], [], []
            feasible = lost = 0
            for i in range(args.warmup + args.repeats):
                P = camera_cloud(total, i)
                # Best effort: a cloud sent before the node's side has matched is lost; each
                # attempt has a frame of its own and is timed from its own publish.
                for attempt in range(5):
                    frame = f'camera_{total}_{i}_{attempt}'
                    cloud = xyz_cloud(P, frame_id=frame)
                    start = time.perf_counter()
                    pub.publish(cloud)
                    end = time.monotonic() + 5
                    while frame not in received and time.monotonic() < end:
                        rclpy.spin_once(node, timeout_sec=0.005)
                    if frame in received:
                        break
                    lost += 1
                else:
                    continue        # lost five times: counted, not timed
                if i < args.warmup:
                    continue
                through.append((received[frame] - start) * 1e3)
                feasible += ok[frame]
                t0 = time.perf_counter()
                Q = read_xyz(cloud)
                t1 = time.perf_counter()
                plan_points(Q, EXTRACT, PlanOptions())
                t2 = time.perf_counter()
                reading.append((t1 - t0) * 1e3)
                core.append((t2 - t1) * 1e3)
            med = statistics.median
            if not through:
                print(f'  {total:>7} points: every cloud lost ({lost} attempts)')
                continue
            print(f'  {total:>7} points ({len(cloud.data) / 2**20:.1f} MiB): node '
                  f'{med(through):.0f} ({min(through):.0f}-{max(through):.0f}); in-process '
                  f'read_xyz {med(reading):.1f}, extraction + plan {med(core):.0f}; '
                  f'overhead {med(through) - med(core) - med(reading):.0f}; '
                  f'force closure {feasible}/{len(through)}; attempts lost {lost} of '
                  f'{lost + len(through) + args.warmup}')
        node.destroy_node()
        return 0
    finally:
        rclpy.try_shutdown()
        node_proc.send_signal(signal.SIGINT)
        node_proc.wait(15)


if __name__ == '__main__':
    sys.exit(main())
