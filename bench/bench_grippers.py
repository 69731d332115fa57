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
mu) of the three-finger rho-optimal grasp (``FrictionQuality.epsilon``), the parallel-jaw
optimum and the three-jaw optimum, with ratios, and draws docs/grippers_comparison.png.
``--timings`` adds the planners' times at n = 100, 300 and 1000 on three families (random
star, regular = round convex, notched circle = non-convex with narrow notches), with
``certified``, candidates and evaluations; ``--only-timings`` skips the table.
Usage: bench/bench_grippers.py [--mu MU] [--png PATH] [--timings] [--only-timings]
       [--sizes 100,300,1000] [--hands parallel,three-jaw] [--families star,convex,notched]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))
sys.path.insert(0, os.path.join(HERE, '..', 'test', 'core'))

from grasp3_core import GripperOptions, plan, plan_gripper, PlanOptions  # noqa: E402
from grasp3_core.geometry.wrenches import part_frame  # noqa: E402
import numpy as np  # noqa: E402
import polygons as pg  # noqa: E402  (the test suite's generators)
from polygons import notched_circle  # noqa: E402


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


def timing_parts(n):
    """Return the timing families at size n (fixed seeds)."""
    return (('star', pg.random_star(np.random.default_rng(7 + n), n)),
            ('convex', pg.regular(n)),
            ('notched', notched_circle(n)))


def timings(mu, sizes, hands_, fams):
    print('| n | part | hand | time [s] | epsilon | candidates | evaluations | certified |')
    print('| --- | --- | --- | --- | --- | --- | --- | --- |')
    for n in sizes:
        for fam, V in timing_parts(n):
            if fam not in fams:
                continue
            for hand in hands_:
                o = GripperOptions(hand=hand, mu=mu, max_opening=5.0, max_radius=5.0)
                t = time.perf_counter()
                p = plan_gripper(V, o)
                dt = time.perf_counter() - t
                eps = '-' if p.best is None else f'{p.best.epsilon:.9f}'
                c, e, ok = p.stats['candidates'], p.stats['evaluations'], p.certified
                print(f'| {len(V)} | {fam} | {hand} | {dt:.2f} | {eps} | {c} | {e} | {ok} |',
                      flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--mu', type=float, default=0.5)
    ap.add_argument('--png', default=os.path.join(HERE, '..', 'docs', 'grippers_comparison.png'))
    ap.add_argument('--timings', action='store_true')
    ap.add_argument('--only-timings', action='store_true')
    ap.add_argument('--sizes', default='100,300,1000')
    ap.add_argument('--hands', default='parallel,three-jaw')
    ap.add_argument('--families', default='star,convex,notched')
    args = ap.parse_args()
    if not args.only_timings:
        table(args.mu, args.png)
    if args.timings or args.only_timings:
        timings(args.mu, [int(s) for s in args.sizes.split(',')], args.hands.split(','),
                args.families.split(','))


if __name__ == '__main__':
    main()
