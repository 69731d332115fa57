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
Grasps concurrent at a known point: fixed centre and circular convex parts (paper, VI.B).

Through a known point c the feasible edges are those whose open slab holds c, and the best
grasp is the best triple of their normals (:func:`~.circular.best_triple_on_circle`, O(n)
after a sort): :func:`solve_fixed_center`. When all open slabs share a point (a *circular*
polygon, :func:`~grasp3_core.geometry.lp.common_slab_point`) every triple is feasible and the
optimum is the best triple of all normals: :func:`solve_circular`; :func:`is_circular_convex`
recognises the paper's circular convex polygons. Local frame inside, input coordinates out;
why: docs/circular.md, "Grasps through a known point".
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import numpy.typing as npt

from .circular import best_triple_on_circle
from .._arrays import FloatArray, IntArray
from .._values import plain
from ..checks import check_points
from ..errors import InvalidCenterError
from ..geometry.lp import common_slab_point, largest_disk
from ..geometry.slabs import Slabs
from ..polygon import Polygon, validate_polygon
from ..polygon.validation import check_finite
from ..result import best_grasp, grasp_at_center, GraspResult, no_grasp
from ..tolerances import CONVEX_TOL, COORDINATE_MAX, SLAB_TOL

__all__ = [
    'active_edges_at',
    'check_center',
    'common_slab_point',
    'is_circular_convex',
    'solve_circular',
    'solve_fixed_center',
]


# --- the active set at a point ----------------------------------------------

def active_edges_at(slabs: Slabs, c_local: npt.ArrayLike) -> IntArray:
    """
    Edges whose open slab contains the point ``c_local`` with margin > SLAB_TOL.

    Parameters
    ----------
    slabs : Slabs
        From :func:`~grasp3_core.geometry.edge_slabs` (local frame).
    c_local : (2,) array
        A point in the local frame.

    Returns
    -------
    (k,) int array, ascending
        The edges e with ``lo_e + SLAB_TOL < u_e·c < hi_e - SLAB_TOL``: the
        normal line of e through c meets e strictly inside, at least
        SLAB_TOL (local units) from both ends.  A point on a slab boundary
        (the normal line at an end vertex) is not active.

    Examples
    --------
    >>> import numpy as np
    >>> from grasp3_core.geometry import edge_slabs
    >>> square = np.array([[0., 0.], [1., 0.], [1., 1.], [0., 1.]])
    >>> s = edge_slabs(square, 1)
    >>> active_edges_at(s, np.array([0.5, 0.5])).tolist()
    [0, 1, 2, 3]
    >>> active_edges_at(s, np.array([1.0, 0.5])).tolist()   # on the slab boundaries of 0 and 2
    [1, 3]

    """
    c = np.asarray(c_local, dtype=float)
    s = slabs.u @ c
    out: IntArray = np.flatnonzero((s - slabs.lo > SLAB_TOL) & (slabs.hi - s > SLAB_TOL))
    return out


# --- the fixed-centre grasp ---------------------------------------------------

def _as_polygon(polygon: Polygon | npt.ArrayLike) -> Polygon:
    return polygon if isinstance(polygon, Polygon) else validate_polygon(polygon)


def check_center(center: object) -> FloatArray:
    """
    Check a fixed centre: a (2,) float64 array, InvalidCenterError if not one finite point.

    Parameters
    ----------
    center : object
        The caller's centre ``[x, y]``, input coordinates.

    Returns
    -------
    (2,) float array
        The centre.

    Raises
    ------
    InvalidCenterError
        Not one point of two finite coordinates.

    Examples
    --------
    >>> check_center((1, 2)).tolist()
    [1.0, 2.0]

    """
    rows = center.reshape(1, -1) if isinstance(center, np.ndarray) else [center]
    try:
        c: FloatArray = check_points(rows, 'centre', dim=2, error=InvalidCenterError)[0]
    except InvalidCenterError:
        raise InvalidCenterError(f'centre must be a point [x, y], got {plain(center)}') from None
    check_finite(c, 'centre', error=InvalidCenterError)
    if np.abs(c).max() > COORDINATE_MAX:
        raise InvalidCenterError(
            f'centre ({plain(c[0])}, {plain(c[1])}) is beyond the exact range '
            f'(|coordinate| <= {COORDINATE_MAX:g})')
    return c


def solve_fixed_center(polygon: Polygon | npt.ArrayLike, center: object, *,
                       slabs: Slabs | None = None) -> GraspResult:
    """
    Find the optimal grasp whose three normal lines pass through ``center`` (paper, VI.B).

    The edges a finger can touch with its normal through c are the *active*
    edges at c (:func:`active_edges_at`); the optimum is the best triple of
    their normals (:func:`~grasp3_core.three_finger.circular.best_triple_on_circle`).  O(n)
    for the active set, O(k log k) for the sort of its k normals, O(k) for
    the rotation.

    Parameters
    ----------
    polygon : Polygon or array-like (n, 2)
        A validated polygon, or vertices to validate.
    center : (2,) array-like
        The concurrency point, input coordinates (anywhere in the plane).
    slabs : Slabs, optional
        The contact sites (e.g. :func:`~grasp3_core.polygon.sites.feasible_sites`);
        default: the polygon's edges.

    Returns
    -------
    GraspResult
        Algorithm ``'fixed-center'``.  ``center`` is the given point; the
        contacts are the feet of the perpendiculars from it on the three
        edges; ``tolerance`` is the distance (input units) from it to the
        nearest boundary line of the three slabs.  ``feasible = False`` when
        no three active edges give force closure.

    Raises
    ------
    InvalidCenterError
        ``center`` is not one finite point.

    Examples
    --------
    >>> r = solve_fixed_center([[0, 0], [2, 0], [1, 3 ** 0.5]], [1, 3 ** 0.5 / 3])
    >>> round(r.rho_con, 12), r.edges, r.algorithm
    (0.5, (0, 1, 2), 'fixed-center')
    >>> solve_fixed_center([[0, 0], [2, 0], [1, 3 ** 0.5]], [5, 5]).feasible
    False

    """
    polygon = _as_polygon(polygon)
    c = check_center(center)
    slabs = polygon.slabs() if slabs is None else slabs
    c_local = polygon.to_local(c)
    active = active_edges_at(slabs, c_local)
    stats = {'active_edges': int(active.size)}
    best = best_triple_on_circle(slabs.angles[active], closure_eps=slabs.closure_eps)
    if best is None:
        return no_grasp(polygon, 'fixed-center', stats)
    result = grasp_at_center(polygon, slabs, active[list(best[1])], c_local,
                             'fixed-center', stats)
    # report the centre exactly as given (to_world(to_local(c)) may round)
    return replace(result, center=c)


def _is_convex(polygon: Polygon, slabs: Slabs) -> bool:
    """No reflex vertex: every turn has the orientation's sign (straight turns allowed)."""
    u = slabs.u
    un = np.roll(u, -1, axis=0)
    turn = polygon.orientation * (u[:, 0] * un[:, 1] - u[:, 1] * un[:, 0])
    return bool(np.all(turn >= -CONVEX_TOL))


def is_circular_convex(polygon: Polygon | npt.ArrayLike) -> bool:
    """
    Tell whether the polygon is *circular convex* (paper, VI.B).

    Convex, and some point c of the interior of P sees every edge's normal
    foot inside the edge: c lies in every open slab and in the open polygon,
    both with margin > SLAB_TOL (local units).  Decided by the largest disk
    inside the slabs and the polygon's inner half-planes.  Collinear
    consecutive edges make it False (their slabs are disjoint).

    Examples
    --------
    >>> is_circular_convex([[1, 0], [0, 1], [-1, 0], [0, -1]])   # on a circle around 0
    True
    >>> is_circular_convex([[0, 0], [1, 0], [3, 1], [2, 1]])     # a sheared parallelogram
    False

    """
    polygon = _as_polygon(polygon)
    slabs = polygon.slabs()
    if not _is_convex(polygon, slabs):
        return False
    # interior of convex P with margin r:  n_e·(x - v_e) >= r,  i.e. -n_e·x + r <= -n_e·v_e
    nrm = slabs.normals
    disk = largest_disk(slabs, -nrm, -np.einsum('ij,ij->i', nrm, polygon.local))
    return disk is not None and disk[1] > SLAB_TOL


def solve_circular(polygon: Polygon | npt.ArrayLike) -> GraspResult | None:
    """
    Optimal grasp of a polygon whose open slabs all share a point (paper, VI.B).

    Every edge triple is then feasible, so the optimum is the best triple of
    all normals, found in O(n) after the sort
    (:func:`~grasp3_core.three_finger.circular.best_triple_on_circle`); the grasp is
    assembled like every other solver's
    (:func:`~grasp3_core.result.grasp_from_triple`: centre of the largest
    disk in the triple's slab intersection).  Convexity is not needed.

    Returns
    -------
    GraspResult or None
        Algorithm ``'circular'`` (``feasible = False`` if no triple of
        normals gives force closure, e.g. a rectangle); None when the open
        slabs share no point (the method does not apply).

    Examples
    --------
    >>> r = solve_circular([[1, 0], [0, 1], [-1, 0], [0, -1]])
    >>> r.feasible, r.algorithm
    (False, 'circular')
    >>> round(solve_circular([[0, 0], [2, 0], [1, 3 ** 0.5]]).rho_con, 12)
    0.5

    """
    polygon = _as_polygon(polygon)
    slabs = polygon.slabs()
    c = common_slab_point(slabs)
    if c is None:
        return None
    stats = {'active_edges': polygon.n}
    best = best_triple_on_circle(slabs.angles, closure_eps=slabs.closure_eps)
    return best_grasp(polygon, slabs, [] if best is None else [best[1]], 'circular', stats)
