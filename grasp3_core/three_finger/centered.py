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

"""Grasps concurrent at a known point: fixed centre and circular convex parts (paper, VI.B).

If the concurrency point c of the three normal lines is known, the feasible
edges are exactly those whose open slab contains c (paper, section IV: the
foot of the normal from c is then strictly inside the edge), and the best
grasp through c is the best triple of their unit-circle points q(e):
:func:`~grasp3_core.three_finger.circular.best_triple_on_circle`, O(n) after a sort.

* :func:`solve_fixed_center`: the optimal grasp whose normals pass through a
  given centre (the last paragraph of VI.B).
* *Circular* polygons (VI.B): all open slabs share a point.  Then every edge
  triple is feasible, so the global optimum is the best triple of *all*
  normals: :func:`solve_circular`.  The paper's *circular convex* polygons
  (convex, with such a point in the interior of P) are recognised by
  :func:`is_circular_convex`.

The common point is found by a small exact linear programme: the largest
disk inside the intersection of the closed slabs (and, for the convex test,
of the polygon's inner half-planes), ``max r`` subject to
``lo_e + r <= u_e·x <= hi_e - r``, in three variables ``(x, y, r)``.  It is
solved by Seidel's randomised incremental algorithm (expected O(n), the
constraint scans vectorised): constraints are added in a fixed pseudo-random
order; when the current optimum violates one, the new optimum lies on its
plane, found by the same method one dimension down.  Ties between optima are
broken lexicographically (largest r, then smallest x, then smallest y), which
makes the optimum unique as the method requires.  The open slabs share a
point iff that radius exceeds :data:`~grasp3_core.geometry.SLAB_TOL`.

All work is in the polygon's local frame (centroid at 0, radius 1, see
:mod:`grasp3_core.polygon`); results are in input coordinates.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .circular import best_triple_on_circle
from ..errors import InvalidCenterError
from ..geometry.slabs import SLAB_TOL, Slabs
from ..polygon import Polygon, validate_polygon
from ..result import GraspResult, grasp_at_center, grasp_from_triple, no_grasp

__all__ = [
    'active_edges_at',
    'check_center',
    'common_slab_point',
    'is_circular_convex',
    'solve_circular',
    'solve_fixed_center',
]

#: Interior angles this close to pi (relative cross product of unit edge
#: directions) count as straight, not reflex, in the convexity test.
_CONVEX_TOL = 1e-12

#: Violation tolerance of the LP (local units, times the size of the box).
_LP_TOL = 1e-13

#: Projected constraint coefficients below this are parallel to the subspace.
_LP_EPS = 1e-14

_LP_SEED = 0x67726173   # fixed: the LP's constraint order, hence its result, is deterministic


# --- the active set at a point ----------------------------------------------

def active_edges_at(slabs: Slabs, c_local) -> np.ndarray:
    """Edges whose open slab contains the point ``c_local`` with margin > SLAB_TOL.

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
    return np.flatnonzero((s - slabs.lo > SLAB_TOL) & (slabs.hi - s > SLAB_TOL))


# --- the fixed-centre grasp ---------------------------------------------------

def _as_polygon(polygon) -> Polygon:
    return polygon if isinstance(polygon, Polygon) else validate_polygon(polygon)


def check_center(center) -> np.ndarray:
    """A fixed centre as a (2,) float64 array; InvalidCenterError if it is not one finite point.

    >>> check_center((1, 2)).tolist()
    [1.0, 2.0]
    """
    try:
        c = np.array(center, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidCenterError(f'centre must be a point [x, y] ({exc})') from None
    if c.shape != (2,):
        raise InvalidCenterError(f'centre must be a point [x, y], got shape {c.shape}')
    if not np.all(np.isfinite(c)):
        raise InvalidCenterError(
            f'centre has a non-finite coordinate ({float(c[0])!r}, {float(c[1])!r})')
    return c


def solve_fixed_center(polygon, center, *, slabs: Slabs | None = None) -> GraspResult:
    """The optimal grasp whose three normal lines pass through ``center`` (paper, VI.B).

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


# --- the largest disk in an intersection of half-planes: a 3-variable LP ------

def _box_corner(objs: list[np.ndarray], d: int, B: float) -> np.ndarray:
    """Lexicographic optimum of ``objs`` over the box ``|t_i| <= B``."""
    t = np.zeros(d)
    free = np.ones(d, dtype=bool)
    for c in objs:
        use = free & (np.abs(c) > _LP_EPS)
        t[use] = B * np.sign(c[use])
        free &= ~use
    return t


def _null_basis(a: np.ndarray) -> np.ndarray:
    """Orthonormal basis (columns) of the hyperplane ``a·t = 0``, for d = 2 or 3."""
    a = a / np.linalg.norm(a)
    if len(a) == 2:
        return np.array([[-a[1]], [a[0]]])
    e = np.zeros(3)
    e[int(np.argmin(np.abs(a)))] = 1.0
    m1 = np.cross(a, e)
    m1 /= np.linalg.norm(m1)
    return np.column_stack((m1, np.cross(a, m1)))


def _lp_line(h: np.ndarray, g: np.ndarray, objs: list[np.ndarray], B: float):
    """1-D case: lexicographic optimum of ``h t <= g``, ``|t| <= B``, or None."""
    tol = _LP_TOL * max(1.0, B)
    pos, neg = h > _LP_EPS, h < -_LP_EPS
    flat = ~(pos | neg)
    if flat.any() and g[flat].min() < -tol:
        return None
    hi = min(B, float(np.min(g[pos] / h[pos]))) if pos.any() else B
    lo = max(-B, float(np.max(g[neg] / h[neg]))) if neg.any() else -B
    if lo > hi:
        if lo - hi > tol:
            return None
        return np.array([0.5 * (lo + hi)])
    for c in objs:
        if c[0] > _LP_EPS:
            return np.array([hi])
        if c[0] < -_LP_EPS:
            return np.array([lo])
    return np.array([0.5 * (lo + hi)])


def _lp(H: np.ndarray, g: np.ndarray, objs: list[np.ndarray], B: float):
    """Seidel's incremental LP: lexicographic max of ``objs`` s.t. ``H t <= g``, ``|t_i| <= B``.

    ``H`` is (k, d) with d in 1..3, rows in the (random) order to add them.
    Returns the optimum ``t`` or None if infeasible.
    """
    d = H.shape[1]
    if d == 1:
        return _lp_line(H[:, 0], g, objs, B)
    tol = _LP_TOL * max(1.0, B)
    eye = np.vstack((np.eye(d), -np.eye(d)))
    t = _box_corner(objs, d, B)
    i = 0
    k = len(g)
    while i < k:
        bad = np.flatnonzero(H[i:] @ t - g[i:] > tol)
        if bad.size == 0:
            break
        j = i + int(bad[0])
        a = H[j]
        na2 = float(a @ a)
        if na2 <= _LP_EPS ** 2:
            return None          # 0·t <= g[j] < 0
        t0 = a * (g[j] / na2)    # the optimum moves onto the plane a·t = g[j]
        M = _null_basis(a)
        prev = np.vstack((H[:j], eye))
        rhs = np.concatenate((g[:j], np.full(2 * d, B)))
        s = _lp(prev @ M, rhs - prev @ t0, [M.T @ c for c in objs],
                float(np.sqrt(d) * B + np.linalg.norm(t0)))
        if s is None:
            return None
        t = t0 + M @ s
        i = j + 1
    return t


def _box_of_strips(slabs: Slabs) -> tuple[np.ndarray, float]:
    """A square (centre, half-side) containing the intersection of all closed slabs.

    Two slabs of least parallel directions bound it: with ``d = x - x0``
    (``x0`` on both centre lines) and ``|u_i·d| <= h_i``,
    ``|d| <= sqrt(h_1^2 + h_2^2) / sqrt(1 - |u_1·u_2|)``.
    """
    u, mid, h = slabs.u, slabs.mid, slabs.half_width
    a = int(np.argmax(h))
    cross = np.abs(u[a, 0] * u[:, 1] - u[a, 1] * u[:, 0])
    b = int(np.argmax(cross))
    Mab = np.array([u[a], u[b]])
    x0 = np.linalg.solve(Mab, np.array([mid[a], mid[b]]))
    cos = min(abs(float(u[a] @ u[b])), 1.0 - 1e-16)
    half = float(np.hypot(h[a], h[b]) / np.sqrt(1.0 - cos))
    return x0, half * (1.0 + 1e-9) + 1e-9


def _largest_disk(slabs: Slabs, extra_a: np.ndarray | None = None,
                  extra_b: np.ndarray | None = None) -> tuple[np.ndarray, float] | None:
    """Centre and radius of the largest disk in all closed slabs and half-planes ``a·x <= b``.

    ``extra_a`` rows must be unit vectors.  Returns None when the closed
    region is empty (no disk of radius >= 0); the radius is recomputed at
    the returned centre from the constraints themselves.
    """
    u = slabs.u
    A = np.vstack((-u, u))                              # u·x - r >= lo,  u·x + r <= hi
    b = np.concatenate((-slabs.lo, slabs.hi))
    if extra_a is not None:
        A = np.vstack((A, extra_a))
        b = np.concatenate((b, extra_b))
    x0, B = _box_of_strips(slabs)
    R0 = float(slabs.half_width.min())                  # r <= every half-width
    order = np.random.default_rng(_LP_SEED).permutation(len(b))
    # variables t = (x - x0, r - R0/2), box |t_i| <= B' keeps r in [-B', B']:
    # add 0 <= r <= R0 explicitly (r >= 0: the closed region is non-empty)
    H = np.column_stack((A, np.ones(len(b))))[order]
    g = (b - A @ x0 - 0.5 * R0)[order]
    H = np.vstack((np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]]), H))
    g = np.concatenate(([0.5 * R0, 0.5 * R0], g))
    Bbox = max(B, R0)
    objs = [np.array([0.0, 0.0, 1.0]), np.array([-1.0, 0.0, 0.0]), np.array([0.0, -1.0, 0.0])]
    t = _lp(H, g, objs, Bbox)
    if t is None:
        return None
    x = x0 + t[:2]
    r = float(np.min(b - A @ x))
    return x, r


def common_slab_point(slabs: Slabs) -> np.ndarray | None:
    """A point in every open slab with margin > SLAB_TOL, or None (paper, VI.B).

    Returns the centre of the largest disk inside the intersection of all
    slabs (local frame), if that disk's radius exceeds SLAB_TOL: the point
    from which every edge's normal foot lies inside the edge, at least the
    radius from both ends.  If several centres are optimal, the one with the
    smallest x, then y, is returned.

    Examples
    --------
    >>> import numpy as np
    >>> from grasp3_core.geometry import edge_slabs
    >>> square = np.array([[-1., -1.], [1., -1.], [1., 1.], [-1., 1.]])
    >>> np.round(common_slab_point(edge_slabs(square, 1)), 12).tolist()
    [0.0, 0.0]
    >>> sheared = np.array([[0., 0.], [1., 0.], [3., 1.], [2., 1.]])  # top, bottom slabs disjoint
    >>> common_slab_point(edge_slabs(sheared, 1)) is None
    True
    """
    disk = _largest_disk(slabs)
    if disk is None or not disk[1] > SLAB_TOL:
        return None
    return disk[0]


def _is_convex(polygon: Polygon, slabs: Slabs) -> bool:
    """No reflex vertex: every turn has the orientation's sign (straight turns allowed)."""
    u = slabs.u
    un = np.roll(u, -1, axis=0)
    turn = polygon.orientation * (u[:, 0] * un[:, 1] - u[:, 1] * un[:, 0])
    return bool(np.all(turn >= -_CONVEX_TOL))


def is_circular_convex(polygon) -> bool:
    """True iff the polygon is *circular convex* (paper, VI.B).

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
    disk = _largest_disk(slabs, -nrm, -np.einsum('ij,ij->i', nrm, polygon.local))
    return disk is not None and disk[1] > SLAB_TOL


def solve_circular(polygon) -> GraspResult | None:
    """Optimal grasp of a polygon whose open slabs all share a point (paper, VI.B).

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
    if best is None:
        return no_grasp(polygon, 'circular', stats)
    return grasp_from_triple(polygon, slabs, best[1], 'circular', stats)
