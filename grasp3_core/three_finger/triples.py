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

"""Edge triples selected by their normals alone, and the choice among optima.

The residual radius of an edge triple depends only on its three unit-circle
points q (paper, section II): ``rho_con = cos(alpha_max / 2)``.  This module
enumerates, for a bound G on ``alpha_max``, every edge triple whose largest
normal gap is at most G, in time proportional to n log n plus their number;
and picks, among feasible triples, the optimum the way every solver reports
it (largest ``rho_con``; ties within :data:`~grasp3_core.geometry.metrics.RHO_TIE`
broken by the largest positional tolerance, then lexicographically).
"""

from __future__ import annotations

import numpy as np

from ..geometry.slabs import SLAB_TOL, TWO_PI, Slabs, slab_chebyshev_radius
from ..geometry.metrics import RHO_TIE, alpha_max_of_angles

__all__ = ['AngleIndex', 'best_feasible', 'best_feasible_within', 'feasible_in_band',
           'select_optimal']

_ANGLE_EPS = 1e-12
_CHUNK = 1 << 20


class AngleIndex:
    """Edges sorted by normal angle, for counting and listing triples by ``alpha_max``."""

    def __init__(self, angles: np.ndarray):
        self.order = np.argsort(angles, kind='stable')
        self.sorted = angles[self.order]
        self.n = len(angles)

    def _pairs(self, G: float):
        """Sorted positions (p, q), p < q, that can start a triple of max gap <= G.

        In counter-clockwise order p < q < r the gaps are A[q]-A[p], A[r]-A[q]
        and 2*pi - (A[r]-A[p]).  Each <= G forces 2*pi - 2G <= A[q]-A[p] <= G.
        Also returns, per pair, the half-open range [r0, r1) of valid r.
        """
        A = self.sorted
        n = self.n
        G = G + _ANGLE_EPS
        qlo = np.searchsorted(A, A + (TWO_PI - 2 * G), 'left')
        qhi = np.searchsorted(A, A + G, 'right')
        qlo = np.maximum(qlo, np.arange(n) + 1)
        cnt = np.clip(qhi - qlo, 0, None)
        p = np.repeat(np.arange(n), cnt)
        if p.size == 0:
            e = np.zeros(0, dtype=np.int64)
            return e, e, e, e
        start = np.repeat(qlo, cnt)
        offs = np.arange(p.size) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        q = start + offs
        r0 = np.maximum(q + 1, np.searchsorted(A, A[p] + (TWO_PI - G), 'left'))
        r1 = np.searchsorted(A, A[q] + G, 'right')
        return p, q, r0, np.maximum(r1, r0)

    def count_within(self, G: float) -> int:
        """Number of edge triples whose largest normal gap is at most G."""
        p, q, r0, r1 = self._pairs(G)
        return int(np.sum(r1 - r0))

    def triples_within(self, G: float):
        """Yield chunks (m, 3) of edge triples (ascending indices) with max gap <= G."""
        p, q, r0, r1 = self._pairs(G)
        cnt = r1 - r0
        keep = cnt > 0
        p, q, r0, cnt = p[keep], q[keep], r0[keep], cnt[keep]
        bounds = np.cumsum(cnt)
        start = 0
        while start < len(p):
            stop = int(np.searchsorted(bounds, bounds[start] - cnt[start] + _CHUNK, 'right'))
            stop = max(stop, start + 1)
            c = cnt[start:stop]
            pp = np.repeat(p[start:stop], c)
            qq = np.repeat(q[start:stop], c)
            rr = np.repeat(r0[start:stop], c) + (
                np.arange(pp.size) - np.repeat(np.cumsum(c) - c, c))
            T = np.sort(self.order[np.column_stack((pp, qq, rr))], axis=1)
            yield T
            start = stop


def select_optimal(T: np.ndarray, rho: np.ndarray, R: np.ndarray):
    """Indices into T of the optimal triples, best first.

    Optimal: ``rho >= max(rho) - RHO_TIE``; ordered by decreasing radius R,
    then lexicographically by the (ascending) triple.
    """
    if len(T) == 0:
        return np.zeros(0, dtype=int)
    best = rho.max()
    idx = np.flatnonzero(rho >= best - RHO_TIE)
    sub = T[idx]
    order = np.lexsort((sub[:, 2], sub[:, 1], sub[:, 0], -R[idx]))
    return idx[order]


def best_feasible(slabs: Slabs, chunks) -> tuple[float, np.ndarray, np.ndarray]:
    """The feasible force-closure triples of largest ``rho_con`` among the given ones.

    Parameters
    ----------
    chunks : iterable of (m, 3) int arrays
        Edge triples with ascending indices.

    Returns
    -------
    rho_star : float
        Largest ``rho_con`` of a feasible force-closure triple, 0.0 if none.
    triples : (m, 3) int array
        All triples reaching it (within RHO_TIE), best first (see
        :func:`select_optimal`).
    radii : (m,) float array
        Their inscribed-disk radii, local units.
    """
    keep_t, keep_r, keep_rho = [], [], []
    best = 0.0
    for T in chunks:
        alpha = alpha_max_of_angles(slabs.angles[T[:, 0]], slabs.angles[T[:, 1]],
                                    slabs.angles[T[:, 2]])
        ok = alpha < np.pi - slabs.closure_eps
        T, alpha = T[ok], alpha[ok]
        if len(T) == 0:
            continue
        R = slab_chebyshev_radius(slabs, T[:, 0], T[:, 1], T[:, 2])
        ok = R > SLAB_TOL
        if not ok.any():
            continue
        rho = np.cos(alpha[ok] / 2)
        if rho.max() < best - RHO_TIE:
            continue
        best = max(best, float(rho.max()))
        sel = rho >= best - RHO_TIE
        keep_t.append(T[ok][sel])
        keep_r.append(R[ok][sel])
        keep_rho.append(rho[sel])
    if not keep_t:
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    T = np.concatenate(keep_t)
    R = np.concatenate(keep_r)
    rho = np.concatenate(keep_rho)
    idx = select_optimal(T, rho, R)
    return float(rho.max()), T[idx], R[idx]


def best_feasible_within(slabs: Slabs, index: AngleIndex, G: float):
    """:func:`best_feasible` over the triples whose largest normal gap is at most G."""
    return best_feasible(slabs, index.triples_within(G))


def _band_chunks(index: AngleIndex, G_lo: float, G_hi: float):
    """Yield chunks of the edge triples whose largest normal gap lies in [G_lo, G_hi].

    The largest gap of a triple is the arc between two of its members with
    the third beyond it: enumerate those *limiting pairs* (p, q), arc
    ``A[q] - A[p]`` in the band (q up to one turn past p), then the thirds r
    whose two other gaps do not exceed the arc.  A triple with two equal
    largest gaps is listed twice; callers deduplicate.
    """
    A = index.sorted
    n = index.n
    A2 = np.concatenate((A, A + TWO_PI))
    p = np.arange(n)
    q_lo = np.maximum(np.searchsorted(A2, A + G_lo - _ANGLE_EPS, 'left'), p + 1)
    q_hi = np.minimum(np.searchsorted(A2, A + G_hi + _ANGLE_EPS, 'right'), p + n)
    cnt = np.clip(q_hi - q_lo, 0, None)
    P = np.repeat(p, cnt)
    Q = np.repeat(q_lo, cnt) + (np.arange(P.size) - np.repeat(np.cumsum(cnt) - cnt, cnt))
    for s in range(0, P.size, _CHUNK // 8):
        pp, qq = P[s:s + _CHUNK // 8], Q[s:s + _CHUNK // 8]
        arc = A2[qq] - A[pp]
        r0 = np.maximum(qq + 1, np.searchsorted(A2, A[pp] + TWO_PI - arc - _ANGLE_EPS, 'left'))
        r1 = np.minimum(pp + n, np.searchsorted(A2, A2[qq] + arc + _ANGLE_EPS, 'right'))
        c = np.clip(r1 - r0, 0, None)
        if not c.any():
            continue
        p3 = np.repeat(pp, c)
        q3 = np.repeat(qq, c)
        r3 = np.repeat(r0, c) + (np.arange(p3.size) - np.repeat(np.cumsum(c) - c, c))
        yield np.sort(index.order[np.column_stack((p3, q3 % n, r3 % n))], axis=1)


def feasible_in_band(slabs: Slabs, index: AngleIndex, G_lo: float, G_hi: float):
    """All feasible force-closure triples whose ``alpha_max`` lies in [G_lo, G_hi].

    Returns ``(triples, rho, radii)`` sorted best first: decreasing
    ``rho_con`` (ties within RHO_TIE by decreasing radius, then
    lexicographically); each triple once.
    """
    keep_t, keep_r, keep_rho = [], [], []
    for T in _band_chunks(index, G_lo, G_hi):
        alpha = alpha_max_of_angles(slabs.angles[T[:, 0]], slabs.angles[T[:, 1]],
                                    slabs.angles[T[:, 2]])
        ok = alpha < np.pi - slabs.closure_eps
        T, alpha = T[ok], alpha[ok]
        R = slab_chebyshev_radius(slabs, T[:, 0], T[:, 1], T[:, 2])
        ok = R > SLAB_TOL
        keep_t.append(T[ok])
        keep_r.append(R[ok])
        keep_rho.append(np.cos(alpha[ok] / 2))
    if not keep_t:
        return np.zeros((0, 3), dtype=int), np.zeros(0), np.zeros(0)
    T, first = np.unique(np.concatenate(keep_t), axis=0, return_index=True)
    rho = np.concatenate(keep_rho)[first]
    R = np.concatenate(keep_r)[first]
    # rank: rho rounded to the tie tolerance, then radius, then the triple
    level = np.round(rho / RHO_TIE)
    order = np.lexsort((T[:, 2], T[:, 1], T[:, 0], -R, -level))
    return T[order], rho[order], R[order]
