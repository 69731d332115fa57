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
The input polygon: validation of a vertex array and its local frame.

Vertices come in boundary order, either orientation; edge ``i`` joins vertex ``i`` to vertex
``(i + 1) % n`` of the *input* order, to which every reported index refers. A last vertex equal
to the first (a GeoJSON or WKT ring) is dropped. Validation accepts exactly the simple polygons:
closed boundaries, not crossing or touching themselves, of positive area (consecutive collinear
vertices are fine). The solvers work in *local* coordinates, the vertices shifted to their
centroid and divided by the largest distance from it, so every tolerance is relative to the
part's size (a 0.1 mm part and a 10 km part are planned alike).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
import shapely

from .._arrays import BoolArray, FloatArray
from .._values import FrozenArrays, plain
from ..checks import check_count, check_points
from ..errors import (CoordinateRangeError, Grasp3Error, MalformedVerticesError,
                      NonFiniteCoordinateError,
                      RepeatedVertexError, SelfIntersectionError, TooFewVerticesError,
                      TooManyVerticesError, ZeroAreaError)
from ..geometry.slabs import edge_slabs, Slabs
from ..tolerances import (AREA_TOL, COORDINATE_MAX, ORIENT_TOL, RADIUS_MIN,
                          RADIUS_MIN_RELATIVE, REPEAT_TOL)

__all__ = [
    'DEFAULT_MAX_VERTICES',
    'Polygon',
    'check_finite',
    'validate_polygon',
    'find_self_intersection',
]

#: Default upper limit on the number of vertices (the sweep is O(n^2 log n)).
DEFAULT_MAX_VERTICES = 5000


@dataclass(frozen=True, eq=False)
class Polygon(FrozenArrays):
    """
    A validated simple polygon.

    A value: the arrays are read-only copies, ``==`` compares them by value
    (see :class:`~grasp3_core._values.FrozenArrays`); not hashable.

    Attributes
    ----------
    vertices : (n, 2) float64 array
        Input coordinates, input order, closing duplicate removed.
    orientation : int
        +1 if the input order is counter-clockwise, -1 if clockwise.
    origin, scale : the local frame: ``local = (vertices - origin) / scale``.
    local : (n, 2) float64 array
        Vertices in the local frame (centroid at 0, max radius 1).

    """

    vertices: FloatArray
    orientation: int
    origin: FloatArray
    scale: float
    local: FloatArray = field(repr=False)

    _array_fields = ('vertices', 'origin', 'local')

    @property
    def n(self) -> int:
        """Return the number of vertices (= number of edges)."""
        return len(self.vertices)

    def slabs(self) -> Slabs:
        """Return the open slabs of its edges, local frame (see :mod:`grasp3_core.geometry`)."""
        extent = 1.0 + float(np.hypot(*self.origin)) / self.scale
        return edge_slabs(self.local, self.orientation, extent=extent)

    def to_world(self, points: npt.ArrayLike) -> FloatArray:
        """Map local-frame points back to input coordinates."""
        out: FloatArray = self.origin + self.scale * np.asarray(points, dtype=float)
        return out

    def to_local(self, points: npt.ArrayLike) -> FloatArray:
        """Map input-coordinate points into the local frame."""
        out: FloatArray = (np.asarray(points, dtype=float) - self.origin) / self.scale
        return out


def check_finite(points: npt.ArrayLike, what: str = 'vertex', *, context: str = '',
                 error: type[Grasp3Error] = NonFiniteCoordinateError) -> None:
    """
    Raise ``error`` naming the first point with a NaN or infinite coordinate.

    Parameters
    ----------
    points : (k, d) or (d,) array-like of float
        Points, one per row; a 1-D array is one point, named without an index.
    what : str
        How the message names a point (``'vertex'``, ``'point'``, ``'centre'``).
    context : str
        Prefix of the message (e.g. ``'keep-out polygon 0: '``).
    error : Grasp3Error subclass
        The exception raised.

    The message shows the coordinates as plain numbers (``nan``, ``inf``).

    Examples
    --------
    >>> check_finite([[0, 0], [1, float('nan')]])
    Traceback (most recent call last):
    ...
    grasp3_core.errors.NonFiniteCoordinateError: vertex 1 has a non-finite coordinate (1.0, nan)

    """
    P = np.asarray(points, dtype=float)
    if P.size == 0:
        return
    rows = P.reshape(1, -1) if P.ndim == 1 else P.reshape(len(P), -1)
    bad = np.flatnonzero(~np.isfinite(rows).all(axis=1))
    if bad.size:
        i = int(bad[0])
        name = what if P.ndim == 1 else f'{what} {i}'
        coords = ', '.join(plain(float(v)) for v in rows[i])
        raise error(f'{context}{name} has a non-finite coordinate ({coords})')


def _as_vertex_array(vertices: object) -> FloatArray:
    """Return ``vertices`` as a new (n, 2) float64 array or raise MalformedVerticesError."""
    if isinstance(vertices, Polygon):
        return vertices.vertices
    try:
        return check_points(vertices, 'vertices', dim=2)
    except MalformedVerticesError:
        if _looks_3d(vertices):
            raise MalformedVerticesError(
                'vertices must be 2-D [x, y] pairs; got 3-D points '
                '(fit their plane first: grasp3_core.polygon.plane_of_points)') from None
        raise


def _looks_3d(vertices: object) -> bool:
    try:
        arr = np.asarray(vertices, dtype=float)
    except (TypeError, ValueError, OverflowError):
        return False
    return arr.ndim == 2 and arr.shape[1] == 3


def check_range(V: FloatArray, what: str = 'vertex', *, context: str = '') -> float:
    """
    Check finite points against the exact range; return their radius about their centroid.

    Every ``|coordinate|`` must be at most :data:`~grasp3_core.tolerances.COORDINATE_MAX`
    (1e150), and the radius (largest distance from the centroid) at least
    :data:`~grasp3_core.tolerances.RADIUS_MIN` (1e-150) and at least
    :data:`~grasp3_core.tolerances.RADIUS_MIN_RELATIVE` (1e-12) times the largest
    ``|coordinate|``. Why these bounds: docs/core.md, "Exact range".

    Raises
    ------
    CoordinateRangeError
        Naming the offending point or the radius and the bound.
    RepeatedVertexError
        All points coincide (radius 0).

    """
    A = np.abs(V)
    i, j = np.unravel_index(int(np.argmax(A)), A.shape)
    big = float(A[i, j])
    if big > COORDINATE_MAX:
        raise CoordinateRangeError(
            f'{context}{what} {i} has a coordinate of magnitude {plain(big)}, beyond the '
            f'exact range (|coordinate| <= {COORDINATE_MAX:g})')
    radius = float(np.max(np.hypot(*(V - V.mean(axis=0)).T)))
    if radius == 0:
        points = 'vertices' if what == 'vertex' else what + 's'
        raise RepeatedVertexError(f'{context}all {points} coincide')
    if radius < RADIUS_MIN:
        raise CoordinateRangeError(
            f'{context}the part is too small: radius {plain(radius)} '
            f'(the exact range needs a radius >= {RADIUS_MIN:g})')
    if radius < RADIUS_MIN_RELATIVE * big:
        raise CoordinateRangeError(
            f'{context}the part is too small for its distance from the origin: radius '
            f'{plain(radius)} at coordinates up to {plain(big)} (the radius must be >= '
            f'{RADIUS_MIN_RELATIVE:g} of the largest |coordinate|: shift it towards the origin)')
    return radius


def validate_polygon(vertices: object, *, max_vertices: int = DEFAULT_MAX_VERTICES) -> Polygon:
    """
    Validate a simple polygon and build its local frame.

    Parameters
    ----------
    vertices : array-like, shape (n, 2)
        Vertices in boundary order, either orientation.  A last vertex equal
        to the first is dropped.
    max_vertices : int
        Largest accepted n.

    Returns
    -------
    Polygon

    Raises
    ------
    MalformedVerticesError, TooFewVerticesError, TooManyVerticesError,
    NonFiniteCoordinateError, RepeatedVertexError, ZeroAreaError,
    SelfIntersectionError
        All subclasses of :class:`~grasp3_core.errors.InvalidPolygonError`.

    Examples
    --------
    >>> p = validate_polygon([[0, 0], [0, 1], [1, 0]])
    >>> p.n, p.orientation
    (3, -1)

    """
    V = _as_vertex_array(vertices)
    if len(V) >= 2 and np.array_equal(V[0], V[-1]):
        V = V[:-1]
    n = len(V)
    limit = check_count(max_vertices, 'max_vertices', minimum=3)
    if n < 3:
        raise TooFewVerticesError(f'a polygon needs at least 3 vertices, got {n}')
    if n > limit:
        raise TooManyVerticesError(
            f'polygon has {n} vertices, more than the limit of {limit}')
    check_finite(V)
    scale = check_range(V)
    origin = V.mean(axis=0)
    P = (V - origin) / scale

    _check_repeated(P)
    area2 = float(np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1]))
    # A zero signed area with vertices off one line is a crossing boundary (a
    # bowtie's lobes cancel): report the crossing, not "zero area".
    if abs(area2) <= 2 * AREA_TOL and _all_on_one_line(P):
        raise ZeroAreaError('polygon has zero area (all vertices on one line)')
    if not shapely.LinearRing(P).is_simple:
        pair = find_self_intersection(P)
        if pair is None:
            raise SelfIntersectionError('polygon boundary is not simple')
        i, j, how = pair
        raise SelfIntersectionError(f'edges {i} and {j} {how}')
    if abs(area2) <= 2 * AREA_TOL:
        raise ZeroAreaError('polygon has zero area')
    return Polygon(vertices=V, orientation=1 if area2 > 0 else -1,
                   origin=origin, scale=scale, local=P)


def _check_repeated(P: FloatArray) -> None:
    """Raise RepeatedVertexError naming the first pair of coinciding vertices."""
    n = len(P)
    step = np.hypot(*(np.roll(P, -1, axis=0) - P).T)
    close = np.flatnonzero(step <= REPEAT_TOL)
    if close.size:
        i = int(close[0])
        raise RepeatedVertexError(
            f'vertices {i} and {(i + 1) % n} coincide (zero-length edge {i})')
    order = np.lexsort((P[:, 1], P[:, 0]))
    S = P[order]
    gaps = np.hypot(*(S[1:] - S[:-1]).T)
    for k in np.flatnonzero(gaps <= REPEAT_TOL):
        i, j = sorted((int(order[k]), int(order[k + 1])))
        raise RepeatedVertexError(f'vertices {i} and {j} coincide (the boundary touches itself)')


def _all_on_one_line(P: FloatArray) -> bool:
    """Tell whether every vertex is within AREA_TOL of the line from P[0] to the farthest."""
    d = P - P[0]
    far = d[np.argmax(np.hypot(*d.T))]
    dev = np.abs(far[0] * d[:, 1] - far[1] * d[:, 0]) / np.hypot(*far)
    return bool(dev.max() <= AREA_TOL)


_Coord = FloatArray | float


def _orient(ax: _Coord, ay: _Coord, bx: _Coord, by: _Coord, cx: _Coord,
            cy: _Coord) -> FloatArray:
    """Twice the signed area of triangle abc (> 0: counter-clockwise)."""
    out: FloatArray = np.asarray((bx - ax) * (cy - ay) - (by - ay) * (cx - ax), dtype=float)
    return out


def _on_seg(px: _Coord, py: _Coord, qx: _Coord, qy: _Coord, rx: _Coord, ry: _Coord) -> BoolArray:
    """Test that r lies in the bounding box of segment pq, within ORIENT_TOL (if collinear)."""
    t = ORIENT_TOL
    out: BoolArray = ((np.minimum(px, qx) - t <= rx) & (rx <= np.maximum(px, qx) + t)
                      & (np.minimum(py, qy) - t <= ry) & (ry <= np.maximum(py, qy) + t))
    return out


def find_self_intersection(P: FloatArray) -> tuple[int, int, str] | None:
    """
    Find a pair of edges of the closed polyline ``P`` that meet improperly.

    Edge ``i`` is the closed segment ``P[i] P[i+1]``.  Adjacent edges may only
    share their common vertex: they meet improperly when they fold back onto
    each other (a zero-width spike).  Non-adjacent edges must be disjoint.

    Parameters
    ----------
    P : (n, 2) float array
        The vertices, in order, no two consecutive ones equal.

    Returns
    -------
    (i, j, description) or None
        Two edges ``i < j`` that meet improperly and how (``'cross'``, ``'touch'`` or a
        fold-back at a vertex), or None when the boundary is simple.

    """
    n = len(P)
    A = P
    B = np.roll(P, -1, axis=0)
    D = B - A
    # adjacent edges i, i+1 folding back: collinear and opposite directions
    Dn = np.roll(D, -1, axis=0)
    cross = D[:, 0] * Dn[:, 1] - D[:, 1] * Dn[:, 0]
    dot = np.einsum('ij,ij->i', D, Dn)
    lens = np.hypot(*D.T) * np.hypot(*Dn.T)
    spike = np.flatnonzero((np.abs(cross) <= ORIENT_TOL * lens) & (dot < 0))
    if spike.size:
        i = int(spike[0])
        nxt = (i + 1) % n
        return (min(i, nxt), max(i, nxt),
                f'fold back onto each other at vertex {nxt} (a zero-width spike)')
    idx = np.arange(n)
    for i in range(n - 2):
        j = idx[i + 2:] if i > 0 else idx[2:n - 1]
        if j.size == 0:
            continue
        ax, ay, bx, by = A[i, 0], A[i, 1], B[i, 0], B[i, 1]
        cx, cy, dx, dy = A[j, 0], A[j, 1], B[j, 0], B[j, 1]
        o1 = _orient(ax, ay, bx, by, cx, cy)
        o2 = _orient(ax, ay, bx, by, dx, dy)
        o3 = _orient(cx, cy, dx, dy, ax, ay)
        o4 = _orient(cx, cy, dx, dy, bx, by)
        proper = (o1 * o2 < 0) & (o3 * o4 < 0)
        z1, z2, z3, z4 = (np.abs(o) <= ORIENT_TOL for o in (o1, o2, o3, o4))
        touch = ((z1 & _on_seg(ax, ay, bx, by, cx, cy)) | (z2 & _on_seg(ax, ay, bx, by, dx, dy))
                 | (z3 & _on_seg(cx, cy, dx, dy, ax, ay))
                 | (z4 & _on_seg(cx, cy, dx, dy, bx, by)))
        hit = np.flatnonzero(proper | touch)
        if hit.size:
            k = int(hit[0])
            jj = int(j[k])
            how = 'cross' if proper[k] else 'touch'
            return i, jj, how
    return None
