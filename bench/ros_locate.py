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
Round trip of the node's locate_part service on a generated catalogue, beside the core alone.

Builds a catalogue of ``--models`` parts (test/parts.py: near-duplicates, mirror pairs,
symmetric parts, plates; 20 by default) for ``--hands`` (default three-finger), writes it to a
temporary file, starts the installed node with ``catalogue`` set to it, and calls
``locate_part`` ``--calls`` times (after ``--warmup``) with outlines of random parts in random
poses (1 mm of noise, sampled every mm). Prints the round trip's quantiles (wall), the CPU time
(user + system) of the node and its workers per call, the worker's own locate time (the JSON's
``time_s``), the core's ``Catalogue.locate`` on the same points in this process (wall and
CPU), and how many answers named the right part.

Run: ``.venv/bin/python bench/ros_locate.py [--models 20] [--hands three-finger,parallel]
[--calls 50]``
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', 'test'))

from grasp3.srv import LocatePart  # noqa: E402
from grasp3_core import Catalogue  # noqa: E402
from grasp3_core.catalogue import default_options  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
import numpy as np  # noqa: E402
import parts  # noqa: E402  (the test suite's generators)
import rclpy  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402
from ros_fairness import tree_cpu  # noqa: E402  (sets the DDS domain)
from ros_latency import quantiles  # noqa: E402


def observations(models: dict, count: int, noise: float, seed: int = 11) -> list:
    """Return ``count`` (part, outline) pairs: random parts, random poses, ``noise`` [m]."""
    rng = np.random.default_rng(seed)
    names = sorted(models)
    out = []
    for _ in range(count):
        name = names[int(rng.integers(len(names)))]
        V = parts.noisy_outline(models[name], rng, noise=noise)
        x, y = rng.uniform(-0.5, 0.5, 2)
        out.append((name, parts.move(V, x, y, rng.uniform(-np.pi, np.pi))))
    return out


def call(node, client, points) -> tuple[float, object]:
    """Call locate_part once; return (seconds, response)."""
    request = LocatePart.Request(polygon=polygon_msg_from_points(points, 'bench'))
    start = time.perf_counter()
    future = client.call_async(request)
    while not future.done() and time.perf_counter() - start < 60:
        rclpy.spin_once(node, timeout_sec=1.0)
    if not future.done() or not future.result().success:
        raise RuntimeError(f'a locate failed: {future.result().message if future.done() else ""}')
    return time.perf_counter() - start, future.result()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--models', type=int, default=20)
    parser.add_argument('--hands', default='three-finger',
                        help='hands planned for the catalogue, comma separated')
    parser.add_argument('--calls', type=int, default=50)
    parser.add_argument('--warmup', type=int, default=5)
    parser.add_argument('--noise', type=float, default=0.001)
    args = parser.parse_args(argv)

    models = parts.catalogue_parts(np.random.default_rng(5), args.models)
    hands = {h: default_options(h) for h in args.hands.split(',') if h}
    start, cpu = time.perf_counter(), time.process_time()
    catalogue = Catalogue.build(models, hands)
    print(f'catalogue of {len(catalogue)} models for {", ".join(hands) or "no hands"} built in '
          f'{time.perf_counter() - start:.2f} s (CPU {time.process_time() - cpu:.2f} s)')
    folder = tempfile.mkdtemp(prefix='grasp3_locate_')
    path = Path(folder) / 'catalogue.json'
    path.write_text(json.dumps(catalogue.to_dict()))
    print(f'catalogue file: {path.stat().st_size / 1e6:.3f} MB')
    seen = observations(models, args.warmup + args.calls, args.noise)

    exe = Path(sys.prefix) / 'lib' / 'grasp3' / 'grasp3_node'
    proc = subprocess.Popen([sys.executable, str(exe), '--ros-args', '-p', f'catalogue:={path}',
                             '--log-level', 'warn'], stdin=subprocess.DEVNULL)
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = rclpy.create_node('grasp3_locate_bench')
        client = node.create_client(LocatePart, 'locate_part')
        if not client.wait_for_service(timeout_sec=30):
            print('ros_locate: error: no locate_part service within 30 s', file=sys.stderr)
            return 1
        loads = []
        for _, points in seen[:args.warmup]:
            loads.append(json.loads(call(node, client, points)[1].location.location_json)[
                'load_s'])
        print(f'  warm-up calls: catalogue read in the locate (load_s) {max(loads):.3f} s at '
              f'most (0: the workers had it from the warm-up at start-up)')
        trips, worker, missed = [], [], []
        used = tree_cpu(proc.pid)
        for name, points in seen[args.warmup:]:
            took, response = call(node, client, points)
            trips.append(took * 1e3)
            worker.append(json.loads(response.location.location_json)['time_s'] * 1e3)
            if response.location.part != name:
                missed.append(f"{name} as {response.location.part or 'no part'}")
        used = tree_cpu(proc.pid) - used
        core, core_cpu = [], time.process_time()
        for _, points in seen[args.warmup:]:
            points32 = np.asarray(points, np.float32).astype(float)
            start = time.perf_counter()
            catalogue.locate(points32)
            core.append((time.perf_counter() - start) * 1e3)
        core_cpu = time.process_time() - core_cpu
        n = args.calls
        print(f'locate_part round trip, {len(catalogue)} models, {n} calls after '
              f'{args.warmup} warm-up, noise {args.noise * 1e3:g} mm, '
              f'{int(np.mean([len(p) for _, p in seen]))} vertices on average:')
        print('  service [ms]: ' + '  '.join(f'{k} {v:.1f}' for k, v in quantiles(trips).items()))
        print(f'  node and workers CPU per call: {used / n * 1e3:.1f} ms')
        print('  worker locate (time_s) [ms]: '
              + '  '.join(f'{k} {v:.1f}' for k, v in quantiles(worker).items()))
        print('  core locate alone [ms]: '
              + '  '.join(f'{k} {v:.1f}' for k, v in quantiles(core).items())
              + f'; CPU per call {core_cpu / n * 1e3:.1f} ms')
        print(f'  ratio service/core (medians): '
              f'{statistics.median(trips) / statistics.median(core):.2f}; right part '
              f'{n - len(missed)} of {n}' + (f' (missed: {", ".join(missed)})' if missed else ''))
        node.destroy_node()
        return 0
    finally:
        rclpy.try_shutdown()
        proc.send_signal(2)
        proc.wait(15)


if __name__ == '__main__':
    sys.exit(main())
