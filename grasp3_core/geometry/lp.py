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
The largest disk inside many open slabs: a small exact linear programme (paper, VI.B).

``max r`` subject to ``lo_e + r <= u_e·x <= hi_e - r`` for every slab (and optional
half-planes ``a·x + r <= b``), in three variables ``(x, y, r)``, solved by Seidel's randomised
incremental algorithm (expected O(n), constraint scans vectorised) with a fixed seed and
lexicographic tie-breaking (largest r, then smallest x, then smallest y), so the optimum is
unique and reproducible.  Its centre is the Chebyshev centre of the slab intersection: the
point from which every edge's normal foot lies inside the edge with the largest margin.  The
open slabs share a point iff that radius exceeds :data:`~grasp3_core.tolerances.SLAB_TOL`.
Derivation and the bounding box: ``docs/core.md``, *The small LP*.
"""

from __future__ import annotations

import numpy as np

from .slabs import slab_triple_fit, Slabs
from .._arrays import FloatArray
from ..tolerances import BOX_MARGIN, COS_CAP, LP_EPS, LP_TOL, QUICK_CROSS_MIN, SLAB_TOL

__all__ = ['common_slab_point', 'largest_disk']

#: Fixed: the LP's constraint order, hence its result, is deterministic.
_LP_SEED = 0x67726173
#: Spread triples of slabs (i, i + m/3, i + 2m/3) tried before the LP (a quick rejection).
_QUICK_TRIPLES = 64


def _box_corner(objs: list[FloatArray], d: int, B: float) -> FloatArray:
    """Lexicographic optimum of ``objs`` over the box ``|t_i| <= B``."""
    t = np.zeros(d)
    free = np.ones(d, dtype=bool)
    for c in objs:
        use = free & (np.abs(c) > LP_EPS)
        t[use] = B * np.sign(c[use])
        free &= ~use
    return t


def _null_basis(a: FloatArray) -> FloatArray:
    """Orthonormal basis (columns) of the hyperplane ``a·t = 0``, for d = 2 or 3."""
    a = a / np.linalg.norm(a)
    if len(a) == 2:
        return np.array([[-a[1]], [a[0]]])
    e = np.zeros(3)
    e[int(np.argmin(np.abs(a)))] = 1.0
    m1 = np.cross(a, e)
    m1 /= np.linalg.norm(m1)
    return np.column_stack((m1, np.cross(a, m1)))


def _lp_line(h: FloatArray, g: FloatArray, objs: list[FloatArray], B: float) -> FloatArray | None:
    """1-D case: lexicographic optimum of ``h t <= g``, ``|t| <= B``, or None."""
    tol = LP_TOL * max(1.0, B)
    pos, neg = h > LP_EPS, h < -LP_EPS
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
        if c[0] > LP_EPS:
            return np.array([hi])
        if c[0] < -LP_EPS:
            return np.array([lo])
    return np.array([0.5 * (lo + hi)])


def _lp(H: FloatArray, g: FloatArray, objs: list[FloatArray], B: float) -> FloatArray | None:
    """
    Seidel's incremental LP: lexicographic max of ``objs`` s.t. ``H t <= g``, ``|t_i| <= B``.

    ``H`` is (k, d) with d in 1..3, rows in the (random) order to add them.
    Returns the optimum ``t`` or None if infeasible.
    """
    d = H.shape[1]
    if d == 1:
        return _lp_line(H[:, 0], g, objs, B)
    tol = LP_TOL * max(1.0, B)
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
        if na2 <= LP_EPS ** 2:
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


def _box_of_strips(slabs: Slabs) -> tuple[FloatArray, float]:
    """
    Bound the intersection of all closed slabs by a square: (centre, half-side).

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
    cos = min(abs(float(u[a] @ u[b])), 1.0 - COS_CAP)
    half = float(np.hypot(h[a], h[b]) / np.sqrt(1.0 - cos))
    return x0, half * (1.0 + BOX_MARGIN) + BOX_MARGIN


def largest_disk(slabs: Slabs, extra_a: FloatArray | None = None,
                 extra_b: FloatArray | None = None) -> tuple[FloatArray, float] | None:
    """
    Centre and radius of the largest disk in all closed slabs and half-planes.

    Parameters
    ----------
    slabs : Slabs
        The slabs, in the local frame.
    extra_a : (m, 2) float array, optional
        Unit normals of extra half-planes: the disk must lie in ``extra_a[m]·x <= extra_b[m]``
        (``extra_a[m]·x + r <= extra_b[m]``).
    extra_b : (m,) float array, optional
        Their offsets (local units); both or neither are given.

    Returns
    -------
    (center, radius) or None
        The centre, a (2,) float array in the local frame, and the radius (local units,
        recomputed at the centre from the constraints themselves); None when the closed
        region is empty (no disk of radius >= 0). Ties: smallest x, then y.

    """
    u = slabs.u
    A = np.vstack((-u, u))                              # u·x - r >= lo,  u·x + r <= hi
    b = np.concatenate((-slabs.lo, slabs.hi))
    if extra_a is not None and extra_b is not None:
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


def common_slab_point(slabs: Slabs) -> FloatArray | None:
    """
    Find a point in every open slab with margin > SLAB_TOL, or None (paper, VI.B).

    Parameters
    ----------
    slabs : Slabs
        The slabs, in the local frame.

    Returns
    -------
    (2,) float array or None
        The centre of the largest disk inside the intersection of all slabs (local frame),
        if that disk's radius exceeds SLAB_TOL: the point from which every edge's normal
        foot lies inside the edge, at least the radius from both ends. If several centres
        are optimal, the one with the smallest x, then y. None when there is none.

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
    if _spread_triple_disjoint(slabs):
        return None
    disk = largest_disk(slabs)
    if disk is None or not disk[1] > SLAB_TOL:
        return None
    return disk[0]


def _spread_triple_disjoint(slabs: Slabs) -> bool:
    """
    Whether three slabs spread out already hold no disk of radius SLAB_TOL / 2.

    The disk inside all slabs lies inside any three, so then
    :func:`common_slab_point` is None without the LP.  Triples ``(i, i + m/3,
    i + 2m/3)`` along the boundary and along the sorted normal angles, the
    pairwise well-conditioned ones only (:func:`slab_triple_fit`'s closed form;
    half of SLAB_TOL is far above its rounding).  False when unsure.
    """
    m = len(slabs.lo)
    if m < 3 or not np.all(slabs.hi > slabs.lo):
        return False        # a point site: the LP says None anyway, let it
    p = np.arange(0, m, max(1, m // _QUICK_TRIPLES))
    q, r = (p + m // 3) % m, (p + 2 * m // 3) % m
    by_angle = np.argsort(slabs.angles, kind='stable')     # and spread around the circle
    i = np.concatenate((p, by_angle[p]))
    j = np.concatenate((q, by_angle[q]))
    k = np.concatenate((r, by_angle[r]))
    u = slabs.u

    def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        out: np.ndarray = np.abs(u[a, 0] * u[b, 1] - u[a, 1] * u[b, 0])
        return out
    good = ((cross(i, j) > QUICK_CROSS_MIN) & (cross(j, k) > QUICK_CROSS_MIN)
            & (cross(k, i) > QUICK_CROSS_MIN))
    if not good.any():
        return False
    fit = slab_triple_fit(slabs, i[good], j[good], k[good])
    return bool(np.any(fit.radius <= 0.5 * SLAB_TOL))
