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
``grasp3 catalogue build`` and ``grasp3 locate``: known parts, planned once, located by shape.

Models and observations are files of any format ``grasp3 plan`` reads.  Each model is read,
checked and planned for every hand in a bounded worker (the machinery of ``grasp3 batch``).
The catalogue is one JSON file (docs/catalogue.md, "File format"), written atomically. The
synopses and options: docs/catalogue.md, "Commands".
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from typing import Any, Mapping

from grasp3_core.catalogue import build_model, Catalogue, HAND_NAMES, Location, Model
from grasp3_core.catalogue.budget import MAX_NOISE_RELATIVE, MIN_COVERAGE, MIN_INLIERS
from grasp3_core.errors import CatalogueError, Grasp3Error, InputFormatError
from grasp3_core.fingers import FingerOptions
from grasp3_core.fixtures import FixtureOptions
from grasp3_core.grippers import DEFAULT_GRIPPER_MU, GripperOptions
from grasp3_core.plan import ALGORITHMS, DEFAULT_ALGORITHM, DEFAULT_MAX_GRASPS, PlanOptions
from grasp3_core.polygon import DEFAULT_MAX_VERTICES
from grasp3_core.tolerances import SYMMETRY_TOL_RELATIVE

from .argtypes import int_at_least, nonnegative, number, positive
from .batch import add_runner_arguments, expand, progress_bar, read_vertices, run_tasks
from .files import file_errors
from .formats import add_input_arguments, input_options
from .report import duration, emit, number as _g, seconds, with_source

__all__ = ['add_catalogue_parser', 'add_locate_parser', 'build_part', 'load_catalogue',
           'run_build', 'run_locate']


def _fraction(text: str) -> float:
    value = number(text)
    if not 0 <= value <= 1:
        raise argparse.ArgumentTypeError(f'must be between 0 and 1, got {text}')
    return value


def _hands(text: str) -> tuple[str, ...]:
    names = tuple(h.strip() for h in text.split(',') if h.strip())
    bad = [h for h in names if h not in HAND_NAMES]
    if bad or not names:
        shown = repr(bad[0]) if bad else repr(text)
        raise argparse.ArgumentTypeError(f'unknown hand {shown}; choose from '
                                         + ', '.join(HAND_NAMES))
    return tuple(dict.fromkeys(names))


def _plate(text: str) -> tuple[int, int]:
    parts = text.split(',')
    try:
        return int(parts[0]), int(parts[1])
    except (ValueError, IndexError):
        raise argparse.ArgumentTypeError(f'expected W,H (holes), got {text!r}') from None


def add_catalogue_parser(sub: Any, summary: str) -> argparse.ArgumentParser:
    """Add ``grasp3 catalogue build`` (help ``summary``) to the subcommands ``sub``."""
    cat = sub.add_parser('catalogue', help=summary,
                         description='Build a catalogue of known parts (docs/catalogue.md).')
    verbs = cat.add_subparsers(dest='verb', metavar='VERB', parser_class=type(cat))
    verbs.required = True
    b = verbs.add_parser(
        'build', help='plan every model once, for every hand, and write the catalogue',
        description='Read, check and plan every model (any format grasp3 plan reads) for '
                    'every hand in bounded workers; write one JSON catalogue.',
        epilog='Exit status: 0 when the catalogue was written, 2 for bad input or a model '
               'that failed (unless --keep-going).')
    b.add_argument('paths', nargs='+', metavar='MODEL',
                   help='model files, or directories of them (walked in sorted order)')
    b.add_argument('--output', required=True, metavar='CATALOGUE',
                   help='the catalogue file to write (JSON)')
    b.add_argument('--names', metavar='FILE',
                   help='JSON object {"model path": "id", ...}; others: the file stem')
    b.add_argument('--hands', type=_hands, default=('three-finger',), metavar='LIST',
                   help=f"comma-separated hands to plan: {', '.join(HAND_NAMES)} "
                        '(default three-finger)')
    b.add_argument('--allow-flip', action='store_true',
                   help='parts may be seen turned over: a mirror image is the same part')
    b.add_argument('--symmetry-tolerance', type=nonnegative, default=SYMMETRY_TOL_RELATIVE,
                   metavar='T', help='symmetries move every vertex by at most T times the '
                                     f'model radius (default {SYMMETRY_TOL_RELATIVE:g})')
    b.add_argument('--keep-going', action='store_true',
                   help='write the catalogue without the models that failed (each a note)')
    b.add_argument('--max-vertices', type=int_at_least(3), default=DEFAULT_MAX_VERTICES,
                   metavar='N', help=f'largest model (default {DEFAULT_MAX_VERTICES})')
    add_runner_arguments(b.add_argument_group('bounded workers (as grasp3 batch)'), 300.0,
                         'model', 'read, check and every plan')
    _add_hand_arguments(b)
    add_input_arguments(b)
    b.set_defaults(handler=run_build)
    return b


def _add_hand_arguments(p: argparse.ArgumentParser) -> None:
    """Add the hands' options (lengths in model units), each for the hands it names."""
    g = p.add_argument_group('hands (the options of grasp3 plan, fingers and fixture)')
    g.add_argument('--algorithm', choices=ALGORITHMS, default=DEFAULT_ALGORITHM,
                   help='three-finger: the exact solver')
    g.add_argument('--top', type=int_at_least(0), metavar='K',
                   help='every hand: also store the K best grasps (fixture: default 1)')
    g.add_argument('--max-grasps', type=int_at_least(1), default=DEFAULT_MAX_GRASPS,
                   metavar='N', help='every hand: list at most N grasps')
    g.add_argument('--finger-radius', type=nonnegative, default=0.0, metavar='R',
                   help='three-finger, grippers, fingers: fingertip radius')
    g.add_argument('--mu', type=positive, metavar='MU',
                   help='three-finger: report friction; grippers: their friction (default '
                        f'{DEFAULT_GRIPPER_MU:g})')
    d = GripperOptions()
    for flag, dest, default in (('--min-opening', 'min_opening', d.min_opening),
                                ('--max-opening', 'max_opening', d.max_opening),
                                ('--min-radius', 'min_radius', d.min_radius),
                                ('--max-radius', 'max_radius', d.max_radius)):
        g.add_argument(flag, dest=dest, type=nonnegative, default=default, metavar='L',
                       help=f'parallel / three-jaw range (default {default:g})')
    g.add_argument('--m', type=int, choices=(4, 5, 6), default=4,
                   help='fingers: how many (default 4)')
    g.add_argument('--spacing', type=positive, metavar='S',
                   help='fingers: candidate spacing along the edges (required with fingers)')
    f = FixtureOptions()
    g.add_argument('--pitch', type=positive, default=f.pitch, metavar='D',
                   help=f'fixture: hole spacing (default {f.pitch:g})')
    g.add_argument('--pin-radius', type=positive, default=f.pin_radius, metavar='R',
                   help=f'fixture: pin radius (default {f.pin_radius:g})')
    g.add_argument('--plate', type=_plate, default=f.plate, metavar='W,H',
                   help='fixture: plate size in holes (default %d,%d)' % f.plate)
    g.add_argument('--clamp-travel', type=nonnegative, default=f.clamp_travel, metavar='T',
                   help=f'fixture: plunger travel (default {f.clamp_travel:g})')
    g.add_argument('--clamp-radius', type=positive, default=f.clamp_radius, metavar='C',
                   help=f'fixture: clamp body radius (default {f.clamp_radius:g})')


def hand_options(args: argparse.Namespace) -> dict[str, Any]:
    """Return hand name -> options of ``--hands`` and the hand flags (not yet checked)."""
    out: dict[str, Any] = {}
    top = args.top
    for hand in args.hands:
        if hand == 'three-finger':
            out[hand] = PlanOptions(algorithm=args.algorithm, top=top or 0,
                                    max_grasps=args.max_grasps, mu=args.mu,
                                    finger_radius=args.finger_radius,
                                    max_vertices=args.max_vertices)
        elif hand in ('parallel', 'three-jaw'):
            out[hand] = GripperOptions(
                hand=hand, mu=DEFAULT_GRIPPER_MU if args.mu is None else args.mu,
                finger_radius=args.finger_radius, min_opening=args.min_opening,
                max_opening=args.max_opening, min_radius=args.min_radius,
                max_radius=args.max_radius, top=top or 0, max_grasps=args.max_grasps,
                max_vertices=args.max_vertices)
        elif hand == 'fingers':
            if args.spacing is None:
                raise CatalogueError('the fingers hand needs --spacing S (candidate spacing)')
            out[hand] = FingerOptions(m=args.m, spacing=args.spacing,
                                      finger_radius=args.finger_radius, top=top or 0,
                                      max_grasps=args.max_grasps,
                                      max_vertices=args.max_vertices)
        else:
            out[hand] = FixtureOptions(pitch=args.pitch, pin_radius=args.pin_radius,
                                       plate=args.plate, clamp_travel=args.clamp_travel,
                                       clamp_radius=args.clamp_radius,
                                       top=1 if top is None else top,
                                       max_grasps=args.max_grasps,
                                       max_vertices=args.max_vertices)
    return out


def build_part(path: str, options: dict[str, Any]) -> dict[str, Any]:
    """
    Read one model file and build its model (a runner task): its record with ``model``.

    ``options``: ``hands`` (checked options), ``allow_flip``, ``symmetry_tolerance``,
    ``max_vertices`` and the input options.  The model's id is its path here (the parent
    names it).  Raises the reader's or the planner's Grasp3Error, naming the file.
    """
    start = time.perf_counter()
    vertices, notes = read_vertices(path, options)
    model = build_model(path, vertices, options['hands'], allow_flip=options['allow_flip'],
                        symmetry_tolerance=options['symmetry_tolerance'],
                        max_vertices=options['max_vertices'], source=path, notes=tuple(notes))
    return {'part': path, 'status': 'ok', 'model': model.to_dict(),
            'build_s': time.perf_counter() - start}


def _model_ids(parts: list[str], names: str | None) -> dict[str, str]:
    """Return path -> id: ``--names`` entries, else the file's stem; refuse a repeated id."""
    given: dict[str, str] = {}
    if names is not None:
        given = _read_json(names, 'names file')
        if not (isinstance(given, dict) and all(isinstance(k, str) and isinstance(v, str)
                                                and v.strip() for k, v in given.items())):
            raise InputFormatError(f'{names}: expected a JSON object {{"model path": "id"}}')
    ids: dict[str, str] = {}
    owner: dict[str, str] = {}
    for p in parts:
        name = given.get(p, os.path.splitext(os.path.basename(p))[0])
        if name in owner:
            raise CatalogueError(f'models {owner[name]} and {p} are both named {name!r} (give '
                                 'them ids with --names)')
        owner[name] = p
        ids[p] = name
    return ids


def run_build(args: argparse.Namespace) -> int:
    """Run ``grasp3 catalogue build``; bad input raises a Grasp3Error (main prints it)."""
    from grasp3_core.catalogue import check_options
    hands = {h: check_options(h, o) for h, o in hand_options(args).items()}
    parts = list(dict.fromkeys(expand(args.paths)))
    if not parts:
        raise InputFormatError('no models: the directories hold no part files')
    ids = _model_ids(parts, args.names)
    folder = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(folder):
        raise InputFormatError(f'cannot write {args.output}: directory {folder} does not exist')
    options: dict[str, Any] = {'hands': hands, 'allow_flip': args.allow_flip,
                               'symmetry_tolerance': args.symmetry_tolerance,
                               'max_vertices': args.max_vertices}
    options.update(input_options(args))
    start = time.monotonic()
    bar = progress_bar(len(parts), not args.no_progress)
    built: dict[str, Model] = {}
    failed: list[dict[str, Any]] = []
    try:
        for rec in run_tasks(build_part, parts, options, jobs=args.jobs, timeout=args.timeout,
                             memory_mb=args.memory_mb, dask=args.dask):
            if rec.get('status') == 'ok':
                data = dict(rec['model'], id=ids[rec['part']])
                built[rec['part']] = Model.from_dict(data, max_vertices=args.max_vertices)
            else:
                failed.append(rec)
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    if failed and not args.keep_going:
        first = failed[0]
        raise CatalogueError(f'{len(failed)} of {len(parts)} models failed, nothing written '
                             f'(--keep-going writes the others); first: {first["part"]}: '
                             f'{first.get("status")}: {first.get("error")}')
    for rec in failed:
        print(f'grasp3: note: left out {rec["part"]}: {rec.get("status")}: '
              f'{rec.get("error")}', file=sys.stderr)
    catalogue = Catalogue([built[p] for p in parts if p in built], hands=hands,
                          allow_flip=args.allow_flip,
                          symmetry_tolerance=args.symmetry_tolerance)
    size = write_catalogue(catalogue, args.output)
    for a, b in catalogue.twins():
        print(f'grasp3: note: models {a} and {b} have the same outline (up to a motion'
              f'{" or a flip" if args.allow_flip else ""}): locate cannot tell them apart',
              file=sys.stderr)
    print(format_build(catalogue, time.monotonic() - start, args.output, size),
          file=sys.stderr)
    return 0


def write_catalogue(catalogue: Catalogue, path: str) -> int:
    """Write the catalogue's JSON to ``path`` atomically (a temporary file, renamed); its size."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix='.catalogue-', suffix='.json', dir=folder)
    try:
        with os.fdopen(fd, 'w', encoding='utf-8') as fh:
            json.dump(catalogue.to_dict(), fh, separators=(',', ':'))
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)      # as open() would create it, not mkstemp's 0600
        os.replace(tmp, path)
    except OSError as exc:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise InputFormatError(f'cannot write {path} ({exc.strerror or exc})') from None
    return os.path.getsize(path)


def format_build(catalogue: Catalogue, wall: float, path: str, size: int) -> str:
    """Return the summary of a build: models, symmetry classes, feasible plans per hand."""
    classes: dict[str, int] = {}
    for m in catalogue:
        k = m.rotations
        name = f'{"D" if len(m.symmetry) > k else "C"}{k}'
        classes[name] = classes.get(name, 0) + 1
    lines = [f'{len(catalogue)} models in {wall:.2f} s; symmetry '
             + ', '.join(f'{c} x{n}' for c, n in sorted(classes.items()))]
    for hand in catalogue.hands:
        ok = sum(1 for m in catalogue if _feasible(m.plans[hand]))
        lines.append(f'  {hand}: a grasp for {ok} of {len(catalogue)} models')
    lines.append(f'catalogue written to {path} ({size / 1e6:.3g} MB)')
    return '\n'.join(lines)


def _feasible(plan: Any) -> bool:
    return bool(plan.get('feasible'))


def _read_json(path: str, kind: str) -> Any:
    """Return the JSON value of the file ``path`` (a ``kind``); failures name the file."""
    with file_errors(path, kind), open(path, encoding='utf-8') as fh:
        text = fh.read()
    try:
        return json.loads(text)
    except ValueError as exc:
        raise InputFormatError(f'{path}: not JSON ({exc})') from None


def load_catalogue(path: str) -> Catalogue:
    """Read a catalogue file (JSON); every failure a Grasp3Error naming the file."""
    data = _read_json(path, 'catalogue file')
    try:
        return Catalogue.from_dict(data)
    except Grasp3Error as exc:
        raise type(exc)(f'{path}: {exc}') from None


def add_locate_parser(sub: Any, summary: str) -> argparse.ArgumentParser:
    """Add ``grasp3 locate`` (help ``summary``) to the subcommands ``sub``."""
    p = sub.add_parser(
        'locate', help=summary,
        description='Recognise which known part an observation is and where it lies; move '
                    'its stored grasps there and check them on the observed outline.',
        epilog='Exit status: 0 when the search ran (also "part": null), 2 for bad input.')
    p.add_argument('catalogue', metavar='CATALOGUE', help='a catalogue file (catalogue build)')
    p.add_argument('observation', metavar='OBSERVATION',
                   help='the observed part: any format grasp3 plan reads ("-": stdin)')
    p.add_argument('--json', action='store_true', help='print the answer as one JSON object')
    p.add_argument('--plot', metavar='OUT', help='draw the located model into OUT.png or .svg')
    p.add_argument('--plan', action='store_true',
                   help='when no model fits, plan every stored hand on the observed outline')
    p.add_argument('--outline-noise', type=positive, metavar='S',
                   help="the observed outline's noise (default: estimated from the fit)")
    p.add_argument('--min-noise', type=nonnegative, metavar='S',
                   help='floor of the estimated noise (default: the point noise of the outline '
                        'of a cloud, half a pixel of a mask, else 0)')
    p.add_argument('--max-noise', type=positive, metavar='S',
                   help='cap of the estimated noise (default: '
                        f'{MAX_NOISE_RELATIVE * 100:g} %% of the model diameter)')
    p.add_argument('--min-inliers', type=_fraction, default=MIN_INLIERS, metavar='F',
                   help='fraction of the observation within the tolerance of the model '
                        f'(default {MIN_INLIERS:g})')
    p.add_argument('--min-coverage', type=_fraction, default=MIN_COVERAGE, metavar='F',
                   help='fraction of the model within the tolerance of the observation '
                        f'(default {MIN_COVERAGE:g})')
    p.add_argument('--candidates', type=int_at_least(0), default=5, metavar='K',
                   help='report up to K other models (default 5)')
    p.add_argument('--max-vertices', type=int_at_least(3), default=DEFAULT_MAX_VERTICES,
                   metavar='N', help=f'largest observation (default {DEFAULT_MAX_VERTICES})')
    add_input_arguments(p)
    p.set_defaults(handler=run_locate)
    return p


def run_locate(args: argparse.Namespace) -> int:
    """Run ``grasp3 locate``; bad input raises a Grasp3Error (main prints it)."""
    from .main import _read_polygon     # lazy: main imports this module
    if args.plot is not None:
        from .plot import check_plot_path
        check_plot_path(args.plot)
    start = time.perf_counter()
    catalogue = load_catalogue(args.catalogue)
    loaded = time.perf_counter()
    part, label, polygon = _read_polygon(argparse.Namespace(**vars(args),
                                                            file=args.observation))
    t0 = time.perf_counter()
    loc = catalogue.locate(polygon, noise=args.outline_noise, min_noise=_min_noise(args, part),
                           max_noise=args.max_noise,
                           min_inliers=args.min_inliers, min_coverage=args.min_coverage,
                           max_candidates=args.candidates, plan_unknown=args.plan,
                           max_vertices=args.max_vertices)
    elapsed = time.perf_counter() - t0
    if args.plot is not None:
        from .plot_catalogue import plot_location
        plot_location(loc, polygon.vertices, args.plot)
    emit(args.json, lambda: with_source(
        {**loc.to_dict(), 'time_s': seconds(elapsed), 'load_s': seconds(loaded - start)}, part),
        lambda: format_location(loc, label, elapsed), args.plot)
    return 0


def _min_noise(args: argparse.Namespace, part: Any) -> float:
    """Return ``--min-noise``, or what the observation's source cannot resolve."""
    if args.min_noise is not None:
        return float(args.min_noise)
    if part is not None and part.outline is not None:
        return float(part.outline.noise)          # a cloud's outline: its points' noise
    if part is not None and args.pixel_size is not None:
        return 0.5 * float(args.pixel_size)       # a mask's contour: half a pixel
    return 0.0


def format_location(loc: Location, label: str, elapsed: float) -> str:
    """Return the human-readable answer of ``grasp3 locate``."""
    s = loc.score
    fit = '' if s is None else (f'cost {_g(s.cost)}, inliers {s.inliers:.3f}, coverage '
                                f'{s.coverage:.3f}, rms {_g(s.rms)}, tolerance '
                                f'{_g(s.tolerance)}')
    head = f'{label}: {loc.n_models} models searched in {duration(elapsed)}'
    if loc.part is None or loc.pose is None:
        lines = [head, 'no model fits well enough' + (f' (best: {fit})' if fit else '')]
    else:
        p = loc.pose
        lines = [head, f'part {loc.part}: {fit}',
                 f'  pose x {_g(p.x)}, y {_g(p.y)}, theta {_g(p.theta)} rad '
                 f'({math.degrees(p.theta):.4g} deg){", flipped" if p.flipped else ""}; '
                 f'{len(loc.equivalent_poses)} equivalent poses under its symmetry',
                 f'  margin to the next model {_margin(loc.margin)}, to the next pose '
                 f'{_margin(loc.pose_margin)}']
    for hand, plan in loc.grasps.items():
        lines.append(f'  {hand}: {_grasp_line(hand, plan)}')
    if loc.planned_on == 'observation':
        lines.append('  (planned on the observed outline: --plan)')
    for c in loc.candidates:
        lines.append(f'  candidate {c.part}: cost {_g(c.score.cost)}, inliers '
                     f'{c.score.inliers:.3f}, coverage {c.score.coverage:.3f}'
                     f'{"" if c.fits else " (does not fit)"}')
    return '\n'.join(lines)


def _margin(value: float | None) -> str:
    return 'none' if value is None else _g(value)


def _grasp_line(hand: str, plan: Mapping[str, Any]) -> str:
    if hand == 'fixture':
        fx = plan.get('fixtures') or []
        if not fx:
            return 'no fixture'
        check = fx[0].get('check') or {}
        return (f'{len(fx)} fixture(s), best epsilon {_g(fx[0]["epsilon"])}, contacts within '
                f'tolerance: {check.get("within_tolerance")}')
    if not plan.get('feasible'):
        return 'no grasp'
    check = plan.get('check') or {}
    line = f'edges {plan.get("edges")} of the model, contacts within tolerance: ' \
           f'{check.get("within_tolerance")} (farthest {_g(check.get("max_distance", 0.0))})'
    if 'force_closure' in check:
        line += f', force closure on the observed outline: {check["force_closure"]}'
    return line
