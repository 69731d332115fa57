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
The optimal centric three-jaw grasp (paper VI.E): tips at ``c + r u(theta + 2 pi k / 3)``.

For an ordered edge triple (tip k on edge ``e_k``) and a yaw theta, the three tips on the three
edge lines are three linear equations in ``(c, r)``.  By Cramer's rule every tip then moves
along its edge line *affinely* in ``tau = tan(theta - theta_0)`` (``theta_0`` where the
system's determinant peaks) and ``r = r_0 sqrt(1 + tau^2)``, so a triple's grasps are a
segment of ``tau``, bounded in closed form by the friction cones, ``r <= max_radius`` and the
tips' edges.  Epsilon is maximised over every feasible ``tau`` of every candidate triple by
the certified branch and bound of :mod:`._search`; model and proof: ``docs/grippers.md``.
"""

from __future__ import annotations

import math

import numpy as np

from ._bounds import epsilon_bound, force_bound
from ._index import EdgeGrid, near_clearance, ragged, region_clear, zonotope
from ._intervals import certified_range
from ._part import (allowed_parts, angle_window, chord_directions_meet, force_hulls, Part,
                    sorted_angles, torque_slopes, wrenches_many)
from ._search import branch_and_bound, CellValues, SearchResult
from .results import GripperGrasp
from .._arrays import AnyArray, BoolArray, FloatArray, IntArray
from ..anytime import Budget
from ..geometry.metrics import alpha_max_of_angles, rho_con_of_alpha
from ..geometry.segments import segment_separation
from ..geometry.slabs import normal_angles
from ..geometry.sums import dot
from ..geometry.wrenches import hull_quality_each, hull_quality_many
from ..tolerances import (CLEARANCE_CAP_CELLS, CONCURRENCY_TOL, INDEX_PAD, TINY,
                          TRIPLE_BASE_CHUNK, TRIPLE_PAD, TRIPLE_PAIR_CHUNK)

__all__ = ['Triples', 'assemble_three_jaw', 'candidate_triples', 'search_three_jaw',
           'three_jaw_bound', 'three_jaw_rules']

_TWO_PI = 2.0 * math.pi
_GAMMA = np.array([0.0, _TWO_PI / 3, 2 * _TWO_PI / 3])
#: Directions of the chords p0 -> p1, p0 -> p2 and p1 -> p2 relative to the yaw theta.
_CHORD = np.radians([150.0, 210.0, 270.0])


def _wrap(x: FloatArray) -> FloatArray:
    out: FloatArray = (x + math.pi) % _TWO_PI - math.pi
    return out


def _unit(t: FloatArray) -> FloatArray:
    out: FloatArray = np.stack((np.cos(t), np.sin(t)), axis=-1)
    return out


class Triples:
    """
    Candidate ordered triples and their closed-form parametrisation (arrays of length K).

    ``E`` (K, 3) edges of tips 0, 1, 2; ``theta0`` the yaw at ``tau = 0``; ``Q``, ``V``
    (K, 3, 2): tip k is at ``Q[:, k] + tau V[:, k]``; ``r0``: ``r = r0 sqrt(1 + tau^2)``;
    ``lo``, ``hi``: the closed tau range allowed by the cones, ``r <= max_radius`` and the
    tips' edges (finger radius included); ``complete``: the listing was not cut by a deadline.
    """

    def __init__(self, E: IntArray, theta0: FloatArray, Q: FloatArray, V: FloatArray,
                 r0: FloatArray, lo: FloatArray, hi: FloatArray, complete: bool = True) -> None:
        self.E, self.theta0, self.Q, self.V, self.r0, self.lo, self.hi = (
            E, theta0, Q, V, r0, lo, hi)
        self.complete = complete

    def subset(self, keep: IntArray | BoolArray) -> 'Triples':
        """Select some triples."""
        return Triples(self.E[keep], self.theta0[keep], self.Q[keep], self.V[keep],
                       self.r0[keep], self.lo[keep], self.hi[keep], self.complete)


def _solve(part: Part, E: IntArray, theta: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Tips (K, 3, 2) and radius (K,) of the centric grasp of triples ``E`` at yaw ``theta``."""
    N = part.N[E]                                                 # (K, 3, 2)
    b = np.einsum('kmj,kmj->km', N, part.A[E])
    U = _unit(theta[:, None] + _GAMMA[None, :])
    M = np.concatenate((N, np.einsum('kmj,kmj->km', N, U)[..., None]), axis=2)
    det = np.linalg.det(M)
    ok = np.abs(det) > TINY
    M = np.where(ok[:, None, None], M, np.eye(3))
    x = np.linalg.solve(M, b[..., None])[..., 0]
    c, r = x[:, :2], np.where(ok, x[:, 2], np.nan)
    return c[:, None, :] + r[:, None, None] * U, r


def _cone_frame(part: Part) -> tuple[FloatArray, IntArray, FloatArray, IntArray, BoolArray]:
    """Return ``phi`` (the direction each tip's u must point), the sorted windows, usable."""
    phi = np.arctan2(-part.N[:, 1], -part.N[:, 0])
    ext, eidx = sorted_angles(phi)
    return phi, np.argsort(phi), ext, eidx, part.ell >= 2 * part.R


def cone_triples_plain(part: Part) -> tuple[IntArray, FloatArray, FloatArray]:
    """
    List every ordered triple whose three friction-cone arcs meet (the unpruned listing).

    Tip 0 on the lowest edge index; returns ``(E, lo, hi)``: the yaw arcs relative to tip 0's
    ``phi``.  O(n (a n / pi)^2) on round parts; the planner uses :func:`cone_triples`, which
    lists the same triples minus those the equilateral rule rules out (tested).
    """
    n = len(part.N)
    a = part.a
    phi, _, ext, eidx, usable = _cone_frame(part)
    rows: list[IntArray] = []
    los: list[FloatArray] = []
    his: list[FloatArray] = []
    for i in range(n):
        if not usable[i]:
            continue
        win = []
        for g in _GAMMA[1:]:
            a0, a1 = np.searchsorted(ext, [phi[i] + g - 2 * a, phi[i] + g + 2 * a])
            w = np.unique(eidx[a0:a1])
            win.append(w[(w > i) & usable[w]])
        if not len(win[0]) or not len(win[1]):
            continue
        d1 = _wrap(phi[win[0]] - _GAMMA[1] - phi[i])
        d2 = _wrap(phi[win[1]] - _GAMMA[2] - phi[i])
        lo1, hi1 = np.maximum(-a, d1 - a), np.minimum(a, d1 + a)
        o2 = np.argsort(d2)
        d2s = d2[o2]
        k0 = np.searchsorted(d2s, lo1 - a, side='right')
        k1 = np.searchsorted(d2s, hi1 + a, side='left')
        jj, kpos = ragged(k0, k1 - k0)
        if not len(jj):
            continue
        kk = o2[kpos]
        keep = win[0][jj] != win[1][kk]
        jj, kk = jj[keep], kk[keep]
        rows.append(np.column_stack((np.full(len(jj), i), win[0][jj], win[1][kk])))
        los.append(np.maximum(lo1[jj], d2[kk] - a))
        his.append(np.minimum(hi1[jj], d2[kk] + a))
    E: IntArray = (np.concatenate(rows) if rows else np.zeros((0, 3))).astype(np.intp)
    lo = np.concatenate(los) if los else np.zeros(0)
    hi = np.concatenate(his) if his else np.zeros(0)
    return E, lo, hi


def cone_triples(part: Part, grid: EdgeGrid, budget: Budget | None = None
                 ) -> tuple[IntArray, FloatArray, FloatArray, bool]:
    """
    List the cone-compatible triples whose tips can form the chuck's equilateral triangle.

    Tips ``p0, p1, p2`` counter-clockwise at 120 degrees around the centre form an
    equilateral triangle, so ``p2 = Rot(-60) p0 + Rot(60) p1``: with ``p0``, ``p1`` on the
    allowed parts of their edges, ``p2`` lies in the parallelogram ``Rot(-60) e0 + Rot(60)
    e1``, which the third edge's allowed part must meet (a necessary condition: nothing
    feasible is lost).  Pairs ``(e0, e1)`` come from a window over the sorted normals, third
    edges from the edge grid near each parallelogram, then the cone arcs and a separating
    axis test: O(n log n + P + T) for P cone-compatible pairs and T listed triples, in chunks
    of first edges and of pairs (memory), the ``budget``'s deadline checked between them.
    Returns ``(E, lo, hi, complete)``: complete False when the deadline cut the listing.
    """
    phi, _, ext, eidx, usable = _cone_frame(part)
    base = np.flatnonzero(usable)
    parts: list[tuple[IntArray, FloatArray, FloatArray]] = []
    step = TRIPLE_BASE_CHUNK if budget is None or budget.deadline is None else \
        max(1, TRIPLE_BASE_CHUNK // 8)
    for b0 in range(0, len(base), step):
        e0, e1, lo1, hi1 = _first_pairs(part, phi, ext, eidx, usable, base[b0:b0 + step])
        pair_step = TRIPLE_PAIR_CHUNK if step == TRIPLE_BASE_CHUNK else \
            max(1, TRIPLE_PAIR_CHUNK // 32)
        for c0 in range(0, len(e0), pair_step):
            if (b0 or c0) and budget is not None and budget.expired():
                return _joined(parts) + (False,)
            s = slice(c0, c0 + pair_step)
            parts.append(_third_edges(part, grid, phi, usable, e0[s], e1[s], lo1[s], hi1[s]))
    return _joined(parts) + (True,)


def _first_pairs(part: Part, phi: FloatArray, ext: FloatArray, eidx: IntArray,
                 usable: BoolArray, base: IntArray
                 ) -> tuple[IntArray, IntArray, FloatArray, FloatArray]:
    """List the pairs ``(e0, e1)`` of :func:`cone_triples` with ``e0`` in ``base``, yaw arcs."""
    a = part.a
    e0, e1 = angle_window(phi, ext, eidx, base, float(_GAMMA[1]), 2 * a)
    ok = (e1 > e0) & usable[e1]
    e0, e1 = e0[ok], e1[ok]
    d1 = _wrap(phi[e1] - _GAMMA[1] - phi[e0])
    lo1, hi1 = np.maximum(-a, d1 - a), np.minimum(a, d1 + a)
    ok = lo1 < hi1
    e0, e1, lo1, hi1 = e0[ok], e1[ok], lo1[ok], hi1[ok]
    # the chord p0 -> p1 points at theta + 150 degrees
    ok = chord_directions_meet(part, e0, e1, phi[e0] + 0.5 * (lo1 + hi1) + _CHORD[0],
                               0.5 * (hi1 - lo1))
    return e0[ok], e1[ok], lo1[ok], hi1[ok]


def _joined(parts: list[tuple[IntArray, FloatArray, FloatArray]]
            ) -> tuple[IntArray, FloatArray, FloatArray]:
    if not parts:
        return np.zeros((0, 3), dtype=np.intp), np.zeros(0), np.zeros(0)
    return (np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
            np.concatenate([p[2] for p in parts]))


def _third_edges(part: Part, grid: EdgeGrid, phi: FloatArray, usable: BoolArray,
                 e0: IntArray, e1: IntArray, lo1: FloatArray,
                 hi1: FloatArray) -> tuple[IntArray, FloatArray, FloatArray]:
    """Complete pairs ``(e0, e1)`` with the third edges of :func:`cone_triples`."""
    a = part.a
    S0, S1 = allowed_parts(part)
    c60, s60 = 0.5, 0.5 * math.sqrt(3.0)
    rm = np.array([[c60, s60], [-s60, c60]])                     # Rot(-60)
    rp = rm.T                                                    # Rot(+60)
    mid0, half0 = 0.5 * (S0 + S1) @ rm.T, 0.5 * (S1 - S0) @ rm.T
    mid1, half1 = 0.5 * (S0 + S1) @ rp.T, 0.5 * (S1 - S0) @ rp.T
    C = mid0[e0] + mid1[e1]
    hA, hB = half0[e0], half1[e1]
    la, lb = np.hypot(hA[:, 0], hA[:, 1]), np.hypot(hB[:, 0], hB[:, 1])
    along = np.where((la >= lb)[:, None], hA, hB)
    reach = np.minimum(la, lb) * math.sqrt(2.0) + TRIPLE_PAD
    pr, k = grid.near(C - along, C + along, reach, unique=False)
    i0, i1 = e0[pr], e1[pr]
    ok = (k > i0) & (k != i1) & usable[k]
    pr, k, i0 = pr[ok], k[ok], i0[ok]
    d2 = _wrap(phi[k] - _GAMMA[2] - phi[i0])
    lo = np.maximum(lo1[pr], d2 - a)
    hi = np.minimum(hi1[pr], d2 + a)
    ok = lo < hi
    pr, k, i0, lo, hi = pr[ok], k[ok], i0[ok], lo[ok], hi[ok]
    # the grid lists an edge once per cell it shares with the query
    pr, k, i0, lo, hi = _dedupe(pr * len(phi) + k, pr, k, i0, lo, hi)
    mid, half = phi[i0] + 0.5 * (lo + hi), 0.5 * (hi - lo)
    ok = (chord_directions_meet(part, i0, k, mid + _CHORD[1], half)
          & chord_directions_meet(part, e1[pr], k, mid + _CHORD[2], half)
          & _meets(S0[k], S1[k], C[pr], hA[pr], hB[pr]))
    E = np.column_stack((i0[ok], e1[pr[ok]], k[ok])).astype(np.intp)
    return E, lo[ok], hi[ok]


def _dedupe(key: IntArray, *cols: AnyArray) -> list[AnyArray]:
    """Keep the first row of each distinct ``key`` (in ``key`` order)."""
    _, first = np.unique(key, return_index=True)
    return [c[first] for c in cols]


def _meets(Q0: FloatArray, Q1: FloatArray, C: FloatArray, hA: FloatArray,
           hB: FloatArray) -> BoolArray:
    """Tell whether segments ``Q0Q1`` come within ``TRIPLE_PAD`` of ``C + [-1,1] (hA, hB)``."""
    out = np.ones(len(C), dtype=bool)
    for w in (np.column_stack((-hA[:, 1], hA[:, 0])), np.column_stack((-hB[:, 1], hB[:, 0])),
              np.column_stack((Q0[:, 1] - Q1[:, 1], Q1[:, 0] - Q0[:, 0]))):
        wl = np.hypot(w[:, 0], w[:, 1])
        c = np.einsum('ij,ij->i', w, C)
        ext_ = np.abs(np.einsum('ij,ij->i', w, hA)) + np.abs(np.einsum('ij,ij->i', w, hB))
        q0, q1 = np.einsum('ij,ij->i', w, Q0), np.einsum('ij,ij->i', w, Q1)
        pad = TRIPLE_PAD * wl
        apart = (np.minimum(q0, q1) > c + ext_ + pad) | (np.maximum(q0, q1) < c - ext_ - pad)
        out &= ~(apart & (wl > 0))
    return out


def candidate_triples(part: Part, grid: EdgeGrid | None = None, plain: bool = False,
                      budget: Budget | None = None) -> Triples:
    """
    Every ordered triple (tip 0 on the lowest edge index) with a non-empty closed tau range.

    Directions and the equilateral rule first (:func:`cone_triples`; ``plain``: the unpruned
    :func:`cone_triples_plain`), then the closed-form range of each triple.  A ``budget``
    whose deadline passes cuts the listing (``Triples.complete`` False).
    """
    complete = True
    if plain:
        E, lo, hi = cone_triples_plain(part)
    else:
        E, lo, hi, complete = cone_triples(part, grid if grid is not None else EdgeGrid(part.P),
                                           budget)
    T = _closed_form(part, E, lo, hi)
    T.complete = complete
    return T


def _closed_form(part: Part, E: IntArray, lo: FloatArray, hi: FloatArray) -> Triples:
    """Bound triples ``E`` in tau in closed form (cone arcs ``lo..hi`` from tip 0's phi)."""
    phi = np.arctan2(-part.N[:, 1], -part.N[:, 0])
    ref = phi[E[:, 0]]
    ok = lo < hi
    E, ref, lo, hi = E[ok], ref[ok], lo[ok], hi[ok]
    # D(theta) = sum_m cof_m cos(theta + gamma_m - angle(n_m)) = rho cos(theta - theta0)
    N = part.N[E]
    cof = np.stack([N[:, (m + 1) % 3, 0] * N[:, (m + 2) % 3, 1]
                    - N[:, (m + 1) % 3, 1] * N[:, (m + 2) % 3, 0] for m in range(3)], axis=1)
    Z = np.sum(cof * np.exp(1j * (_GAMMA[None, :] - np.arctan2(N[..., 1], N[..., 0]))), axis=1)
    rho = np.abs(Z)
    theta0 = -np.angle(Z)
    bvec = np.einsum('kmj,kmj->km', N, part.A[E])
    num_r = np.linalg.det(np.concatenate((N, bvec[..., None]), axis=2))
    # branch with r > 0 at tau = 0
    theta0 = np.where(num_r < 0, theta0 + math.pi, theta0)
    r0 = np.abs(num_r) / np.maximum(rho, TINY)
    good = (rho > TINY) & (r0 > 0)
    # phi = theta - theta0 must keep cos phi >= r0 / rad_hi
    psi = np.arccos(np.clip(r0 / part.rad_hi, 0.0, 1.0))
    good &= r0 <= part.rad_hi
    mid = ref + 0.5 * (lo + hi)
    half = 0.5 * (hi - lo)
    delta = _wrap(theta0 - mid)
    plo = np.maximum(-half, delta - psi) + mid - theta0            # phi range
    phi_hi = np.minimum(half, delta + psi) + mid - theta0
    good &= plo < phi_hi
    plo, phi_hi = _wrap(plo), _wrap(phi_hi)
    tlo, thi = np.tan(plo), np.tan(phi_hi)
    T = Triples(E, theta0, np.zeros((len(E), 3, 2)), np.zeros((len(E), 3, 2)), r0, tlo, thi)
    T = T.subset(np.flatnonzero(good & (tlo <= thi)))
    if not len(T.E):
        return T
    p0, _ = _solve(part, T.E, T.theta0)
    p1, _ = _solve(part, T.E, T.theta0 + 0.25 * math.pi)
    T.Q, T.V = p0, p1 - p0
    # the tips' edges: s_k(tau) = s0 + tau s1 within [R, ell - R]
    tvec = part.T[T.E]
    s0 = np.einsum('kmj,kmj->km', T.Q - part.A[T.E], tvec)
    s1 = np.einsum('kmj,kmj->km', T.V, tvec)
    ell = part.ell[T.E]
    lo_s, hi_s = part.inset - s0, ell - part.inset - s0
    with np.errstate(divide='ignore', invalid='ignore'):
        a_ = np.where(s1 > 0, lo_s / s1, np.where(s1 < 0, hi_s / s1, -np.inf))
        b_ = np.where(s1 > 0, hi_s / s1, np.where(s1 < 0, lo_s / s1, np.inf))
    flat_bad = (s1 == 0) & ((lo_s > 0) | (hi_s < 0))
    T.lo = np.maximum(T.lo, a_.max(axis=1))
    T.hi = np.minimum(T.hi, b_.min(axis=1))
    return T.subset(np.flatnonzero((T.lo <= T.hi) & ~flat_bad.any(axis=1)))


def three_jaw_rules(part: Part, T: Triples, tau: FloatArray, h: FloatArray,
                    clear: BoolArray | None = None, costly: bool = True,
                    epsilon: bool = True) -> tuple[dict[str, FloatArray], CellValues]:
    """
    Rate centric grasps of triples ``T`` at ``tau`` (cells of half-width ``h``; 0: points).

    Margins: the tips' edge positions, the cones, ``min_radius`` (``max_radius`` and the
    cones' ranges are in ``T.lo..T.hi`` already but checked again) and, on non-convex parts
    and unless ``costly`` is False, each tip's radial approach (from the edge grid, capped:
    ``docs/grippers.md``, "Edge index"), skipped where ``clear``.  Lipschitz bounds in tau:
    ``docs/grippers.md``, "Bounds".  Without ``epsilon`` only the rules are rated (``eps``
    is zero).
    """
    p = T.Q + tau[:, None, None] * T.V
    r = T.r0 * np.sqrt(1 + tau * tau)
    theta = T.theta0 + np.arctan(tau)
    U = _unit(theta[:, None] + _GAMMA[None, :])
    N = part.N[T.E]
    s = np.einsum('kmj,kmj->km', p - part.A[T.E], part.T[T.E])
    ell = part.ell[T.E]
    edge = np.minimum(s - part.inset, ell - part.inset - s)       # (B, 3)
    cross = np.abs(N[..., 0] * U[..., 1] - N[..., 1] * U[..., 0])
    cone = part.a - np.arctan2(cross, -np.einsum('kmj,kmj->km', N, U))
    vlen = np.linalg.norm(T.V, axis=2)                             # (B, 3)
    lip_p = vlen * h[:, None]
    lip_r = T.r0 * h
    margins = {'edge': edge, 'cone': cone, 'rad_lo': r - part.rad_lo, 'rad_hi': part.rad_hi - r}
    feasible = ((edge >= 0).all(axis=1) & (cone > 0).all(axis=1) & (margins['rad_lo'] >= 0)
                & (margins['rad_hi'] >= 0) & (r > 0))
    excluded = ((edge + lip_p < 0).any(axis=1) | (cone + h[:, None] <= 0).any(axis=1)
                | (margins['rad_lo'] + lip_r < 0) | (margins['rad_hi'] + lip_r < 0))
    sure = ((edge - lip_p >= 0).all(axis=1) & (cone - h[:, None] > 0).all(axis=1)
            & (margins['rad_lo'] - lip_r >= 0) & (margins['rad_hi'] - lip_r >= 0)
            & (T.r0 > 0))
    done = np.ones(len(tau), dtype=bool) if part.convex or not costly else (
        np.zeros(len(tau), dtype=bool) if clear is None else clear.copy())
    todo = np.flatnonzero(~done)
    margins['sweep'] = np.full((len(tau), 3), np.inf)
    work = 0
    if len(todo):
        ok, safe, out, margins['sweep'][todo], work = _tip_sweeps(
            part, T.E[todo], p[todo], N[todo], U[todo], r[todo], lip_p[todo], lip_r[todo],
            h[todo])
        excluded[todo] |= out
        feasible[todo] &= ok
        done[todo] = safe
        sure[todo] &= safe
    eps = hull_quality_many(wrenches_many(part, p, N)) if epsilon else np.zeros(len(tau))
    lip = math.cos(part.a) * lip_p.max(axis=1) / part.L
    return margins, CellValues(eps=eps, lip=lip, feasible=feasible, excluded=excluded,
                               clear=done, sure=sure & done, work=work)


def _tip_sweeps(part: Part, E: IntArray, p: FloatArray, N: FloatArray, U: FloatArray,
                r: FloatArray, lip_p: FloatArray, lip_r: FloatArray, h: FloatArray
                ) -> tuple[BoolArray, BoolArray, BoolArray, FloatArray, int]:
    """
    Rate each tip's radial approach (its disk from ``max_radius`` in to ``r`` along ``-u``).

    Returns ``(holds, clear, excluded, margins (B, 3), work)``: the centres' sweeps miss the
    part, the cells' do (margin minus its Lipschitz bound), some tip's is blocked everywhere:
    by the whole sweep's margin and Lipschitz bound, or by its nearest edge (the witness)
    against the sweep's first part only, whose bound lacks the long travel's turn
    (:func:`_witness_blocks`; ``docs/grippers.md``, "Bounds of the rules").
    """
    strict = part.R == 0
    ok = np.ones(len(E), dtype=bool)
    safe = np.ones(len(E), dtype=bool)
    out = np.zeros(len(E), dtype=bool)
    margins = np.zeros((len(E), 3))
    grid = part.grid if part.grid is not None else EdgeGrid(part.P)
    reach = CLEARANCE_CAP_CELLS * grid.cell
    work = 0
    for k in range(3):
        q = p[:, k] - part.R * N[:, k]
        travel = np.maximum(part.rad_hi - r, 0.0)[:, None]
        lip = lip_p[:, k] + lip_r + (np.abs(part.rad_hi - r) + lip_r) * h
        cap = part.R + np.clip(lip, INDEX_PAD * grid.cell, reach)
        sep, wit, w = near_clearance(grid, q, q + travel * U[:, k], cap, [E[:, k]])
        sw = sep - part.R
        work += w
        margins[:, k] = sw
        ok &= (sw > 0) if strict else (sw >= 0)
        out |= (sw + lip <= 0) if strict else (sw + lip < 0)
        safe &= (sw - lip > 0) if strict else (sw - lip >= 0)
        t = np.flatnonzero(~out & ~safe & (wit >= 0))
        if len(t):
            out[t] = _witness_blocks(part, q[t], U[t, k], travel[t, 0] - lip_r[t], wit[t],
                                     lip_p[t, k], h[t])
    return ok, safe, out, margins, work


def _witness_blocks(part: Part, q: FloatArray, u: FloatArray, reach: FloatArray,
                    e: IntArray, lip_q: FloatArray, h: FloatArray) -> BoolArray:
    """
    Tell whether the first part of each tip's sweep meets edge ``e`` everywhere in its cell.

    The part ``q -> q + L u`` with ``L`` twice the farthest reach of the edge along ``u``
    (at most ``reach``, the least travel over the cell): its ends move by at most
    ``lip_q + L h`` over the cell (``|du| <= h``: the yaw is ``theta0 + atan(tau)``), so its
    signed separation from the edge stays below its centre's plus that bound; at or below
    the finger radius (below it for disk tips) the tip meets the edge at every ``tau``.
    """
    A, Bv = part.P[e], part.P[(e + 1) % part.n]
    far = np.maximum(dot(A - q, u), dot(Bv - q, u))
    L = np.minimum(2.0 * np.maximum(far, 0.0), reach)
    sep = segment_separation(q, q + L[:, None] * u, A, Bv) - part.R
    lip = lip_q + L * h
    out: BoolArray = (L > 0) & ((sep + lip <= 0) if part.R == 0 else (sep + lip < 0))
    return out


def three_jaw_bound(part: Part, T: Triples, tau: FloatArray, h: FloatArray) -> FloatArray:
    """
    Bound epsilon from above over cells ``tau +- h`` of centric grasps, tightly.

    The tips move affinely in tau (``p_k = Q_k + tau V_k``), so only the torques move
    (:func:`~._bounds.epsilon_bound`: the facet planes' closed form in one parameter); also at
    most the forces' bound :func:`~._bounds.force_bound`.
    """
    N = part.N[T.E]
    W = wrenches_many(part, T.Q + tau[:, None, None] * T.V, N)
    out: FloatArray = np.minimum(
        epsilon_bound(W, torque_slopes(part, N, T.V[:, :, None, :]), h[:, None]),
        force_bound(force_hulls(part, N)))
    return out


def search_three_jaw(part: Part, T: Triples, keep: int, budget: Budget | None = None,
                     floor: float = -np.inf) -> SearchResult:
    """
    Run the certified search over candidate triples (:mod:`._search`).

    Parameters
    ----------
    part : Part
        The part and the gripper's lengths (local units).
    T : Triples
        The candidates (:func:`candidate_triples`).
    keep : int
        How many best triples to certify (the listing; ties within the band are kept too).
    budget : Budget or None
        Work bound, deadline and progress reports of the search.
    floor : float
        A known epsilon at most the K-th best (a piece of a split search).

    Returns
    -------
    SearchResult
        The best epsilon and ``tau`` per triple.

    """
    K = len(T.E)

    def tight(c: IntArray, x: FloatArray, h: FloatArray) -> FloatArray:
        return three_jaw_bound(part, T.subset(c), x[:, 0], h[:, 0])

    def cheap(c: IntArray, x: FloatArray, h: FloatArray) -> CellValues:
        return three_jaw_rules(part, T.subset(c), x[:, 0], h[:, 0], costly=False)[1]

    def costly(c: IntArray, x: FloatArray, h: FloatArray) -> CellValues:
        return three_jaw_rules(part, T.subset(c), x[:, 0], h[:, 0])[1]

    return branch_and_bound(np.arange(K), T.lo[:, None], T.hi[:, None], K, cheap,
                            None if part.convex else costly, tight, keep=keep, budget=budget,
                            floor=floor)


def sweeps_clear(part: Part, T: Triples, t0: FloatArray, t1: FloatArray) -> BoolArray:
    """
    Tell whether every tip's radial approach is clear for every yaw of a cell ``[t0, t1]``.

    Tip k's disk centre moves affinely from ``qa`` to ``qb`` and its direction ``u_k`` turns
    over an arc of width ``delta < pi``; its sweeps, at most ``T = max_radius - r_min`` long,
    lie in ``[qa, qb] + sector``, and the sector in the triangle ``{0, A, B}``
    (``A, B = T u / cos(delta / 2)`` at the arc's ends), which lies in the parallelogram
    ``[0,1] A + [0,1] (B - A)``: so in a hexagon, which no edge but the tip's may come into.
    """
    B = len(t0)
    ok = np.ones(B, dtype=bool)
    grid = part.grid if part.grid is not None else EdgeGrid(part.P)
    th0, th1 = T.theta0 + np.arctan(t0), T.theta0 + np.arctan(t1)
    delta = th1 - th0
    tmin = np.where((t0 <= 0) & (t1 >= 0), 0.0, np.minimum(np.abs(t0), np.abs(t1)))
    reach = np.maximum(part.rad_hi - T.r0 * np.sqrt(1 + tmin * tmin), 0.0)
    scale = reach / np.maximum(np.cos(0.5 * delta), TINY)
    N = part.N[T.E]
    strict = part.R == 0
    for k in range(3):
        qa = T.Q[:, k] + t0[:, None] * T.V[:, k] - part.R * N[:, k]
        qb = T.Q[:, k] + t1[:, None] * T.V[:, k] - part.R * N[:, k]
        # past |q| + 2 + R from q a sweep is far out of the part's disk (radius 1): no edge
        edge_reach = np.maximum(np.hypot(*qa.T), np.hypot(*qb.T)) + 2 + part.R
        sk = np.minimum(scale, edge_reach / np.maximum(np.cos(0.5 * delta), TINY))
        A = sk[:, None] * _unit(th0 + _GAMMA[k])
        Bv = sk[:, None] * _unit(th1 + _GAMMA[k])
        hexagon = zonotope(qa, qb - qa, A, Bv - A)
        ok &= region_clear(grid, hexagon, [T.E[:, k]], part.R, strict)
    out: BoolArray = ok & (delta < 0.5 * math.pi)
    return out


def assemble_three_jaw(part: Part, T: Triples, params: FloatArray,
                       budget: Budget | None = None) -> list[GripperGrasp]:
    """
    Build the gripper grasps of triples ``T`` at ``tau = params[:, 0]`` (B, 1).

    Each with its yaw arc (:func:`~._intervals.certified_range` over tau, stopped at the
    ``budget``'s deadline), centre shift and ``rho_con``; local units in, input units out.
    """
    tau = params[:, 0]
    margins, _ = three_jaw_rules(part, T, tau, np.zeros_like(tau))

    def rate(ids: IntArray, x: FloatArray, h: FloatArray) -> CellValues:
        cv = three_jaw_rules(part, T.subset(ids), x, h, costly=False, epsilon=False)[1]
        assert cv.sure is not None
        t = np.flatnonzero(cv.sure)
        if len(t) and not part.convex:
            cv.sure[t] = sweeps_clear(part, T.subset(ids[t]), x[t] - h[t], x[t] + h[t])
        return cv

    def point_ok(ids: IntArray, x: FloatArray) -> BoolArray:
        return three_jaw_rules(part, T.subset(ids), x, np.zeros_like(x),
                               epsilon=False)[1].feasible

    arc = certified_range(rate, point_ok, tau, T.lo, T.hi, budget=budget)
    poly = part.polygon
    P = T.Q + tau[:, None, None] * T.V
    eps = hull_quality_each(wrenches_many(part, P, part.N[T.E]))
    out = []
    for b in range(len(tau)):
        E = T.E[b]
        p = T.Q[b] + tau[b] * T.V[b]
        r = float(T.r0[b] * math.sqrt(1 + tau[b] ** 2))
        theta = float(T.theta0[b] + math.atan(tau[b]))
        U = _unit(theta + _GAMMA)
        c = p[0] - r * U[0]
        N = part.N[E]
        # part offset: tip k's ray lands at s_k + delta . w_k
        tv = part.T[E]
        w = tv - N * (np.einsum('ij,ij->i', U, tv) / np.einsum('ij,ij->i', N, U))[:, None]
        room = margins['edge'][b]
        wlen = np.maximum(np.linalg.norm(w, axis=1), TINY)
        shift = float(np.min(np.maximum(room, 0.0) / wlen))
        concurrent = bool(np.all(np.abs(U[:, 0] * N[:, 1] - U[:, 1] * N[:, 0]) <=
                                 CONCURRENCY_TOL))
        rho = float(rho_con_of_alpha(alpha_max_of_angles(*normal_angles(N)))) \
            if concurrent else None
        ends = np.stack([T.Q[b] + t * T.V[b] for t in arc[b]], axis=1)   # (3, 2, 2)
        yaw = float(_wrap(np.array(theta + math.pi)))
        # yaw of jaw 1 over the arc, on the same 2 pi branch as the reported yaw
        th = T.theta0[b] + np.arctan(arc[b]) + (yaw - theta)
        out.append(GripperGrasp(
            hand='three-jaw', edges=tuple(int(e) for e in E), contacts=poly.to_world(p),
            normals=N, closing=-U, epsilon=float(eps[b]), margins=margins['cone'][b],
            intervals=poly.to_world(ends), position=poly.to_world(c),
            yaw=yaw, opening=r * poly.scale,
            robustness=shift * poly.scale, theta_arc=th, center_shift=shift * poly.scale,
            rho_con=rho))
    return out
