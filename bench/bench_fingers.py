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

For a 12-vertex star and a 12-vertex convex part (test/polygons.py generators, fixed seeds)
prints, per (m, k): the candidates k, the time, the work (nodes plus m-sets evaluated), the
number of m-sets C(k, m) the brute force would evaluate, epsilon and certified; then the
plain O(k^m) reference against the branch and bound at k = 30, m = 4 (ratio of times).
Usage: bench/bench_fingers.py [--cases 4:100,4:400,5:60,5:100,6:40,6:60] [--brute-k 30]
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
    return {'star12': pg.random_star(rng, 12), 'convex12': pg.random_convex(rng, 12)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument('--cases', default='4:100,4:400,5:60,5:100,6:40,6:60')
    ap.add_argument('--brute-k', type=int, default=30)
    args = ap.parse_args()
    cases = [tuple(int(x) for x in c.split(':')) for c in args.cases.split(',')]
    print(f'{"part":9s} {"m":>2s} {"k":>5s} {"time_s":>8s} {"work":>10s} {"C(k,m)":>12s} '
          f'{"epsilon":>10s} certified')
    for name, V in parts().items():
        for m, k in cases:
            t = time.perf_counter()
            p = plan_fingers(V, FingerOptions(m=m, spacing=_spacing_for(V, k)))
            dt = time.perf_counter() - t
            eps = p.best.epsilon if p.best else 0.0
            print(f'{name:9s} {m:2d} {p.n_candidates:5d} {dt:8.3f} '
                  f'{p.stats["evaluations"]:10d} {math.comb(p.n_candidates, m):12d} '
                  f'{eps:10.6f} {p.certified}')
    print(f'\nplain reference against the branch and bound, m = 4, k ~ {args.brute_k}:')
    for name, V in parts().items():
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
