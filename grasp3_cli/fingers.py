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
``grasp3 fingers``: the optimal m-finger frictionless grasp on preselected points (paper VI.D).

``FILE`` holds the part (JSON, GeoJSON or WKT, as ``grasp3 plan`` reads it).  The candidates
file is JSON ``{"candidates": [{"edge": i, "point": [x, y]}, ...]}`` (or the bare list), each
point on the open interior of edge i (edge i joins vertex i to vertex i + 1).  Exit status 0
when a plan was made (also ``feasible: false``), 2 and one line for bad input; the synopsis,
the JSON and the algorithm: docs/fingers.md.
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from grasp3_core.errors import Grasp3Error, InputFormatError
from grasp3_core.fingers import FINGER_COUNTS, FingerOptions, FingerPlan, plan_fingers
from grasp3_core.plan import DEFAULT_MAX_GRASPS
from grasp3_core.polygon import DEFAULT_MAX_VERTICES, validate_polygon
from grasp3_core.polygon.parsing import parse_polygon_text, parse_polygons_text
from grasp3_core.tolerances import FINGER_MAX_CANDIDATES, FINGER_MAX_EVALUATIONS

from .anytime import add_anytime_arguments, run_planner
from .argtypes import int_at_least
from .files import file_errors
from .report import emit, seconds

__all__ = ['add_fingers_parser', 'plot_fingers', 'read_candidates', 'run_fingers']


def _number(minimum: float, exclusive: bool):
    """Make an argparse type: a finite number >= (or >) ``minimum``."""
    def convert(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f'not a number: {text!r}') from None
        if not math.isfinite(value) or value < minimum or (exclusive and value == minimum):
            sign = '>' if exclusive else '>='
            raise argparse.ArgumentTypeError(f'must be a finite number {sign} {minimum:g}, '
                                             f'got {text}')
        return value
    return convert


def add_fingers_parser(sub: Any, summary: str) -> argparse.ArgumentParser:
    """Add the ``fingers`` subcommand (one-line help ``summary``) to the subparsers ``sub``."""
    p = sub.add_parser(
        'fingers', help=summary,
        description='Choose m of the candidate contacts maximising the frictionless epsilon '
                    '(form closure iff epsilon > 0), exactly; docs/fingers.md.',
        epilog='Exit status: 0 when a plan was made (also feasible: false), 2 for bad input.')
    p.add_argument('file', metavar='FILE',
                   help='polygon as JSON {"vertices": [[x, y], ...]}, GeoJSON or WKT')
    p.add_argument('--m', type=int, choices=FINGER_COUNTS, default=4,
                   help='number of fingers (default 4)')
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('--spacing', type=_number(0.0, True), metavar='S',
                     help='generate candidates every S along each edge (polygon units)')
    src.add_argument('--candidates', metavar='FILE',
                     help='candidates as JSON {"candidates": [{"edge": i, "point": [x, y]}, '
                          '...]}')
    p.add_argument('--finger-radius', type=_number(0.0, False), default=0.0, metavar='R',
                   help='keep every contact at least R from both ends of its edge')
    p.add_argument('--keep-out', metavar='FILE',
                   help='keep-out polygons (as for grasp3 plan): no contact inside or on them')
    p.add_argument('--top', type=int_at_least(1), default=0, metavar='K',
                   help='also list the K best distinct candidate sets in "grasps"')
    p.add_argument('--max-grasps', type=int_at_least(1), default=DEFAULT_MAX_GRASPS, metavar='N',
                   help=f'list at most N sets with --top (default {DEFAULT_MAX_GRASPS})')
    p.add_argument('--max-candidates', type=int_at_least(1), default=FINGER_MAX_CANDIDATES,
                   metavar='N', help=f'refuse more candidates (default {FINGER_MAX_CANDIDATES})')
    p.add_argument('--max-evaluations', type=int_at_least(1), default=FINGER_MAX_EVALUATIONS,
                   metavar='N', help='work bound of the exact search; past it the answer is '
                                     f'uncertified (default {FINGER_MAX_EVALUATIONS})')
    p.add_argument('--max-vertices', type=int_at_least(3), default=DEFAULT_MAX_VERTICES,
                   metavar='N',
                   help=f'reject polygons with more vertices (default {DEFAULT_MAX_VERTICES})')
    p.add_argument('--json', action='store_true', help='print the plan as one JSON object')
    p.add_argument('--plot', metavar='OUT',
                   help='draw the part, the candidates and the chosen contacts into OUT.png '
                        'or OUT.svg')
    add_anytime_arguments(p)
    p.set_defaults(handler=run_fingers)
    return p


def _read(path: str, kind: str) -> str:
    with file_errors(path, kind), open(path, encoding='utf-8') as fh:
        return fh.read()


def read_candidates(path: str) -> list[Any]:
    """
    Read a candidates file: JSON ``{"candidates": [...]}`` or the bare list.

    Raises
    ------
    InputFormatError
        Unreadable, not JSON, or without a list of candidates; the entries themselves are
        checked by the planner (InvalidCandidateError).

    """
    text = _read(path, 'candidates file')
    try:
        data = json.loads(text)
    except ValueError as exc:
        raise InputFormatError(f'{path}: not JSON ({exc})') from None
    if isinstance(data, dict):
        data = data.get('candidates')
    if not isinstance(data, list):
        raise InputFormatError(f'{path}: expected {{"candidates": [{{"edge": i, '
                               f'"point": [x, y]}}, ...]}}')
    return data


def _labelled(label: str, call):
    try:
        return call()
    except Grasp3Error as exc:
        raise type(exc)(f'{label}: {exc}') from None


def run_fingers(args: argparse.Namespace) -> int:
    """Run ``grasp3 fingers``; bad input raises a Grasp3Error (main prints it as one line)."""
    if args.plot is not None:
        from .plot import check_plot_path
        check_plot_path(args.plot)
    vertices = _labelled(args.file, lambda: parse_polygon_text(_read(args.file,
                                                                     'polygon file')))
    polygon = _labelled(args.file, lambda: validate_polygon(vertices,
                                                            max_vertices=args.max_vertices))
    keep_out = [] if args.keep_out is None else _labelled(
        args.keep_out, lambda: parse_polygons_text(_read(args.keep_out, 'keep-out file')))
    candidates = None if args.candidates is None else read_candidates(args.candidates)
    options = FingerOptions(
        m=args.m, spacing=args.spacing, candidates=candidates,
        finger_radius=args.finger_radius, keep_out=keep_out, top=args.top,
        max_grasps=args.max_grasps, max_vertices=args.max_vertices,
        max_candidates=args.max_candidates, max_evaluations=args.max_evaluations,
        time_limit=args.time_limit)
    plan = _labelled(args.candidates or args.file,
                     lambda: run_planner(plan_fingers, polygon, options, args.jobs))
    if args.plot is not None:
        plot_fingers(plan, polygon.vertices, args.plot)
    emit(args.json, lambda: {**plan.to_dict(), 'time_s': seconds(plan.stats.get('time_s', 0.0))},
         lambda: format_fingers(plan, args.file), args.plot)
    return 0


def format_fingers(plan: FingerPlan, label: str) -> str:
    """Return the human-readable summary of an m-finger plan."""
    m = plan.options.m
    head = (f'{label}: {m} fingers, {plan.n_candidates} candidates, '
            f'{plan.stats.get("evaluations", 0)} evaluations, '
            + ('certified' if plan.certified else
               f'NOT certified ({"time limit" if plan.stats.get("timed_out") else "work bound"}'
               f' hit: the best so far, gap {plan.gap:.3g})'))
    if plan.best is None:
        return head + f'\nno form closure: every {m} candidates have epsilon <= 0'
    g = plan.best
    lines = [head, f'epsilon {g.epsilon:.6g} (form closure)']
    for c, e, p, f in zip(g.candidates, g.edges, g.contacts, g.forces):
        lines.append(f'  candidate {c:4d}  edge {e:3d}  at ({p[0]:.6g}, {p[1]:.6g})  '
                     f'force {f:.4g}')
    for i, h in enumerate(plan.grasps[1:], 2):
        lines.append(f'#{i}: epsilon {h.epsilon:.6g}, candidates {list(h.candidates)}')
    if plan.truncated:
        lines.append('(listing truncated at --max-grasps)')
    return '\n'.join(lines)


def plot_fingers(plan: FingerPlan, vertices: Any, path: str) -> None:
    """
    Draw the part, every candidate, the chosen contacts and their push directions.

    Raises
    ------
    PlotError
        Unknown extension, missing directory, or the file cannot be written.

    """
    from .plot import check_plot_path, save_figure
    fmt = check_plot_path(path)
    from matplotlib.figure import Figure  # lazy: only --plot pays for matplotlib
    import numpy as np

    V = np.asarray(vertices, dtype=float)
    fig = Figure(figsize=(6.4, 6.0), layout='constrained')
    ax = fig.subplots()
    ring = np.vstack((V, V[:1]))
    ax.fill(ring[:, 0], ring[:, 1], color='#dddddd', zorder=0)
    ax.plot(ring[:, 0], ring[:, 1], color='#333333', lw=1.2)
    if plan.candidate_points is not None and len(plan.candidate_points):
        C = plan.candidate_points
        ax.plot(C[:, 0], C[:, 1], '.', color='#7f7f7f', ms=3, label='candidates')
    size = float(np.ptp(V, axis=0).max())
    if plan.best is not None:
        g = plan.best
        ax.plot(g.contacts[:, 0], g.contacts[:, 1], 'o', color='#d62728', ms=7,
                label='contacts')
        ax.quiver(g.contacts[:, 0] - 0.12 * size * g.normals[:, 0],
                  g.contacts[:, 1] - 0.12 * size * g.normals[:, 1],
                  g.normals[:, 0], g.normals[:, 1], angles='xy', scale_units='xy',
                  scale=1 / (0.12 * size), color='#d62728', width=0.006)
        title = f'{plan.options.m} fingers: epsilon = {g.epsilon:.4f}'
    else:
        title = f'{plan.options.m} fingers: no form closure from these candidates'
    ax.set_title(title + ('' if plan.certified else ' (not certified)'))
    ax.set_aspect('equal')
    ax.legend(loc='best', fontsize=8)
    save_figure(fig, path, fmt)
