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
Edge geometry of a polygon: inner normals, open slabs, unit-circle points (paper, IV).

Vertices are in the local frame (:mod:`grasp3_core.polygon`); ``orientation`` is +1 for a
counter-clockwise boundary, -1 for a clockwise one. Edge ``e = ab`` (vertex i to i + 1, unit
direction ``u``) has the open slab ``{x : u·a < u·x < u·b}``, the strip its normal line sweeps
as the foot runs over the open edge. A centre ``c`` serves an edge triple iff it lies in their
three open slabs; each contact is then the foot from ``c``, strictly inside its edge. The inner
normal points into the polygon (the left normal of ``u`` when counter-clockwise); its direction
is the point q(e) of the unit circle.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt

from .._arrays import BoolArray, FloatArray, IntArray
from .._values import FrozenArrays
from ..tolerances import (ANGLE_GRID, CENTER_GROW, CENTER_SLACK, CLOSURE_NOISE_FACTOR,
                          FORCE_CLOSURE_EPS, QUICK_CROSS_MIN, SLAB_TOL)

__all__ = [
    'TWO_PI',
    'SLAB_TOL',
    'FORCE_CLOSURE_EPS',
    'SlabFit',
    'Slabs',
    'edge_slabs',
    'site_slabs',
    'inner_normals',
    'normal_angles',
    'slab_chebyshev_radius',
    'PairCorners',
    'pair_corners',
    'misses_corners',
    'slab_chebyshev_center',
    'slab_triple_fit',
    'feet_on_edges',
]

TWO_PI = 2.0 * np.pi


@dataclass(frozen=True, eq=False)
class Slabs(FrozenArrays):
    """
    The open slabs of contact sites, in the local frame.

    A *site* is the part of an edge a finger may touch: the whole open edge
    (:func:`edge_slabs`), or a sub-segment of it (forbidden regions, paper
    section VI.A).  ``slab(i) = { x : lo[i] < u[i]·x < hi[i] }``, with
    ``u[i]`` the unit direction of edge ``edge[i]`` (from its vertex to the
    next), so ``lo <= hi``.  A site with ``lo == hi`` is a single point of
    the edge; its slab degenerates to the (closed) normal line there.

    A value: the arrays are read-only copies, ``==`` compares them by value
    (see :class:`~grasp3_core._values.FrozenArrays`); not hashable.

    Attributes
    ----------
    u : (m, 2) float array
        Unit edge directions.
    lo, hi : (m,) float arrays
        The slab's bounds along ``u``.
    normals : (m, 2) float array
        Unit inner normals.
    angles : (m,) float array
        Angle of each inner normal in [0, 2*pi).
    edge : (m,) int array
        Polygon edge of each site.
    closure_eps : float
        Force closure needs ``alpha_max < pi - closure_eps``: at least
        FORCE_CLOSURE_EPS, more when float64 input cannot pin the normals
        down (short edges far from the origin; see :func:`edge_slabs`).

    """

    u: FloatArray
    lo: FloatArray
    hi: FloatArray
    normals: FloatArray
    angles: FloatArray
    edge: IntArray
    closure_eps: float = field(default=FORCE_CLOSURE_EPS)

    _array_fields = ('u', 'lo', 'hi', 'normals', 'angles', 'edge')

    @property
    def mid(self) -> FloatArray:
        """Centre line offsets ``(lo + hi) / 2``."""
        return 0.5 * (self.lo + self.hi)

    @property
    def half_width(self) -> FloatArray:
        """Half the edge lengths ``(hi - lo) / 2``."""
        return 0.5 * (self.hi - self.lo)

    def subset(self, keep: npt.ArrayLike) -> Slabs:
        """
        Select the sites ``keep`` (an index array or a boolean mask), same closure_eps.

        >>> s = edge_slabs(np.array([[0., 0.], [1., 0.], [0., 1.]]), 1)
        >>> s.subset([2, 0]).edge.tolist()
        [2, 0]
        """
        k = np.asarray(keep)
        return Slabs(u=self.u[k], lo=self.lo[k], hi=self.hi[k], normals=self.normals[k],
                     angles=self.angles[k], edge=self.edge[k], closure_eps=self.closure_eps)


def inner_normals(P: npt.ArrayLike, orientation: int) -> FloatArray:
    """
    Compute the unit inner normals of the edges of the closed polygon ``P``.

    Edge i runs from ``P[i]`` to ``P[(i+1) % n]``; its inner normal is the
    edge direction turned by +90 degrees if ``orientation`` is +1 (interior on
    the left) and by -90 degrees if it is -1.

    Parameters
    ----------
    P : (n, 2) array_like
        The vertices, in order; no two consecutive ones equal.
    orientation : int
        +1 if the boundary runs counter-clockwise, -1 if clockwise.

    Returns
    -------
    (n, 2) float array
        Unit inner normal of each edge.

    Examples
    --------
    >>> (inner_normals([[0, 0], [2, 0], [0, 2]], 1).round(4) + 0.0).tolist()   # + 0.0: no -0
    [[0.0, 1.0], [-0.7071, -0.7071], [1.0, 0.0]]

    """
    V = np.asarray(P, dtype=float)
    D = np.roll(V, -1, axis=0) - V
    L = np.hypot(D[:, 0], D[:, 1])
    out: FloatArray = orientation * np.column_stack((-D[:, 1], D[:, 0])) / L[:, None]
    return out


def normal_angles(normals: npt.ArrayLike) -> FloatArray:
    """
    Angles in [0, 2*pi) of unit vectors (the q_i of the paper), on the grid of ANGLE_GRID.

    Each angle is rounded to the nearest multiple of
    :data:`~grasp3_core.tolerances.ANGLE_GRID` (about 5.7e-14 rad; an angle within half of it
    of 2*pi is 0), so that parallel edges whose directions differ by rounding share one angle.

    Parameters
    ----------
    normals : (m, 2) array_like
        Unit vectors.

    Returns
    -------
    (m,) float array
        Their angles [rad] from the x axis, counter-clockwise, in [0, 2*pi).

    Examples
    --------
    >>> a = normal_angles(np.array([[1.0, 0.0], [1.0, -1e-15], [0.0, 1.0]]))
    >>> a[:2].tolist(), bool(abs(a[2] - np.pi / 2) <= 2 ** -45)
    ([0.0, 0.0], True)

    """
    N = np.asarray(normals, dtype=float)
    a = np.arctan2(N[:, 1], N[:, 0])
    a = np.where(a < 0, a + TWO_PI, a)
    out: FloatArray = np.round(a / ANGLE_GRID) * ANGLE_GRID
    out[out > TWO_PI - 0.5 * ANGLE_GRID] = 0.0    # the grid's last point before 2 pi is 0
    return out


def edge_slabs(P: FloatArray, orientation: int, *, extent: float = 1.0) -> Slabs:
    """
    Open slabs, inner normals and normal angles of every edge of ``P``.

    ``extent`` is the largest input coordinate magnitude in local units
    (``1 + |origin| / scale``).  Input rounding moves a vertex by about
    ``eps * extent`` local units, which turns the normal of an edge of local
    length L by up to about ``eps * extent / L``; two normals that are
    antiparallel in the part the user meant (a rotated thin rectangle) may
    then come out a hair less than pi apart.  ``closure_eps`` is set well
    above that noise (:data:`~grasp3_core.tolerances.CLOSURE_NOISE_FACTOR`
    times it) so that such triples are not taken for force closure.

    Parameters
    ----------
    P : (n, 2) float array
        The vertices in the local frame, in order.
    orientation : int
        +1 if the boundary runs counter-clockwise, -1 if clockwise.
    extent : float, optional
        The largest input coordinate magnitude in local units (at least 1).

    Returns
    -------
    Slabs
        One site per edge (``edge[i] == i``), its slab the whole open edge.

    """
    B = np.roll(P, -1, axis=0)
    D = B - P
    L = np.hypot(D[:, 0], D[:, 1])
    u = D / L[:, None]
    lo = np.einsum('ij,ij->i', u, P)
    hi = lo + L
    normals = orientation * np.column_stack((-u[:, 1], u[:, 0]))
    noise = CLOSURE_NOISE_FACTOR * float(np.finfo(float).eps) * extent / float(L.min())
    return Slabs(u=u, lo=lo, hi=hi, normals=normals, angles=normal_angles(normals),
                 edge=np.arange(len(P)), closure_eps=max(FORCE_CLOSURE_EPS, noise))


def site_slabs(edges: Slabs, edge: npt.ArrayLike, lo: npt.ArrayLike,
               hi: npt.ArrayLike) -> Slabs:
    """
    Slabs of sub-segments ``lo <= u·x <= hi`` of the given edges.

    Parameters
    ----------
    edges : Slabs
        The polygon's edge slabs (:func:`edge_slabs`).
    edge : (m,) array_like of int
        The edge of each site.
    lo, hi : (m,) array_like of float
        Each site's bounds along its edge's direction ``u`` (local units), within the
        edge's ``[lo, hi]``; ``lo == hi`` makes a point site.

    Returns
    -------
    Slabs
        The m sites, with the normals, angles and ``closure_eps`` of their edges.

    """
    e = np.asarray(edge, dtype=np.int64)
    return replace(edges.subset(e), lo=np.asarray(lo, dtype=float),
                   hi=np.asarray(hi, dtype=float), edge=e)


class SlabFit(NamedTuple):
    """
    How three slabs meet (see :func:`slab_triple_fit`).

    Attributes
    ----------
    radius : float array
        Radius of the largest disk inside the intersection (local units);
        <= 0 (magnitude meaningless) when the open slabs do not intersect; 0
        when all three sites are points (lines) meeting in one point.
    feasible : bool array
        The open slabs share a point: ``radius > SLAB_TOL``, or, for three
        point sites, their lines are concurrent within SLAB_TOL.

    """

    radius: FloatArray
    feasible: BoolArray


def slab_triple_fit(slabs: Slabs, i: npt.ArrayLike, j: npt.ArrayLike,
                    k: npt.ArrayLike) -> SlabFit:
    """
    Largest disk inside ``slab(i) ∩ slab(j) ∩ slab(k)``, and whether they intersect.

    Vectorised over index arrays.  The three edges must be pairwise
    non-parallel (true for every force-closure triple).

    Point sites (``lo == hi``) are lines: they take part as equalities and
    are not shrunk, so the radius is the largest margin the other members
    allow (0 when all three are points; such a triple is feasible when its
    lines are concurrent within SLAB_TOL).

    Derivation: with ``s_m = u_m·x``, strip m shrunk by r is
    ``|s_m - mid_m| <= h_m - r``.  Write ``u_k = alpha u_i + beta u_j``; then
    ``s_k = alpha s_i + beta s_j`` ranges over an interval of centre
    ``alpha mid_i + beta mid_j`` and half-width
    ``|alpha|(h_i - r) + |beta|(h_j - r)``, which must meet strip k shrunk
    by r.  This is linear in r, giving a closed form.  The pair (i, j) is
    chosen as the best-conditioned of the three.

    Parameters
    ----------
    slabs : Slabs
        The sites.
    i, j, k : (t,) array_like of int
        The three sites of each triple, pairwise non-parallel.

    Returns
    -------
    SlabFit
        The radius (local units) and feasibility of each of the t triples.

    """
    ia, ja, ka = np.asarray(i), np.asarray(j), np.asarray(k)
    ux, uy = slabs.u[:, 0], slabs.u[:, 1]
    xi, yi, xj, yj, xk, yk = ux[ia], uy[ia], ux[ja], uy[ja], ux[ka], uy[ka]
    cij = np.abs(xi * yj - yi * xj)
    cjk = np.abs(xj * yk - yj * xk)
    cki = np.abs(xk * yi - yk * xi)
    # rotate (i, j, k) so that the first two are the least parallel pair
    use_jk = (cjk > cij) & (cjk >= cki)
    use_ki = (cki > cij) & (cki > cjk)
    a = np.where(use_jk, ja, np.where(use_ki, ka, ia))
    b = np.where(use_jk, ka, np.where(use_ki, ia, ja))
    c = np.where(use_jk, ia, np.where(use_ki, ja, ka))
    xa, ya, xb, yb, xc, yc = ux[a], uy[a], ux[b], uy[b], ux[c], uy[c]
    det = xa * yb - ya * xb
    alpha = (xc * yb - yc * xb) / det
    beta = (xa * yc - ya * xc) / det
    mid, h = slabs.mid, slabs.half_width
    ha, hb, hc = h[a], h[b], h[c]
    abs_a, abs_b = np.abs(alpha), np.abs(beta)
    centre = alpha * mid[a] + beta * mid[b]
    H = abs_a * ha + abs_b * hb + hc
    wa, wb, wc = (ha > 0), (hb > 0), (hc > 0)
    slack = H - np.abs(centre - mid[c])
    weight = abs_a * wa + abs_b * wb + 1.0 * wc
    points_only = ~(weight > 0)
    concurrent = slack >= -SLAB_TOL
    with np.errstate(divide='ignore', invalid='ignore'):
        r = np.where(points_only, np.where(concurrent, 0.0, -1.0),
                     slack / np.where(points_only, 1.0, weight))
    big = np.inf
    cap = np.minimum(np.minimum(np.where(wa, ha, big), np.where(wb, hb, big)),
                     np.where(wc, hc, big))
    radius: FloatArray = np.minimum(r, cap)
    feasible: BoolArray = np.where(points_only, concurrent, radius > SLAB_TOL)
    return SlabFit(radius=radius, feasible=feasible)


_LONG_RUNS = 16     # thirds per pair from which PairCorners.expand repeats rather than gathers


class PairCorners(NamedTuple):
    """
    Two opposite corners of ``slab(i) ∩ slab(j)`` (see :func:`pair_corners`).

    Attributes
    ----------
    lo_x, lo_y : float arrays
        The point with ``u_i·x = lo_i`` and ``u_j·x = lo_j``.
    hi_x, hi_y : float arrays
        The point with ``u_i·x = hi_i`` and ``u_j·x = hi_j``.
    sharp : bool array
        The corners may be used to drop triples: the edge directions are at
        least QUICK_CROSS_MIN from parallel (so both corners are well
        conditioned), and not both sites are points.

    """

    lo_x: FloatArray
    lo_y: FloatArray
    hi_x: FloatArray
    hi_y: FloatArray
    sharp: BoolArray

    @property
    def lo(self) -> FloatArray:
        """Stack the ``lo`` corners as an (m, 2) array."""
        out: FloatArray = np.column_stack((self.lo_x, self.lo_y))
        return out

    @property
    def hi(self) -> FloatArray:
        """Stack the ``hi`` corners as an (m, 2) array."""
        out: FloatArray = np.column_stack((self.hi_x, self.hi_y))
        return out

    def expand(self, first: int, counts: IntArray, rows: IntArray) -> PairCorners:
        """
        Rows ``first, first + 1, ...`` repeated ``counts`` times (one row per third site).

        ``rows`` is that expansion as indices (``np.repeat(np.arange(first, ...), counts)``).
        Long runs are repeated, short ones gathered (the faster of the two in numpy).
        """
        if len(rows) >= _LONG_RUNS * len(counts):
            part = slice(first, first + len(counts))

            def pick(a: Any) -> Any:
                return np.repeat(a[part], counts)
        else:
            def pick(a: Any) -> Any:
                return a[rows]
        return PairCorners(lo_x=pick(self.lo_x), lo_y=pick(self.lo_y), hi_x=pick(self.hi_x),
                           hi_y=pick(self.hi_y), sharp=pick(self.sharp))


def pair_corners(slabs: Slabs, i: npt.ArrayLike, j: npt.ArrayLike) -> PairCorners:
    """
    Return the corners of ``slab(i) ∩ slab(j)`` that a third slab must straddle.

    Vectorised over index arrays.  If the normals of i, j and a third site k
    are in counter-clockwise order with every gap in (0, pi) (a force-closure
    triple listed by its sorted normals), then ``u_k = a u_i + b u_j`` with
    ``a, b < 0``, so over the parallelogram ``u_k·x`` is smallest at the
    ``hi`` corner and largest at the ``lo`` corner: slab k meets it iff
    ``u_k·hi < hi_k`` and ``u_k·lo > lo_k`` (see :func:`misses_corners`).
    """
    ia, ja = np.asarray(i), np.asarray(j)
    ux, uy = slabs.u[:, 0], slabs.u[:, 1]
    xi, yi, xj, yj = ux[ia], uy[ia], ux[ja], uy[ja]
    det = xi * yj - yi * xj
    lo, hi = slabs.lo, slabs.hi
    li, lj, hi_i, hj = lo[ia], lo[ja], hi[ia], hi[ja]
    sharp = (np.abs(det) >= QUICK_CROSS_MIN) & ((hi_i > li) | (hj > lj))
    d = np.where(sharp, det, 1.0)
    return PairCorners(lo_x=(li * yj - lj * yi) / d, lo_y=(lj * xi - li * xj) / d,
                       hi_x=(hi_i * yj - hj * yi) / d, hi_y=(hj * xi - hi_i * xj) / d,
                       sharp=sharp)


def misses_corners(slabs: Slabs, corners: PairCorners, k: npt.ArrayLike) -> BoolArray:
    """
    Whether slab k surely misses its pair's parallelogram (elementwise).

    ``corners`` from :func:`pair_corners` of the pairs (i, j), one row per
    k; the normals of i, j, k counter-clockwise, every gap in (0, pi).  True
    only for a sharp pair when k misses by more than SLAB_TOL: then
    :func:`slab_triple_fit` finds the triple infeasible (its radius and
    this test both err by less than 1e-12 local units on well-conditioned
    pairs; ``docs/sweep.md``, "Corner test").
    """
    ka = np.asarray(k)
    # contiguous columns: a gather from them is several times faster than from u[:, 0]
    ux = np.ascontiguousarray(slabs.u[:, 0])[ka]
    uy = np.ascontiguousarray(slabs.u[:, 1])[ka]
    top = ux * corners.hi_x
    top += uy * corners.hi_y
    out: BoolArray = top > slabs.hi[ka] + SLAB_TOL
    low = ux * corners.lo_x
    low += uy * corners.lo_y
    out |= low < slabs.lo[ka] - SLAB_TOL
    out &= corners.sharp
    return out


def slab_chebyshev_radius(slabs: Slabs, i: npt.ArrayLike, j: npt.ArrayLike,
                          k: npt.ArrayLike) -> FloatArray:
    """
    Radius of the largest disk inside ``slab(i) ∩ slab(j) ∩ slab(k)``, for ``R > SLAB_TOL``.

    :func:`slab_triple_fit`'s radius, for callers whose feasibility test is
    ``R > SLAB_TOL``: a feasible triple of three point sites (true radius
    0) is reported as ``2 * SLAB_TOL`` so that it passes that test.  That
    value is a stand-in, not a radius: use :func:`slab_triple_fit` (its
    ``feasible`` flag) to tell such triples apart.

    Parameters
    ----------
    slabs : Slabs
        The sites.
    i, j, k : (t,) array_like of int
        The three sites of each triple, pairwise non-parallel.

    Returns
    -------
    (t,) float array
        Each triple's radius (local units); ``<= SLAB_TOL`` when the open slabs do not meet.

    """
    fit = slab_triple_fit(slabs, i, j, k)
    out: FloatArray = np.where(fit.feasible & ~(fit.radius > SLAB_TOL), 2 * SLAB_TOL,
                               fit.radius)
    return out


def _clip(poly: FloatArray, normal: FloatArray, offset: float) -> FloatArray:
    """Clip a convex polygon to the closed half-plane ``normal·x >= offset``."""
    if len(poly) == 0:
        return poly
    s = poly @ normal - offset
    out = []
    m = len(poly)
    for t in range(m):
        p, q = poly[t], poly[(t + 1) % m]
        sp, sq = s[t], s[(t + 1) % m]
        if sp >= 0:
            out.append(p)
        if (sp >= 0) != (sq >= 0):
            out.append(p + (q - p) * (sp / (sp - sq)))
    return np.array(out, dtype=float).reshape(-1, 2)


def slab_chebyshev_center(slabs: Slabs, triple: npt.ArrayLike) -> tuple[FloatArray, float]:
    """
    Centre and radius of the largest disk inside the triple's slab intersection.

    When the largest disk can slide (its centres form a segment), the
    midpoint of that segment is returned, so the choice is invariant under
    rigid motions, scaling and relabelling.

    Parameters
    ----------
    slabs : Slabs
        The sites.
    triple : (3,) array_like of int
        The three sites, pairwise non-parallel.

    Returns
    -------
    center : (2,) float array
        The disk's centre in the local frame; NaN when the slabs do not intersect (radius
        <= 0, not three concurrent point sites).
    radius : float
        As :func:`slab_triple_fit`'s (local units; 0 for three concurrent point sites).

    """
    i, j, k = (int(t) for t in np.asarray(triple).ravel())
    fit = slab_triple_fit(slabs, np.array([i]), np.array([j]), np.array([k]))
    r = float(fit.radius[0])
    feasible = bool(fit.feasible[0])
    if not (r > 0 or feasible):
        return np.full(2, np.nan), r
    points_only = bool(np.all(slabs.hi[[i, j, k]] <= slabs.lo[[i, j, k]]))
    # the set of optimal centres, thickened by a hair so that clipping keeps it (by SLAB_TOL
    # for three point lines: they are only concurrent within it); clipping starts from the
    # parallelogram of the least parallel pair (it can lie far away when the edges are nearly
    # parallel, so no fixed box would do)
    slack = CENTER_SLACK * max(1.0, r) + (SLAB_TOL if points_only else 0.0)
    u = slabs.u
    pairs = ((i, j), (j, k), (k, i))
    a, b = max(pairs, key=lambda p: abs(u[p[0], 0] * u[p[1], 1] - u[p[0], 1] * u[p[1], 0]))
    M = np.array([u[a], u[b]])
    grow = 2 * slack + CENTER_GROW
    corners = [(slabs.lo[a] - grow, slabs.lo[b] - grow), (slabs.hi[a] + grow, slabs.lo[b] - grow),
               (slabs.hi[a] + grow, slabs.hi[b] + grow), (slabs.lo[a] - grow, slabs.hi[b] + grow)]
    poly = np.array([np.linalg.solve(M, np.array(cv)) for cv in corners])
    for m in (i, j, k):
        um = slabs.u[m]
        rm = r if slabs.hi[m] > slabs.lo[m] else 0.0    # point sites are not shrunk
        poly = _clip(poly, um, slabs.lo[m] + rm - slack)
        poly = _clip(poly, -um, -(slabs.hi[m] - rm + slack))
    if len(poly) == 0:  # numerically impossible, but never return garbage
        return np.full(2, np.nan), r
    d2 = np.sum((poly[:, None, :] - poly[None, :, :]) ** 2, axis=-1)
    p, q = np.unravel_index(np.argmax(d2), d2.shape)
    center: FloatArray = 0.5 * (poly[p] + poly[q])
    return center, r


def feet_on_edges(slabs: Slabs, P: FloatArray, sites: npt.ArrayLike,
                  center: FloatArray) -> FloatArray:
    """
    Feet of the perpendiculars from ``center`` onto the edge lines of ``sites``.

    For a centre inside ``slab(site)`` the foot lies inside the site (strictly, for a
    segment).

    Parameters
    ----------
    slabs : Slabs
        The sites.
    P : (n, 2) float array
        The polygon's vertices in the local frame.
    sites : (t,) array_like of int
        The sites to project onto.
    center : (2,) float array
        The point to project, in the local frame.

    Returns
    -------
    (t, 2) float array
        The feet, one per site, in the local frame.

    """
    idx = np.asarray(sites, dtype=int)
    u = slabs.u[idx]
    a = P[slabs.edge[idx]]
    t = np.einsum('ij,ij->i', u, center[None, :] - a)
    out: FloatArray = a + t[:, None] * u
    return out
