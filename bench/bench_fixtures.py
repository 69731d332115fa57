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
Timings and fixture counts of the complete fixture search on a 20 x 20 plate.

A 12-vertex part (target: under 10 s) and a 100-vertex part (random star polygons of the test
suite's generator, fixed seed, scaled to the given radius), and with ``--rectilinear`` the
rectilinear parts of docs/fixtures.md (an L and a comb of 12 and 100 vertices), on the default
plate: 25 mm pitch, 5 mm pins, 10 mm clamp body, 50 mm plunger travel.  ``--large`` adds the
reviewer's part larger than the plate (a 12-vertex star 1.25 m across on an 8 x 8 plate).
Prints the median CPU and wall time of ``--repeat`` plans, the classes found, the work, the hole
pairs solved and whether the search finished.  ``--core DIR`` times grasp3_core from DIR as well
(an older checkout, in a child process: ``git archive <commit> grasp3_core | tar -x -C DIR``)
and prints its CPU time and the ratio.  Usage: bench/bench_fixtures.py [--radius R]
[--sizes 12,100] [--max-work N] [--rectilinear] [--large] [--core DIR] [--repeat R]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))

import numpy as np  # noqa: E402
import polygons as pg  # noqa: E402  (the test suite's generators)

#: The default work limit (grasp3_core.tolerances.FIXTURE_MAX_WORK), spelled out so that
#: ``--core`` can pick the package before anything imports it.
MAX_WORK = 200_000_000


def part(n: int, radius: float, seed: int = 2026) -> np.ndarray:
    """Return a random star polygon of ``n`` vertices and largest radius ``radius``."""
    V = pg.random_star(np.random.default_rng(seed), n)
    V = V - V.mean(axis=0)
    return V * (radius / np.max(np.hypot(V[:, 0], V[:, 1])))


def comb(teeth: int, size: float) -> np.ndarray:
    """Return a rectilinear comb of ``4 teeth`` vertices filling a ``size`` square (CCW)."""
    w, h = size / (2 * teeth - 1), size / 3
    V = [[0.0, 0.0], [size, 0.0]]
    for q in range(teeth - 1, -1, -1):        # the teeth from the right, their gaps to h
        V += [[(2 * q + 1) * w, size], [2 * q * w, size]]
        if q:
            V += [[2 * q * w, h], [(2 * q - 1) * w, h]]
    return np.array(V, dtype=float)


def rectilinear(n: int, size: float) -> np.ndarray:
    """Return an L (``n <= 6``) or a comb of about ``n`` vertices, all edges axis-parallel."""
    if n <= 6:
        return np.array([[0, 0], [1, 0], [1, 0.4], [0.4, 0.4], [0.4, 1], [0, 1]]) * size
    return comb(max(2, n // 4), size)


def large_part() -> np.ndarray:
    """Return the reviewer's star: 12 vertices, about 1.25 m across (seed 9, third draw)."""
    rng = np.random.default_rng(9)
    pg.random_star(rng, 60)
    return pg.random_star(rng, 12)


def cases(args: argparse.Namespace) -> list[tuple[str, np.ndarray, tuple[int, int]]]:
    """Return the parts timed: ``(name, vertices, plate)``."""
    out = []
    for n in (int(s) for s in args.sizes.split(',') if s):
        V = rectilinear(n, args.radius * 1.4) if args.rectilinear else part(n, args.radius)
        out.append((f'{"rect" if args.rectilinear else "star"} {len(V)}', V, (20, 20)))
    if args.large:
        out.append(('large star 12 on 8 x 8', large_part(), (8, 8)))
    return out


def run(args: argparse.Namespace) -> list[dict[str, object]]:
    """Plan every case ``--repeat`` times; return the medians and the plan's numbers."""
    from grasp3_core import FixtureOptions, plan_fixture
    rows = []
    for name, V, plate in cases(args):
        o = FixtureOptions(plate=plate, max_work=args.max_work)
        cpu, wall = [], []
        for _ in range(max(1, args.repeat)):
            c0, t0 = time.process_time(), time.perf_counter()
            p = plan_fixture(V, o)
            cpu.append(time.process_time() - c0)
            wall.append(time.perf_counter() - t0)
        rows.append({'name': name, 'cpu': statistics.median(cpu), 'wall': statistics.median(wall),
                     'count': p.count, 'eps': p.best.epsilon if p.best else 0.0,
                     'work': p.stats['work'], 'pairs': p.stats['pairs'],
                     'poses': p.stats['poses'], 'complete': p.complete})
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--radius', type=float, default=0.06, help='part radius [m] (0.06)')
    ap.add_argument('--sizes', default='12,100', help='vertex counts (12,100)')
    ap.add_argument('--max-work', type=int, default=MAX_WORK)
    ap.add_argument('--rectilinear', action='store_true', help='rectilinear parts instead')
    ap.add_argument('--core', default=None, help='import grasp3_core from this directory')
    ap.add_argument('--repeat', type=int, default=3, help='plans per part; the median (3)')
    ap.add_argument('--large', action='store_true', help='add the part larger than the plate')
    ap.add_argument('--json', action='store_true', help=argparse.SUPPRESS)   # the child's output
    args = ap.parse_args()
    if args.json:                               # a child timing another checkout
        sys.path.insert(0, os.path.abspath(args.core))
        print(json.dumps(run(args)))
        return 0
    rows = run(args)
    old = None
    if args.core:
        cmd = [sys.executable, os.path.abspath(__file__), '--json'] + [
            a for a in sys.argv[1:] if a != '--json']
        old = json.loads(subprocess.run(cmd, check=True, capture_output=True,
                                        text=True).stdout.splitlines()[-1])
    print('| part | CPU [s] | wall [s] | CPU before [s] | ratio | count | best epsilon | work '
          '| pairs | poses | complete |')
    print('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |')
    for q, r in enumerate(rows):
        before = f'{old[q]["cpu"]:.3f}' if old else '-'
        ratio = f'{float(old[q]["cpu"]) / max(float(r["cpu"]), 1e-9):.1f} x' if old else '-'
        same = '' if not old or (old[q]['count'], old[q]['eps']) == (r['count'], r['eps']) \
            else ' (DIFFERENT)'
        print(f'| {r["name"]} | {r["cpu"]:.3f} | {r["wall"]:.3f} | {before} | {ratio} | '
              f'{r["count"]}{same} | {r["eps"]:.4f} | {r["work"]} | {r["pairs"]} | '
              f'{r["poses"]} | {r["complete"]} |', flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
