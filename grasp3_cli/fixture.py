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
``grasp3 fixture``: the best modular fixtures of a part on a lattice plate (paper VI.F).

Reads the part as ``grasp3 plan`` does, enumerates every fixture (three locator pins and a
clamp) completely (:func:`grasp3_core.plan_fixture`), and prints the best ``K`` by epsilon,
the number of distinct fixtures and whether the search finished.  "no fixture" (exit 0) when
the part has none on the plate.  Exit 2 and one line for bad input.  The synopsis and
options: docs/fixtures.md, "CLI".
"""

from __future__ import annotations

import argparse
import time
from typing import Any

from grasp3_core.fixtures import (DEFAULT_CLAMP_RADIUS, DEFAULT_CLAMP_TRAVEL,
                                  DEFAULT_PIN_RADIUS, DEFAULT_PITCH, DEFAULT_PLATE,
                                  FixtureOptions, FixturePlan, plan_fixture)
from grasp3_core.plan import DEFAULT_MAX_GRASPS
from grasp3_core.polygon import DEFAULT_MAX_VERTICES
from grasp3_core.tolerances import FIXTURE_MAX_WORK
import numpy as np

from .anytime import add_anytime_arguments, run_planner
from .argtypes import number
from .report import duration, emit, number as _g, seconds

__all__ = ['add_fixture_parser', 'format_fixtures', 'plot_fixture', 'run_fixture']


def _whole(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not an integer: {text!r}') from None


def _plate(text: str) -> tuple[int, int]:
    parts = text.split(',')
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f'expected W,H (holes), got {text!r}')
    return _whole(parts[0]), _whole(parts[1])


def add_fixture_parser(sub: Any, summary: str) -> argparse.ArgumentParser:
    """Add ``grasp3 fixture`` (help ``summary``) to the subcommands ``sub``; it runs it."""
    p = sub.add_parser(
        'fixture', help=summary,
        description='Enumerate every fixture of a part on a plate with holes on a square '
                    'lattice: three locator pins and a clamp in form closure; list the best '
                    'by epsilon.',
        epilog='Exit status: 0 when the search ran (also "no fixture"), 2 for bad input.')
    p.add_argument('file', nargs='?', metavar='FILE',
                   help='the part, in any format grasp3 plan reads; "-" reads standard '
                        'input; default: the embedded default part')
    p.add_argument('--pitch', type=number, default=DEFAULT_PITCH, metavar='D',
                   help=f'hole spacing (default {DEFAULT_PITCH:g})')
    p.add_argument('--pin-radius', type=number, default=DEFAULT_PIN_RADIUS, metavar='R',
                   help=f'locator pin and plunger tip radius (default {DEFAULT_PIN_RADIUS:g})')
    p.add_argument('--plate', type=_plate, default=DEFAULT_PLATE, metavar='W,H',
                   help='plate size in holes (default %d,%d)' % DEFAULT_PLATE)
    p.add_argument('--clamp-travel', type=number, default=DEFAULT_CLAMP_TRAVEL, metavar='T',
                   help=f'plunger travel (default {DEFAULT_CLAMP_TRAVEL:g})')
    p.add_argument('--clamp-radius', type=number, default=DEFAULT_CLAMP_RADIUS, metavar='C',
                   help=f'clamp body radius (default {DEFAULT_CLAMP_RADIUS:g})')
    p.add_argument('--top', type=_whole, default=1, metavar='K',
                   help='list the K best fixtures (default 1)')
    p.add_argument('--max-grasps', type=_whole, default=DEFAULT_MAX_GRASPS, metavar='N',
                   help=f'list at most N fixtures (default {DEFAULT_MAX_GRASPS})')
    p.add_argument('--max-work', type=_whole, default=FIXTURE_MAX_WORK, metavar='N',
                   help='stop the search after N units of work ("complete": false)')
    p.add_argument('--max-vertices', type=_whole, default=DEFAULT_MAX_VERTICES, metavar='N',
                   help=f'reject polygons with more than N vertices '
                        f'(default {DEFAULT_MAX_VERTICES})')
    p.add_argument('--json', action='store_true', help='print the plan as one JSON object')
    p.add_argument('--plot', metavar='OUT', help='draw the best fixture into OUT.png or .svg')
    add_anytime_arguments(p)
    p.set_defaults(handler=run_fixture)
    return p


def run_fixture(args: argparse.Namespace) -> int:
    """Run ``grasp3 fixture``; returns 0 (bad input raises a Grasp3Error for main)."""
    from .main import _read_input      # lazy: main imports this module
    if args.plot is not None:
        from .plot import check_plot_path
        check_plot_path(args.plot)
    label, vertices = _read_input(args.file)
    options = FixtureOptions(
        pitch=args.pitch, pin_radius=args.pin_radius, plate=args.plate,
        clamp_travel=args.clamp_travel, clamp_radius=args.clamp_radius, top=args.top,
        max_grasps=args.max_grasps, max_work=args.max_work, max_vertices=args.max_vertices,
        time_limit=args.time_limit)
    start = time.perf_counter()
    plan = run_planner(plan_fixture, vertices, options, args.jobs)
    elapsed = time.perf_counter() - start
    if args.plot is not None:
        plot_fixture(plan, args.plot)
    emit(args.json, lambda: {**plan.to_dict(), 'time_s': seconds(elapsed)},
         lambda: format_fixtures(plan, label, elapsed), args.plot)
    return 0


def format_fixtures(plan: FixturePlan, label: str, elapsed: float) -> str:
    """Format the human-readable report of ``grasp3 fixture``."""
    o = plan.options
    lines = [f'{label}: {plan.n_vertices} vertices, plate {o.plate[0]} x {o.plate[1]} holes '
             f'at pitch {_g(o.pitch)}, searched in {duration(elapsed)}']
    why = ('time limit' if plan.stats.get('timed_out') else
           'work limit or degenerate poses')
    state = 'complete' if plan.complete else (f'INCOMPLETE ({why}: the best so far, gap '
                                              f'{_g(plan.gap)})')
    if not plan.feasible:
        lines.append(f'no fixture: no three locators and clamp hold this part in form '
                     f'closure on this plate (search {state})')
        return '\n'.join(lines)
    lines.append(f'{plan.count} distinct fixtures (up to lattice translations and 90 degree '
                 f'turns), search {state}; best first:')
    for k, f in enumerate(plan.fixtures):
        holes = ' '.join(f'({h[0]},{h[1]})' for h in f.locator_holes)
        lines.append(f'  {k + 1:<3} epsilon {_g(f.epsilon):<10} pose ({_g(f.pose[0])}, '
                     f'{_g(f.pose[1])}, {_g(f.pose[2])} rad)  pins {holes} on edges '
                     f'{", ".join(map(str, f.locator_edges))}  clamp ({f.clamp_hole[0]},'
                     f'{f.clamp_hole[1]}) {f.direction_name} travel {_g(f.travel)} on edge '
                     f'{f.clamp_edge}')
    if plan.truncated:
        lines.append(f'  (listing cut at max_grasps {o.max_grasps})')
    return '\n'.join(lines)


def plot_fixture(plan: FixturePlan, path: Any) -> None:
    """
    Draw the plate, its holes, the best fixture's pins, clamp, part and contact normals.

    A plan without a fixture draws the empty plate under the title "no fixture".  Raises
    :class:`grasp3_cli.plot.PlotError` when the file cannot be written.
    """
    from .plot import check_plot_path, save_figure
    fmt = check_plot_path(path)
    from matplotlib.figure import Figure  # lazy: only --plot pays for matplotlib
    from matplotlib.patches import Circle, Polygon as PolygonPatch, Rectangle
    o = plan.options
    d, r, (W, H) = o.pitch, o.pin_radius, o.plate
    fig = Figure(figsize=(7.0, 7.0 * H / W + 0.6), layout='constrained')
    ax = fig.subplots()
    ax.add_patch(Rectangle((-d / 2, -d / 2), W * d, H * d, facecolor='#eeeeee',
                           edgecolor='#888888'))
    j, i = np.mgrid[0:H, 0:W]
    ax.plot(i.ravel() * d, j.ravel() * d, '.', color='#999999', markersize=3)
    f = plan.best
    if f is None:
        fig.suptitle(f'no fixture ({plan.n_vertices} vertices, plate {W} x {H})')
    else:
        ax.add_patch(PolygonPatch(f.vertices, closed=True, facecolor='#9ecae1',
                                  edgecolor='#08519c', alpha=0.8))
        for h in f.locator_holes:
            ax.add_patch(Circle((h[0] * d, h[1] * d), r, color='#d62728'))
        c = np.asarray(f.clamp_hole, float) * d
        tip = c + f.travel * np.asarray(f.clamp_direction, float)
        ax.add_patch(Circle(tuple(c), o.clamp_radius, color='#2ca02c', alpha=0.7))
        ax.plot([c[0], tip[0]], [c[1], tip[1]], color='#2ca02c', linewidth=2)
        ax.add_patch(Circle(tuple(tip), r, color='#2ca02c'))
        ax.quiver(f.contacts[:, 0], f.contacts[:, 1], f.normals[:, 0], f.normals[:, 1],
                  angles='xy', scale_units='xy', scale=1.0 / (1.5 * d), color='k', width=0.004)
        fig.suptitle(f'best of {plan.count} fixtures: epsilon {f.epsilon:.4f}, pins '
                     f'{", ".join(f"({h[0]},{h[1]})" for h in f.locator_holes)}, clamp '
                     f'({f.clamp_hole[0]},{f.clamp_hole[1]}) {f.direction_name}')
    ax.set_aspect('equal')
    ax.set_xlim(-d, W * d)
    ax.set_ylim(-d, H * d)
    save_figure(fig, path, fmt, dpi=110, tight=False)
