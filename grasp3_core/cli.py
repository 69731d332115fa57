"""The ``grasp3`` command line: the only module of grasp3_core that does I/O.

::

    grasp3 plan [FILE] [--algorithm sweep|brute] [--json] [--plot OUT.png|OUT.svg]
                [--max-vertices N]
    grasp3 demo [ARGS...]       the ROS 2 demo (needs rclpy and the built interfaces)
    grasp3 --version

``FILE`` holds a polygon as JSON, GeoJSON or WKT (see :mod:`grasp3_core.parsing`);
``-`` reads standard input; no ``FILE`` plans the embedded default part.

Exit status: 0 when a plan was made (also when the polygon has no force-closure
grasp: ``feasible`` is then false), 2 for bad input or usage, with exactly one
line ``grasp3: error: <what and where>`` on standard error and no traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from typing import NoReturn, Sequence

from ._version import __version__
from .default_part import DEFAULT_PART
from .errors import Grasp3Error, InputFormatError
from .parsing import parse_polygon_text
from .polygon import DEFAULT_MAX_VERTICES, validate_polygon
from .result import GraspResult
from .solve import ALGORITHMS, DEFAULT_ALGORITHM, solve

__all__ = ['main', 'EXIT_OK', 'EXIT_ERROR']

PROG = 'grasp3'
EXIT_OK = 0
EXIT_ERROR = 2

_DEMO_MISSING = ('the ROS demo needs rclpy and the built grasp3 interfaces '
                 '(run scripts/setup.sh)')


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
    sub.add_parser('demo', add_help=False,
                   help='run the ROS 2 demo (node and client); arguments go to the demo')
    return parser


def _vertex_limit(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not an integer: {text!r}') from None
    if value < 3:
        raise argparse.ArgumentTypeError(f'must be at least 3, got {value}')
    return value


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (never raises for bad input)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        if argv and argv[0] == 'demo':
            return _demo(argv[1:])
        try:
            args = _build_parser().parse_args(argv)
        except SystemExit as exc:  # --help and --version: main returns, never exits
            return EXIT_OK if exc.code is None else int(exc.code)
        if args.command is None:
            raise _UsageError('a command is required: plan or demo (see grasp3 --help)')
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


def _demo(rest: list[str]) -> int:
    try:
        from grasp3_ros.demo import main as demo_main
    except ImportError:
        return _fail(_DEMO_MISSING)
    status = demo_main(rest)
    return EXIT_OK if status is None else int(status)


def _read_input(path: str | None):
    """Return ``(label, vertices)`` for FILE, '-' or the default part."""
    if path is None:
        return 'default part', DEFAULT_PART
    if path == '-':
        label = '<stdin>'
        try:
            text = sys.stdin.read()
        except UnicodeDecodeError as exc:
            raise InputFormatError(f'{label}: not UTF-8 text (byte {exc.start})') from None
    else:
        label = path
        try:
            with open(path, encoding='utf-8') as fh:
                text = fh.read()
        except FileNotFoundError:
            raise InputFormatError(f'{path}: no such file') from None
        except IsADirectoryError:
            raise InputFormatError(f'{path}: is a directory, not a polygon file') from None
        except PermissionError:
            raise InputFormatError(f'{path}: permission denied') from None
        except UnicodeDecodeError as exc:
            raise InputFormatError(f'{path}: not UTF-8 text (byte {exc.start})') from None
        except OSError as exc:
            raise InputFormatError(f'{path}: cannot read ({exc.strerror or exc})') from None
    try:
        return label, parse_polygon_text(text)
    except InputFormatError as exc:
        raise InputFormatError(f'{label}: {exc}') from None


def _plan(args: argparse.Namespace) -> int:
    if args.plot is not None:
        from .plot import check_plot_path
        check_plot_path(args.plot)
    label, vertices = _read_input(args.file)
    try:
        polygon = validate_polygon(vertices, max_vertices=args.max_vertices)
    except Grasp3Error as exc:
        raise type(exc)(f'{label}: {exc}') from None
    start = time.perf_counter()
    result = solve(polygon, algorithm=args.algorithm)
    elapsed = time.perf_counter() - start
    if args.plot is not None:
        from .plot import plot_grasp
        plot_grasp(result, args.plot)
    if args.json:
        out = result.to_dict()
        out['time_s'] = elapsed
        print(json.dumps(out))
    else:
        print(format_summary(result, label, elapsed))
    if args.plot is not None and not args.json:
        print(f'plot written to {args.plot}')
    sys.stdout.flush()
    return EXIT_OK


def _g(x: float) -> str:
    return f'{float(x) + 0.0:.6g}'  # + 0.0 turns -0 into 0


def format_summary(result: GraspResult, label: str, elapsed: float) -> str:
    """The human-readable report of ``grasp3 plan`` (without --json)."""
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
    cx, cy = result.center
    lines.append(f'  centre    ({_g(cx)}, {_g(cy)}), tolerance {_g(result.tolerance)}')
    lines.append('  finger  edge  contact (x, y)            inward normal         force')
    for k, (e, p, nrm, f) in enumerate(zip(result.edges, result.contacts, result.normals,
                                           result.forces)):
        contact = f'({_g(p[0])}, {_g(p[1])})'
        normal = f'({_g(nrm[0])}, {_g(nrm[1])})'
        lines.append(f'  {k + 1:<6}  {e:<4}  {contact:<24}  {normal:<20}  {f:.4f}')
    return '\n'.join(lines)
