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
Edge triples selected by their normals alone, and the choice among optima.

The residual radius of an edge triple depends only on its three unit-circle
points q (paper, section II): ``rho_con = cos(alpha_max / 2)``.  This module
enumerates, for a bound G on ``alpha_max``, every edge triple whose largest
normal gap is at most G, in time proportional to n log n plus their number;
and picks, among feasible triples, the optimum the way every solver reports
it (largest ``rho_con``; ties within :data:`~grasp3_core.geometry.metrics.RHO_TIE`
broken by the largest positional tolerance, then lexicographically).
"""

from __future__ import annotations

import math
from typing import Any, Iterable, Iterator

import numpy as np

from ..compiled import kernels
from ..geometry.metrics import alpha_max_of_angles, RHO_TIE
from ..geometry.slabs import (misses_corners, pair_corners, slab_chebyshev_radius, SLAB_TOL,
                              Slabs, TWO_PI)
from ..tolerances import ANGLE_EPS, QUICK_CROSS_MIN

__all__ = ['AngleIndex', 'BestTriples', 'best_feasible', 'best_feasible_within',
           'best_in_band', 'feasible_best_first', 'feasible_in_band', 'feasible_triples',
           'radius_caps', 'select_optimal']

_ANGLE_EPS = ANGLE_EPS   # grasp3_core/tolerances.py
_CHUNK = 1 << 16      # triples per chunk: their temporaries stay in the cache
_PAIRS = 1 << 15      # pairs per block of the listings
_KERNEL_CHUNK = 1 << 20     # triples one call of the C++ listing may list (memory bound)
#: Candidates of a chunk slab-tested first (largest radius bounds), then 8 times more each
#: step, the rest pruned in between: a search step, results do not depend on it.
_PROBE = 1024
#: Radius bounds sampled to pick a probe's threshold (:func:`_widest`); a search step.
_SAMPLE = 4096


class AngleIndex:
    """
    Edges sorted by normal angle, for counting and listing triples by ``alpha_max``.

    Memory O(n) plus one chunk: triples and their pairs are produced in
    blocks of at most about :data:`_CHUNK` entries, and :meth:`count_within`
    counts without listing.
    """

    def __init__(self, angles: np.ndarray):
        self.order = np.argsort(angles, kind='stable')
        self.sorted = angles[self.order]
        self.n = len(angles)
        self._next = np.arange(1, self.n + 1)      # q + 1 for each position q
        # angles in [0, 2 pi) (as Slabs has them): a listed triple's alpha_max can be read
        # off its sorted positions, the reference's arithmetic on the same values
        self._in_range = bool(self.n == 0 or (self.sorted[0] >= 0
                                              and self.sorted[-1] < TWO_PI))

    def _windows(self, G: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """
        Per sorted position p: the range [qlo, qhi) of q, the bound s of r, and t(q).

        In counter-clockwise order p < q < r the gaps are A[q]-A[p], A[r]-A[q]
        and 2*pi - (A[r]-A[p]).  Each <= G forces 2*pi - 2G <= A[q]-A[p] <= G;
        the valid r of a pair are ``[max(q + 1, s[p]), max(t[q], that))``.
        """
        A = self.sorted
        G = G + _ANGLE_EPS
        qlo = np.maximum(np.searchsorted(A, A + (TWO_PI - 2 * G), 'left'), self._next)
        t = np.searchsorted(A, A + G, 'right')
        qhi = np.maximum(t, qlo)
        s = np.searchsorted(A, A + (TWO_PI - G), 'left')
        return qlo, qhi, s, t

    def count_within(self, G: float, compiled: bool = True) -> int:
        """
        Count the edge triples whose largest normal gap is at most G, in O(n log n).

        Per pair the count is ``max(0, t[q] - max(q + 1, s[p]))``; ``t`` is
        non-decreasing and ``t[q] >= q + 1``, so the sum over q of each p
        splits into two ranges read off prefix sums.  In C++ when the extension
        imports (``compiled``: the shortcut's bisections call this some 100 times
        per part), in the same arithmetic; the numpy code below is its reference.
        """
        n = self.n
        if n < 3:
            return 0
        kern = kernels() if compiled else None
        if kern is not None:
            return int(kern.count_within(self.sorted, G, _ANGLE_EPS))
        qlo, qhi, s, t = self._windows(G)
        c1 = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(t - self._next, out=c1[1:])       # sum of t[q] - q - 1
        c2 = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(t, out=c2[1:])                    # sum of t[q]
        # q >= s - 1: term t[q] - q - 1 (a, b, a2, b2 are in [0, n]: clipped by hand, as
        # np.clip costs more than the rest)
        a = np.minimum(np.maximum(qlo, s - 1), n)
        b = np.maximum(qhi, a)
        total = int((c1[b] - c1[a]).sum())
        # q < s - 1 and t[q] >= s: term t[q] - s
        q0 = np.searchsorted(t, s, 'left')
        a2 = np.minimum(np.maximum(qlo, q0), n)
        b2 = np.maximum(np.minimum(qhi, s - 1), a2)
        total += int((c2[b2] - c2[a2] - s * (b2 - a2)).sum())
        return total

    def _pair_blocks(
            self, G: float) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        """Yield blocks ``(p, q, r0, r1)`` of the pairs of :meth:`_windows`, bounded in size."""
        qlo, qhi, s, t = self._windows(G)
        cnt = qhi - qlo
        bounds = np.cumsum(cnt)
        step = _PAIRS
        start = 0
        n = self.n
        while start < n:
            base = int(bounds[start] - cnt[start])
            stop = int(np.searchsorted(bounds, base + step, 'right'))
            stop = min(n, max(stop, start + 1))
            c = cnt[start:stop]
            p = np.repeat(np.arange(start, stop), c)
            if p.size:
                q = np.repeat(qlo[start:stop], c) + (
                    np.arange(p.size) - np.repeat(np.cumsum(c) - c, c))
                r0 = np.maximum(q + 1, s[p])
                r1 = np.maximum(t[q], r0)
                yield p, q, r0, r1
            start = stop

    def triples_within(self, G: float, exclude: float | None = None) -> Iterator[np.ndarray]:
        """
        Yield chunks (m, 3) of edge triples (ascending indices) with max gap <= G.

        With ``exclude``, the triples also listed for that smaller bound are
        left out (the same index arithmetic decides both lists, so successive
        bounds never repeat a triple).
        """
        for T, _ in self.triples_and_alpha_within(G, exclude, alpha=False):
            yield T

    def _pair_runs(self, G: float, exclude: float | None
                   ) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        """
        Yield blocks ``(p, q, start, count)``: each pair's run of fresh thirds (non-empty).

        With ``exclude``, the thirds also listed for that bound are [x0, x1) (empty when q is
        outside its window); the fresh ones, [r0, x0) and [x1, r1), are two runs per pair.
        """
        if exclude is not None:
            e_lo, e_hi, e_s, e_t = self._windows(exclude)
        for p, q, r0, r1 in self._pair_blocks(G):
            if exclude is None:
                start, cnt = r0, r1 - r0
            else:
                inside = (q >= e_lo[p]) & (q < e_hi[p])
                x0 = np.maximum(q + 1, e_s[p])
                x1 = np.where(inside, np.maximum(e_t[q], x0), x0)
                end1 = np.minimum(r1, x0)
                start2 = np.maximum(np.maximum(r0, x1), end1)
                p, q = np.repeat(p, 2), np.repeat(q, 2)
                start = np.column_stack((r0, start2)).ravel()
                cnt = np.column_stack((end1 - r0, r1 - start2)).ravel()
            keep = cnt > 0
            yield p[keep], q[keep], start[keep], cnt[keep]

    def _listed_compiled(self, kern: Any, sites: Slabs | None, G: float,
                         exclude: float | None,
                         alpha: bool) -> Iterator[tuple[np.ndarray, np.ndarray | None]]:
        """:meth:`triples_and_alpha_within` by the C++ listing (``_kernels.list_thirds``)."""
        A = self.sorted
        corner = sites is not None
        if sites is not None:
            ux = np.ascontiguousarray(sites.u[:, 0])
            uy = np.ascontiguousarray(sites.u[:, 1])
            lo, hi = sites.lo, sites.hi
        else:
            ux = uy = lo = hi = np.zeros(self.n)
        premise = G + 2 * _ANGLE_EPS < np.pi
        for p, q, start, cnt in self._pair_runs(G, exclude):
            ends = np.cumsum(cnt)
            first = 0
            while first < len(p):
                stop = int(np.searchsorted(ends, ends[first] - cnt[first] + _KERNEL_CHUNK,
                                           'right'))
                part = slice(first, max(stop, first + 1))
                first = part.stop
                P, Q, R, gaps = kern.list_thirds(A, ux, uy, lo, hi, p[part], q[part],
                                                 start[part], cnt[part], corner, premise,
                                                 _ANGLE_EPS, SLAB_TOL, QUICK_CROSS_MIN)
                if len(P):
                    T = np.sort(self.order[np.column_stack((P, Q, R))], axis=1)
                    yield T, (gaps if alpha else None)

    def triples_and_alpha_within(
            self, G: float, exclude: float | None = None, alpha: bool = True,
            slabs: Slabs | None = None,
            compiled: bool = True) -> Iterator[tuple[np.ndarray, np.ndarray | None]]:
        """
        :meth:`triples_within`, each chunk with its triples' ``alpha_max``.

        Bit for bit :func:`~grasp3_core.geometry.metrics.alpha_max_of_angles`
        of the triple's angles: the three sorted positions hold the sorted
        values, so the gaps are the same differences (read off directly when
        the angles lie in [0, 2 pi), else through that function).

        With ``slabs`` (the sites of this index's angles), the triples whose
        slabs surely do not meet (:func:`~grasp3_core.geometry.slabs.misses_corners`)
        are left out.  The expansion runs in C++ when the extension imports (``compiled``),
        in the same order and arithmetic, in chunks of up to 2^20 listed triples; the numpy
        expansion below is its reference.
        """
        # the corner test needs the counter-clockwise order of the sorted positions
        sites = slabs.subset(self.order) if slabs is not None and self._in_range else None
        premise = G + 2 * _ANGLE_EPS < np.pi    # every listed gap is below pi
        kern = kernels() if compiled and self._in_range else None
        if kern is not None:
            yield from self._listed_compiled(kern, sites, G, exclude, alpha)
            return
        A = self.sorted
        for p, q, start, cnt in self._pair_runs(G, exclude):
            corners = pair_corners(sites, p, q) if sites is not None else None
            bounds = np.cumsum(cnt)
            first = 0
            while first < len(p):
                stop = int(np.searchsorted(bounds, bounds[first] - cnt[first] + _CHUNK, 'right'))
                stop = max(stop, first + 1)
                c = cnt[first:stop]
                rep = np.repeat(np.arange(first, stop), c)
                rr = start[rep] + (np.arange(rep.size) - np.repeat(np.cumsum(c) - c, c))
                part = slice(first, stop)
                first = stop
                if not rep.size:
                    continue
                if corners is not None and sites is not None:
                    miss = misses_corners(sites, corners.expand(part.start, c, rep), rr)
                    if not premise:
                        # (every gap below pi: the corner test's premise)
                        P, Q, R = A[p[rep]], A[q[rep]], A[rr]
                        miss &= (np.maximum(np.maximum(Q - P, R - Q), TWO_PI - (R - P))
                                 < np.pi - _ANGLE_EPS)
                    if miss.any():
                        near = ~miss
                        rep, rr = rep[near], rr[near]
                        if not rr.size:
                            continue
                pp, qq = p[rep], q[rep]
                gaps = None
                if alpha:
                    if self._in_range:
                        lo, mid, hi = A[pp], A[qq], A[rr]
                        gaps = np.maximum(np.maximum(mid - lo, hi - mid), TWO_PI - (hi - lo))
                    else:
                        gaps = alpha_max_of_angles(A[pp], A[qq], A[rr])
                T = np.sort(self.order[np.column_stack((pp, qq, rr))], axis=1)
                yield T, gaps


def feasible_triples(slabs: Slabs,
                     T: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """
    Keep the force-closure triples of ``T`` whose three open slabs meet.

    A triple is kept when its normals' largest gap is below ``pi - closure_eps`` (force
    closure, section II) and the largest disk in its three slabs has a radius above
    ``SLAB_TOL`` (torque equilibrium, section IV).

    Returns
    -------
    (triples, rho_con, radii) of the kept triples, in the order of ``T``.

    """
    alpha = alpha_max_of_angles(slabs.angles[T[:, 0]], slabs.angles[T[:, 1]],
                                slabs.angles[T[:, 2]])
    ok = alpha < np.pi - slabs.closure_eps
    T, alpha = T[ok], alpha[ok]
    if len(T) == 0:
        return T, np.zeros(0), np.zeros(0)
    R = slab_chebyshev_radius(slabs, T[:, 0], T[:, 1], T[:, 2])
    ok = R > SLAB_TOL
    return T[ok], np.cos(alpha[ok] / 2), R[ok]


def select_optimal(T: np.ndarray, rho: np.ndarray, R: np.ndarray) -> np.ndarray:
    """
    Return the indices into T of the optimal triples, best first.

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


class BestTriples:
    """
    Streaming choice of the reference's optimum over chunks of candidate triples.

    Keeps, of the feasible force-closure triples seen, only those that can
    still be the reference's choice (:func:`select_optimal`: largest
    ``rho_con``, ties within RHO_TIE by largest radius, then
    lexicographically): a triple beaten both in ``rho_con`` and in (radius,
    lexicographic) order by another is dropped, since whenever it ties with
    the best, so does the other.  Memory: the chunk plus that front (one
    triple per distinct ``rho_con`` level within RHO_TIE of the best).

    With ``prune`` (branch and bound on the radius), a candidate is not
    slab-tested when it cannot change the choice: its ``rho_con`` is below
    the best seen by more than RHO_TIE, or a kept triple whose ``rho_con``
    is at least the candidate's minus RHO_TIE has a radius above the
    candidate's radius bound (its smallest half-width, :func:`radius_caps`).
    Within a chunk the candidates of largest bound are tested first.  A
    candidate skipped for a dominator of smaller ``rho_con`` (a tie within
    RHO_TIE) is recorded; :attr:`exact` tells whether the choice is provably
    the reference's (``docs/sweep.md``, "Radius bound"); when it is False the
    caller lists again with ``prune=False``.
    """

    def __init__(self, prune: bool = True) -> None:
        self.T = np.zeros((0, 3), dtype=np.int64)
        self.rho = np.zeros(0)
        self.R = np.zeros(0)
        self.examined = 0
        self.tested = 0
        self.prune = prune
        # triples skipped for a dominator of smaller rho_con: (their rho_con, the dominator's),
        # reduced to what :attr:`exact` needs (see _record_ties)
        self._tie_rho = np.zeros(0)
        self._tie_dom = np.zeros(0)

    def add(self, slabs: Slabs, T: np.ndarray, alpha: np.ndarray | None = None,
            listed: int | None = None) -> None:
        """
        Test the triples T (ascending indices) and keep the candidates among them.

        ``alpha``: their ``alpha_max`` if the caller has it (bit for bit
        :func:`~grasp3_core.geometry.metrics.alpha_max_of_angles`).
        ``listed``: how many triples to count in :attr:`examined` (default
        ``len(T)``; a caller that dropped triples surely infeasible counts them).
        """
        self.examined += len(T) if listed is None else listed
        if alpha is None:
            alpha = alpha_max_of_angles(slabs.angles[T[:, 0]], slabs.angles[T[:, 1]],
                                        slabs.angles[T[:, 2]])
        ok = alpha < np.pi - slabs.closure_eps
        if not ok.all():
            T, alpha = T[ok], alpha[ok]
        rho = np.cos(alpha / 2)
        if not self.prune:
            self._test(slabs, T, rho)
            return
        cap = radius_caps(slabs, T)
        k = _PROBE
        while len(T):
            keep = self._undominated(T, rho, cap)
            if not keep.all():
                T, rho, cap = T[keep], rho[keep], cap[keep]
            if len(T) <= 2 * k:
                self._test(slabs, T, rho)
                return
            first = _widest(cap, k)
            self._test(slabs, T[first], rho[first])
            T, rho, cap = T[~first], rho[~first], cap[~first]
            k *= 8

    def skip_all(self, rho_max: float, radius: float) -> None:
        """
        Record that triples were skipped unseen: ``rho_con <= rho_max``, radius bound < radius.

        The caller found a kept triple of that radius or more; the
        dominator's ``rho_con`` is the largest among the kept triples of
        radius >= ``radius`` (see :attr:`exact`).
        """
        dom = float(self.rho[self.R >= radius].max())
        if rho_max > dom:
            self._record_ties(np.array([rho_max]), np.array([dom]))

    def sure_radius(self, rho_max: float) -> float:
        """
        Largest radius of a kept triple surely tied with anything up to ``rho_max``.

        That is, with ``rho_con >= rho_max - RHO_TIE``; 0.0 if none.
        """
        sure = self.rho >= rho_max - RHO_TIE
        return float(self.R[sure].max()) if sure.any() else 0.0

    def _undominated(self, T: np.ndarray, rho: np.ndarray, cap: np.ndarray) -> np.ndarray:
        """Mask of the candidates that may still change the choice (see the class)."""
        if not len(self.rho):
            return np.ones(len(rho), dtype=bool)
        keep = rho >= self.rho.max() - RHO_TIE
        o = np.argsort(-self.R, kind='stable')
        Rs = self.R[o]
        lead = np.maximum.accumulate(self.rho[o])
        beat = np.searchsorted(-Rs, -cap, 'left')     # kept triples of radius > cap
        dom = np.where(beat > 0, lead[np.maximum(beat - 1, 0)], -np.inf)
        # a kept triple of radius equal to the bound beats the candidates after it
        # lexicographically (the candidate's radius is at most its bound)
        at = np.minimum(beat, len(Rs) - 1)
        hit = np.bincount(at[Rs[at] == cap], minlength=len(Rs)) > 0   # (no np.isin: it
        for s in o[hit]:                                              # imports numpy.ma)
            e = np.flatnonzero(cap == self.R[s])
            a0, a1, a2 = self.T[s]
            t0, t1, t2 = T[e, 0], T[e, 1], T[e, 2]
            after = (t0 > a0) | ((t0 == a0) & ((t1 > a1) | ((t1 == a1) & (t2 > a2))))
            e = e[after]
            dom[e] = np.maximum(dom[e], self.rho[s])
        skip = keep & (dom >= rho - RHO_TIE)
        tie = skip & (rho > dom)
        if tie.any():
            self._record_ties(rho[tie], dom[tie])
        out: np.ndarray = keep & ~skip
        return out

    def _record_ties(self, rho: np.ndarray, dom: np.ndarray) -> None:
        """
        Remember skipped ties ``(rho_con, dominator's rho_con)``, reduced.

        :attr:`exact` needs, over the ties whose ``rho_con`` is within RHO_TIE
        of the final best, their largest ``rho_con`` and their dominators'
        smallest: so ties already below the best by more than RHO_TIE are
        dropped (the best only grows), and of the rest, sorted by decreasing
        ``rho_con``, only the first and those lowering the running minimum
        of the dominators are kept.
        """
        rho = np.concatenate((self._tie_rho, rho))
        dom = np.concatenate((self._tie_dom, dom))
        near = rho >= self.best_rho - RHO_TIE
        rho, dom = rho[near], dom[near]
        o = np.argsort(-rho, kind='stable')
        rho, dom = rho[o], dom[o]
        low = np.minimum.accumulate(dom)
        keep = np.ones(len(rho), dtype=bool)
        keep[1:] = dom[1:] < low[:-1]
        self._tie_rho, self._tie_dom = rho[keep], dom[keep]

    def _test(self, slabs: Slabs, T: np.ndarray, rho: np.ndarray) -> None:
        """Slab-test force-closure triples T of the given ``rho_con``; merge the feasible."""
        if not len(T):
            return
        self.tested += len(T)
        R = slab_chebyshev_radius(slabs, T[:, 0], T[:, 1], T[:, 2])
        ok = R > SLAB_TOL
        T, rho, R = T[ok], rho[ok], R[ok]
        if len(T) == 0:
            return
        if len(self.rho) and rho.max() < self.rho.max() - RHO_TIE:
            return
        T = np.concatenate((self.T, T))
        R = np.concatenate((self.R, R))
        rho = np.concatenate((self.rho, rho))
        near = np.flatnonzero(rho >= rho.max() - RHO_TIE)
        T, R, rho = T[near], R[near], rho[near]
        rank = np.empty(len(T), dtype=np.int64)
        rank[np.lexsort((T[:, 2], T[:, 1], T[:, 0], -R))] = np.arange(len(T))
        order = np.lexsort((rank, -rho))
        r = rank[order]
        front = np.ones(len(r), dtype=bool)
        front[1:] = r[1:] < np.minimum.accumulate(r)[:-1]
        keep = order[front]
        self.T, self.R, self.rho = T[keep], R[keep], rho[keep]

    @property
    def exact(self) -> bool:
        """
        Whether the choice is the reference's despite the ties skipped.

        A feasible skipped tie could raise the best ``rho_con`` up to the
        largest recorded; the choice and every recorded dominator must stay
        within RHO_TIE of that.  Ties below the best by more than RHO_TIE
        can neither be chosen nor raise it.
        """
        near = self._tie_rho >= self.best_rho - RHO_TIE
        if not near.any():
            return True     # every skipped tie is below the best by more than RHO_TIE
        limit = max(self.best_rho, float(self._tie_rho[near].max())) - RHO_TIE
        chosen = float(self.rho[select_optimal(self.T, self.rho, self.R)[0]])
        return bool(self._tie_dom[near].min() >= limit) and chosen >= limit

    @property
    def best_rho(self) -> float:
        """Largest ``rho_con`` of a feasible triple seen, 0.0 if none."""
        return float(self.rho.max()) if len(self.rho) else 0.0

    def result(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Return ``(rho_star, triples, radii)``: the kept optimal triples, the choice first."""
        if not len(self.T):
            return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
        idx = select_optimal(self.T, self.rho, self.R)
        return self.best_rho, self.T[idx], self.R[idx]


def _widest(cap: np.ndarray, k: int) -> np.ndarray:
    """
    Mask of about k candidates of largest radius bound (a probe: any choice is exact).

    The threshold is the k-th largest of a strided sample of at most
    :data:`_SAMPLE` bounds, ties at it taken in listing order up to k in all.
    (``argpartition`` slows down about tenfold on bounds of a few distinct
    values, which parts with few edge lengths have.)
    """
    m = len(cap)
    sample = np.sort(cap[::max(1, m // _SAMPLE)])
    tau = sample[max(0, len(sample) - 1 - (k * len(sample)) // m)]
    first: np.ndarray = cap > tau
    room = k - int(first.sum())
    if room > 0:
        first[np.flatnonzero(cap == tau)[:room]] = True
    return first


def radius_caps(slabs: Slabs, T: np.ndarray) -> np.ndarray:
    """
    Upper bound on each triple's inscribed radius: its smallest positive half-width.

    The intersection of the slabs lies in each one, so its largest disk has
    a radius of at most each half-width; point sites (half-width 0) do not
    bound it (inf when all three are points).  Exactly :func:`slab_triple_fit`'s
    cap, so the computed radius never exceeds it.
    """
    h = slabs.half_width
    h = np.where(h > 0, h, np.inf)
    out: np.ndarray = np.minimum(np.minimum(h[T[:, 0]], h[T[:, 1]]), h[T[:, 2]])
    return out


def best_feasible(slabs: Slabs,
                  chunks: Iterable[np.ndarray]) -> tuple[float, np.ndarray, np.ndarray]:
    """
    Find the feasible force-closure triples of largest ``rho_con`` among the given ones.

    Parameters
    ----------
    slabs : Slabs
        The contact sites.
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
        T, rho, R = feasible_triples(slabs, T)
        if len(T) == 0 or rho.max() < best - RHO_TIE:
            continue
        best = max(best, float(rho.max()))
        sel = rho >= best - RHO_TIE
        keep_t.append(T[sel])
        keep_r.append(R[sel])
        keep_rho.append(rho[sel])
    if not keep_t:
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    T = np.concatenate(keep_t)
    R = np.concatenate(keep_r)
    rho = np.concatenate(keep_rho)
    idx = select_optimal(T, rho, R)
    return float(rho.max()), T[idx], R[idx]


def best_feasible_within(slabs: Slabs, index: AngleIndex,
                         G: float) -> tuple[float, np.ndarray, np.ndarray]:
    """:func:`best_feasible` over the triples whose largest normal gap is at most G."""
    return best_feasible(slabs, index.triples_within(G))


def _band_chunks(index: AngleIndex, G_lo: float, G_hi: float,
                 slabs: Slabs | None = None) -> Iterator[np.ndarray]:
    """
    Yield chunks of the edge triples whose largest normal gap lies in [G_lo, G_hi].

    With ``slabs`` (the sites of the index's angles, in [0, 2 pi)), the
    triples whose slabs surely do not meet
    (:func:`~grasp3_core.geometry.slabs.misses_corners`) are left out.

    The largest gap of a triple is the arc between two of its members with
    the third beyond it: enumerate those *limiting pairs* (p, q), arc
    ``A[q] - A[p]`` in the band (q up to one turn past p), then the thirds r
    whose two other gaps do not exceed the arc.  A triple with two or three
    equal largest gaps is listed once, at the limiting pair of smallest first
    position that lists it (:func:`_listed`).  Pairs are generated
    in blocks of p, so memory stays bounded by the chunk size.
    """
    A = index.sorted
    n = index.n
    A2 = np.concatenate((A, A + TWO_PI))
    p_all = np.arange(n)
    sites = slabs.subset(index.order) if slabs is not None and index._in_range else None
    q_lo = np.maximum(np.searchsorted(A2, A + G_lo - _ANGLE_EPS, 'left'), p_all + 1)
    q_hi = np.minimum(np.searchsorted(A2, A + G_hi + _ANGLE_EPS, 'right'), p_all + n)
    cnt_all = np.clip(q_hi - q_lo, 0, None)
    bounds = np.cumsum(cnt_all)
    step = _PAIRS
    b0 = 0
    while b0 < n:
        b1 = int(np.searchsorted(bounds, int(bounds[b0] - cnt_all[b0]) + step, 'right'))
        b1 = min(n, max(b1, b0 + 1))
        cnt = cnt_all[b0:b1]
        pp = np.repeat(p_all[b0:b1], cnt)
        qq = np.repeat(q_lo[b0:b1], cnt) + (
            np.arange(pp.size) - np.repeat(np.cumsum(cnt) - cnt, cnt))
        b0 = b1
        if not pp.size:
            continue
        arc = A2[qq] - A[pp]
        r0 = np.maximum(qq + 1, np.searchsorted(A2, A[pp] + TWO_PI - arc - _ANGLE_EPS, 'left'))
        r1 = np.minimum(pp + n, np.searchsorted(A2, A2[qq] + arc + _ANGLE_EPS, 'right'))
        c = np.clip(r1 - r0, 0, None)
        keep = c > 0
        pp, qq, r0, c = pp[keep], qq[keep], r0[keep], c[keep]
        cb = np.cumsum(c)
        s0 = 0
        while s0 < len(pp):
            s1 = int(np.searchsorted(cb, int(cb[s0] - c[s0]) + _CHUNK, 'right'))
            s1 = max(s1, s0 + 1)
            cc = c[s0:s1]
            p3 = np.repeat(pp[s0:s1], cc)
            q3 = np.repeat(qq[s0:s1], cc)
            r3 = np.repeat(r0[s0:s1], cc) + (
                np.arange(p3.size) - np.repeat(np.cumsum(cc) - cc, cc))
            # each triple once: at the listing limiting pair of smallest first position
            pq, pr = q3 % n, r3 % n
            once = ~((pq < p3) & _listed(A, A2, G_lo, G_hi, pq, r3 - n, p3))
            once &= ~((pr < p3) & _listed(A, A2, G_lo, G_hi, pr, p3, q3))
            if sites is not None:
                # the limiting pair's arc is the largest gap: below pi, the corner test holds
                part = slice(s0, s1)
                C = pair_corners(sites, pp[part], qq[part] % n)
                C = C.expand(0, cc, np.repeat(np.arange(len(cc)), cc))
                arc = np.repeat(A2[qq[part]] - A[pp[part]], cc)
                once &= ~(misses_corners(sites, C, pr) & (arc < np.pi - _ANGLE_EPS))
            p3, pq, pr = p3[once], pq[once], pr[once]
            if p3.size:
                yield np.sort(index.order[np.column_stack((p3, pq, pr))], axis=1)
            s0 = s1


def _listed(A: np.ndarray, A2: np.ndarray, G_lo: float, G_hi: float, p: np.ndarray,
            q: np.ndarray, r: np.ndarray) -> np.ndarray:
    """
    Whether :func:`_band_chunks` lists third r at limiting pair (p, q), elementwise.

    ``p`` in [0, n), ``p < q < r < p + n`` (positions in the doubled sorted angles ``A2``):
    the listing's ``searchsorted`` bounds, as the same float expressions compared.
    """
    Ap, Aq, Ar = A[p], A2[q], A2[r]
    arc = Aq - Ap
    out: np.ndarray = ((Aq >= Ap + G_lo - _ANGLE_EPS) & (Aq <= Ap + G_hi + _ANGLE_EPS)
                       & (Ar >= Ap + TWO_PI - arc - _ANGLE_EPS)
                       & (Ar <= Aq + arc + _ANGLE_EPS))
    return out


def best_in_band(slabs: Slabs, index: AngleIndex, G_lo: float,
                 G_hi: float) -> tuple[float, np.ndarray, np.ndarray]:
    """
    :class:`BestTriples` over the triples whose ``alpha_max`` lies in [G_lo, G_hi].

    Costs the listing of that band (limiting pairs times their thirds),
    vectorised in bounded chunks; returns ``(rho_star, triples, radii)``.
    """
    best = BestTriples()
    for T in _band_chunks(index, G_lo, G_hi, slabs):
        best.add(slabs, T)
    if not best.exact:
        best = BestTriples(prune=False)
        for T in _band_chunks(index, G_lo, G_hi, slabs):
            best.add(slabs, T)
    return best.result()


_Listing = tuple[np.ndarray, np.ndarray, np.ndarray]
#: Candidate triples (by normals) the first band of :func:`feasible_best_first` aims at,
#: at least; each next band aims at 4 times more.  A search step: results do not depend on it.
_FIRST_BAND = 64


def _best_first_order(T: np.ndarray, rho: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Order of the listing: ``rho_con`` level (RHO_TIE), then decreasing radius, then T."""
    level = np.round(rho / RHO_TIE)
    return np.lexsort((T[:, 2], T[:, 1], T[:, 0], -R, -level))


def _next_bound(index: AngleIndex, lo: float, c_lo: int, G_hi: float,
                target: int) -> tuple[float, bool]:
    """
    Pick the upper end of the next band above ``lo``: about ``target`` triples by normals.

    Returns ``(hi, final)``; ``final`` when ``hi`` is ``G_hi``.  The band holds at
    least the next non-empty level of ``alpha_max`` however many triples that has.
    """
    if index.count_within(G_hi) - c_lo <= target:
        return G_hi, True
    a, b = lo, G_hi
    for _ in range(60):
        m = 0.5 * (a + b)
        if m <= a or m >= b:
            break
        if index.count_within(m) - c_lo <= target:
            a = m
        else:
            b = m
    if index.count_within(a) > c_lo:
        return a, False
    # the next level alone passes the target: take all of it (b is just below it)
    hi = b + 4 * _ANGLE_EPS
    return (G_hi, True) if hi >= G_hi else (hi, False)


def feasible_best_first(slabs: Slabs, index: AngleIndex, G_lo: float, G_hi: float,
                        rho_min: float = 0.0, want: int = _FIRST_BAND,
                        stats: dict[str, int] | None = None) -> Iterator[_Listing]:
    """
    Stream the feasible force-closure triples of :func:`feasible_in_band`, best first.

    Yields chunks ``(triples, rho, radii)``; concatenated they are exactly
    :func:`feasible_in_band`'s listing (restricted to ``rho_con >= rho_min``),
    in the same order.  The band [G_lo, G_hi] is walked in sub-bands of
    increasing ``alpha_max`` (sized by :meth:`AngleIndex.count_within`, about
    ``want`` triples by normals first, then 4 times more each); a triple belongs
    to the sub-band of its computed ``alpha_max``, so none is listed twice.
    After a sub-band, every ``rho_con`` level (the order's tie classes) above
    the largest ``rho_con`` an unseen triple can have is complete and is
    yielded.  A consumer that stops after m triples has paid for the
    candidates of the sub-bands up to the m-th triple's level only.

    ``stats`` (a dict) counts ``candidates`` (triples listed by normals, less those whose
    slabs surely miss, :func:`_band_chunks`) and
    ``bands``.
    """
    st = stats if stats is not None else {}
    st['candidates'] = st.get('candidates', 0)
    st['bands'] = st.get('bands', 0)
    top = np.pi - slabs.closure_eps
    pend_T = np.zeros((0, 3), dtype=np.int64)
    pend_rho = np.zeros(0)
    pend_R = np.zeros(0)
    lo = G_lo
    c_lo = index.count_within(lo) if G_lo > 0 else 0
    target = max(int(want), _FIRST_BAND)
    first = True
    while True:
        hi, final = _next_bound(index, lo, c_lo, G_hi, target)
        st['bands'] += 1
        parts_T, parts_rho, parts_R = [pend_T], [pend_rho], [pend_R]
        fresh = []
        for T in _band_chunks(index, lo, hi, slabs):
            st['candidates'] += len(T)
            alpha = alpha_max_of_angles(slabs.angles[T[:, 0]], slabs.angles[T[:, 1]],
                                        slabs.angles[T[:, 2]])
            ok = alpha < top
            if not first:
                ok &= alpha >= lo
            if not final:
                ok &= alpha < hi
            rho = np.cos(alpha / 2)
            ok &= rho >= rho_min
            T, rho = T[ok], rho[ok]
            if not len(T):
                continue
            R = slab_chebyshev_radius(slabs, T[:, 0], T[:, 1], T[:, 2])
            ok = R > SLAB_TOL
            fresh.append((T[ok], rho[ok], R[ok]))
        if fresh:
            T = np.concatenate([f[0] for f in fresh])
            T, first_at = np.unique(T, axis=0, return_index=True)
            parts_T.append(T)
            parts_rho.append(np.concatenate([f[1] for f in fresh])[first_at])
            parts_R.append(np.concatenate([f[2] for f in fresh])[first_at])
        pend_T = np.concatenate(parts_T)
        pend_rho = np.concatenate(parts_rho)
        pend_R = np.concatenate(parts_R)
        if final:
            if len(pend_T):
                o = _best_first_order(pend_T, pend_rho, pend_R)
                yield pend_T[o], pend_rho[o], pend_R[o]
            return
        # an unseen triple has alpha_max >= hi: rho_con <= cos(hi / 2) (4 ulp of slack)
        bound = float(np.cos(hi / 2))
        bound += 4 * math.ulp(bound)
        done = np.round(pend_rho / RHO_TIE) > np.round(bound / RHO_TIE)
        if done.any():
            T, rho, R = pend_T[done], pend_rho[done], pend_R[done]
            o = _best_first_order(T, rho, R)
            keep = ~done
            pend_T, pend_rho, pend_R = pend_T[keep], pend_rho[keep], pend_R[keep]
            yield T[o], rho[o], R[o]
        lo, c_lo, first = hi, index.count_within(hi), False
        target *= 4


def feasible_in_band(slabs: Slabs, index: AngleIndex, G_lo: float,
                     G_hi: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """
    All feasible force-closure triples whose ``alpha_max`` lies in [G_lo, G_hi].

    Returns ``(triples, rho, radii)`` sorted best first: decreasing
    ``rho_con`` (ties within RHO_TIE by decreasing radius, then
    lexicographically); each triple once.
    """
    keep_t, keep_r, keep_rho = [], [], []
    for T in _band_chunks(index, G_lo, G_hi, slabs):
        T, rho, R = feasible_triples(slabs, T)
        keep_t.append(T)
        keep_r.append(R)
        keep_rho.append(rho)
    if not keep_t:
        return np.zeros((0, 3), dtype=int), np.zeros(0), np.zeros(0)
    T, first = np.unique(np.concatenate(keep_t), axis=0, return_index=True)
    rho = np.concatenate(keep_rho)[first]
    R = np.concatenate(keep_r)[first]
    order = _best_first_order(T, rho, R)
    return T[order], rho[order], R[order]
