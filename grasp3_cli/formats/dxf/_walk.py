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
The visible curve entities of a drawing's model space, flattened into bounded pieces.

Block references are exploded recursively (layer ``0`` inside a block takes the reference's
layer); entities on off or frozen layers, invisible entities, and whatever ``--layer`` does
not select are skipped. Every piece's vertex count is known before it is made, and refused past
the per-entity and per-drawing limits. Rules: docs/inputs.md, "DXF drawings".
"""

from __future__ import annotations

from dataclasses import dataclass, field
import math
from typing import Any, Iterator

from grasp3_core.errors import InputFormatError
import numpy as np

from .curves import Arc, Curve, EllipseArc, FloatArray, Spline

__all__ = ['MAX_DRAWING_VERTICES', 'MAX_ENTITIES', 'MAX_ENTITY_VERTICES', 'Piece', 'Walk',
           'pieces_of']

#: Chords.  Most vertices one entity may flatten into (a circle at 0.1 mm chords of radius
#: 125 m needs 100,000): past it the drawing is refused, naming the entity.
MAX_ENTITY_VERTICES = 100_000
#: Chords.  Most vertices of all the entities of a drawing.
MAX_DRAWING_VERTICES = 1_000_000
#: Entities visited (block contents included) before a drawing is refused.
MAX_ENTITIES = 1_000_000
#: Deepest nesting of block references followed.
MAX_BLOCK_DEPTH = 16
#: Entity types read as outline.
CURVES = ('LINE', 'ARC', 'CIRCLE', 'ELLIPSE', 'LWPOLYLINE', 'POLYLINE', 'SPLINE')
#: A plane curve's extrusion must be within this of +z or -z (else it is not in the drawing's
#: plane: skipped with a note).
_EXTRUSION_TOL = 1e-9


@dataclass
class Piece:
    """
    One flattened piece of an entity: a line segment, or the chords of one curve.

    ``points`` (k, 2) in metres; ``curve`` and ``params`` (k,) for a curve, None for a line;
    ``kind``, ``handle``, ``layer`` name the entity.
    """

    points: FloatArray
    kind: str
    handle: str
    layer: str
    curve: Curve | None = None
    params: FloatArray | None = None


@dataclass
class Walk:
    """The walk's state: budgets, the layers seen, notes, and the pieces made."""

    path: str
    scale: float
    chord: float
    layers: set[str] | None
    pieces: list[Piece] = field(default_factory=list)
    seen_layers: set[str] = field(default_factory=set)
    hidden: dict[str, int] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    entities: int = 0
    vertices: int = 0

    def budget(self, count: int, what: str) -> None:
        """
        Count the vertices of one entity, before they are made.

        Parameters
        ----------
        count : int
            Its chords (or vertices).
        what : str
            The entity, as the message names it.

        Raises
        ------
        InputFormatError
            Past :data:`MAX_ENTITY_VERTICES` or, with the others, :data:`MAX_DRAWING_VERTICES`.

        """
        if count > MAX_ENTITY_VERTICES:
            raise InputFormatError(
                f'{self.path}: {what} needs {_plain(count)} chords at --chord {self.chord:g} m, '
                f'more than the limit of {MAX_ENTITY_VERTICES} per entity (a larger --chord, '
                'or check its size and units)')
        self.vertices += count
        if self.vertices > MAX_DRAWING_VERTICES:
            raise InputFormatError(
                f'{self.path}: the drawing needs more than {MAX_DRAWING_VERTICES} chords at '
                f'--chord {self.chord:g} m (a larger --chord, or --layer to read fewer layers)')


def _plain(count: int) -> str:
    return f'{count:.3g}' if count >= 10**6 else str(count)


def _name(e: Any) -> str:
    handle = e.dxf.get('handle') or ''
    return f'{e.dxftype()} {handle}'.strip() + f" on layer {e.dxf.get('layer', '0')}"


def _layer_state(doc: Any, name: str) -> str:
    """Return 'off', 'frozen' or 'on' for a layer name (a missing layer is on)."""
    try:
        layer = doc.layers.get(name)
    except Exception:       # noqa: BLE001 -- ezdxf raises DXFTableEntryError for a missing one
        return 'on'
    if layer.is_frozen():
        return 'frozen'
    return 'off' if layer.is_off() else 'on'


def _visible(doc: Any, w: Walk, e: Any, layer: str) -> bool:
    """Tell whether entity ``e`` on effective ``layer`` is read (and count the hidden)."""
    if e.dxf.get('invisible', 0):
        return False
    if w.layers is not None:
        return layer.lower() in w.layers
    state = _layer_state(doc, layer)
    if state != 'on':
        w.hidden[f'{layer} ({state})'] = w.hidden.get(f'{layer} ({state})', 0) + 1
        return False
    return True


def _entities(doc: Any, w: Walk, layout: Any, parent: str | None,
              depth: int) -> Iterator[tuple[Any, str]]:
    """Yield ``(entity, effective layer)`` of the visible curve entities, blocks exploded."""
    for e in layout:
        w.entities += 1
        if w.entities > MAX_ENTITIES:
            raise InputFormatError(f'{w.path}: more than {MAX_ENTITIES} entities (with the '
                                   'contents of block references)')
        kind = e.dxftype()
        layer = e.dxf.get('layer', '0')
        if parent is not None and layer == '0':
            layer = parent      # layer 0 in a block takes the reference's layer
        if kind == 'INSERT':
            if depth >= MAX_BLOCK_DEPTH or _layer_state(doc, layer) == 'frozen' \
                    and w.layers is None:
                continue        # a frozen reference hides its whole block
            for insert in (e.multi_insert() if e.mcount > 1 else (e,)):
                yield from _entities(doc, w, insert.virtual_entities(), layer, depth + 1)
        elif kind in CURVES:
            w.seen_layers.add(layer)
            if _visible(doc, w, e, layer):
                yield e, layer


def _ocs_map(e: Any) -> tuple[np.ndarray, bool] | None:
    """Return the OCS-to-xy matrix (2, 2) and whether it mirrors; None if tilted."""
    ocs = e.ocs()
    uz = ocs.uz
    if abs(abs(uz.z) - 1.0) > _EXTRUSION_TOL:
        return None
    M = np.array([[ocs.ux.x, ocs.uy.x], [ocs.ux.y, ocs.uy.y]])
    return M, uz.z < 0


def _line(w: Walk, e: Any, layer: str, p: FloatArray, q: FloatArray, kind: str) -> None:
    if np.hypot(*(q - p)) > 0:
        w.budget(1, _name(e))
        w.pieces.append(Piece(np.array([p, q]) * w.scale, kind, e.dxf.get('handle') or '',
                              layer))


def _curve(w: Walk, e: Any, layer: str, curve: Curve, ends: tuple | None = None) -> None:
    """Flatten ``curve`` (metres) within the chord; ``ends`` pins its first and last point."""
    w.budget(curve.chords(w.chord), _name(e))
    t = curve.params(w.chord)
    P = curve.points(t)
    if ends is not None:
        P[0], P[-1] = ends
    w.pieces.append(Piece(P, curve.kind, curve.handle, layer, curve, t))


def _arc(w: Walk, e: Any, layer: str, centre: FloatArray, radius: float, a0: float,
         sweep: float, kind: str, ends: tuple | None = None) -> None:
    """Add the arc of OCS-free xy ``centre`` and start angle ``a0`` [rad], CCW ``sweep``."""
    if not (radius > 0 and math.isfinite(radius) and sweep > 0):
        return
    s = w.scale
    arc = Arc(kind=kind, handle=e.dxf.get('handle') or '', layer=layer, t0=a0,
              t1=a0 + sweep, centre=(float(centre[0]) * s, float(centre[1]) * s),
              radius=radius * s)
    _curve(w, e, layer, arc, None if ends is None else (ends[0] * s, ends[1] * s))


def _circular(w: Walk, e: Any, layer: str) -> None:
    """ARC or CIRCLE: centre and angles in the OCS, mapped to xy."""
    m = _ocs_map(e)
    if m is None:
        w.notes.append(f'{w.path}: {_name(e)} is not in the drawing plane: skipped')
        return
    M, mirrored = m
    c = M @ np.array([e.dxf.center.x, e.dxf.center.y])
    r = float(e.dxf.radius)
    if e.dxftype() == 'CIRCLE':
        _arc(w, e, layer, c, r, 0.0, 2 * math.pi, 'CIRCLE')
        return
    a0, a1 = math.radians(e.dxf.start_angle), math.radians(e.dxf.end_angle)
    sweep = (a1 - a0) % (2 * math.pi) or 2 * math.pi
    start = M @ np.array([math.cos(a0), math.sin(a0)])
    end = M @ np.array([math.cos(a1), math.sin(a1)])
    first = end if mirrored else start      # a mirrored arc runs clockwise: start at its end
    _arc(w, e, layer, c, r, math.atan2(first[1], first[0]), sweep, 'ARC')


def _ellipse(w: Walk, e: Any, layer: str) -> None:
    tool = e.construction_tool()
    if abs(abs(tool.extrusion.z) - 1.0) > _EXTRUSION_TOL:
        w.notes.append(f'{w.path}: {_name(e)} is not in the drawing plane: skipped')
        return
    s = w.scale
    t0, t1 = float(tool.start_param), float(tool.end_param)
    t1 = t1 + 2 * math.pi if t1 <= t0 else t1
    curve = EllipseArc(kind='ELLIPSE', handle=e.dxf.get('handle') or '', layer=layer, t0=t0,
                       t1=t1, centre=(tool.center.x * s, tool.center.y * s),
                       major=(tool.major_axis.x * s, tool.major_axis.y * s),
                       minor=(tool.minor_axis.x * s, tool.minor_axis.y * s))
    if math.hypot(*curve.major) > 0 and math.hypot(*curve.minor) > 0:
        _curve(w, e, layer, curve)


def _spline(w: Walk, e: Any, layer: str) -> None:
    tool = e.construction_tool()
    w.budget(tool.count, _name(e) + ' (control points)')
    weights = tuple(tool.weights()) or (1.0,) * tool.count
    if min(weights) <= 0:
        raise InputFormatError(f'{w.path}: {_name(e)} has a weight <= 0 (not a valid NURBS)')
    s = w.scale
    knots = tuple(float(k) for k in tool.knots())
    p = tool.degree
    curve = Spline(kind='SPLINE', handle=e.dxf.get('handle') or '', layer=layer, t0=knots[p],
                   t1=knots[len(knots) - p - 1], degree=p, knots=knots,
                   control=tuple((v.x * s, v.y * s) for v in tool.control_points),
                   weights=tuple(float(x) for x in weights))
    if curve.t1 > curve.t0:
        _curve(w, e, layer, curve)


def _polyline(w: Walk, e: Any, layer: str) -> None:
    """LWPOLYLINE and 2-D POLYLINE (bulges are arcs, in the OCS), 3-D POLYLINE (lines)."""
    kind = e.dxftype()
    if kind == 'POLYLINE' and not (e.is_2d_polyline or e.is_3d_polyline):
        return          # polyface and polygon meshes are no outline
    mapped: tuple[np.ndarray, bool] | None
    if kind == 'POLYLINE' and e.is_3d_polyline:
        pts = [(v.x, v.y, 0.0) for v in e.points_in_wcs()]
        mapped = (np.eye(2), False)
    else:
        mapped = _ocs_map(e)
        if mapped is None:
            w.notes.append(f'{w.path}: {_name(e)} is not in the drawing plane: skipped')
            return
        pts = (e.get_points('xyb') if kind == 'LWPOLYLINE' else
               [(v.dxf.location.x, v.dxf.location.y, v.dxf.get('bulge', 0.0))
                for v in e.vertices])
    w.budget(len(pts), _name(e))
    assert mapped is not None
    M, mirrored = mapped
    n = len(pts)
    for i in range(n if e.is_closed and n >= 2 else n - 1):
        x0, y0, b = pts[i]
        x1, y1, _ = pts[(i + 1) % n]
        p, q = M @ np.array([x0, y0]), M @ np.array([x1, y1])
        if b and abs(b) > 1e-12:
            _bulge(w, e, layer, p, q, -b if mirrored else b)
        else:
            _line(w, e, layer, p, q, kind)


def _bulge(w: Walk, e: Any, layer: str, p: FloatArray, q: FloatArray, b: float) -> None:
    """Add the arc from p to q of bulge b (tan of a quarter of its signed sweep), in xy."""
    chord = q - p
    length = float(np.hypot(*chord))
    if length == 0:
        return
    sweep = 4.0 * math.atan(b)
    left = np.array([-chord[1], chord[0]])
    centre = 0.5 * (p + q) + left * (1.0 - b * b) / (4.0 * b)
    radius = length / (2.0 * abs(math.sin(sweep / 2.0)))
    start, ends = (p, (p, q)) if sweep > 0 else (q, (q, p))
    a0 = math.atan2(*(start - centre)[::-1])
    _arc(w, e, layer, centre, radius, a0, abs(sweep), e.dxftype(), ends)


_READERS = {'LINE': None, 'ARC': _circular, 'CIRCLE': _circular, 'ELLIPSE': _ellipse,
            'SPLINE': _spline, 'LWPOLYLINE': _polyline, 'POLYLINE': _polyline}


def pieces_of(doc: Any, w: Walk) -> Walk:
    """
    Walk the model space of ``doc`` into ``w.pieces`` (metres), bounded, visible entities only.

    Parameters
    ----------
    doc : ezdxf Drawing
        The drawing.
    w : Walk
        The walk's settings (scale, chord, layers); filled in place.

    Returns
    -------
    Walk
        ``w``, with its pieces, notes, hidden-layer counts and layers seen.

    Raises
    ------
    InputFormatError
        An entity or the drawing past its vertex limit, too many entities, a bad spline.

    """
    for e, layer in _entities(doc, w, doc.modelspace(), None, 0):
        kind = e.dxftype()
        if kind == 'LINE':
            s, t = e.dxf.start, e.dxf.end
            _line(w, e, layer, np.array([s.x, s.y]), np.array([t.x, t.y]), 'LINE')
            continue
        reader = _READERS[kind]
        assert reader is not None
        reader(w, e, layer)
    return w
