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

``grasp3 plan`` is here; ``batch``, ``fingers``, ``fixture``, ``catalogue build`` and
``locate`` are modules of their own, imported only when they run. The synopses are in the
README and on each subcommand's page (docs/core.md for ``plan``), where a test holds them to
``--help``. Exit status: 0 when a plan was made (also ``feasible: false``), 2 for bad input,
usage or a bug of ours, with exactly one line ``grasp3: error: ...`` on standard error and no
traceback, 130 on Ctrl-C; never 1 (docs/core.md, "Errors and exit status").
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from typing import Any, NoReturn, Sequence, TYPE_CHECKING

from grasp3_core._version import __version__
from grasp3_core.errors import Grasp3Error, InputFormatError
from grasp3_core.grippers import (check_gripper_options, DEFAULT_GRIPPER_MU, GripperOptions,
                                  HANDS)
from grasp3_core.plan import ALGORITHMS, DEFAULT_ALGORITHM, DEFAULT_MAX_GRASPS, plan, PlanOptions
from grasp3_core.polygon import DEFAULT_MAX_VERTICES, validate_polygon
from grasp3_core.polygon.default_part import DEFAULT_PART
from grasp3_core.polygon.parsing import parse_polygon_text, parse_polygons_text
from grasp3_core.result import GraspResult

from .anytime import add_anytime_arguments, run_planner
from .argtypes import int_at_least, nonnegative, number, point, positive
from .files import file_errors
from .formats import add_input_arguments, handles, read_part
from .report import duration, emit, number as _g, seconds, with_source

if TYPE_CHECKING:
    from grasp3_core.grippers import GripperPlan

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


def _build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """
    Build the ``grasp3`` parser; of the other modules' subcommands only ``command`` in full.

    The other subcommands are registered by name and summary only, so that their modules
    (and the planners they import) load only when they run.
    """
    parser = _Parser(
        prog=PROG,
        description='Exact optimal three-finger frictionless grasps of simple polygons.')
    parser.add_argument('--version', action='version', version=f'{PROG} {__version__}')
    sub = parser.add_subparsers(dest='command', metavar='COMMAND', parser_class=_Parser)
    _add_plan_parser(sub)
    _add_other_parsers(sub, command)
    return parser


def _add_plan_parser(sub: Any) -> None:
    """Add ``grasp3 plan``: the file, the solver, the outputs, the variants, the inputs."""
    plan = sub.add_parser(
        'plan', help='plan the optimal grasp of a polygon',
        description='Plan the optimal three-finger grasp of a simple polygon (with --gripper: '
                    'the optimal parallel-jaw or centric three-jaw gripper grasp).',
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
    _add_variant_arguments(plan)
    _add_gripper_arguments(plan)
    add_anytime_arguments(plan)
    add_input_arguments(plan)


def _add_variant_arguments(plan: argparse.ArgumentParser) -> None:
    """Add the three-finger variants of ``grasp3 plan`` (paper, sections III and VI)."""
    v = plan.add_argument_group('variants (paper, sections III and VI)')
    v.add_argument('--keep-out', metavar='FILE',
                   help='keep-out polygons (JSON {"keep_out": [[[x, y], ...], ...]}, a JSON '
                        'list of polygons, GeoJSON, or one polygon): boundary inside or on '
                        'them is not touched')
    v.add_argument('--finger-radius', type=nonnegative, default=0.0, metavar='R',
                   help='keep every contact at least R from both ends of its edge')
    v.add_argument('--center', type=point, metavar='X,Y',
                   help='fixed concurrency point: the best grasp whose normals meet there '
                        '(write --center=X,Y when X is negative)')
    v.add_argument('--all', action='store_true',
                   help='also list every optimal grasp in "grasps"')
    v.add_argument('--eps', type=nonnegative, default=0.0, metavar='E',
                   help='with --all: list every grasp with rho_con >= rho* - E')
    v.add_argument('--max-grasps', type=_positive_int, default=DEFAULT_MAX_GRASPS, metavar='N',
                   help='list at most N grasps with --all/--top; a longer listing is cut '
                        f'("truncated": true) (default {DEFAULT_MAX_GRASPS})')
    v.add_argument('--top', type=_positive_int, default=0, metavar='K',
                   help='also list the K best distinct edge triples in "grasps"')
    v.add_argument('--mu', type=number, metavar='MU',
                   help='friction coefficient (> 0): report the closure quality with '
                        "friction; with --gripper: the fingertips' friction "
                        f'(default {DEFAULT_GRIPPER_MU:g})')
    v.add_argument('--torque-length', type=positive, default=1.0, metavar='L',
                   help='with --mu: torques are divided by L (default 1, polygon units)')


def _add_other_parsers(sub: Any, command: str | None) -> None:
    """Add the other modules' subcommands: ``command`` in full, the rest by name only."""
    for name, summary in _SUBCOMMANDS.items():
        if name != command:      # listed in --help and accepted as a choice, never parsed
            sub.add_parser(name, help=summary)
        elif name == 'batch':
            from .batch import add_batch_parser
            add_batch_parser(sub, _batch_options, summary)
        elif name == 'fingers':
            from .fingers import add_fingers_parser
            add_fingers_parser(sub, summary)
        elif name in ('catalogue', 'locate'):
            from . import catalogue
            getattr(catalogue, f'add_{name}_parser')(sub, summary)
        else:
            from .fixture import add_fixture_parser
            add_fixture_parser(sub, summary)


#: The subcommands of their own modules and their one-line summaries (``grasp3 --help``).
#: Only the module of the command being run is imported (:func:`_build_parser`): each pulls
#: in its own planner, which ``grasp3 plan`` does not need.
_SUBCOMMANDS = {
    'batch': 'plan many parts (files or directories), bounded',
    'fingers': 'plan the optimal m-finger form-closure grasp on preselected points',
    'fixture': 'plan modular fixtures (pins and a clamp) on a lattice plate',
    'catalogue': 'build a catalogue of known parts: every model planned once, for every hand',
    'locate': 'recognise a known part and its pose; its stored grasps, moved and checked',
}


def _command_of(argv: Sequence[str]) -> str | None:
    """
    Return the subcommand named in ``argv``: its first word not starting with ``-``.

    The top-level options (``--help``, ``--version``) take no value, so that word is the
    command argparse will select; None when there is none.
    """
    return next((word for word in argv if not word.startswith('-')), None)


def _batch_options(parser: argparse.ArgumentParser) -> None:
    """Add the options that ``grasp3 batch`` shares with ``grasp3 plan``."""
    parser.add_argument('--algorithm', choices=ALGORITHMS, default=DEFAULT_ALGORITHM,
                        help=f'exact solver to use (default: {DEFAULT_ALGORITHM})')
    parser.add_argument('--max-vertices', type=_vertex_limit, default=DEFAULT_MAX_VERTICES,
                        metavar='N', help='reject polygons with more than N vertices')
    _add_gripper_arguments(parser)
    parser.add_argument('--mu', type=number, metavar='MU',
                        help=f"with --gripper: the fingertips' friction (default "
                             f'{DEFAULT_GRIPPER_MU:g})')
    parser.add_argument('--finger-radius', type=number, metavar='R',
                        help='with --gripper: the fingertip radius (default 0)')
    add_input_arguments(parser)


#: Gripper-only options: (dest, flag, the hand they belong to).
_GRIPPER_ONLY = (('min_opening', '--min-opening', 'parallel'),
                 ('max_opening', '--max-opening', 'parallel'),
                 ('min_radius', '--min-radius', 'three-jaw'),
                 ('max_radius', '--max-radius', 'three-jaw'))
#: Three-finger options of ``grasp3 plan`` a gripper refuses: (dest, flag, their default).
_THREE_FINGER_ONLY = (('algorithm', '--algorithm', DEFAULT_ALGORITHM),
                      ('keep_out', '--keep-out', None), ('center', '--center', None),
                      ('all', '--all', False), ('eps', '--eps', 0.0),
                      ('torque_length', '--torque-length', 1.0))


def _add_gripper_arguments(parser: argparse.ArgumentParser) -> None:
    """
    Add ``--gripper`` and the gripper-only options (lengths in polygon units).

    Their values are only parsed as finite numbers here: ranges and order are checked by
    :func:`~grasp3_core.grippers.check_gripper_options`, whose message the CLI prints.
    """
    d = GripperOptions()
    g = parser.add_argument_group('grippers (paper VI.E; docs/grippers.md)')
    g.add_argument('--gripper', choices=HANDS,
                   help='plan this gripper instead of three point fingers: a parallel-jaw or '
                        'a centric three-jaw gripper (uses --mu, --finger-radius, --top, '
                        '--max-grasps)')
    g.add_argument('--min-opening', type=number, metavar='W',
                   help=f'parallel: the contacts are at least W apart (default {d.min_opening:g})')
    g.add_argument('--max-opening', type=number, metavar='W',
                   help='parallel: the jaws open W wide and the contacts are at most W apart '
                        f'(default {d.max_opening:g})')
    g.add_argument('--min-radius', type=number, metavar='R',
                   help='three-jaw: the tips close to radius at least R '
                        f'(default {d.min_radius:g})')
    g.add_argument('--max-radius', type=number, metavar='R',
                   help='three-jaw: the tips open to radius R and close at most there '
                        f'(default {d.max_radius:g})')


_vertex_limit = int_at_least(3)
_positive_int = int_at_least(1)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (never raises for bad input)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        if argv and argv[0] == 'demo':
            raise _UsageError(_DEMO_MOVED)
        try:
            args = _build_parser(_command_of(argv)).parse_args(argv)
        except SystemExit as exc:  # --help and --version: main returns, never exits
            return EXIT_OK if exc.code is None else int(exc.code)
        if args.command is None:
            raise _UsageError('a command is required: plan, batch, fingers, fixture, '
                              'catalogue or locate (see grasp3 --help)')
        if getattr(args, 'handler', None) is not None:   # subcommands of their own modules
            return args.handler(args)
        if args.command == 'batch':
            from .batch import run_batch
            return run_batch(args, _batch_gripper(args))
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


def _read_polygon(args: argparse.Namespace):
    """Return ``(part, label, polygon)`` of FILE, '-' or the default part (any format)."""
    part = read_part(args.file, args, max_vertices=args.max_vertices) \
        if handles(args.file) else None
    label, vertices = (part.label, part.vertices) if part else _read_input(args.file)
    for note in part.notes if part else ():
        print(f'{PROG}: note: {note}', file=sys.stderr)
    try:
        polygon = validate_polygon(vertices, max_vertices=args.max_vertices)
    except Grasp3Error as exc:
        raise type(exc)(f'{label}: {exc}') from None
    return part, label, polygon


def _plan(args: argparse.Namespace) -> int:
    if args.gripper is not None:
        return _plan_gripper(args)
    _refuse_gripper_only(args)
    if args.time_limit is not None or args.jobs != 1:
        flag = '--time-limit' if args.time_limit is not None else '--jobs'
        raise _UsageError(f'{flag} goes with --gripper (and grasp3 fingers, grasp3 fixture): '
                          'the three-finger plan is not anytime')
    if args.mu is not None and args.mu <= 0:
        raise _UsageError(f'argument --mu: must be > 0, got {args.mu:g}')
    if args.plot is not None:
        from .plot import check_plot_path
        check_plot_path(args.plot)
    part, label, polygon = _read_polygon(args)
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
    if part is not None:        # a drawing's curves: the grasp placed on the true curves
        result_plan, notes = part.hold(result_plan)
        for note in notes:
            print(f'{PROG}: note: {note}', file=sys.stderr)
    elapsed = time.perf_counter() - start
    result = result_plan.best
    if args.plot is not None:
        from .plot import plot_grasp
        plot_grasp(result, args.plot)
    emit(args.json,
         lambda: with_source({**result_plan.to_dict(), 'time_s': seconds(elapsed)}, part),
         lambda: '\n'.join(t for t in (format_summary(result, label, elapsed),
                                       _format_extras(result_plan)) if t), args.plot)
    return EXIT_OK


def _refuse_gripper_only(args: argparse.Namespace) -> None:
    """Refuse a gripper-only option given without ``--gripper``."""
    for dest, flag, hand in _GRIPPER_ONLY:
        if getattr(args, dest, None) is not None:
            raise _UsageError(f'{flag} goes with --gripper {hand}')


def _gripper_options(args: argparse.Namespace) -> GripperOptions:
    """
    Return the checked :class:`GripperOptions` of ``--gripper`` and its options.

    Refuses (``_UsageError``) a three-finger option away from its default and an option of
    the other hand; bad values raise the core's :class:`Grasp3Error` (its one-line message).
    """
    hand = args.gripper
    for dest, flag, default in _THREE_FINGER_ONLY:
        if hasattr(args, dest) and getattr(args, dest) != default:
            raise _UsageError(f'{flag} is a three-finger option: it does not apply to '
                              f'--gripper {hand}')
    for dest, flag, owner in _GRIPPER_ONLY:
        if getattr(args, dest, None) is not None and owner != hand:
            raise _UsageError(f'{flag} goes with --gripper {owner}, not --gripper {hand}')
    ranges = {dest: getattr(args, dest) for dest, _, _ in _GRIPPER_ONLY
              if getattr(args, dest, None) is not None}
    options = GripperOptions(
        hand=hand, mu=DEFAULT_GRIPPER_MU if args.mu is None else args.mu,
        finger_radius=args.finger_radius, top=getattr(args, 'top', 0),
        max_grasps=getattr(args, 'max_grasps', DEFAULT_MAX_GRASPS),
        max_vertices=args.max_vertices, time_limit=getattr(args, 'time_limit', None),
        **ranges)
    check_gripper_options(options)
    return options


def _batch_gripper(args: argparse.Namespace) -> GripperOptions | None:
    """Return the checked gripper of ``grasp3 batch --gripper``, None without it."""
    if args.gripper is None:
        _refuse_gripper_only(args)
        for dest, flag in (('mu', '--mu'), ('finger_radius', '--finger-radius')):
            if getattr(args, dest) is not None:
                raise _UsageError(f'{flag} goes with --gripper in grasp3 batch')
        return None
    if args.finger_radius is None:
        args.finger_radius = GripperOptions().finger_radius
    return _gripper_options(args)


def _plan_gripper(args: argparse.Namespace) -> int:
    """Run ``grasp3 plan --gripper HAND``: the same inputs and outputs as three fingers."""
    options = _gripper_options(args)
    if args.plot is not None:
        from .plot import check_plot_path
        check_plot_path(args.plot)
    part, label, polygon = _read_polygon(args)
    start = time.perf_counter()
    from grasp3_core.grippers import plan_gripper   # the planner: only for --gripper
    result = run_planner(plan_gripper, polygon, options, args.jobs)
    elapsed = time.perf_counter() - start
    if args.plot is not None:
        from .plot_gripper import plot_gripper
        plot_gripper(result, polygon.vertices, args.plot)
    emit(args.json, lambda: with_source({**result.to_dict(), 'time_s': seconds(elapsed)}, part),
         lambda: format_gripper_summary(result, label, elapsed), args.plot)
    return EXIT_OK


def format_gripper_summary(p: GripperPlan, label: str, elapsed: float) -> str:
    """Format the human-readable report of ``grasp3 plan --gripper`` (without --json)."""
    from .plot_gripper import HAND_NAMES    # lazy: plot_gripper imports the plotting helpers
    o = p.options
    name = HAND_NAMES[o.hand]
    lines = [f'{label}: {p.n_vertices} vertices, {name} gripper, mu {_g(o.mu)}, '
             f'planned in {duration(elapsed)}']
    stop = 'time limit' if p.stats.get('timed_out') else 'work bound'
    certified = ('certified true (epsilon within 1e-9 of the optimum)' if p.certified else
                 f'certified false ({stop} hit: the best found so far; a better grasp may '
                 f'exist, by at most {_g(p.gap)} in epsilon)')
    g = p.best
    if g is None:
        lines.append(f'no {name} grasp: no contacts meet every rule (friction cones, '
                     f'{"opening" if o.hand == "parallel" else "radius"} range, edge '
                     'interiors, clear approach)')
        lines.append(f'feasible false, epsilon 0, {certified}')
        return '\n'.join(lines)
    lines.append(f'{name} grasp on edges {", ".join(map(str, g.edges))}')
    lines.append(f'  epsilon   {_g(g.epsilon)}   (dimensionless; > 0: force closure)')
    if o.hand == 'parallel':
        lines.append(f'  opening   {_g(g.opening)}   (distance of the contacts; the jaws open '
                     f'{_g(o.max_opening)})')
    else:
        lines.append(f'  opening   {_g(g.opening)}   (radius of the tips; they open to '
                     f'{_g(o.max_radius)})')
    x, y = g.position
    lines.append(f'  pose      position ({_g(x)}, {_g(y)}), yaw {_g(g.yaw)} rad '
                 f'({math.degrees(g.yaw):.4g} deg)')
    lines.append(f'  {certified}')
    if g.theta_arc is not None:
        lo, hi = g.theta_arc
        rho = 'none' if g.rho_con is None else _g(g.rho_con)
        lines.append(f'  yaw arc   [{_g(lo)}, {_g(hi)}] rad, centre shift '
                     f'{_g(g.center_shift or 0.0)}, rho_con {rho}')
    lines.append('  jaw  edge  contact (x, y)            closing direction      margin [rad]')
    for k, (e, c, d, m) in enumerate(zip(g.edges, g.contacts, g.closing, g.margins)):
        contact = f'({_g(c[0])}, {_g(c[1])})'
        closing = f'({_g(d[0])}, {_g(d[1])})'
        lines.append(f'  {k + 1:<3}  {e:<4}  {contact:<24}  {closing:<21}  {_g(m)}')
    if o.top:
        cut = ' (cut at --max-grasps)' if p.truncated else ''
        lines.append(f'{len(p.grasps)} listed grasp(s), best first{cut}:')
        for k, h in enumerate(p.grasps):
            lines.append(f'  {k + 1:<3} edges {", ".join(map(str, h.edges)):<14} '
                         f'epsilon {_g(h.epsilon):<10} opening {_g(h.opening):<10} '
                         f'robustness {_g(h.robustness)}')
    return '\n'.join(lines)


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


def format_summary(result: GraspResult, label: str, elapsed: float) -> str:
    """Format the human-readable report of ``grasp3 plan`` (without --json)."""
    lines = [f'{label}: {result.n_vertices} vertices, algorithm {result.algorithm}, '
             f'solved in {duration(elapsed)}']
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
