#!/usr/bin/env python3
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
Benchmark: the arrangement sweep against the O(n^3) reference.

For n = 25 ... 3200 on random simple polygons (star-shaped with random radii,
fixed seeds; 2-opt untangled random polygons up to n = 400) and on regular
polygons, times in the same run:

* ``sweep``  the default solver: the paper's walk behind the exact best-first
  shortcut (grasp3_core.three_finger.sweep, module docstring);
* ``walk``   the paper's algorithm alone (``shortcut=False``);
* ``brute``  the exhaustive reference;

skipping a solver where one run is predicted to exceed the time cap (default
60 s) from the previous size.  Prints a table with the times and their
ratios, the walk's operation counts (cells visited, threshold tests passed
and failed) next to n^2 log2 n, and the fitted log-log slopes over n = 200 ..
3200.  All results are checked against each other (rho_con to 1e-9).

Usage: bench/bench_sweep.py [--max-n N] [--cap SECONDS] [--families star,simple,regular]
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))

from grasp3_core import validate_polygon  # noqa: E402
from grasp3_core.three_finger.brute import solve_brute  # noqa: E402
from grasp3_core.three_finger.sweep import solve_sweep  # noqa: E402
import numpy as np  # noqa: E402
import polygons as pg  # noqa: E402  (the test suite's generators)

SIZES = [25, 50, 100, 200, 400, 800, 1600, 3200]


def make(family: str, n: int):
    rng = np.random.default_rng(1000 + n)
    if family == 'star':
        return pg.random_star(rng, n)
    if family == 'simple':
        return pg.random_simple(rng, n)
    if family == 'regular':
        return pg.regular(n)
    raise ValueError(family)


def timed(fn, *args, **kw):
    t = time.perf_counter()
    r = fn(*args, **kw)
    return time.perf_counter() - t, r


def slope(ns, ts):
    pts = [(math.log(n), math.log(t)) for n, t in zip(ns, ts) if t and 200 <= n <= 3200]
    if len(pts) < 2:
        return float('nan')
    x, y = np.array(pts).T
    return float(np.polyfit(x, y, 1)[0])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--max-n', type=int, default=3200)
    ap.add_argument('--cap', type=float, default=60.0, help='skip runs predicted above this (s)')
    ap.add_argument('--families', default='star,simple,regular')
    args = ap.parse_args()
    print(f'# grasp3 sweep benchmark  (python {sys.version.split()[0]}, numpy {np.__version__}, '
          f'{os.cpu_count()} cpus)')
    header = (f'{"family":8} {"n":>5} {"sweep s":>9} {"path":>8} {"walk s":>9} {"brute s":>9} '
              f'{"brute/sweep":>11} {"brute/walk":>10} {"cells":>9} {"passed":>7} '
              f'{"failed":>8} {"n^2 log n":>10} {"cells/n2logn":>12}')
    for family in args.families.split(','):
        print()
        print(header)
        pred = {'walk': 0.0, 'brute': 0.0}
        ns, t_sweep, t_walk = [], [], []
        for n in SIZES:
            if n > args.max_n or (family == 'simple' and n > 400):
                continue
            P = validate_polygon(make(family, n))
            ts, rs = timed(solve_sweep, P)
            tw = tb = None
            rw = rb = None
            if pred['walk'] <= args.cap:
                tw, rw = timed(solve_sweep, P, shortcut=False)
                pred['walk'] = tw * 4.6
            if pred['brute'] <= args.cap:
                tb, rb = timed(solve_brute, P)
                pred['brute'] = tb * 8.5
            for other in (rw, rb):
                if other is not None and abs(other.rho_con - rs.rho_con) > 1e-9:
                    print(f'MISMATCH at n={n}: {other.algorithm} {other.rho_con} vs {rs.rho_con}')
                    return 1
            nlog = n * n * math.log2(n)
            st = rw.stats if rw is not None else {}
            fmt = (lambda x: f'{x:9.4f}' if x is not None else f'{"skip":>9}')
            ratio = (lambda a, b: f'{a / b:10.1f}x' if a is not None and b else f'{"-":>11}')
            print(f'{family:8} {n:5d} {ts:9.4f} {rs.stats.get("path", ""):>8} {fmt(tw)} {fmt(tb)} '
                  f'{ratio(tb, ts)} {ratio(tb, tw)[1:]} '
                  f'{st.get("cells", 0):9d} {st.get("tests_passed", 0):7d} '
                  f'{st.get("tests_failed", 0):8d} {nlog:10.0f} '
                  f'{(st.get("cells", 0) / nlog if st else float("nan")):12.3f}')
            sys.stdout.flush()
            ns.append(n)
            t_sweep.append(ts)
            t_walk.append(tw)
        print(f'{family:8} log-log slope over n=200..3200: sweep {slope(ns, t_sweep):.2f}, '
              f'walk {slope(ns, t_walk):.2f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
