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
The outline of an in-plane point cluster: alpha shape (or convex hull), then simplification.

The alpha shape is the union of the Delaunay triangles whose circumradius is at most ``alpha``
(Edelsbrunner, Kirkpatrick and Seidel 1983); its outer boundary is the outline. Bounds and
measurements: docs/inputs.md, "Outline extraction".
"""

from __future__ import annotations

import math

import numpy as np
import shapely

from .._arrays import FloatArray
from ..errors import OutlineError
from ..polygon.validation import validate_polygon
from ..tolerances import CORNER_PARALLEL_TOL, CORNER_SIN_MIN

__all__ = ['CORNER_REACH', 'MAX_COARSENINGS', 'alpha_shape', 'hull_polygon', 'restore_corners',
           'simple_outline']

#: Restored depths.  A restored corner lies at most this far from the chamfer it replaces;
#: a notch tip of half-opening ``t`` up to ``1 / sin(t) - 1`` depths more (how far a disc of
#: the restored depth's radius stays out of it: the alpha shape's bridge).
CORNER_REACH = 2.0
#: Simplification retries, each at twice the tolerance, to meet ``max_vertices``.
MAX_COARSENINGS = 64


def _largest_exterior(geom: object, what: str) -> shapely.Polygon:
    """Return the outer ring, as a polygon, of the largest polygon in ``geom``."""
    parts = [g for g in shapely.get_parts(geom) if isinstance(g, shapely.Polygon)]
    parts = [g for g in parts if g.area > 0.0]
    if not parts:
        raise OutlineError(f'the points span no area in the support plane ({what})')
    return shapely.Polygon(max(parts, key=lambda g: g.area).exterior)


def alpha_shape(points: FloatArray, alpha: float) -> shapely.Polygon:
    """
    Return the outer boundary of the alpha shape of in-plane points, as a polygon.

    Parameters
    ----------
    points : (m, 2) float64 array
        Distinct points (m >= 3).
    alpha : float
        Largest circumradius of a kept Delaunay triangle [same unit as ``points``].

    Returns
    -------
    shapely.Polygon
        The exterior of the largest (by area) component of the kept triangles' union; holes
        and smaller components are dropped.

    Raises
    ------
    OutlineError
        No triangle is kept (all points on one line, or ``alpha`` below every circumradius).

    """
    triangles = shapely.get_parts(shapely.delaunay_triangles(shapely.multipoints(points)))
    if len(triangles) == 0:
        raise OutlineError('the points span no area in the support plane (all on one line)')
    corners = shapely.get_coordinates(triangles).reshape(-1, 4, 2)[:, :3]
    a, b, c = corners[:, 0], corners[:, 1], corners[:, 2]
    la, lb, lc = (np.hypot(*(q - p).T) for p, q in ((b, c), (c, a), (a, b)))
    area2 = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    # R = la lb lc / (4 area) <= alpha, without dividing by a zero area
    keep = la * lb * lc <= 2.0 * alpha * area2
    return _largest_exterior(shapely.coverage_union_all(triangles[keep]), 'no triangle kept')


def hull_polygon(points: FloatArray, kind: str, alpha: float,
                 ratio: float | None = None) -> shapely.Polygon:
    """
    Return the hull of in-plane points: alpha shape, GEOS concave hull or convex hull.

    Parameters
    ----------
    points : (m, 2) float64 array
        The cluster's points.
    kind : 'concave' or 'convex'
        The outline asked for.
    alpha : float
        The alpha shape's largest circumradius (``kind='concave'`` without ``ratio``).
    ratio : float or None
        Use shapely's ``concave_hull`` with this ratio instead of the alpha shape.

    Returns
    -------
    shapely.Polygon
        Outer boundary only (no holes).

    """
    mp = shapely.multipoints(points)
    if kind == 'convex':
        return _largest_exterior(shapely.convex_hull(mp), 'all on one line')
    if ratio is not None:
        return _largest_exterior(shapely.concave_hull(mp, ratio=ratio, allow_holes=False),
                                 'all on one line')
    return alpha_shape(points, alpha)


def simple_outline(poly: shapely.Polygon, tolerance: float, max_vertices: int,
                   unit: float = 1.0) -> tuple[FloatArray, float, list[str]]:
    """
    Simplify ``poly`` until it is a valid polygon of at most ``max_vertices`` vertices.

    Parameters
    ----------
    poly : shapely.Polygon
        The hull.
    tolerance : float
        First Douglas-Peucker tolerance (topology preserved); doubled on each retry.
    max_vertices : int
        Most vertices of the result.
    unit : float
        Length of one unit of ``poly`` in the caller's units: the result is validated, and
        the note worded, in those (the work stays in ``poly``'s units, where squares of
        lengths neither overflow nor underflow).

    Returns
    -------
    vertices : (k, 2) float64 array
        Counter-clockwise, in ``poly``'s units; ``vertices * unit`` is checked by
        :func:`grasp3_core.validate_polygon`.
    tolerance : float
        The tolerance used, in ``poly``'s units.
    notes : list of str
        Says so when the tolerance had to grow.

    Raises
    ------
    Grasp3Error
        No simple polygon within :data:`MAX_COARSENINGS` retries (the caller falls back to
        the convex hull), or what :func:`validate_polygon` finds.

    """
    tol = tolerance
    for _ in range(MAX_COARSENINGS):
        simple = shapely.simplify(poly, tol, preserve_topology=True)
        if isinstance(simple, shapely.Polygon) and not simple.is_empty:
            simple = shapely.geometry.polygon.orient(shapely.Polygon(simple.exterior))
            V = np.asarray(simple.exterior.coords)[:-1]
            if len(V) <= max_vertices:
                validate_polygon(V * unit, max_vertices=max_vertices)
                notes = [] if tol == tolerance else [
                    f'simplified at {tol * unit:.6g} instead of {tolerance * unit:.6g} to '
                    f'stay within {max_vertices} vertices']
                return V, tol, notes
        tol *= 2.0
    raise OutlineError(f'no outline of at most {max_vertices} vertices')


def _line_meet(p: FloatArray, d: FloatArray, q: FloatArray, e: FloatArray) -> FloatArray | None:
    """Return the meeting point of the lines ``p + t d`` and ``q + u e`` (None if parallel)."""
    cross = float(d[0] * e[1] - d[1] * e[0])
    if abs(cross) <= CORNER_PARALLEL_TOL * float(np.hypot(*d) * np.hypot(*e)):
        return None
    t = float((q - p)[0] * e[1] - (q - p)[1] * e[0]) / cross
    out: FloatArray = p + t * d
    return out


def _line_distance(p: FloatArray, a: FloatArray, b: FloatArray) -> float:
    """Distance of point ``p`` from the line through ``a`` and ``b``."""
    d = b - a
    return abs(float(d[0] * (p - a)[1] - d[1] * (p - a)[0])) / float(np.hypot(*d))


def _corner(W: list[FloatArray], k: int, m: int, depth: float) -> FloatArray | None:
    """Return where edges ``k`` and ``k + m`` meet, if the chain between hugs their lines."""
    n = len(W)
    a0, a1 = W[k], W[(k + 1) % n]
    b0, b1 = W[(k + m) % n], W[(k + m + 1) % n]
    x = _line_meet(a1, a1 - a0, b0, b1 - b0)
    if x is None or float((x - a1) @ (a1 - a0)) < -depth * float(np.hypot(*(a1 - a0))) \
            or float((b0 - x) @ (b1 - b0)) < -depth * float(np.hypot(*(b1 - b0))):
        return None     # the lines meet behind the chain: not a cut corner
    chain = [W[(k + j) % n] for j in range(1, m + 1)]
    if max(min(_line_distance(p, a0, a1), _line_distance(p, b0, b1)) for p in chain) > depth:
        return None
    u, v = a0 - a1, b1 - b0
    reach = CORNER_REACH * depth
    if float((a1 - a0)[0] * v[1] - (a1 - a0)[1] * v[0]) < 0:    # a notch tip (reflex)
        cos = float(u @ v) / float(np.hypot(*u) * np.hypot(*v))
        half = 0.5 * math.acos(max(-1.0, min(1.0, cos)))      # half the notch's opening
        reach += depth * max(0.0, 1.0 / max(math.sin(half), CORNER_SIN_MIN) - 1.0)
    if shapely.distance(shapely.Point(x), shapely.LineString([a1, *chain, b0])) > reach:
        return None     # the corner would reach farther than any cut it restores
    return x


def restore_corners(V: FloatArray, long: float, depth: float) -> FloatArray:
    """
    Replace the chain of short edges between two long edges by the long edges' meeting point.

    Sampling cuts a polygon's sharp corners and bridges the tips of its notches: the outline
    then has a chamfer whose normals no face of the part has. A chain of edges shorter than
    ``long`` between two edges at least ``long`` long is replaced by the point where the two
    long edges' lines meet, ahead of both, when every vertex of the chain lies within
    ``depth`` of one of the two lines (a cut corner, not a rounded end or a curve).

    Parameters
    ----------
    V : (n, 2) float64 array
        A simple polygon, counter-clockwise.
    long : float
        Shortest edge that counts as a face of the part [same unit as ``V``].
    depth : float
        Deepest cut restored.

    Returns
    -------
    (m, 2) float64 array
        ``m <= n``; the caller validates it (and keeps ``V`` if it is not simple).

    """
    W = [np.asarray(v, dtype=np.float64) for v in V]
    k = 0
    while k < len(W) and len(W) > 3:
        n = len(W)
        length = [float(np.hypot(*(W[(j + 1) % n] - W[j]))) for j in range(n)]
        m = 1
        while m < n and length[(k + m) % n] < long:
            m += 1
        x = _corner(W, k, m, depth) if length[k] >= long and 1 < m < n - 1 else None
        if x is None:
            k += 1
            continue
        drop = [(k + j) % n for j in range(2, m + 1)]
        W[(k + 1) % n] = x
        W = [w for j, w in enumerate(W) if j not in drop]
        k = 0 if any(j < k for j in drop) else k
    out: FloatArray = np.asarray(W)
    return out
