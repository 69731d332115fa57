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
The ``grasp3`` command line: reads files, prints JSON and text, draws plots.

::

    grasp3 plan [FILE] [--algorithm sweep|brute|walk] [--json] [--plot OUT.png|OUT.svg]
                [--max-vertices N] [--keep-out FILE] [--finger-radius R]
                [--center=X,Y] [--all] [--eps E] [--top K] [--max-grasps N]
                [--mu MU] [--torque-length L]
    grasp3 --version

``FILE`` holds a polygon as JSON, GeoJSON or WKT (see :mod:`grasp3_core.polygon.parsing`);
``-`` reads standard input; no ``FILE`` plans the embedded default part.

Exit status: 0 when a plan was made (also when the polygon has no force-closure
grasp: ``feasible`` is then false), 2 for bad input or usage, with exactly one
line ``grasp3: error: <what and where>`` on standard error and no traceback;
2 also for a bug of ours (one line ``grasp3: error: internal error: ...``), 130
on Ctrl-C. Never 1 (docs/core.md, "Exit status").
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from typing import NoReturn, Sequence

from grasp3_core._version import __version__
from grasp3_core.errors import Grasp3Error, InputFormatError
from grasp3_core.plan import ALGORITHMS, DEFAULT_ALGORITHM, DEFAULT_MAX_GRASPS, plan, PlanOptions
from grasp3_core.polygon import DEFAULT_MAX_VERTICES, validate_polygon
from grasp3_core.polygon.default_part import DEFAULT_PART
from grasp3_core.polygon.parsing import parse_polygon_text, parse_polygons_text
from grasp3_core.result import GraspResult

from .batch import add_batch_parser, run_batch
from .files import file_errors
from .fingers import add_fingers_parser
from .formats import add_input_arguments, handles, read_part

__all__ = ['main', 'EXIT_OK', 'EXIT_ERROR']

PROG = 'grasp3'
EXIT_OK = 0
EXIT_ERROR = 2

# `grasp3 demo` moved to the ROS side in 0.2.0 (the core and CLI never import ROS).
_DEMO_MOVED = ('the ROS demo is no longer part of the grasp3 command: run '
               '`ros2 run grasp3 grasp3_demo` '
               '(.venv/lib/grasp3/grasp3_demo after scripts/setup.sh)')


class _UsageError(Exception):
    """An argparse usage error, carried to :func:`main` to be printed as one line."""


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line ``grasp3: error: ...`` with exit status 2."""

    def error(self, message: str) -> NoReturn:
        raise _UsageError(message)


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog=PROG,
        description='Exact optimal three-finger frictionless grasps of simple polygons.')
    parser.add_argument('--version', action='version', version=f'{PROG} {__version__}')
    sub = parser.add_subparsers(dest='command', metavar='COMMAND', parser_class=_Parser)
    plan = sub.add_parser(
        'plan', help='plan the optimal grasp of a polygon',
        description='Plan the optimal three-finger grasp of a simple polygon.',
        epilog='Exit status: 0 when a plan was made (also feasible: false), '
               '2 for bad input.')
    plan.add_argument(
        'file', nargs='?', metavar='FILE',
        help='polygon as JSON {"vertices": [[x, y], ...]}, a JSON list of pairs, GeoJSON '
             'or WKT POLYGON; "-" reads standard input; default: the embedded default part')
    plan.add_argument('--algorithm', choices=ALGORITHMS, default=DEFAULT_ALGORITHM,
                      help=f'exact solver to use (default: {DEFAULT_ALGORITHM})')
    plan.add_argument('--json', action='store_true',
                      help='print the result as one JSON object')
    plan.add_argument('--plot', metavar='OUT', help='draw the grasp into OUT.png or OUT.svg')
    plan.add_argument('--max-vertices', type=_vertex_limit, default=DEFAULT_MAX_VERTICES,
                      metavar='N',
                      help=f'reject polygons with more than N vertices '
                           f'(default: {DEFAULT_MAX_VERTICES})')
    v = plan.add_argument_group('variants (paper, sections III and VI)')
    v.add_argument('--keep-out', metavar='FILE',
                   help='keep-out polygons (JSON {"keep_out": [[[x, y], ...], ...]}, a JSON '
                        'list of polygons, GeoJSON, or one polygon): boundary inside or on '
                        'them is not touched')
    v.add_argument('--finger-radius', type=_nonnegative, default=0.0, metavar='R',
                   help='keep every contact at least R from both ends of its edge')
    v.add_argument('--center', type=_point, metavar='X,Y',
                   help='fixed concurrency point: the best grasp whose normals meet there '
                        '(write --center=X,Y when X is negative)')
    v.add_argument('--all', action='store_true',
                   help='also list every optimal grasp in "grasps"')
    v.add_argument('--eps', type=_nonnegative, default=0.0, metavar='E',
                   help='with --all: list every grasp with rho_con >= rho* - E')
    v.add_argument('--max-grasps', type=_positive_int, default=DEFAULT_MAX_GRASPS, metavar='N',
                   help='list at most N grasps with --all/--top; a longer listing is cut '
                        f'("truncated": true) (default {DEFAULT_MAX_GRASPS})')
    v.add_argument('--top', type=_positive_int, default=0, metavar='K',
                   help='also list the K best distinct edge triples in "grasps"')
    v.add_argument('--mu', type=_positive, metavar='MU',
                   help='friction coefficient: report the closure quality with friction')
    v.add_argument('--torque-length', type=_positive, default=1.0, metavar='L',
                   help='with --mu: torques are divided by L (default 1, polygon units)')
    add_input_arguments(plan)
    add_batch_parser(sub, _batch_options)
    add_fingers_parser(sub)
    return parser


def _batch_options(parser: argparse.ArgumentParser) -> None:
    """Add the options that ``grasp3 batch`` shares with ``grasp3 plan``."""
    parser.add_argument('--algorithm', choices=ALGORITHMS, default=DEFAULT_ALGORITHM,
                        help=f'exact solver to use (default: {DEFAULT_ALGORITHM})')
    parser.add_argument('--max-vertices', type=_vertex_limit, default=DEFAULT_MAX_VERTICES,
                        metavar='N', help='reject polygons with more than N vertices')
    add_input_arguments(parser)


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not a number: {text!r}') from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f'not a finite number: {text!r}')
    return value


def _nonnegative(text: str) -> float:
    value = _number(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f'must be >= 0, got {text}')
    return value


def _positive(text: str) -> float:
    value = _number(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f'must be > 0, got {text}')
    return value


def _point(text: str) -> tuple[float, float]:
    parts = text.split(',')
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f'expected X,Y, got {text!r}')
    return _number(parts[0]), _number(parts[1])


def _int_at_least(minimum: int):
    """Make an argparse type: a whole number >= minimum."""
    def convert(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f'not an integer: {text!r}') from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f'must be at least {minimum}, got {value}')
        return value
    return convert


_vertex_limit = _int_at_least(3)
_positive_int = _int_at_least(1)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (never raises for bad input)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        if argv and argv[0] == 'demo':
            raise _UsageError(_DEMO_MOVED)
        try:
            args = _build_parser().parse_args(argv)
        except SystemExit as exc:  # --help and --version: main returns, never exits
            return EXIT_OK if exc.code is None else int(exc.code)
        if args.command is None:
            raise _UsageError('a command is required: plan or batch (see grasp3 --help)')
        if args.command == 'batch':
            return run_batch(args)
        if getattr(args, 'run', None) is not None:     # subcommands of their own modules
            return int(args.run(args))
        return _plan(args)
    except _UsageError as exc:
        return _fail(str(exc))
    except Grasp3Error as exc:
        return _fail(str(exc))
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        # the reader went away (grasp3 plan | head): not an error of ours
        _silence_stdout()
        return EXIT_OK
    except Exception as exc:   # noqa: BLE001 -- the last resort: a bug, never a traceback
        return _fail(f'internal error: {type(exc).__name__}: {_clip(str(exc))}')


def _clip(text: str, limit: int = 300) -> str:
    """Cut a message to ``limit`` characters (an internal error may quote a huge value)."""
    return text if len(text) <= limit else text[:limit - 3] + '...'


def _fail(message: str) -> int:
    line = ' '.join(message.split())  # exactly one line, whatever the message holds
    print(f'{PROG}: error: {line}', file=sys.stderr)
    return EXIT_ERROR


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _read_input(path: str | None):
    """Return ``(label, vertices)`` for FILE, '-' or the default part."""
    if path is None:
        return 'default part', DEFAULT_PART
    label, text = _read_text(path)
    try:
        return label, parse_polygon_text(text)
    except Grasp3Error as exc:      # InputFormatError, or CoordinateRangeError for 1e400
        raise type(exc)(f'{label}: {exc}') from None


def _read_text(path: str) -> tuple[str, str]:
    """``(label, text)`` of a file, or of standard input for '-'."""
    if path == '-':
        label = '<stdin>'
        try:
            text = sys.stdin.read()
        except UnicodeDecodeError as exc:
            raise InputFormatError(f'{label}: not UTF-8 text (byte {exc.start})') from None
    else:
        label = path
        with file_errors(path, 'polygon file'), open(path, encoding='utf-8') as fh:
            text = fh.read()
    return label, text


def _read_keep_out(path: str | None) -> list:
    if path is None:
        return []
    label, text = _read_text(path)
    try:
        return parse_polygons_text(text)
    except Grasp3Error as exc:
        raise type(exc)(f'{label}: {exc}') from None


def _plan(args: argparse.Namespace) -> int:
    if args.plot is not None:
        from .plot import check_plot_path
        check_plot_path(args.plot)
    part = read_part(args.file, args, max_vertices=args.max_vertices) \
        if handles(args.file) else None
    label, vertices = (part.label, part.vertices) if part else _read_input(args.file)
    for note in part.notes if part else ():
        print(f'{PROG}: note: {note}', file=sys.stderr)
    try:
        polygon = validate_polygon(vertices, max_vertices=args.max_vertices)
    except Grasp3Error as exc:
        raise type(exc)(f'{label}: {exc}') from None
    if (args.eps or 0) > 0 and not args.all:
        raise _UsageError('--eps goes with --all')
    options = PlanOptions(
        algorithm=args.algorithm, max_vertices=args.max_vertices,
        keep_out=_read_keep_out(args.keep_out), finger_radius=args.finger_radius,
        center=args.center, all_optimal=args.all, eps=args.eps, top=args.top,
        max_grasps=args.max_grasps, mu=args.mu,
        torque_length=args.torque_length)
    start = time.perf_counter()
    result_plan = plan(polygon, options)
    elapsed = time.perf_counter() - start
    result = result_plan.best
    if args.plot is not None:
        from .plot import plot_grasp
        plot_grasp(result, args.plot)
    if args.json:
        out = result_plan.to_dict()
        out['time_s'] = elapsed
        if part is not None:
            out['source'] = part.info()
        print(json.dumps(out))
    else:
        print(format_summary(result, label, elapsed))
        extras = _format_extras(result_plan)
        if extras:
            print(extras)
    if args.plot is not None and not args.json:
        print(f'plot written to {args.plot}')
    sys.stdout.flush()
    return EXIT_OK


def _format_extras(p) -> str:
    """Friction report and listed grasps for the human-readable summary."""
    lines = []
    if p.options.mu is not None and p.friction and p.friction[0] is not None:
        f = p.friction[0]
        lines.append(f'  friction mu {_g(f.mu)}: closure quality {_g(f.quality)} '
                     f'(guaranteed bound {_g(f.lower_bound)}, paper bound {_g(f.paper_bound)}, '
                     f'torque length {_g(f.torque_length)})')
    if p.listed:
        lines.append(f'{len(p.grasps)} listed grasp(s), best first:')
        for k, g in enumerate(p.grasps):
            lines.append(f'  {k + 1:<3} edges {", ".join(map(str, g.edges)):<14} '
                         f'rho_con {_g(g.rho_con):<10} tolerance {_g(g.tolerance)}')
    return '\n'.join(lines)


def _g(x: float) -> str:
    return f'{float(x) + 0.0:.6g}'  # + 0.0 turns -0 into 0


def format_summary(result: GraspResult, label: str, elapsed: float) -> str:
    """Format the human-readable report of ``grasp3 plan`` (without --json)."""
    lines = [f'{label}: {result.n_vertices} vertices, algorithm {result.algorithm}, '
             f'solved in {elapsed * 1e3:.3g} ms']
    if not result.feasible:
        lines.append('no force-closure three-finger grasp: no three edges with '
                     'positively spanning inner normals have intersecting open slabs')
        lines.append('feasible false, rho_con 0, rho_max 0')
        return '\n'.join(lines)
    a, b, c = result.edges
    lines.append(f'force-closure grasp on edges {a}, {b}, {c}')
    lines.append(f'  rho_con   {_g(result.rho_con)}   (sum of finger forces <= 1)')
    lines.append(f'  rho_max   {_g(result.rho_max)}   (each finger force <= 1)')
    lines.append(f'  alpha_max {_g(result.alpha_max)} rad '
                 f'({math.degrees(result.alpha_max):.4g} deg)')
    assert result.center is not None   # a feasible result has a centre
    cx, cy = result.center
    lines.append(f'  centre    ({_g(cx)}, {_g(cy)}), tolerance {_g(result.tolerance)}')
    lines.append('  finger  edge  contact (x, y)            inward normal         force')
    for k, (e, p, nrm, f) in enumerate(zip(result.edges, result.contacts, result.normals,
                                           result.forces)):
        contact = f'({_g(p[0])}, {_g(p[1])})'
        normal = f'({_g(nrm[0])}, {_g(nrm[1])})'
        lines.append(f'  {k + 1:<6}  {e:<4}  {contact:<24}  {normal:<20}  {f:.4f}')
    return '\n'.join(lines)
