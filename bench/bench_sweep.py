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
Benchmark: the default sweep, the walk alone and the O(n^3) reference, family x n.

Every solve runs in a fresh child process (``--child``) on vertices the parent generated
and saved (the generators' own memory stays out); it reports CPU and wall time and its peak
RSS (VmHWM, interpreter included).  Families: typical (``star``, ``simple`` = 2-opt,
``regular``), ADVERSARIAL and TIES of ``test/polygons.py`` (the latter built against the
tie-break: few directions with equal widths, near-ties, equal-edge fractals, kinked 3k-gons).
Columns: ``cpu``/``wall`` of the default sweep in a fresh process, ``rep`` its CPU time
repeated in-process, its ``path``, ``walk`` (the walk alone, ``shortcut=False``, repeat CPU),
``brute`` (CPU) and brute/default, peak RSS of the default and of the walk, the walk's
crossings and ns (CPU) per crossing.  Slopes of the default's CPU time are fitted over
n = 300..3200 (log-log).  Results are checked against each other (rho_con to 1e-9,
tolerance to 1e-9 relative).  The machine is shared: read CPU time and ratios.

Usage: bench/bench_sweep.py [--sizes 100,200,...] [--families a,b] [--cap SECONDS]
       [--brute-max N]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))

import polygons as pg  # noqa: E402  (the test suite's generators)

SIZES = [300, 600, 1000, 1600, 3200]
TYPICAL = {
    'star': lambda n, rng: pg.random_star(rng, n),
    'simple': lambda n, rng: pg.random_simple(rng, n),
    'regular': lambda n, rng: pg.regular(n),
}
FAMILIES = {**TYPICAL, **pg.ADVERSARIAL, **pg.TIES}
#: Families whose generator (2-opt untangling, in Python) takes minutes past this size.
SLOW_GENERATORS = {'simple': 800, 'twoopt': 1600}


def make(family: str, n: int) -> np.ndarray:
    return FAMILIES[family](n, np.random.default_rng(1000 + n))


def child(path: str, what: str) -> None:
    """One solve of the vertices saved at ``path``; print JSON with time, peak RSS, result."""
    import resource
    from grasp3_core import validate_polygon
    from grasp3_core.three_finger.brute import solve_brute
    from grasp3_core.three_finger.sweep import solve_sweep
    V = np.load(path)
    P = validate_polygon(V, max_vertices=max(5000, len(V)))

    def once() -> tuple[float, float, object]:
        t, c = time.perf_counter(), time.process_time()
        if what == 'brute':
            r = solve_brute(P)
        else:
            r = solve_sweep(P, shortcut=(what == 'default'))
        return time.perf_counter() - t, time.process_time() - c, r
    dt, dc, r = once()
    rss = _peak_rss_mb(resource)
    dt2, dc2, _ = once() if what != 'brute' else (dt, dc, r)     # in-process repeat
    print(json.dumps({'t': dt, 'c': dc, 't2': dt2, 'c2': dc2, 'rss': rss, 'rho': r.rho_con,
                      'tol': r.tolerance, 'n': P.n, 'path': r.stats.get('path', ''),
                      'events': r.stats.get('events', 0)}))


def _peak_rss_mb(resource: object) -> float:
    """
    Peak RSS of this process in MB: VmHWM (Linux), else getrusage.

    (``ru_maxrss`` survives execve on Linux: a child forked from a big parent
    would report the parent's size.)
    """
    try:
        with open('/proc/self/status') as f:
            for line in f:
                if line.startswith('VmHWM:'):
                    return float(line.split()[1]) / 1024.0
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # type: ignore


def run(path: str, what: str, cap: float) -> dict | None:
    """Solve the part saved at ``path`` in a fresh process (the generator's memory stays out)."""
    cmd = [sys.executable, os.path.abspath(__file__), '--child', path, what]
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=cap * 3 + 60)
    except subprocess.TimeoutExpired:
        return None
    if out.returncode != 0:
        print(out.stderr, file=sys.stderr)
        return None
    return json.loads(out.stdout.strip().splitlines()[-1])


def slope(ns: list[int], ts: list[float | None]) -> float:
    pts = [(math.log(n), math.log(t)) for n, t in zip(ns, ts) if t and 280 <= n <= 3400]
    if len(pts) < 2:
        return float('nan')
    x, y = np.array(pts).T
    return float(np.polyfit(x, y, 1)[0])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--child', nargs=2, help=argparse.SUPPRESS)
    ap.add_argument('--sizes', default=','.join(map(str, SIZES)))
    ap.add_argument('--families', default=','.join(FAMILIES))
    ap.add_argument('--cap', type=float, default=60.0, help='skip runs predicted above this (s)')
    ap.add_argument('--brute-max', type=int, default=300, help='largest n for brute')
    args = ap.parse_args()
    if args.child:
        child(args.child[0], args.child[1])
        return 0
    tmp = tempfile.TemporaryDirectory(prefix='grasp3-bench-')

    def saved(family: str, n: int) -> str:
        path = os.path.join(tmp.name, f'{family}-{n}.npy')
        np.save(path, make(family, n))
        return path
    sizes = [int(s) for s in args.sizes.split(',')]
    print(f'# grasp3 sweep benchmark  (python {sys.version.split()[0]}, numpy {np.__version__}, '
          f'{os.cpu_count()} cpus; one fresh process per solve)')
    print(f'{"family":13} {"n":>5} {"cpu s":>8} {"wall s":>8} {"rep s":>8} {"path":>11} '
          f'{"walk s":>8} {"brute s":>8} {"b/def":>7} {"RSS MB":>6} {"walkRSS":>7} '
          f'{"crossings":>10} {"ns/cross":>8}')
    bad = 0
    summary = []
    for family in args.families.split(','):
        ns, td, tw = [], [], []
        pred = {'walk': 0.0, 'brute': 0.0, 'default': 0.0}
        for n in sizes:
            if n > SLOW_GENERATORS.get(family, n):
                continue
            res = {}
            path = saved(family, n)
            for what in ('default', 'walk', 'brute'):
                if what == 'brute' and n > args.brute_max:
                    continue
                if pred[what] > args.cap:
                    continue
                r = run(path, what, args.cap)
                if r is None:
                    pred[what] = math.inf
                    continue
                res[what] = r
                pred[what] = r['c'] * (8.5 if what == 'brute' else 3.0)
            d = res.get('default')
            if d is None:
                continue
            for other in ('walk', 'brute'):
                o = res.get(other)
                if o and (abs(o['rho'] - d['rho']) > 1e-9
                          or abs(o['tol'] - d['tol']) > 1e-9 * max(1.0, abs(d['tol']))):
                    print(f'MISMATCH {family} n={n}: {other} {o["rho"]} {o["tol"]} vs '
                          f'{d["rho"]} {d["tol"]}')
                    bad += 1
            w, b = res.get('walk'), res.get('brute')

            def f(x: dict | None, key: str = 'c') -> str:
                return f'{x[key]:8.4f}' if x else f'{"-":>8}'
            r1 = f'{b["c"] / d["c"]:6.1f}x' if b else f'{"-":>7}'
            nsx = (f'{1e9 * w["c2"] / w["events"]:8.0f}' if w and w['events'] else f'{"-":>8}')
            print(f'{family:13} {d["n"]:5d} {d["c"]:8.4f} {d["t"]:8.4f} {d["c2"]:8.4f} '
                  f'{d["path"]:>11} {f(w, "c2")} {f(b)} {r1} {d["rss"]:6.0f} '
                  f'{(w["rss"] if w else float("nan")):7.0f} '
                  f'{(w["events"] if w else 0):10d} {nsx}', flush=True)
            ns.append(d['n'])
            td.append(d['c'])
            tw.append(w['c2'] if w else None)
        summary.append(f'{family:13} slope (n=300..3200): default {slope(ns, td):.2f}, '
                       f'walk {slope(ns, tw):.2f}')
    print()
    print('\n'.join(summary))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
