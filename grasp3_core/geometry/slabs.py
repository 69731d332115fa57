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

"""Edge geometry of a polygon: inner normals, open slabs, unit-circle points.

All functions take vertices in the local frame (see :mod:`grasp3_core.polygon`)
and the polygon's orientation (+1 counter-clockwise, -1 clockwise).

Paper, section IV.  For edge ``e = ab`` (``a`` = vertex i, ``b`` = vertex
i+1) with unit direction ``u = (b - a)/|b - a|``, the *open slab*

    slab(e) = HP(a, ab) ∩ HP(b, ab) = { x : u·a < u·x < u·b }

is the open strip swept by the normal line of ``e`` as its foot runs over the
open edge.  It is bounded by the two normal lines at ``a`` and ``b`` only; the
edge's own line crosses it.  A point ``c`` is a valid concurrency centre for
an edge triple iff it lies in all three open slabs; the contact on each edge
is then the foot of the perpendicular from ``c``, strictly inside the edge.

The *inner* normal ``n(e)`` points into the polygon: the left normal of ``u``
for a counter-clockwise boundary, the right normal for a clockwise one.  Its
direction is the point ``q(e)`` of the unit circle (paper, section IV).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    'TWO_PI',
    'SLAB_TOL',
    'FORCE_CLOSURE_EPS',
    'Slabs',
    'edge_slabs',
    'site_slabs',
    'inner_normals',
    'normal_angles',
    'slab_chebyshev_radius',
    'slab_chebyshev_center',
    'feet_on_edges',
]

TWO_PI = 2.0 * np.pi

#: Smallest margin below pi that ``alpha_max`` needs for force closure.
FORCE_CLOSURE_EPS = 1e-12

#: Open slabs intersect iff their common largest disk has a radius above this
#: (local units: a fraction of the part's radius).  Touching slabs (a shared
#: boundary line or a single common point) are disjoint as open sets.
SLAB_TOL = 1e-9


@dataclass(frozen=True)
class Slabs:
    """The open slabs of contact sites, in the local frame.

    A *site* is the part of an edge a finger may touch: the whole open edge
    (:func:`edge_slabs`), or a sub-segment of it (forbidden regions, paper
    section VI.A).  ``slab(i) = { x : lo[i] < u[i]·x < hi[i] }``, with
    ``u[i]`` the unit direction of edge ``edge[i]`` (from its vertex to the
    next), so ``lo <= hi``.  A site with ``lo == hi`` is a single point of
    the edge; its slab degenerates to the (closed) normal line there.
    """

    u: np.ndarray       # (m, 2) unit edge directions
    lo: np.ndarray      # (m,)
    hi: np.ndarray      # (m,)
    normals: np.ndarray  # (m, 2) unit inner normals
    angles: np.ndarray   # (m,) angle of each inner normal in [0, 2*pi)
    edge: np.ndarray     # (m,) polygon edge of each site
    #: force closure needs ``alpha_max < pi - closure_eps``: at least
    #: FORCE_CLOSURE_EPS, more when float64 input cannot pin the normals down
    #: (short edges far from the origin; see :func:`edge_slabs`)
    closure_eps: float = FORCE_CLOSURE_EPS

    @property
    def mid(self) -> np.ndarray:
        """Centre line offsets ``(lo + hi) / 2``."""
        return 0.5 * (self.lo + self.hi)

    @property
    def half_width(self) -> np.ndarray:
        """Half the edge lengths ``(hi - lo) / 2``."""
        return 0.5 * (self.hi - self.lo)


def inner_normals(P: np.ndarray, orientation: int) -> np.ndarray:
    """Unit inner normals of the edges of the closed polygon ``P``.

    Edge i runs from ``P[i]`` to ``P[(i+1) % n]``; its inner normal is the
    edge direction turned by +90 degrees if ``orientation`` is +1 (interior on
    the left) and by -90 degrees if it is -1.
    """
    D = np.roll(P, -1, axis=0) - P
    L = np.hypot(D[:, 0], D[:, 1])
    return orientation * np.column_stack((-D[:, 1], D[:, 0])) / L[:, None]


def normal_angles(normals: np.ndarray) -> np.ndarray:
    """Angles in [0, 2*pi) of unit vectors (the q_i of the paper)."""
    a = np.arctan2(normals[:, 1], normals[:, 0])
    return np.where(a < 0, a + TWO_PI, a) % TWO_PI


def edge_slabs(P: np.ndarray, orientation: int, *, extent: float = 1.0) -> Slabs:
    """Open slabs, inner normals and normal angles of every edge of ``P``.

    ``extent`` is the largest input coordinate magnitude in local units
    (``1 + |origin| / scale``).  Input rounding moves a vertex by about
    ``eps * extent`` local units, which turns the normal of an edge of local
    length L by up to about ``eps * extent / L``; two normals that are
    antiparallel in the part the user meant (a rotated thin rectangle) may
    then come out a hair less than pi apart.  ``closure_eps`` is set well
    above that noise so that such triples are not taken for force closure.
    """
    B = np.roll(P, -1, axis=0)
    D = B - P
    L = np.hypot(D[:, 0], D[:, 1])
    u = D / L[:, None]
    lo = np.einsum('ij,ij->i', u, P)
    hi = lo + L
    normals = orientation * np.column_stack((-u[:, 1], u[:, 0]))
    noise = 1024 * np.finfo(float).eps * extent / float(L.min())
    return Slabs(u=u, lo=lo, hi=hi, normals=normals, angles=normal_angles(normals),
                 edge=np.arange(len(P)), closure_eps=max(FORCE_CLOSURE_EPS, noise))


def site_slabs(edges: Slabs, edge, lo, hi) -> Slabs:
    """Slabs of sub-segments ``lo <= u·x <= hi`` of the given edges (``edges`` from :func:`edge_slabs`)."""
    edge = np.asarray(edge, dtype=np.int64)
    return Slabs(u=edges.u[edge], lo=np.asarray(lo, dtype=float), hi=np.asarray(hi, dtype=float),
                 normals=edges.normals[edge], angles=edges.angles[edge], edge=edge,
                 closure_eps=edges.closure_eps)


def slab_chebyshev_radius(slabs: Slabs, i, j, k) -> np.ndarray:
    """Radius of the largest disk inside ``slab(i) ∩ slab(j) ∩ slab(k)``.

    Vectorised over index arrays.  The three edges must be pairwise
    non-parallel (true for every force-closure triple).  A positive radius
    means the open slabs intersect; a value <= 0 means they do not (its
    magnitude is then meaningless).

    Point sites (``lo == hi``) are lines: they take part as equalities and
    are not shrunk, so the value is the largest margin the other members
    allow (0 when all three are points and concurrent within SLAB_TOL, and
    then reported as ``2 * SLAB_TOL`` so that the triple counts as feasible).

    Derivation: with ``s_m = u_m·x``, strip m shrunk by r is
    ``|s_m - mid_m| <= h_m - r``.  Write ``u_k = alpha u_i + beta u_j``; then
    ``s_k = alpha s_i + beta s_j`` ranges over an interval of centre
    ``alpha mid_i + beta mid_j`` and half-width
    ``|alpha|(h_i - r) + |beta|(h_j - r)``, which must meet strip k shrunk
    by r.  This is linear in r, giving the closed form below.  The pair
    (i, j) is chosen as the best-conditioned of the three.
    """
    i = np.asarray(i)
    j = np.asarray(j)
    k = np.asarray(k)
    u = slabs.u
    cij = np.abs(u[i, 0] * u[j, 1] - u[i, 1] * u[j, 0])
    cjk = np.abs(u[j, 0] * u[k, 1] - u[j, 1] * u[k, 0])
    cki = np.abs(u[k, 0] * u[i, 1] - u[k, 1] * u[i, 0])
    # rotate (i, j, k) so that the first two are the least parallel pair
    use_jk = (cjk > cij) & (cjk >= cki)
    use_ki = (cki > cij) & (cki > cjk)
    a = np.where(use_jk, j, np.where(use_ki, k, i))
    b = np.where(use_jk, k, np.where(use_ki, i, j))
    c = np.where(use_jk, i, np.where(use_ki, j, k))
    ua, ub, uc = u[a], u[b], u[c]
    det = ua[..., 0] * ub[..., 1] - ua[..., 1] * ub[..., 0]
    alpha = (uc[..., 0] * ub[..., 1] - uc[..., 1] * ub[..., 0]) / det
    beta = (ua[..., 0] * uc[..., 1] - ua[..., 1] * uc[..., 0]) / det
    mid, h = slabs.mid, slabs.half_width
    centre = alpha * mid[a] + beta * mid[b]
    H = np.abs(alpha) * h[a] + np.abs(beta) * h[b] + h[c]
    wa, wb, wc = (h[a] > 0), (h[b] > 0), (h[c] > 0)
    slack = H - np.abs(centre - mid[c])
    weight = np.abs(alpha) * wa + np.abs(beta) * wb + 1.0 * wc
    with np.errstate(divide='ignore', invalid='ignore'):
        r = np.where(weight > 0, slack / np.where(weight > 0, weight, 1.0),
                     np.where(slack >= -SLAB_TOL, 2 * SLAB_TOL, -1.0))
    big = np.inf
    cap = np.minimum(np.minimum(np.where(wa, h[a], big), np.where(wb, h[b], big)),
                     np.where(wc, h[c], big))
    return np.minimum(r, cap)


def _clip(poly: np.ndarray, normal: np.ndarray, offset: float) -> np.ndarray:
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
    return np.array(out).reshape(-1, 2)


def slab_chebyshev_center(slabs: Slabs, triple) -> tuple[np.ndarray, float]:
    """Centre and radius of the largest disk inside the triple's slab intersection.

    When the largest disk can slide (its centres form a segment), the
    midpoint of that segment is returned, so the choice is invariant under
    rigid motions, scaling and relabelling.  Returns ``(center, radius)`` in
    the local frame; radius <= 0 means the open slabs do not intersect.
    """
    i, j, k = (int(t) for t in triple)
    r = float(slab_chebyshev_radius(slabs, np.array([i]), np.array([j]), np.array([k]))[0])
    if r <= 0:
        return np.full(2, np.nan), r
    # the set of optimal centres, thickened by a hair so that clipping keeps it; clipping
    # starts from the parallelogram of the least parallel pair (it can lie far away when
    # the edges are nearly parallel, so no fixed box would do)
    slack = 1e-12 * max(1.0, r) + (SLAB_TOL if r == 2 * SLAB_TOL else 0.0)
    u = slabs.u
    pairs = ((i, j), (j, k), (k, i))
    a, b = max(pairs, key=lambda p: abs(u[p[0], 0] * u[p[1], 1] - u[p[0], 1] * u[p[1], 0]))
    M = np.array([u[a], u[b]])
    grow = 2 * slack + 1e-9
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
    a, b = np.unravel_index(np.argmax(d2), d2.shape)
    return 0.5 * (poly[a] + poly[b]), r


def feet_on_edges(slabs: Slabs, P: np.ndarray, sites, center: np.ndarray) -> np.ndarray:
    """Feet of the perpendiculars from ``center`` onto the edge lines of ``sites``.

    ``P`` are the polygon's local vertices.  For a centre inside
    ``slab(site)`` the foot lies inside the site (strictly, for a segment).
    """
    sites = np.asarray(sites, dtype=int)
    u = slabs.u[sites]
    a = P[slabs.edge[sites]]
    t = np.einsum('ij,ij->i', u, center[None, :] - a)
    return a + t[:, None] * u
