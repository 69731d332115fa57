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
DXF drawings: the part's outline in metres, and which of its edges are chords of which curve.

Visible LINE, ARC, CIRCLE, ELLIPSE, LWPOLYLINE/POLYLINE (bulges) and SPLINE entities of the
model space (block references exploded) are flattened within ``chord`` metres, provably and
within vertex limits (:mod:`._walk`, :mod:`.curves`), snapped at a tenth of the chord, and
noded into loops; a stated rule peels sheet frames and picks the part (:mod:`._loops`).
Units, rules, bounds and errors: docs/inputs.md, "DXF drawings".
"""

from __future__ import annotations

from dataclasses import dataclass, field
import os

from grasp3_core.errors import InputFormatError
import numpy as np
import shapely

from ._loops import choose_part, edge_sources, snap_ends
from ._walk import MAX_DRAWING_VERTICES, MAX_ENTITY_VERTICES, pieces_of, Walk
from .curves import Curve, FloatArray
from .._extra import require
from ...files import bad_file, file_errors, quiet

__all__ = ['DEFAULT_CHORD', 'DXF_EXTENSIONS', 'DxfOutline', 'INSUNITS', 'MAX_DRAWING_VERTICES',
           'MAX_DXF_BYTES', 'MAX_ENTITY_VERTICES', 'UNITS', 'read_dxf']

#: File name endings read as DXF drawings.
DXF_EXTENSIONS = ('.dxf',)
#: Default chord tolerance of curves [m] (0.1 mm).
DEFAULT_CHORD = 1e-4
#: Bytes.  Largest drawing read (checked before parsing).
MAX_DXF_BYTES = 256 * 2**20
#: Every length unit of ``$INSUNITS`` (the DXF reference's codes 1 to 24): name, metres.
INSUNITS = {1: ('in', 0.0254), 2: ('ft', 0.3048), 3: ('mi', 1609.344), 4: ('mm', 1e-3),
            5: ('cm', 1e-2), 6: ('m', 1.0), 7: ('km', 1e3), 8: ('uin', 2.54e-8),
            9: ('mil', 2.54e-5), 10: ('yd', 0.9144), 11: ('angstrom', 1e-10),
            12: ('nm', 1e-9), 13: ('um', 1e-6), 14: ('dm', 0.1), 15: ('dam', 10.0),
            16: ('hm', 100.0), 17: ('Gm', 1e9), 18: ('au', 149_597_870_700.0),
            19: ('ly', 9_460_730_472_580_800.0), 20: ('pc', 3.0856775814913673e16),
            21: ('us-ft', 1200 / 3937), 22: ('us-in', 100 / 3937), 23: ('us-yd', 3600 / 3937),
            24: ('us-mi', 6_336_000 / 3937)}
#: Unit names accepted by ``--units`` and their length in metres.
UNITS = dict(INSUNITS.values())
#: The snapping gap, as a fraction of the chord tolerance.
_SNAP_FRACTION = 0.1


@dataclass
class DxfOutline:
    """
    What a drawing gives the planner.

    Attributes
    ----------
    vertices : (n, 2) float64 array
        The part's outer loop [m], counter-clockwise.
    notes : list of str
        What was chosen or skipped (frames, hidden layers, snapped ends, ...).
    edge_curves : list of int
        For each edge ``i`` (vertex i to i + 1), the index in ``curves`` of the curve it is a
        chord of, or -1 (a straight entity: the edge lies on the drawn line).
    curves : list of Curve
        The curves (exact, metres) the outline's edges are chords of.
    chord : float
        The chord tolerance [m]: every curve edge is within it of its curve.

    """

    vertices: FloatArray
    notes: list[str] = field(default_factory=list)
    edge_curves: list[int] = field(default_factory=list)
    curves: list[Curve] = field(default_factory=list)
    chord: float = DEFAULT_CHORD


def _scale(path: str, doc, units: str | None) -> float:
    """Return the drawing unit in metres: ``units``, else ``$INSUNITS``."""
    if units is not None:
        return UNITS[units]
    code = doc.header.get('$INSUNITS', 0)
    try:
        code = int(code)
    except (TypeError, ValueError):
        code = -1
    if code not in INSUNITS:
        raise InputFormatError(f'{path}: the drawing has no length unit ($INSUNITS {code}): '
                               f'give --units (mm, cm, m, in, ft, ...)')
    return INSUNITS[code][1]


def _read(path: str):
    """Parse the drawing (ezdxf), refusing one larger than :data:`MAX_DXF_BYTES` first."""
    ezdxf = require('ezdxf', path, 'DXF drawings')
    if os.path.getsize(path) > MAX_DXF_BYTES:
        raise InputFormatError(f'{path}: larger than {MAX_DXF_BYTES // 2**20} MiB')
    try:
        return ezdxf.readfile(path)
    except (FileNotFoundError, IsADirectoryError, PermissionError):
        raise
    except (OSError, ezdxf.DXFStructureError, ezdxf.DXFError, UnicodeDecodeError, ValueError,
            EOFError, IndexError, KeyError, TypeError) as exc:
        # ezdxf's OSError names the file again: say what it found instead
        detail = 'no DXF structure' if type(exc) is OSError else exc
        raise bad_file(path, 'not a readable DXF drawing', detail) from None


def _hidden_note(path: str, w: Walk) -> list[str]:
    if not w.hidden:
        return []
    layers = ', '.join(sorted(w.hidden))
    return [f'{path}: {sum(w.hidden.values())} entities on hidden layers ignored ({layers})']


def read_dxf(path: str, *, units: str | None = None, chord: float = DEFAULT_CHORD,
             layers: list[str] | None = None, loop: int | None = None) -> DxfOutline:
    """
    Read the part's outer loop from a DXF drawing.

    Parameters
    ----------
    path : str
        The drawing.
    units : str or None
        Drawing unit (a key of :data:`UNITS`); overrides ``$INSUNITS``; required when the
        drawing is unitless.
    chord : float
        Largest distance of a chord from its curve [m].
    layers : list of str or None
        Read only these layers (case-insensitive; visible or not); None: every visible layer.
    loop : int or None
        The candidate loop to take (1: the largest), when the rule leaves several.

    Returns
    -------
    DxfOutline
        The outline, the notes, and which edges are chords of which curve.

    Raises
    ------
    InputFormatError
        One line naming the file: unreadable, unitless, no curves, an entity or the drawing
        past the vertex limits, a self-crossing outline, several candidate loops, no loop.

    """
    with file_errors(path, 'DXF drawing'), quiet(path):
        doc = _read(path)
        scale = _scale(path, doc, units)
        select = None if layers is None else {name.lower() for name in layers}
        w = pieces_of(doc, Walk(path=path, scale=scale, chord=chord, layers=select))
    if select is not None:
        missing = sorted(select - {name.lower() for name in w.seen_layers})
        if missing:
            raise InputFormatError(f"{path}: no curves on layer {', '.join(missing)} (layers "
                                   f"with curves: {', '.join(sorted(w.seen_layers)) or 'none'})")
    if not w.pieces:
        raise InputFormatError(f'{path}: no visible lines, arcs, polylines or splines in the '
                               'drawing' + (' (all on hidden layers)' if w.hidden else ''))
    gap = _SNAP_FRACTION * chord
    snap_ends(w.pieces, gap)
    _refuse_self_crossing(path, w)
    poly, notes = choose_part(path, w.pieces, loop, gap)
    V = np.asarray(poly.exterior.coords)[:-1]
    return _outline(V, w, chord, _hidden_note(path, w) + w.notes + notes)


def _outline(V: FloatArray, w: Walk, chord: float, notes: list[str]) -> DxfOutline:
    """Attach to each edge the curve it is a chord of."""
    sources = edge_sources(V, w.pieces, _SNAP_FRACTION * chord)
    curves: list[Curve] = []
    ids: dict[int, int] = {}
    edge_curves = []
    for k in sources:
        curve = w.pieces[k].curve if k >= 0 else None
        if curve is None:
            edge_curves.append(-1)
            continue
        if id(curve) not in ids:
            ids[id(curve)] = len(curves)
            curves.append(curve)
        edge_curves.append(ids[id(curve)])
    return DxfOutline(V, notes, edge_curves, curves, chord)


def _refuse_self_crossing(path: str, w: Walk) -> None:
    """Refuse an entity whose own chords cross (a self-crossing polyline, spline, ...)."""
    by_entity: dict[tuple[str, str, str], list] = {}
    for p in w.pieces:
        if p.handle:
            by_entity.setdefault((p.kind, p.handle, p.layer), []).append(p.points)
    for (kind, handle, layer), chains in by_entity.items():
        line = shapely.MultiLineString([c for c in chains if len(c) >= 2])
        if not line.is_simple:
            reason = shapely.is_valid_reason(shapely.Polygon(np.concatenate(chains))) \
                if len(chains) else ''
            xy = reason[reason.find('[') + 1:reason.find(']')].split() if '[' in reason else []
            where = f' at ({float(xy[0]):.6g}, {float(xy[1]):.6g}) m' if len(xy) >= 2 else ''
            raise InputFormatError(f'{path}: {kind} {handle} on layer {layer} crosses itself'
                                   f'{where} (a self-crossing outline)')
