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

Table in the cloud (``plane=None``: fitted by RANSAC and removed) or the object alone on a given
plane; the object's points are projected onto the support plane, downsampled, cleared of
strays and other clusters, and outlined by an alpha shape (or a convex hull), simplified and
validated. The outline of a non-convex object is its silhouette (holes ignored). Everything
runs in local units (the cloud over its robust size), so that scale and far strays decide
nothing. Modes, defaults, claims, bounds and measurements: docs/inputs.md.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from ._hull import hull_polygon, restore_corners, simple_outline
from ._points import (components, grid_downsample, NEIGHBOUR_CELLS, neighbour_pairs, PER_CELL,
                      spacing)
from ._scene import (HEIGHT_SIGMAS, object_above_table, object_on_plane,
                     PLANE_THRESHOLD_RELATIVE, PLANE_THRESHOLD_SIGMAS, robust_extent,
                     ROBUST_QUANTILE)
from .support import DEFAULT_ITERATIONS, SupportPlane
from .._arrays import BoolArray, FloatArray
from .._values import FrozenArrays, plain
from ..checks import check_count, check_points, check_real
from ..errors import Grasp3Error, OutlineError
from ..polygon.plane import in_plane_axes, PlanarPolygon
from ..polygon.validation import DEFAULT_MAX_VERTICES, validate_polygon
from ..tolerances import COORDINATE_MAX, RADIUS_MIN, RADIUS_MIN_RELATIVE

__all__ = ['ALPHA_SPACINGS', 'DEFAULT_MAX_POINTS', 'HEIGHT_SIGMAS', 'MAX_INPUT_POINTS',
           'MIN_NEIGHBOURS', 'OUTLIER_RADIUS_SPACINGS', 'Outline', 'PLANE_THRESHOLD_RELATIVE',
           'PLANE_THRESHOLD_SIGMAS', 'SIMPLIFY_SIGMAS', 'SIMPLIFY_SPACINGS', 'STRAY_EXTENTS',
           'extract_outline']

#: Most points that reach the outlier removal and the hull (grid downsampling above it).
DEFAULT_MAX_POINTS = 20_000
#: Largest accepted cloud (finite points and NaN rows together): bigger ones are refused.
MAX_INPUT_POINTS = 20_000_000
#: Robust sizes (see :func:`._scene.robust_extent`).  A point farther than this from the box of
#: the cloud's 1-99 % quantiles is a stray: dropped before anything is fitted or gridded.
STRAY_EXTENTS = 4.0
#: Neighbour radius of the outlier removal and of the clusters, in median point spacings.
OUTLIER_RADIUS_SPACINGS = 4.0
#: A point with fewer neighbours than this within the radius is an outlier.
MIN_NEIGHBOURS = 2
#: Largest circumradius of the alpha shape's triangles, in median point spacings: an empty
#: half-disc of this radius at the boundary of a uniform sample has odds below 1e-3 per part
#: (4 spacings left 4.6 mm bites); concavities narrower than twice this are bridged.
ALPHA_SPACINGS = 6.0
#: The simplification tolerance is the larger of this many noise deviations and
#: ``SIMPLIFY_SPACINGS`` point spacings: the noise's and the sampling's wiggle of the alpha
#: shape, whose short edges would offer the planner normals the part does not have.
SIMPLIFY_SIGMAS = 3.0
#: See ``SIMPLIFY_SIGMAS``.
SIMPLIFY_SPACINGS = 2.0
#: Deepest cut corner restored, in point spacings, plus ``CORNER_SIGMAS`` noise deviations
#: (:func:`._hull.restore_corners`): the alpha shape's bridging (about ``ALPHA_SPACINGS``)
#: and the noise's rounding (about 2 deviations) with a margin.
CORNER_SPACINGS = 6.0
#: See ``CORNER_SPACINGS``.
CORNER_SIGMAS = 0.0
#: An edge at least this many restored depths long is a face of the part (a side of a cut
#: corner); shorter ones may be the chamfer.
CORNER_LONG = 8.0
#: The first grid cell is the projection's robust size over this times ``sqrt(max_points)``.
_GRID_START = 4.0
#: Percentile of the object's heights above the support that stands for its height.
_HEIGHT_PERCENTILE = 95.0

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
        ``points`` (finite input points), ``skipped`` (non-finite rows), ``strays`` (far
        points dropped first), ``object`` (points of the object), ``used`` (after
        downsampling), ``outliers`` (dropped as isolated or not in the largest cluster).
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
        """
        Return a JSON-ready summary.

        Returns
        -------
        dict
            The attributes but ``plane``: vertices and support as lists, numbers as floats.

        """
        return {'vertices': self.vertices.tolist(), 'support': self.support.tolist(),
                'noise': self.noise, 'tolerance': self.tolerance, 'spacing': self.spacing,
                'height': self.height, 'hull': self.hull, 'counts': dict(self.counts),
                'notes': list(self.notes)}


@dataclass(frozen=True)
class _Local:
    """The extraction's local units: ``local = (cloud - centre) / scale``."""

    centre: FloatArray
    scale: float

    @classmethod
    def of(cls, P: FloatArray) -> _Local:
        """Centre at the points' median, scale their robust size (checked against the range)."""
        big = float(np.abs(P).max())
        if big > COORDINATE_MAX:
            raise OutlineError(f'a coordinate of magnitude {plain(big)} is beyond the exact '
                               f'range (|coordinate| <= {COORDINATE_MAX:g}): rescale the cloud')
        centre = np.median(P, axis=0)
        scale = robust_extent(P - centre)
        if scale == 0.0:
            raise OutlineError('all points coincide')
        if scale < RADIUS_MIN or scale < RADIUS_MIN_RELATIVE * big:
            raise OutlineError(f'the cloud is too small ({plain(scale)} across) for its '
                               f'coordinates (up to {plain(big)}): shift or rescale it')
        return cls(centre=centre, scale=scale)

    def plane(self, plane: npt.ArrayLike) -> FloatArray:
        """Map ``[a, b, c, d]`` of the cloud's frame to local units."""
        from .support import support_plane_from_coefficients
        p = support_plane_from_coefficients(plane)
        out: FloatArray = np.append(p.normal, (p.offset + p.normal @ self.centre) / self.scale)
        return out

    def support(self, s: SupportPlane) -> FloatArray:
        """Return the local plane ``s`` as ``[a, b, c, d]`` of the cloud's frame."""
        out: FloatArray = np.append(s.normal, s.offset * self.scale - s.normal @ self.centre)
        return out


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


def _not_strays(L: FloatArray) -> BoolArray:
    """Mask of the local points within ``STRAY_EXTENTS`` robust sizes of the quantile box."""
    lo, hi = np.quantile(L, [ROBUST_QUANTILE, 1.0 - ROBUST_QUANTILE], axis=0)
    reach = STRAY_EXTENTS       # the robust size is 1 in local units
    out: BoolArray = np.all((L >= lo - reach) & (L <= hi + reach), axis=1)
    return out


def _cluster(xy: FloatArray, max_points: int) -> tuple[FloatArray, FloatArray, float, int]:
    """
    Downsample, drop isolated points, keep the largest cluster and the groups beside it.

    Returns ``(cluster, downsampled, spacing, used)`` (local units): the cluster's points, all
    downsampled points, their median spacing, the count after the first downsampling.
    """
    extent = robust_extent(xy)
    if extent == 0.0:
        raise OutlineError('the object points project onto one point of the support plane')
    # Exact duplicates go (Delaunay needs distinct points); a cloud of more than max_points
    # points is thinned on a grid, one point per cell.
    Q = np.unique(xy, axis=0) if len(xy) <= max_points else grid_downsample(
        xy, extent / (_GRID_START * math.sqrt(max_points)), max_points)[0]
    used = len(Q)
    s = spacing(Q)
    reach = max(OUTLIER_RADIUS_SPACINGS, ALPHA_SPACINGS) * s
    # At most PER_CELL points per cell of reach / NEIGHBOUR_CELLS: the pairs stay linear.
    Q = grid_downsample(Q, reach / NEIGHBOUR_CELLS, max_points, PER_CELL)[0]
    i, j = neighbour_pairs(Q, reach)
    near = np.hypot(*(Q[i] - Q[j]).T) <= OUTLIER_RADIUS_SPACINGS * s
    keep = np.flatnonzero(np.bincount(i[near], minlength=len(Q)) >= MIN_NEIGHBOURS)
    if len(keep) < 3:
        raise OutlineError(f'no cluster of points: every one of the {len(Q)} points has fewer '
                           f'than {MIN_NEIGHBOURS} neighbours within {OUTLIER_RADIUS_SPACINGS:g} '
                           'spacings')
    label = np.full(len(Q), -1)
    index = np.full(len(Q), -1)
    index[keep] = np.arange(len(keep))
    inside = near & (index[i] >= 0) & (index[j] >= 0)
    label[keep] = components(len(keep), index[i[inside]], index[j[inside]])
    main = np.bincount(label[keep]).argmax()
    # A group of the sampling's thin spot at the boundary, cut off from the cluster by a gap
    # the alpha shape bridges, is the part's too: groups within the alpha reach join.
    beside = (label[i] == main) & (label[j] >= 0)
    member = np.isin(label, np.unique(label[j[beside]])) | (label == main)
    return Q[member], Q, s, used


def _outline(C: FloatArray, scale: float, hull: Hull, ratio: float | None, s: float,
             noise: float, max_vertices: int) -> tuple[FloatArray, float, str, list[str]]:
    """
    Return the simplified hull of cluster ``C`` (local units): vertices, tolerance, hull, notes.

    Vertices and tolerance come back in cloud units; a concave outline that cannot be made
    simple falls back to the convex hull (and a note says so).
    """
    tolerance = max(SIMPLIFY_SIGMAS * noise, SIMPLIFY_SPACINGS * s)
    try:
        V, tol, notes = simple_outline(hull_polygon(C, hull, ALPHA_SPACINGS * s, ratio),
                                       tolerance, max_vertices, scale)
        if hull == 'concave' and ratio is None:
            V = _restored(V, CORNER_SPACINGS * s + CORNER_SIGMAS * noise, scale, max_vertices)
        return V * scale, tol * scale, hull, notes
    except Grasp3Error as exc:
        if hull == 'convex':
            raise
        note = f'the concave outline was not a simple polygon ({exc}): convex hull taken'
    V, tol, notes = simple_outline(hull_polygon(C, 'convex', 0.0), tolerance, max_vertices,
                                   scale)
    return V * scale, tol * scale, 'convex', [note] + notes


def _restored(V: FloatArray, depth: float, scale: float, max_vertices: int) -> FloatArray:
    """Return ``V`` with its cut corners restored, when that leaves it a valid polygon."""
    W = restore_corners(V, CORNER_LONG * depth, depth)
    if len(W) == len(V):
        return V
    try:
        validate_polygon(W * scale, max_vertices=max_vertices)
    except Grasp3Error:
        return V        # a restored corner that crosses another edge: keep the chamfers
    return W


def _options(noise: object, hull: object, ratio: object, min_height: object,
             max_points: object, max_vertices: object, iterations: object,
             seed: object) -> dict[str, Any]:
    """Check the keyword arguments of :func:`extract_outline`; return them, clean."""
    if hull not in ('concave', 'convex'):
        raise OutlineError(f"hull must be 'concave' or 'convex', got {plain(hull)}")
    real = {'noise': noise, 'ratio': ratio, 'min_height': min_height}
    out: dict[str, Any] = {
        k: None if v is None else check_real(v, k, minimum=0.0,
                                             maximum=1.0 if k == 'ratio' else None,
                                             error=OutlineError) for k, v in real.items()}
    out['hull'] = hull
    out['max_points'] = check_count(max_points, 'max_points', minimum=3, error=OutlineError)
    out['max_vertices'] = check_count(max_vertices, 'max_vertices', minimum=3,
                                      error=OutlineError)
    out['ransac'] = {'iterations': check_count(iterations, 'iterations', minimum=1,
                                               error=OutlineError),
                     'seed': check_count(seed, 'seed', minimum=0, error=OutlineError),
                     'max_points': out['max_points']}
    return out


def _support(L: FloatArray, local: _Local, plane: npt.ArrayLike | None,
             o: dict[str, Any]) -> tuple[SupportPlane, BoolArray, float]:
    """Return the support plane, the object's points and the noise, in local units."""
    noise = None if o['noise'] is None else o['noise'] / local.scale
    min_height = None if o['min_height'] is None else o['min_height'] / local.scale
    if plane is None:
        return object_above_table(L, noise, min_height, o['ransac'])
    return object_on_plane(L, local.plane(plane), noise, min_height, o['ransac'])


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
        The cloud [any length unit: the outputs are in it]; NaN/inf rows are skipped; (n, 2)
        points are in-plane already (support z = 0, ``plane`` None).
    plane : [a, b, c, d] or None
        The support plane ``a x + b y + c z + d = 0`` of a cloud of the object alone; None:
        the cloud holds the table (RANSAC).
    noise : float or None
        The points' noise standard deviation [cloud units]; None: estimated.
    hull : 'concave' or 'convex'
        The alpha shape (the silhouette) or the convex hull.
    ratio : float or None
        Use shapely's ``concave_hull`` with this ratio instead of the alpha shape.
    min_height : float or None
        Points at most this high above the support are not the object's [cloud units].
    max_points, max_vertices, iterations : int
        Most points reaching the hull, outline vertices, RANSAC candidates.
    seed : int
        RANSAC's seed: the result is deterministic.

    Returns
    -------
    Outline
        The validated polygon in the support plane's coordinates, and how it was found.

    Raises
    ------
    OutlineError
        Too few points, no object above the table, a bad parameter, coordinates out of the
        exact range (defaults and claims: docs/inputs.md).

    Examples
    --------
    >>> g = np.mgrid[0:1:41j, 0:1:41j].reshape(2, -1).T
    >>> out = extract_outline(np.column_stack([g, np.ones(len(g))]), plane=[0, 0, 1, 0],
    ...                       noise=0.0, hull='convex')
    >>> len(out.vertices), round(float(out.height), 3)
    (4, 0.5)

    """
    o = _options(noise, hull, ratio, min_height, max_points, max_vertices, iterations, seed)
    P, skipped = _finite_points(points)
    if len(P) < 3:
        raise OutlineError(f'an outline needs at least 3 finite points, got {len(P)}')
    flat = P.shape[1] == 2
    if flat:
        if plane is not None:
            raise OutlineError('2-D points are in-plane already: give no plane')
        P, plane = np.column_stack([P, np.zeros(len(P))]), [0.0, 0.0, 1.0, 0.0]
        o['noise'] = 0.0 if o['noise'] is None else o['noise']
    local = _Local.of(P)
    L = (P - local.centre) / local.scale
    near = _not_strays(L)
    support, obj, noise_local = _support(L[near], local, plane, o)
    return _finish(L[near][obj], support, local, flat, noise_local, o,
                   {'points': int(len(P)), 'skipped': skipped,
                    'strays': int(len(P) - np.count_nonzero(near)),
                    'object': int(np.count_nonzero(obj))})


def _finish(obj: FloatArray, support: SupportPlane, local: _Local, flat: bool,
            noise: float, o: dict[str, Any], counts: dict[str, int]) -> Outline:
    """Project the object's local points, outline them, and map back to cloud units."""
    h = support.distance(obj)
    height = 0.5 * max(0.0, float(np.percentile(h, _HEIGHT_PERCENTILE)))
    axes = in_plane_axes(support.normal)
    centroid = obj.mean(axis=0)
    foot = centroid - (float(centroid @ support.normal) + support.offset) * support.normal
    # 2-D input keeps its own coordinates; 3-D ones are relative to the object's foot point.
    origin = -local.centre / local.scale if flat else foot + height * support.normal
    C, Q, s, used = _cluster((obj - origin) @ axes[:2].T, o['max_points'])
    V, tol, kind, notes = _outline(C, local.scale, o['hull'], o['ratio'], s, noise,
                                   o['max_vertices'])
    origin_cloud = np.zeros(3) if flat else local.centre + local.scale * origin
    plane_polygon = PlanarPolygon(points=origin_cloud + V @ axes[:2], origin=origin_cloud,
                                  axes=axes, xy=V, deviation=0.0)
    counts.update(used=used, outliers=int(len(Q) - len(C)))
    return Outline(vertices=V, plane=plane_polygon, support=local.support(support),
                   noise=noise * local.scale, tolerance=tol, spacing=s * local.scale,
                   height=height * local.scale, hull=kind, counts=counts, notes=tuple(notes))
