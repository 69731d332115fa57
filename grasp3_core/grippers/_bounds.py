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
Upper bounds of epsilon over a box of gripper grasps whose wrenches move only in torque.

A contact keeps its edge, so its cone-edge forces are fixed and only its torques move, affinely
in the box's parameters: ``w_j(c + d) = W_j + (A_j . d) e3``.  :func:`epsilon_bound` combines
three valid bounds of ``sup`` epsilon over the box (fixed facet directions, the facet planes'
closed form in one parameter, a Taylor bound of the facet planes mixed by a small LP for the
parallel jaw's tetrahedron).  Derivations and proofs: ``docs/grippers.md``, "Bounds of epsilon".
"""

from __future__ import annotations

import itertools

import numpy as np

from .._arrays import BoolArray, FloatArray, IntArray
from ..compiled import chosen, kernels
from ..geometry.sums import dot, ordered_sum
from ..geometry.wrenches import hull_facets_many, KERNEL_POINTS
from ..tolerances import HULL_TOL, TINY

__all__ = ['direction_bound', 'epsilon_bound', 'facet_bound_1d', 'force_bound',
           'tetrahedron_bound', 'tetrahedron_peak']

#: The four triples of a tetrahedron's wrenches and the wrench opposite each.
_TETRA = np.array([(0, 1, 2, 3), (0, 1, 3, 2), (0, 2, 3, 1), (1, 2, 3, 0)], dtype=np.intp)


def epsilon_bound(W: FloatArray, A: FloatArray, H: FloatArray,
                  compiled: bool | None = None) -> FloatArray:
    """
    Bound epsilon from above over boxes of grasps whose wrenches move only in torque.

    Parameters
    ----------
    W : (B, m, 3) float array
        The wrenches ``[F_x, F_y, tau]`` at each box's centre (m >= 3).
    A : (B, m, d) float array
        Each wrench's torque slope along each of the box's d parameters.
    H : (B, d) float array
        The box's half-widths (>= 0).
    compiled : bool or None
        The C++ kernel when built (None), never (False: the numpy reference), or required
        (True: RuntimeError without the extension).

    Returns
    -------
    (B,) float array
        ``b`` with ``eps(w(c + delta)) <= b`` for every ``|delta_k| <= H_k`` (``+inf`` where no
        bound applies).  Tight (second order) at smooth maxima and ridges: the parallel jaw's
        tetrahedra (m = 4) by :func:`tetrahedron_bound`, one-parameter boxes by
        :func:`facet_bound_1d`; always at most :func:`direction_bound`.  In C++ when the
        extension is built (``compiled=None``) and ``m <= 7``, ``d <= 2``: the same values.

    """
    native = chosen(compiled, kernels, 'epsilon bound')
    if native is not None and 3 <= W.shape[1] <= KERNEL_POINTS and 1 <= A.shape[2] <= 2:
        bound: FloatArray = native.epsilon_bound(W, A, H, HULL_TOL, TINY)
        return bound
    Z, off, facet = hull_facets_many(W)
    out = direction_bound(W, A, H, Z, facet)
    if W.shape[1] == 4:
        out = np.minimum(out, tetrahedron_bound(W, A, H))
    if A.shape[2] == 1:
        out = np.minimum(out, facet_bound_1d(W, A[..., 0], H[:, 0], Z, facet))
    return out


def direction_bound(W: FloatArray, A: FloatArray, H: FloatArray, Z: FloatArray,
                    use: BoolArray) -> FloatArray:
    """
    Bound epsilon by the support of fixed directions: ``min_z max_j sup_box z . w_j``.

    ``Z`` (B, P, 3) are unit directions (the centre's outward facet normals), ``use`` (B, P)
    marks those to try.  Exact for each fixed z: ``z . w_j`` is affine in the box, so its
    supremum is ``z . W_j + |z_3| sum_k |A_jk| H_k``.  Exact (no loss) on plateaus where the
    worst disturbance is a pure force (``z_3 = 0``).
    """
    slack = dot(np.abs(A), H[:, None, :])                                # (B, m)
    val = dot(Z[:, :, None, :], W[:, None, :, :]) + np.abs(Z[..., 2:3]) * slack[:, None, :]
    out: FloatArray = np.where(use, val.max(axis=2), np.inf).min(axis=1)
    return out


def _planes(W: FloatArray, A: FloatArray, tri: IntArray) -> tuple[FloatArray, FloatArray]:
    """
    Return the normals of the planes through wrench triples and their slopes: ``N0``, ``G``.

    ``N = (w_b - w_a) x (w_c - w_a)`` is affine in the box (the force parts are fixed and the
    torque parts affine, so the products of two torque parts cancel): ``N(d) = N0 + G d``,
    ``G`` (B, P, 3, d) with a zero last row (``N_z`` depends on the forces only).
    """
    Wa, Wb, Wc = W[:, tri[:, 0]], W[:, tri[:, 1]], W[:, tri[:, 2]]
    Aa, Ab, Ac = A[:, tri[:, 0]], A[:, tri[:, 1]], A[:, tri[:, 2]]
    p, q = Wb - Wa, Wc - Wa                                              # (B, P, 3)
    dp, dq = Ab - Aa, Ac - Aa                                            # (B, P, d) torques
    N0 = np.cross(p, q)
    gx = p[..., 1, None] * dq - dp * q[..., 1, None]
    gy = dp * q[..., 0, None] - p[..., 0, None] * dq
    G = np.stack((gx, gy, np.zeros_like(gx)), axis=2)                    # (B, P, 3, d)
    return N0, G


def facet_bound_1d(W: FloatArray, A: FloatArray, h: FloatArray, Z: FloatArray,
                   facet: BoolArray) -> FloatArray:
    """
    Bound epsilon over one-parameter boxes ``[-h, h]`` by the moving facet planes, in closed form.

    For each facet triple F of the centre's hull, ``z_F(t) = N(t) / |N(t)|`` (oriented as the
    facet) gives ``eps(t) <= max_j z_F(t) . w_j(t) = max_j (alpha_j + beta_j t) / |N(t)|``;
    each term has at most one critical point (its derivative's numerator is affine in t), so
    its supremum over ``[-h, h]`` is exact.  ``A`` (B, m) torque slopes, ``h`` (B,).
    """
    tri = np.array(list(itertools.combinations(range(W.shape[1]), 3)), dtype=np.intp)
    N0, G = _planes(W, A[..., None], tri)
    N1 = G[..., 0]                                                       # (B, P, 3)
    sign = np.where(dot(N0, Z) < 0, -1.0, 1.0)                          # as the facet
    N0, N1 = N0 * sign[..., None], N1 * sign[..., None]
    # alpha_j + beta_j t = N(t) . w_j(t): the t^2 term is N1_z a_j = 0
    alpha = dot(N0[:, :, None, :], W[:, None, :, :])
    beta = dot(N1[:, :, None, :], W[:, None, :, :]) + N0[..., 2:3] * A[:, None, :]
    q0 = dot(N0, N0)[..., None]
    q1 = 2 * dot(N0, N1)[..., None]
    q2 = dot(N1, N1)[..., None]
    hh = h[:, None, None]
    ends = [_ratio(alpha, beta, q0, q1, q2, s * hh) for s in (-1.0, 1.0)]
    den = beta * q1 / 2 - alpha * q2
    with np.errstate(divide='ignore', invalid='ignore'):
        crit = -(beta * q0 - alpha * q1 / 2) / den
    inside = np.isfinite(crit) & (np.abs(crit) < hh)
    mid = np.where(inside, _ratio(alpha, beta, q0, q1, q2, np.where(inside, crit, 0.0)),
                   -np.inf)
    sup = np.maximum(np.maximum(ends[0], ends[1]), mid).max(axis=2)      # (B, P)
    # the plane must exist all over the box: |N(t)|^2 > 0
    tmin = np.clip(np.where(q2[..., 0] > 0, -q1[..., 0] / (2 * np.maximum(q2[..., 0], TINY)),
                            0.0), -h[:, None], h[:, None])
    qmin = q0[..., 0] + q1[..., 0] * tmin + q2[..., 0] * tmin * tmin
    ok = facet & (qmin > TINY)
    out: FloatArray = np.where(ok, sup, np.inf).min(axis=1)
    return out


def _ratio(alpha: FloatArray, beta: FloatArray, q0: FloatArray, q1: FloatArray,
           q2: FloatArray, t: FloatArray) -> FloatArray:
    q = np.maximum(q0 + q1 * t + q2 * t * t, TINY)
    out: FloatArray = (alpha + beta * t) / np.sqrt(q)
    return out


def tetrahedron_bound(W: FloatArray, A: FloatArray, H: FloatArray) -> FloatArray:
    """
    Bound epsilon over boxes of four moving wrenches by their face planes (second order).

    While the tetrahedron keeps its orientation over the box (its volume is affine in the box),
    each face plane F is a facet and ``eps <= f_F = D_F / |N_F|`` (signed distance of the
    origin, positive inside).  Each ``f_F`` has a closed-form gradient and a Hessian bound
    ``M_F``, so any convex combination ``sum lambda_F f_F`` is at most its Taylor bound; the
    best lambda (a small LP: its optimum has at most d + 1 faces and cancels the gradient's
    components) makes ridges and smooth maxima cost O(1) boxes per level.
    """
    f, g, M, kept = _tetra_faces(W, A, H)
    out = _lp_min(f, g, M, H)
    return np.where(kept, out, np.inf)


def _tetra_faces(W: FloatArray, A: FloatArray, H: FloatArray
                 ) -> tuple[FloatArray, FloatArray, FloatArray, BoolArray]:
    """
    Return the tetrahedron's face distances, gradients, Hessian bounds and kept orientation.

    ``f`` (B, 4) signed distances of the origin to the faces (positive inside), ``g`` (B, 4, d)
    their gradients at the centre, ``M`` (B, 4) their Hessian bounds over the box, ``kept``
    (B,) whether the tetrahedron keeps its orientation over the box.
    """
    N0, G = _planes(W, A, _TETRA)                                        # (B, 4, 3), (B,4,3,d)
    Wa, Wo = W[:, _TETRA[:, 0]], W[:, _TETRA[:, 3]]
    Aa, Ao = A[:, _TETRA[:, 0]], A[:, _TETRA[:, 3]]
    # D = N . w_a is affine: its gradient is G^T w_a + N_z A_a
    D0 = dot(N0, Wa)
    gD = _rows_dot(G, Wa) + N0[..., 2:3] * Aa
    # orientation: the opposite wrench below each plane; the volume N.(w_o - w_a) is affine
    vol = dot(N0, Wo - Wa)
    gvol = _rows_dot(G, Wo - Wa) + N0[..., 2:3] * (Ao - Aa)
    kept: BoolArray = np.abs(vol[:, 0]) > dot(np.abs(gvol[:, 0]), H)
    s = np.where(vol < 0, 1.0, -1.0)
    N0, G, D0, gD = N0 * s[..., None], G * s[..., None, None], D0 * s, gD * s[..., None]
    f, g, M = _face_taylor(N0, G, D0, gD, H)
    return f, g, M, kept


def _rows_dot(G: FloatArray, w: FloatArray) -> FloatArray:
    """``sum_k G[..., k, j] w[..., k]`` for the (..., 3, d) slopes ``G`` of plane normals."""
    return dot(np.swapaxes(G, -1, -2), w[..., None, :])


def _face_taylor(N0: FloatArray, G: FloatArray, D0: FloatArray, gD: FloatArray,
                 H: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Value, gradient and Hessian bound over the box of ``f = D / |N|`` per face (B, P)."""
    n0 = np.sqrt(dot(N0, N0))
    safe = np.maximum(n0, TINY)
    f = D0 / safe
    GtN = _rows_dot(G, N0)
    with np.errstate(divide='ignore', invalid='ignore', over='ignore'):
        g = gD / safe[..., None] - (D0 / (safe * safe * safe))[..., None] * GtN
    # over the box: |N| >= n_min (N_z fixed, |N_xy| moves by at most |G_xy| h), |D| <= D_max
    gnorm = np.sqrt(ordered_sum((G * G).reshape(*G.shape[:2], -1)))     # Frobenius >= spectral
    shrink = dot(np.sqrt(ordered_sum(G * G, axis=2)), H[:, None, :])
    nxy = np.hypot(N0[..., 0], N0[..., 1])
    n_min = np.hypot(N0[..., 2], np.maximum(nxy - shrink, 0.0))
    d_max = np.abs(D0) + dot(np.abs(gD), H[:, None, :])
    dnorm = np.sqrt(dot(gD, gD))
    with np.errstate(divide='ignore', invalid='ignore', over='ignore'):
        M = 2 * dnorm * gnorm / n_min ** 2 + 3 * d_max * gnorm ** 2 / (n_min * n_min * n_min)
    M = np.where((n_min > 0) & np.isfinite(M), M, np.inf)
    return f, g, M


def _lp_min(f: FloatArray, g: FloatArray, M: FloatArray, H: FloatArray) -> FloatArray:
    """
    ``min over lambda`` of ``sum lambda f + sum_k |sum lambda g_k| H_k + (sum lambda M) |H|^2/2``.

    Convex and piecewise linear on the simplex: its minimum is at a vertex of the arrangement
    of the simplex's faces and the planes ``sum lambda g_k = 0``: lambda on one face, on two
    with one component cancelled, or on three with two cancelled (d = 2).  All these
    candidates are evaluated at once.
    """
    lam, ok = _lp_vertices(g)                                            # (B, C, P), (B, C)
    finite = np.isfinite(M)
    ok = ok & ~np.any((lam > 0) & ~finite[:, None, :], axis=2)
    f0, M0 = np.where(finite, f, 0.0), np.where(finite, M, 0.0)
    gl = ordered_sum(lam[..., None] * g[:, None, :, :], axis=2)         # (B, C, d)
    h2 = dot(H, H) / 2
    v = (dot(lam, f0[:, None, :]) + dot(np.abs(gl), H[:, None, :])
         + dot(lam, M0[:, None, :]) * h2[:, None])
    out: FloatArray = np.where(ok, v, np.inf).min(axis=1)
    return out


def _lp_vertices(g: FloatArray) -> tuple[FloatArray, BoolArray]:
    """Return the candidate mixtures ``lambda`` (B, C, P) of :func:`_lp_min` and their validity."""
    B, P, d = g.shape
    cands = [np.broadcast_to(np.eye(P), (B, P, P))]
    oks = [np.ones((B, P), dtype=bool)]
    pairs = np.array(list(itertools.combinations(range(P), 2)), dtype=np.intp)
    for k in range(d):
        gi, gj = g[:, pairs[:, 0], k], g[:, pairs[:, 1], k]              # (B, pairs)
        den = gi - gj
        ok = den != 0
        t = np.where(ok, -gj / np.where(ok, den, 1.0), 0.0)
        ok &= (t >= 0) & (t <= 1)
        lam = np.zeros((B, len(pairs), P))
        rows = np.arange(len(pairs))
        lam[:, rows, pairs[:, 0]] = t
        lam[:, rows, pairs[:, 1]] = 1.0 - t
        cands.append(lam)
        oks.append(ok)
    if d == 2:
        tri = np.array(list(itertools.combinations(range(P), 3)), dtype=np.intp)
        x, y = g[:, tri, 0], g[:, tri, 1]                                # (B, T, 3)
        # lambda with sum 1 and sum lambda g = 0: the cofactors of [x; y; 1] (Cramer)
        c = np.stack((x[..., 1] * y[..., 2] - x[..., 2] * y[..., 1],
                      x[..., 2] * y[..., 0] - x[..., 0] * y[..., 2],
                      x[..., 0] * y[..., 1] - x[..., 1] * y[..., 0]), axis=-1)
        det = c.sum(axis=-1)
        ok = np.abs(det) > TINY
        sol = c / np.where(ok, det, 1.0)[..., None]
        ok &= np.all(sol >= 0, axis=-1)
        lam = np.zeros((B, len(tri), P))
        rows = np.arange(len(tri))
        for m in range(3):
            lam[:, rows, tri[:, m]] = np.where(ok, sol[..., m], 0.0)
        cands.append(lam)
        oks.append(ok)
    return np.concatenate(cands, axis=1), np.concatenate(oks, axis=1)


def force_bound(F: FloatArray, compiled: bool | None = None) -> FloatArray:
    """
    Bound epsilon by the forces alone: the inradius of their 2-D hull (B, m, 2) -> (B,).

    The projection of the wrench hull on the force plane contains the projection of its
    inscribed ball, so epsilon is at most the signed distance of the origin to the boundary of
    the forces' hull, whatever the contacts' positions (one bound per edge pair or triple).
    In C++ when the extension is built (``compiled=None``): the same values.
    """
    native = chosen(compiled, kernels, 'force bound')
    if native is not None:
        bound: FloatArray = native.force_bound(F, HULL_TOL)
        return bound
    m = F.shape[1]
    pairs = np.array(list(itertools.combinations(range(m), 2)), dtype=np.intp)
    a, b = F[:, pairs[:, 0]], F[:, pairs[:, 1]]
    t = b - a
    n = np.stack((t[..., 1], -t[..., 0]), axis=-1)
    length = np.hypot(n[..., 0], n[..., 1])
    ok = length > 0
    n = n / np.where(ok, length, 1.0)[..., None]
    off = dot(n, a)
    side = dot(F[:, None, :, :], n[:, :, None, :]) - off[..., None]
    tol = HULL_TOL * np.maximum(length, 1.0)[..., None]
    below = ok & np.all(side <= tol, axis=2)
    above = ok & np.all(side >= -tol, axis=2)
    val = np.minimum(np.where(below, off, np.inf), np.where(above, -off, np.inf))
    out: FloatArray = np.min(val, axis=1)
    return np.where(np.isfinite(out), out, np.inf)


#: Face pairs and triples of a tetrahedron (:func:`tetrahedron_peak`'s candidate points).
_FACE_PAIRS = np.array(list(itertools.combinations(range(4), 2)), dtype=np.intp)
_FACE_TRIPLES = np.array(list(itertools.combinations(range(4), 3)), dtype=np.intp)


def tetrahedron_peak(W: FloatArray, A: FloatArray, H: FloatArray
                     ) -> tuple[FloatArray, FloatArray]:
    """
    Find where in each box the faces' first-order model of epsilon peaks (d = 2, m = 4).

    Epsilon is the least face distance ``min_F f_F`` while the tetrahedron holds the origin;
    to first order ``f_F(delta) ~ f_F + g_F . delta`` (:func:`tetrahedron_bound`'s values and
    gradients).  The model ``min_F (f_F + g_F . delta)`` is concave and piecewise affine, so
    its maximum over ``|delta_k| <= H_k`` is at a corner, where two faces meet on a side, or
    where three faces meet: those points (clipped to the box) are tried.  Returns
    ``(delta, t)``: the best offset and the model there (``-inf`` where the tetrahedron does
    not keep its orientation).  A point to try, not a bound: the search rates it exactly.
    """
    f, g, _, kept = _tetra_faces(W, A, H)                               # (B, 4), (B, 4, 2)
    B = len(f)
    h1, h2 = H[:, 0:1], H[:, 1:2]
    corners = np.stack([np.concatenate((a * h1, b * h2), axis=1)
                        for a in (-1.0, 1.0) for b in (-1.0, 1.0)], axis=1)    # (B, 4, 2)
    # two faces equal on a side: the side's coordinate k fixed, the other solved
    fa, fb = f[:, _FACE_PAIRS[:, 0]], f[:, _FACE_PAIRS[:, 1]]
    dg = g[:, _FACE_PAIRS[:, 0]] - g[:, _FACE_PAIRS[:, 1]]               # (B, 6, 2)
    sides = []
    with np.errstate(divide='ignore', invalid='ignore'):
        for k in range(2):
            o = 1 - k
            for sign in (-1.0, 1.0):
                fixed = sign * H[:, k:k + 1]                             # (B, 1)
                free = -(fa - fb + dg[..., k] * fixed) / dg[..., o]
                pt = np.zeros((B, len(_FACE_PAIRS), 2))
                pt[..., k] = fixed
                pt[..., o] = free
                sides.append(pt)
        # three faces equal: (g_a - g_b) . delta = f_b - f_a, (g_a - g_c) . delta = f_c - f_a
        ta, tb, tc = (_FACE_TRIPLES[:, i] for i in range(3))
        u, v = g[:, ta] - g[:, tb], g[:, ta] - g[:, tc]                  # (B, 4, 2)
        ru, rv = f[:, tb] - f[:, ta], f[:, tc] - f[:, ta]
        det = u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]
        inner = np.stack(((ru * v[..., 1] - rv * u[..., 1]) / det,
                          (u[..., 0] * rv - v[..., 0] * ru) / det), axis=-1)
    pts = np.concatenate([corners] + sides + [inner], axis=1)            # (B, 32, 2)
    pts = np.where(np.isfinite(pts), pts, 0.0)
    pts = np.clip(pts, -H[:, None, :], H[:, None, :])
    model = (f[:, None, :] + np.einsum('bfk,bpk->bpf', g, pts)).min(axis=2)   # (B, 32)
    model = np.where(np.isfinite(model), model, -np.inf)
    best = np.argmax(model, axis=1)
    rows = np.arange(B)
    top = np.where(kept, model[rows, best], -np.inf)
    return np.where(np.isfinite(top)[:, None], pts[rows, best], 0.0), top
