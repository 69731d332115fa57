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
Timings of the exact m-finger planner (grasp3_core.fingers) and its ratio to the plain reference.

For 12-vertex star and convex parts, a square, a regular 12-gon and a 20-vertex star (the
test suite's generators, fixed seeds) prints, per (m, k): the candidates k, the CPU and wall
time of one plan, the work (nodes plus m-sets evaluated), C(k, m), epsilon and certified;
then the plain O(k^m) reference against the branch and bound at k = 30, m = 4.  ``--core
DIR`` imports grasp3_core from DIR (an older checkout: before/after within one run).
Usage: bench/bench_fingers.py [--cases 4:100,4:400,5:60,5:100,6:40,6:60,6:80] [--brute-k 30]
       [--core DIR] [--parts star12,convex12,square,regular12,star20]
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
if '--core' in sys.argv:                      # before anything imports grasp3_core
    sys.path.insert(0, os.path.abspath(sys.argv[sys.argv.index('--core') + 1]))
sys.path.insert(1, os.path.join(HERE, '..'))
sys.path.insert(1, os.path.join(HERE, '..', 'test'))

from grasp3_core import FingerOptions, plan_fingers  # noqa: E402
from grasp3_core.fingers import candidate_wrenches, place_candidates  # noqa: E402
from grasp3_core.fingers.reference import reference_sets  # noqa: E402
from grasp3_core.polygon import validate_polygon  # noqa: E402
import numpy as np  # noqa: E402
import polygons as pg  # noqa: E402  (the test suite's generators)


def _perimeter(V):
    return float(np.sum(np.hypot(*(np.roll(V, -1, axis=0) - V).T)))


def _spacing_for(V, k):
    """Return a spacing giving about k candidates (floor per site: a few fewer)."""
    return _perimeter(V) / k


def parts():
    rng = np.random.default_rng(7)
    return {'star12': pg.random_star(rng, 12), 'convex12': pg.random_convex(rng, 12),
            'square': pg.regular(4), 'regular12': pg.regular(12),
            'star20': pg.random_star(np.random.default_rng(3), 20)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument('--cases', default='4:100,4:400,5:60,5:100,6:40,6:60,6:80')
    ap.add_argument('--brute-k', type=int, default=30)
    ap.add_argument('--core', default=None, help='import grasp3_core from this directory')
    ap.add_argument('--parts', default='star12,convex12,square,regular12,star20')
    args = ap.parse_args()
    cases = [tuple(int(x) for x in c.split(':')) for c in args.cases.split(',')]
    plan_fingers(pg.regular(4), FingerOptions(m=4, spacing=0.5))          # warm up
    print('| part | m | k | CPU [s] | wall [s] | work | C(k, m) | epsilon | certified |')
    print('| --- | --- | --- | --- | --- | --- | --- | --- | --- |')
    chosen = {k: v for k, v in parts().items() if k in args.parts.split(',')}
    for name, V in chosen.items():
        for m, k in cases:
            c, t = time.process_time(), time.perf_counter()
            p = plan_fingers(V, FingerOptions(m=m, spacing=_spacing_for(V, k)))
            cpu, dt = time.process_time() - c, time.perf_counter() - t
            eps = p.best.epsilon if p.best else 0.0
            print(f'| {name} | {m} | {p.n_candidates} | {cpu:.3f} | {dt:.3f} | '
                  f'{p.stats["evaluations"]} | {math.comb(p.n_candidates, m)} | {eps:.6f} | '
                  f'{p.certified} |', flush=True)
    print(f'\nplain reference against the branch and bound, m = 4, k ~ {args.brute_k}:')
    for name, V in chosen.items():
        o = FingerOptions(m=4, spacing=_spacing_for(V, args.brute_k))
        poly = validate_polygon(V)
        W = candidate_wrenches(poly, place_candidates(poly, o))
        t = time.perf_counter()
        ref = reference_sets(W, 4)
        t_ref = time.perf_counter() - t
        t = time.perf_counter()
        p = plan_fingers(V, o)
        t_bb = time.perf_counter() - t
        same = abs(max(ref.values()) - p.best.epsilon) <= 1e-9
        print(f'{name:9s} k={len(W):3d} reference {t_ref:7.3f} s  branch and bound '
              f'{t_bb:7.3f} s  ratio {t_ref / t_bb:7.1f}  same optimum: {same}')


if __name__ == '__main__':
    main()
