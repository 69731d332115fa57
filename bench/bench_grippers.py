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
Grippers against three fingers on one number, and the gripper planners' timings.

For each benchmark family (test/polygons.py generators, fixed seeds) prints epsilon (same
mu) of the three-finger rho-optimal grasp, the parallel-jaw and the three-jaw optimum, with
ratios, and draws docs/grippers_comparison.png.  ``--timings`` adds the planners' CPU and
wall time of one plan (a warm process) on the plateau parts of issue 21, the n = 1000
families and parts built against the planner (sawtooth, combs, thin bands:
``timing_parts``); ``--only-timings`` skips the table; ``--core DIR`` imports grasp3_core
from DIR (an older checkout, for before/after within one run: ``git archive <commit>
grasp3_core | tar -x -C DIR``); each timing is the median of ``--repeat`` plans (3).
Usage: bench/bench_grippers.py [--mu MU] [--png PATH] [--timings] [--only-timings]
       [--core DIR] [--only NAME,NAME] [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
if '--core' in sys.argv:                      # before anything imports grasp3_core
    sys.path.insert(0, os.path.abspath(sys.argv[sys.argv.index('--core') + 1]))
sys.path.insert(1, os.path.join(HERE, '..'))
sys.path.insert(1, os.path.join(HERE, '..', 'test'))

from grasp3_core import GripperOptions, plan, plan_gripper, PlanOptions  # noqa: E402
from grasp3_core.geometry.wrenches import part_frame  # noqa: E402
import numpy as np  # noqa: E402
import polygons as pg  # noqa: E402  (the test suite's generators)


def families():
    """Name and vertices of each benchmark part (small n: the table is about the hands)."""
    rng = np.random.default_rng(2026)
    out = [('triangle', pg.regular(3)), ('square', pg.regular(4)),
           ('regular 6', pg.regular(6)), ('regular 7', pg.regular(7)),
           ('regular 24', pg.regular(24)), ('rectangle 3:1', pg.rectangle(3, 1))]
    out += [(f'random convex 12 #{k}', pg.random_convex(rng, 12)) for k in range(3)]
    out += [(f'random star 12 #{k}', pg.random_star(rng, 12)) for k in range(3)]
    out += [('thin ellipse 40', pg.fine_ellipse(40)), ('gear 24', pg.gear(24)),
            ('sawtooth 16', pg.sawtooth(16)), ('glyph C 30', pg.glyph_c(30)),
            ('default part', None)]
    return out


def hands(V, mu):
    """Return epsilon of three fingers, the parallel jaw and the three-jaw (None: no grasp)."""
    if V is None:
        from grasp3_core import DEFAULT_PART
        V = DEFAULT_PART
    L = part_frame(V).radius
    fq = plan(V, PlanOptions(mu=mu)).friction[0]
    three = None if fq is None else fq.epsilon
    par = plan_gripper(V, GripperOptions(hand='parallel', mu=mu, max_opening=4 * L)).best
    jaw = plan_gripper(V, GripperOptions(hand='three-jaw', mu=mu, max_radius=2 * L)).best
    return three, None if par is None else par.epsilon, None if jaw is None else jaw.epsilon


def fmt(x):
    return '   -   ' if x is None else f'{x:.4f}'


def table(mu, png):
    rows = []
    print(f'epsilon, mu = {mu} (three fingers: the rho-optimal grasp rated with friction)')
    print('| part | three fingers | parallel jaw | three-jaw | parallel / 3f | three-jaw / 3f |')
    print('| --- | --- | --- | --- | --- | --- |')
    for name, V in families():
        e3, ep, ej = hands(V, mu)
        rows.append((name, e3, ep, ej))
        rp = '-' if not (e3 and ep) else f'{ep / e3:.2f}'
        rj = '-' if not (e3 and ej) else f'{ej / e3:.2f}'
        print(f'| {name} | {fmt(e3)} | {fmt(ep)} | {fmt(ej)} | {rp} | {rj} |', flush=True)
    if png:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(11, 4.2))
        x = np.arange(len(rows))
        for k, (label, colour) in enumerate((('three fingers (rho-optimal)', '#4477aa'),
                                             ('parallel jaw', '#ee6677'),
                                             ('three-jaw', '#228833'))):
            vals = [r[1 + k] or 0.0 for r in rows]
            ax.bar(x + (k - 1) * 0.27, vals, 0.27, label=label, color=colour)
        ax.set_xticks(x, [r[0] for r in rows], rotation=40, ha='right', fontsize=8)
        ax.set_ylabel(f'epsilon (mu = {mu})')
        ax.set_title('Grasp quality epsilon of three hands on one metric (0: no grasp)')
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(png, dpi=110)
        print(f'wrote {png}')


def notched_plate(notches: int, w: float = 4.0, h: float = 2.0, nw: float = 0.3,
                  nd: float = 0.4) -> np.ndarray:
    """Return a w x h plate with rectangular notches in its top edge (counter-clockwise)."""
    pts = [(0.0, 0.0), (w, 0.0), (w, h)]
    for x in np.linspace(0, w, notches + 2)[1:-1][::-1]:
        pts += [(x + nw / 2, h), (x + nw / 2, h - nd), (x - nw / 2, h - nd), (x - nw / 2, h)]
    pts.append((0.0, h))
    return np.array(pts)


L_SHAPE = np.array([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)], dtype=float)


def timing_parts():
    """Return ``(name, hand, vertices, mu, wide)`` of every timed plan (fixed seeds)."""
    def rng(seed):
        return np.random.default_rng(seed)
    jitter = pg.regular(1000) + rng(1).normal(scale=1e-9, size=(1000, 2))
    small = [('comb 12', 'parallel', pg.many_parallel('comb', 3), 0.5),
             ('convex 18, mu 0.05', 'parallel', pg.random_convex(rng(18), 18), 0.05),
             ('L-shape', 'parallel', L_SHAPE, 0.5),
             ('notched plate 3', 'parallel', notched_plate(3), 0.5),
             ('notched plate 5', 'parallel', notched_plate(5), 0.5),
             ('convex 20', 'parallel', pg.random_convex(rng(20), 20), 0.5),
             ('star 20', 'parallel', pg.random_star(rng(20), 20), 0.5),
             ('gear 48', 'parallel', pg.gear(48), 0.5),
             ('regular 50', 'parallel', pg.regular(50), 0.5),
             ('jittered regular 50', 'parallel',
              pg.regular(50) + rng(2).normal(scale=1e-9, size=(50, 2)), 0.5),
             ('sawtooth 16', 'parallel', pg.sawtooth(16), 0.5),
             ('star 20', 'three-jaw', pg.random_star(rng(20), 20), 0.5),
             ('convex 20', 'three-jaw', pg.random_convex(rng(20), 20), 0.5),
             ('gear 48', 'three-jaw', pg.gear(48), 0.5),
             ('notched circle 48', 'three-jaw', pg.notched_circle(48), 0.5),
             ('jittered regular 50', 'three-jaw',
              pg.regular(50) + rng(2).normal(scale=1e-9, size=(50, 2)), 0.5)]
    large = []
    for hand in ('parallel', 'three-jaw'):
        large += [('star 1000', hand, pg.random_star(rng(1007), 1000), 0.5),
                  ('regular 1000', hand, pg.regular(1000), 0.5),
                  ('notched 1000', hand, pg.notched_circle(1000), 0.5),
                  ('jittered regular 1000', hand, jitter, 0.5)]
    # built against the planner (scaled to a unit half-width; the jaws open to 5): repeated
    # teeth that tie or nearly tie, long sweeps grazing them, thin and dense parts
    against = [('sawtooth 1000', pg.sawtooth(1000)), ('comb 250 teeth', pg.many_parallel(
        'comb', 250)), ('tilted comb 1000', pg.tilted_comb(1000)),
        ('zigzag band 1000', pg.zigzag_band(1000)), ('lattice strip 1000', pg.lattice_strip(1000)),
        ('gear 1000', pg.gear(1000))]
    for hand in ('parallel', 'three-jaw'):
        large += [(name, hand, V / np.abs(V).max(), 0.5) for name, V in against]
    return [(*x, True) for x in small] + [(*x, False) for x in large]


def timings(only, repeat=3):
    """Print CPU and wall time of one plan per timing part (after a warm-up; median of runs)."""
    for hand in ('parallel', 'three-jaw'):   # warm: every path's imports (numpy.ma: 25 ms)
        plan_gripper(pg.notched_circle(24), GripperOptions(hand=hand, max_radius=2.0,
                                                           max_opening=4.0))
    print('| part | hand | n | CPU [s] | wall [s] | epsilon | certified | candidates |')
    print('| --- | --- | --- | --- | --- | --- | --- | --- |')
    for name, hand, V, mu, wide in timing_parts():
        if only and name not in only:
            continue
        L = part_frame(V).radius
        ranges = ({'max_opening': 4 * L, 'max_radius': 2 * L} if wide else
                  {'max_opening': 5.0, 'max_radius': 5.0})
        o = GripperOptions(hand=hand, mu=mu, **ranges)
        runs = []
        for _ in range(repeat):
            c, t = time.process_time(), time.perf_counter()
            p = plan_gripper(V, o)
            runs.append((time.process_time() - c, time.perf_counter() - t))
        cpu, wall = sorted(runs)[len(runs) // 2]         # the median run (a shared machine)
        eps = '-' if p.best is None else f'{p.best.epsilon:.9f}'
        print(f'| {name} | {hand} | {len(V)} | {cpu:.3f} | {wall:.3f} | {eps} | '
              f'{p.certified} | {p.stats["candidates"]} |', flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--mu', type=float, default=0.5)
    ap.add_argument('--png', default=os.path.join(HERE, '..', 'docs', 'grippers_comparison.png'))
    ap.add_argument('--timings', action='store_true')
    ap.add_argument('--only-timings', action='store_true')
    ap.add_argument('--core', default=None, help='import grasp3_core from this directory')
    ap.add_argument('--only', default='', help='comma-separated part names to time')
    ap.add_argument('--repeat', type=int, default=3, help='plans per part (the median is shown)')
    args = ap.parse_args()
    if not args.only_timings:
        table(args.mu, args.png)
    if args.timings or args.only_timings:
        timings([x for x in args.only.split(',') if x], args.repeat)


if __name__ == '__main__':
    main()
