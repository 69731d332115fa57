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
Input files beyond polygon text: point clouds, mask images and DXF drawings.

:func:`read_part` turns a file into the polygon to plan on, by its name's ending: point files
(:mod:`.points`) go through :func:`grasp3_core.outline.extract_outline`, masks
(:mod:`.mask`) and drawings (:mod:`.dxf`) give their outline directly. JSON, GeoJSON and WKT
stay with :mod:`grasp3_core.polygon.parsing`. The optional readers are imported only for the
files that need them (:mod:`._extra`). Formats and conventions: docs/inputs.md.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
import math
from typing import Any, TYPE_CHECKING

from grasp3_core.errors import Grasp3Error, InputFormatError
import numpy as np
import numpy.typing as npt

from .dxf import DEFAULT_CHORD, DXF_EXTENSIONS, DxfOutline, read_dxf, UNITS
from .mask import MASK_EXTENSIONS, read_mask
from .points import POINT_EXTENSIONS, read_points

if TYPE_CHECKING:  # grasp3_core.outline is imported only to read a point file
    from grasp3_core.outline import Outline
    from grasp3_core.plan import Plan

__all__ = ['EXTENSIONS', 'INPUT_OPTIONS', 'Part', 'add_input_arguments', 'handles',
           'input_options', 'read_part']

#: Every file ending read here (lower case).
EXTENSIONS = POINT_EXTENSIONS + MASK_EXTENSIONS + DXF_EXTENSIONS


@dataclass
class Part:
    """
    A part read from a file: its label, the polygon to plan on, and how it was found.

    ``outline`` is the extraction's result for point files (the polygon is then in the
    support plane's in-plane coordinates), ``drawing`` the DXF reader's (which edges are chords
    of which curve), None otherwise; ``notes`` say what was chosen.
    """

    label: str
    vertices: npt.NDArray[np.float64]
    outline: Outline | None = None
    notes: list[str] = field(default_factory=list)
    drawing: DxfOutline | None = None
    curves_report: dict[str, Any] | None = None

    def hold(self, result: Plan) -> tuple[Plan, list[str]]:
        """
        Return the plan with its grasp placed on a drawing's true curves, and notes.

        Parameters
        ----------
        result : Plan
            The plan of :attr:`vertices`.

        Returns
        -------
        plan : Plan
            ``result`` itself for parts without curves; else :func:`.curved.hold_on_curves`'s
            (its report kept for :meth:`info`).
        notes : list of str
            What changed, naming the file.

        """
        if self.drawing is None or not self.drawing.curves:
            return result, []
        from .curved import hold_on_curves
        held, self.curves_report, notes = hold_on_curves(result, self.drawing)
        return held, [f'{self.label}: {n}' for n in notes]

    def info(self) -> dict[str, Any]:
        """
        Return the JSON of the source.

        Returns
        -------
        dict
            ``file``, ``notes``, and ``outline`` (point files: the extraction's summary, 3-D
            points, origin, axes) or ``curves`` (drawings: which edges are chords of which
            curve, and the grasp's placement on them).

        """
        out: dict[str, Any] = {'file': self.label, 'notes': list(self.notes)}
        if self.outline is not None:
            o = self.outline
            out['outline'] = o.to_dict()
            out['outline']['origin'] = o.plane.origin.tolist()
            out['outline']['axes'] = o.plane.axes.tolist()
            out['outline']['points_3d'] = o.plane.points.tolist()
        if self.drawing is not None:
            out['curves'] = _curves_json(self.drawing)
            if self.curves_report is not None:
                out['curves']['grasp'] = self.curves_report
        return out


def _curves_json(d: DxfOutline) -> dict[str, Any]:
    """Which edges are chords of which curve: ``[{kind, handle, layer, edges: [[a, b]]}]``."""
    runs: list[list[list[int]]] = [[] for _ in d.curves]
    for e, c in enumerate(d.edge_curves):
        if c < 0:
            continue
        if runs[c] and runs[c][-1][1] == e - 1:
            runs[c][-1][1] = e
        else:
            runs[c].append([e, e])
    return {'chord': d.chord,
            'curves': [{'kind': c.kind, 'handle': c.handle, 'layer': c.layer, 'edges': r}
                       for c, r in zip(d.curves, runs)]}


def handles(path: str | None) -> bool:
    """
    Tell whether ``path`` is a file this package reads (by its name's ending).

    Parameters
    ----------
    path : str or None
        A file name.

    Returns
    -------
    bool
        True for the endings of :data:`EXTENSIONS` (any case).

    """
    return path is not None and path.lower().endswith(EXTENSIONS)


def _plane(text: str) -> tuple[float, float, float, float]:
    parts = text.split(',')
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected A,B,C,D, got {text!r}') from None
    if len(values) != 4 or not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f'expected four finite numbers A,B,C,D, got {text!r}')
    return values    # type: ignore[return-value]


def _length(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not a number: {text!r}') from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f'must be a finite number > 0, got {text}')
    return value


def _count(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'not a whole number: {text!r}') from None
    if value < 1:
        raise argparse.ArgumentTypeError(f'must be at least 1, got {text}')
    return value


def _noise(text: str) -> float:
    value = _length(text) if text.strip() not in ('0', '0.0') else 0.0
    return value


def add_input_arguments(parser: argparse.ArgumentParser) -> None:
    """
    Add the options of point, mask and DXF files to a subcommand's parser.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        ``grasp3 plan`` or ``grasp3 batch``.

    """
    g = parser.add_argument_group(
        'point clouds, masks and drawings (FILE ending in ' + ', '.join(EXTENSIONS) + ')')
    g.add_argument('--plane', type=_plane, metavar='A,B,C,D',
                   help='support plane ax+by+cz+d=0 of a cloud of the object alone; without '
                        'it the cloud must hold the table, fitted by RANSAC')
    g.add_argument('--noise', type=_noise, metavar='SIGMA',
                   help="the points' noise (standard deviation, cloud units); default: "
                        'estimated from the plane fit')
    g.add_argument('--hull', choices=('concave', 'convex'), default='concave',
                   help='outline of the points: concave (the silhouette, default) or convex')
    g.add_argument('--pixel-size', type=_length, metavar='M',
                   help='metres per pixel of a mask image (required for .png)')
    g.add_argument('--units', choices=tuple(UNITS), metavar='UNIT',
                   help="a DXF drawing's unit: mm, cm, m, km, in, ft, yd, mi, um, ... (every "
                        '$INSUNITS unit; overrides $INSUNITS; required when unitless)')
    g.add_argument('--chord', type=_length, default=DEFAULT_CHORD, metavar='M',
                   help=f'chord tolerance of DXF curves in metres (default {DEFAULT_CHORD:g})')
    g.add_argument('--layer', action='append', metavar='NAME',
                   help='read only this DXF layer (repeatable; visible or not)')
    g.add_argument('--loop', type=_count, metavar='N',
                   help='the DXF loop to take when several could be the part (1: the largest; '
                        'the error lists them)')


def _input_dests() -> tuple[str, ...]:
    parser = argparse.ArgumentParser(add_help=False)
    add_input_arguments(parser)
    return tuple(action.dest for action in parser._actions)


#: The names of the options :func:`add_input_arguments` adds (their ``dest``), which the readers
#: take: what a subcommand forwards to :func:`read_part` in another process (``grasp3 batch``,
#: ``grasp3 catalogue build``). Derived from the parser, so a new reader option is forwarded.
INPUT_OPTIONS: tuple[str, ...] = _input_dests()


def input_options(args: argparse.Namespace) -> dict[str, Any]:
    """Give the input options of parsed ``args`` (:data:`INPUT_OPTIONS`; None when absent)."""
    return {k: getattr(args, k, None) for k in INPUT_OPTIONS}


def read_part(path: str, args: argparse.Namespace | None = None, *,
              max_vertices: int | None = None) -> Part:
    """
    Read a point, mask or DXF file into the :class:`Part` to plan.

    Parameters
    ----------
    path : str
        The file; its ending chooses the reader.
    args : argparse.Namespace or None
        The options of :func:`add_input_arguments` (None: their defaults).
    max_vertices : int or None
        Most outline vertices of a point file's outline.

    Returns
    -------
    Part
        The polygon [m, or the cloud's units], the notes, and the reader's details.

    Raises
    ------
    InputFormatError, OutlineError
        One line naming the file.

    """
    opts: dict[str, Any] = vars(args) if args is not None else {}
    lower = path.lower()
    if lower.endswith(MASK_EXTENSIONS):
        vertices, notes = read_mask(path, opts.get('pixel_size'))
        return Part(path, vertices, None, notes)
    if lower.endswith(DXF_EXTENSIONS):
        drawing = read_dxf(path, units=opts.get('units'), chord=opts.get('chord') or DEFAULT_CHORD,
                           layers=opts.get('layer'), loop=opts.get('loop'))
        return Part(path, drawing.vertices, None, drawing.notes, drawing)
    if lower.endswith(POINT_EXTENSIONS):
        points = read_points(path)
        kwargs: dict[str, Any] = {'plane': opts.get('plane'), 'noise': opts.get('noise'),
                                  'hull': opts.get('hull') or 'concave'}
        if max_vertices is not None:
            kwargs['max_vertices'] = max_vertices
        from grasp3_core.outline import extract_outline   # lazy: only point files need it
        try:
            outline = extract_outline(points, **kwargs)
        except Grasp3Error as exc:
            raise type(exc)(f'{path}: {exc}') from None
        notes = [f'{path}: {n}' for n in outline.notes]
        return Part(path, outline.vertices, outline, notes)
    raise InputFormatError(f'{path}: not a point, mask or DXF file')
