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
The outline polygon of one object's 3-D points: what a planner needs from a point cloud.

Two modes. **Table in the cloud** (``plane=None``): the support plane is fitted robustly
(RANSAC, :mod:`.support`), its inliers are removed, and the object is what lies above it (on
the side with more points). **Object alone, plane given** (``plane=[a, b, c, d]`` in the
cloud's frame): every point is the object's. The object's points are projected onto the
support plane; the projection is downsampled on a grid (at most ``max_points`` points go on),
isolated points are dropped (radius outlier removal) and only the largest connected cluster is
kept; its concave hull (shapely's ``concave_hull``; a convex hull on request) is simplified at a
tolerance tied to the noise and checked with :func:`grasp3_core.validate_polygon`.

The outline of a non-convex object seen from above is its *silhouette*: the outer boundary of
the projection of everything above the table, where fingers moving in the support plane meet
it. Holes are ignored (fingers reach the outer boundary only), and so are concavities narrower
than the hull's edge length. Derivations, defaults and bounds: docs/inputs.md.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any, Literal

import numpy as np
import numpy.typing as npt
import shapely

from ._points import components, grid_downsample, NEIGHBOUR_CELLS, neighbour_pairs, spacing
from .support import (DEFAULT_ITERATIONS, fit_support_plane, support_plane_from_coefficients,
                      SupportPlane)
from .._arrays import BoolArray, FloatArray
from .._values import FrozenArrays
from ..checks import check_count, check_points, check_real
from ..errors import Grasp3Error, OutlineError
from ..polygon.plane import in_plane_axes, PlanarPolygon
from ..polygon.validation import DEFAULT_MAX_VERTICES, validate_polygon

__all__ = ['DEFAULT_MAX_POINTS', 'HULL_LENGTH_SPACINGS', 'MAX_INPUT_POINTS', 'MIN_NEIGHBOURS',
           'OUTLIER_RADIUS_SPACINGS', 'Outline', 'PLANE_THRESHOLD_RELATIVE', 'SIMPLIFY_SIGMAS',
           'SIMPLIFY_SPACINGS',
           'extract_outline']

#: Most points that reach the outlier removal and the hull (grid downsampling above it).
DEFAULT_MAX_POINTS = 20_000
#: Largest accepted cloud (finite points and NaN rows together): bigger ones are refused.
MAX_INPUT_POINTS = 20_000_000
#: Dimensionless (times the cloud's bounding-box diagonal).  Inlier band of the RANSAC table
#: fit, and the least height of an object above it, when no ``noise`` is given.
PLANE_THRESHOLD_RELATIVE = 0.01
#: Inlier band of the table fit when ``noise`` is given, in noise standard deviations.
PLANE_THRESHOLD_SIGMAS = 3.0
#: Least height of the object above the table, in the table's noise deviations (and at
#: least the inlier band), when no ``min_height`` is given.
HEIGHT_SIGMAS = 5.0
#: Neighbour radius of the outlier removal and of the clusters, in median point spacings.
OUTLIER_RADIUS_SPACINGS = 4.0
#: A point with fewer neighbours than this within the radius is an outlier.
MIN_NEIGHBOURS = 2
#: Longest boundary edge of the concave hull, in median point spacings (when ``ratio`` is
#: None): gaps between points up to this long are bridged, longer ones are concavities.
HULL_LENGTH_SPACINGS = 15.0
#: The simplification tolerance is the larger of this many noise deviations and
#: ``SIMPLIFY_SPACINGS`` point spacings.
SIMPLIFY_SIGMAS = 3.0
#: See ``SIMPLIFY_SIGMAS``: the sampling's own wiggle of a hull is about half a spacing.
SIMPLIFY_SPACINGS = 2.0
#: The first grid cell is the projection's diagonal over this times ``sqrt(max_points)``.
_GRID_START = 4.0
#: Percentile of the object's heights above the support that stands for its height.
_HEIGHT_PERCENTILE = 95.0
#: Simplification retries, each at twice the tolerance, to meet ``max_vertices``.
_MAX_COARSENINGS = 64

Hull = Literal['concave', 'convex']


@dataclass(frozen=True, eq=False)
class Outline(FrozenArrays):
    """
    The extracted outline and how it was found.

    A value: read-only arrays, ``==`` by value, not hashable.

    Attributes
    ----------
    vertices : (k, 2) float64 array
        The outline, counter-clockwise, in the support plane's in-plane coordinates
        (``plane.xy``); a valid simple polygon (:func:`grasp3_core.validate_polygon`).
    plane : PlanarPolygon
        The outline in the cloud's frame: ``plane.points`` are its vertices in 3-D, at half the
        object's height above the support (mid-height of an extruded part's sides, where the
        fingers push); ``plane.to_space`` maps planned contacts back to the cloud's frame.
    support : (4,) float64 array
        The support plane ``[a, b, c, d]``, unit normal pointing to the object.
    noise : float
        Noise standard deviation used [cloud units]: given, or estimated (the robust deviation
        of the table's residuals; with a given plane, of the object's own dominant plane).
    tolerance : float
        The simplification tolerance [cloud units].
    spacing : float
        Median point spacing after downsampling [cloud units].
    height : float
        Height of the outline's plane above the support [cloud units].
    hull : 'concave' or 'convex'
        The hull taken (``convex`` also when a concave outline could not be made simple).
    counts : dict
        ``points`` (finite input points), ``skipped`` (non-finite rows), ``object`` (points of
        the object), ``used`` (after downsampling), ``outliers`` (dropped as isolated or not in
        the largest cluster).
    notes : tuple of str
        What the caller should know (the convex fallback, a coarser simplification).

    """

    vertices: FloatArray
    plane: PlanarPolygon
    support: FloatArray
    noise: float
    tolerance: float
    spacing: float
    height: float
    hull: str
    counts: dict[str, int]
    notes: tuple[str, ...] = ()

    _array_fields = ('vertices', 'support')

    def to_dict(self) -> dict[str, Any]:
        """Return a JSON-ready summary (vertices as lists, numbers as Python floats)."""
        return {'vertices': self.vertices.tolist(), 'support': self.support.tolist(),
                'noise': self.noise, 'tolerance': self.tolerance, 'spacing': self.spacing,
                'height': self.height, 'hull': self.hull, 'counts': dict(self.counts),
                'notes': list(self.notes)}


def _finite_points(points: object) -> tuple[FloatArray, int]:
    """Return the finite rows of an (n, 3) or (n, 2) point set and the number skipped."""
    if isinstance(points, np.ndarray) and points.ndim == 2 and points.shape[1] in (2, 3):
        dim = points.shape[1]
    else:
        try:
            dim = 3 if len(points[0]) == 3 else 2   # type: ignore[index]
        except (TypeError, IndexError, KeyError):
            dim = 3
    size = len(points) if hasattr(points, '__len__') else 0
    if size > MAX_INPUT_POINTS:
        raise OutlineError(f'{size} points, more than the limit of {MAX_INPUT_POINTS} '
                           '(downsample the cloud first)')
    P = check_points(points, 'points', dim=dim, error=OutlineError)
    finite = np.isfinite(P).all(axis=1)
    return P[finite], int(len(P) - np.count_nonzero(finite))


def _diagonal(P: FloatArray) -> float:
    return float(np.linalg.norm(np.ptp(P, axis=0))) if len(P) else 0.0


def _surrounded(table: SupportPlane, P: FloatArray, off: BoolArray) -> float:
    """Fraction of the off-plane points whose projection lies in the hull of the inliers."""
    axes = in_plane_axes(table.normal)
    hull = shapely.convex_hull(shapely.multipoints(P[table.inliers] @ axes[:2].T))
    xy = P[off] @ axes[:2].T
    return float(np.mean(shapely.contains_xy(hull, xy[:, 0], xy[:, 1]))) if len(xy) else 0.0


def _object_above_table(P: FloatArray, noise: float | None, min_height: float | None,
                        iterations: int, max_points: int,
                        seed: int) -> tuple[SupportPlane, BoolArray, float]:
    """Fit the table, orient its normal to the object; return (plane, object mask, noise)."""
    extent = _diagonal(P)
    if extent == 0.0:
        raise OutlineError('all points coincide')
    threshold = (PLANE_THRESHOLD_SIGMAS * noise if noise else PLANE_THRESHOLD_RELATIVE * extent)
    table = fit_support_plane(P, threshold=threshold, iterations=iterations,
                              max_points=max_points, seed=seed)
    # Above the band, the table's own noise leaves no point (a 5-sigma tail: 3e-7).
    band = max(threshold, HEIGHT_SIGMAS * table.noise) if min_height is None else min_height
    off = np.abs(table.distance(P)) > band
    # The table surrounds the object: the off-plane points project inside its inliers' hull.
    # A large top face (as many points as the table) can be the dominant plane instead: then
    # the table is the dominant plane of the remaining points.
    if np.count_nonzero(off) >= 3 and _surrounded(table, P, off) < 0.5:
        other = fit_support_plane(P[off], threshold=threshold, iterations=iterations,
                                  max_points=max_points, seed=seed)
        inliers = np.abs(other.distance(P)) <= threshold
        other = SupportPlane(normal=other.normal, offset=other.offset, inliers=inliers,
                             noise=other.noise)
        other_off = np.abs(other.distance(P)) > band
        if _surrounded(other, P, other_off) > _surrounded(table, P, off):
            table = other
    h = table.distance(P)
    above, below = int(np.count_nonzero(h > band)), int(np.count_nonzero(h < -band))
    if below > above:
        table = SupportPlane(normal=-table.normal, offset=-table.offset,
                             inliers=table.inliers, noise=table.noise)
        h = -h
    obj = h > band
    if np.count_nonzero(obj) < 3:
        raise OutlineError(
            f'no object above the support plane: {int(np.count_nonzero(obj))} of {len(P)} '
            f'points are more than {band:.6g} above the fitted plane (for a cloud of the '
            'object alone, give its support plane)')
    return table, obj, table.noise if noise is None else noise


def _object_on_plane(P: FloatArray, plane: npt.ArrayLike, noise: float | None,
                     min_height: float | None, iterations: int, max_points: int,
                     seed: int) -> tuple[SupportPlane, BoolArray, float]:
    support = support_plane_from_coefficients(plane)
    h = support.distance(P)
    if np.median(h) < 0:
        support = SupportPlane(normal=-support.normal, offset=-support.offset,
                               inliers=support.inliers, noise=support.noise)
        h = -h
    obj = np.ones(len(P), dtype=bool) if min_height is None else h > min_height
    if np.count_nonzero(obj) < 3:
        raise OutlineError(f'only {int(np.count_nonzero(obj))} points more than {min_height:g} '
                           'above the given plane (an outline needs 3)')
    if noise is None:
        extent = _diagonal(P[obj])
        if extent == 0.0:
            raise OutlineError('all points coincide')
        own = fit_support_plane(P[obj], threshold=PLANE_THRESHOLD_RELATIVE * extent,
                                iterations=iterations, max_points=max_points, seed=seed)
        noise = own.noise
    return support, obj, noise


def _hull(Q: FloatArray, kind: Hull, ratio: float | None, length: float) -> shapely.Polygon:
    """Return the hull polygon of ``Q`` (outer boundary only)."""
    mp = shapely.multipoints(Q)
    if kind == 'convex':
        geom = shapely.convex_hull(mp)
    else:
        if ratio is None:
            edges = shapely.get_parts(shapely.delaunay_triangles(mp, only_edges=True))
            lengths = shapely.length(edges)
            lo, hi = float(lengths.min()), float(lengths.max())
            ratio = 1.0 if hi <= lo else min(1.0, max(0.0, (length - lo) / (hi - lo)))
        geom = shapely.concave_hull(mp, ratio=ratio, allow_holes=False)
    if isinstance(geom, shapely.MultiPolygon):
        geom = max(geom.geoms, key=lambda g: g.area)
    if not isinstance(geom, shapely.Polygon) or geom.area <= 0.0:
        raise OutlineError('the points span no area in the support plane (all on one line)')
    return shapely.Polygon(geom.exterior)


def _simple_outline(poly: shapely.Polygon, tolerance: float,
                    max_vertices: int) -> tuple[FloatArray, float, list[str]]:
    """Simplify until valid and at most ``max_vertices``; raise Grasp3Error if it cannot."""
    notes: list[str] = []
    tol = tolerance
    for _ in range(_MAX_COARSENINGS):
        simple = shapely.simplify(poly, tol, preserve_topology=True)
        if isinstance(simple, shapely.Polygon) and not simple.is_empty:
            simple = shapely.orient_polygons(simple) if hasattr(shapely, 'orient_polygons') \
                else shapely.geometry.polygon.orient(simple)
            V = np.asarray(simple.exterior.coords)[:-1]
            if len(V) <= max_vertices:
                validate_polygon(V, max_vertices=max_vertices)
                if tol > tolerance:
                    notes.append(f'simplified at {tol:.6g} instead of {tolerance:.6g} to stay '
                                 f'within {max_vertices} vertices')
                return V, tol, notes
        tol *= 2.0
    raise OutlineError(f'no outline of at most {max_vertices} vertices')


def extract_outline(points: object, *, plane: npt.ArrayLike | None = None,
                    noise: float | None = None, hull: Hull = 'concave',
                    ratio: float | None = None, min_height: float | None = None,
                    max_points: int = DEFAULT_MAX_POINTS,
                    max_vertices: int = DEFAULT_MAX_VERTICES,
                    iterations: int = DEFAULT_ITERATIONS, seed: int = 0) -> Outline:
    """
    Extract the outline polygon of one object from its 3-D points (or 2-D in-plane points).

    Parameters
    ----------
    points : (n, 3) or (n, 2) array-like of float
        The cloud, in its frame [any length unit: the outputs are in it]. Rows with a NaN or
        infinite coordinate are skipped (a depth camera's missing returns). (n, 2) points are
        in-plane already (``plane`` must then be None; the support is z = 0).
    plane : [a, b, c, d] or None
        None: the cloud holds the table, fitted by RANSAC (the largest plane). Four numbers:
        the support plane ``a x + b y + c z + d = 0`` of a cloud of the object alone.
    noise : float or None
        Standard deviation of the points' noise [cloud units], assumed isotropic; None:
        estimated (see :class:`Outline`). It sets the simplification and the table band.
    hull : 'concave' or 'convex'
        The convex hull ignores every concavity (robust, and enough for convex parts).
    ratio : float or None
        shapely's ``concave_hull`` ratio in [0, 1] (0: most concave, 1: convex); None: chosen
        so that the longest boundary edge is ``HULL_LENGTH_SPACINGS`` point spacings.
    min_height : float or None
        Points at most this high above the support are not the object's. None: the larger of
        the table's inlier band and ``HEIGHT_SIGMAS`` times its noise (table mode), no limit
        (given plane).
    max_points : int
        Most points reaching outlier removal and the hull (grid downsampling above it).
    max_vertices : int
        Most outline vertices (the simplification coarsens until it holds).
    iterations : int
        Most RANSAC candidates.
    seed : int
        RANSAC's seed: the result is deterministic.

    Returns
    -------
    Outline

    Raises
    ------
    OutlineError
        Too few points, no object above the table, a bad ``plane`` or parameter.
    InvalidPolygonError
        Never for a returned outline: it is validated (an outline that cannot be made simple
        falls back to the convex hull).

    Examples
    --------
    >>> g = np.mgrid[0:1:41j, 0:1:41j].reshape(2, -1).T
    >>> out = extract_outline(np.column_stack([g, np.ones(len(g))]), plane=[0, 0, 1, 0],
    ...                       noise=0.0, hull='convex')
    >>> len(out.vertices), round(float(out.height), 3)
    (4, 0.5)

    """
    if hull not in ('concave', 'convex'):
        raise OutlineError(f"hull must be 'concave' or 'convex', got {hull!r}")
    if noise is not None:
        noise = check_real(noise, 'noise', minimum=0.0, error=OutlineError)
    if ratio is not None:
        ratio = check_real(ratio, 'ratio', minimum=0.0, maximum=1.0, error=OutlineError)
    if min_height is not None:
        min_height = check_real(min_height, 'min_height', minimum=0.0, error=OutlineError)
    max_points = check_count(max_points, 'max_points', minimum=3, error=OutlineError)
    max_vertices = check_count(max_vertices, 'max_vertices', minimum=3, error=OutlineError)
    iterations = check_count(iterations, 'iterations', minimum=1, error=OutlineError)
    seed = check_count(seed, 'seed', minimum=0, error=OutlineError)
    P, skipped = _finite_points(points)
    if len(P) < 3:
        raise OutlineError(f'an outline needs at least 3 finite points, got {len(P)}')
    if P.shape[1] == 2:
        if plane is not None:
            raise OutlineError('2-D points are in-plane already: give no plane')
        P = np.column_stack([P, np.zeros(len(P))])
        plane = [0.0, 0.0, 1.0, 0.0]
        noise = 0.0 if noise is None else noise
        flat = True
    else:
        flat = False
    if plane is None:
        support, obj, noise = _object_above_table(P, noise, min_height, iterations,
                                                  max_points, seed)
    else:
        support, obj, noise = _object_on_plane(P, plane, noise, min_height, iterations,
                                               max_points, seed)
    obj_points = P[obj]
    h = support.distance(obj_points)
    height = 0.5 * max(0.0, float(np.percentile(h, _HEIGHT_PERCENTILE)))
    axes = in_plane_axes(support.normal)
    centroid = obj_points.mean(axis=0)
    foot = centroid - (float(centroid @ support.normal) + support.offset) * support.normal
    # 2-D input keeps its own coordinates; 3-D ones are relative to the object's foot point.
    origin = np.zeros(3) if flat else foot + height * support.normal
    xy = (obj_points - origin) @ axes[:2].T
    extent = _diagonal(xy)
    if extent == 0.0:
        raise OutlineError('the object points project onto one point of the support plane')
    cell0 = extent / (_GRID_START * math.sqrt(max_points))
    Q, cell = grid_downsample(xy, cell0, max_points)
    used = len(Q)
    s = spacing(Q)
    radius = OUTLIER_RADIUS_SPACINGS * s
    if cell < radius / NEIGHBOUR_CELLS:
        Q, cell = grid_downsample(Q, radius / NEIGHBOUR_CELLS, max_points)
    i, j = neighbour_pairs(Q, radius)
    count = np.bincount(i, minlength=len(Q))
    keep = np.flatnonzero(count >= MIN_NEIGHBOURS)
    if len(keep) < 3:
        raise OutlineError(f'no cluster of points: every one of the {len(Q)} points has fewer '
                           f'than {MIN_NEIGHBOURS} neighbours within {radius:.6g}')
    index = np.full(len(Q), -1)
    index[keep] = np.arange(len(keep))
    inside = (index[i] >= 0) & (index[j] >= 0)
    labels = components(len(keep), index[i[inside]], index[j[inside]])
    biggest = np.bincount(labels).argmax()
    C = Q[keep[labels == biggest]]
    tolerance = max(SIMPLIFY_SIGMAS * noise, SIMPLIFY_SPACINGS * s)
    notes: list[str] = []
    kind: str = hull
    try:
        V, tol, more = _simple_outline(_hull(C, hull, ratio, HULL_LENGTH_SPACINGS * s),
                                       tolerance, max_vertices)
    except Grasp3Error as exc:
        if hull == 'convex':
            raise
        V, tol, more = _simple_outline(_hull(C, 'convex', None, 0.0), tolerance, max_vertices)
        kind = 'convex'
        notes.append(f'the concave outline was not a simple polygon ({exc}): convex hull taken')
    notes.extend(more)
    plane_polygon = PlanarPolygon(points=origin + V @ axes[:2], origin=origin, axes=axes, xy=V,
                                  deviation=0.0)
    counts = {'points': int(len(P)), 'skipped': skipped, 'object': int(len(obj_points)),
              'used': used, 'outliers': int(len(Q) - len(C))}
    return Outline(vertices=V, plane=plane_polygon, support=support.coefficients, noise=noise,
                   tolerance=tol, spacing=s, height=height, hull=kind, counts=counts,
                   notes=tuple(notes))
