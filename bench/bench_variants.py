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
Timings of the paper's variants (sections III, VI) at n = 200 (k = 200 sites).

Each row is the median of a few runs of ``grasp3_core.plan`` (or the named
function) on a random star-shaped 200-gon (fixed seed), with the reference
time where one exists.  Usage: bench/bench_variants.py [--n N] [--repeat R]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))

from grasp3_core import plan, validate_polygon  # noqa: E402
from grasp3_core.plan import PlanOptions  # noqa: E402
from grasp3_core.polygon.sites import feasible_sites  # noqa: E402
from grasp3_core.three_finger.brute import brute_optimal_triples  # noqa: E402
import numpy as np  # noqa: E402
import polygons as pg  # noqa: E402  (the test suite's generators)


def med(fn, repeat):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts), out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--n', type=int, default=200)
    ap.add_argument('--repeat', type=int, default=3)
    a = ap.parse_args()
    n, rep = a.n, a.repeat
    rng = np.random.default_rng(2026)
    V = pg.random_star(rng, n)
    P = validate_polygon(V)
    # k = n sites: a star-shaped n/2-gon, every edge cut in two by a small keep-out square
    # at its midpoint, and a finger radius
    H = pg.random_star(np.random.default_rng(7), n // 2)
    PH = validate_polygon(H)
    mids = 0.5 * (H + np.roll(H, -1, axis=0))
    L = np.hypot(*(np.roll(H, -1, axis=0) - H).T)
    keep = [m + 0.02 * L[i] * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1.0]])
            for i, m in enumerate(mids)]
    R = 0.01 * float(L.min())
    S = feasible_sites(PH, keep, R)
    base = plan(P).best
    rows = []
    t, p = med(lambda: plan(PH, PlanOptions(keep_out=keep, finger_radius=R)), rep)
    tb, ref = med(lambda: brute_optimal_triples(S), 1)
    assert abs(p.best.rho_con - ref[0]) <= 1e-9
    rows.append((f'forbidden regions (k = {len(S.lo)} sites)', t, tb))
    t, p = med(lambda: plan(P, PlanOptions(center=base.center)), rep)
    rows.append(('fixed centre (the optimal one)', t, None))
    phi = np.sort(rng.uniform(0, 2 * np.pi, n))
    cyc = np.column_stack((np.cos(phi), np.sin(phi)))
    t, p = med(lambda: plan(cyc), rep)
    rows.append((f'circular convex (cyclic {n}-gon), path {p.best.stats.get("path")}', t, None))
    t, p = med(lambda: plan(P, PlanOptions(all_optimal=True)), rep)
    rows.append((f'all optimal ({len(p.grasps)} grasps)', t, None))
    t, p = med(lambda: plan(P, PlanOptions(all_optimal=True, eps=0.01)), rep)
    rows.append((f'epsilon band 0.01 ({len(p.grasps)} grasps)', t, None))
    t, p = med(lambda: plan(P, PlanOptions(top=10)), rep)
    rows.append(('top 10', t, None))
    t, p = med(lambda: plan(P, PlanOptions(mu=0.3, torque_length=float(P.scale))), rep)
    rows.append(('friction report (mu = 0.3)', t, None))
    t0, _ = med(lambda: plan(P), rep)
    print(f'# n = {n}; plain optimal grasp (sweep): {t0 * 1e3:.1f} ms')
    print(f'{"variant":50} {"time ms":>9} {"brute ms":>9}')
    for name, t, tb in rows:
        print(f'{name:50} {t * 1e3:9.1f} {tb * 1e3 if tb else float("nan"):9.1f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
