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
The most robust optimal triple, found by direction classes (docs/sweep.md, "Tie-break").

Sites with equal (grid) normal angles form a class; all triples of three classes share one
``alpha_max``, so the triples tied with the optimum are a union of class products.  Each
product's largest inscribed radius is found without listing the product: a bisection on the
radius whose test costs one pass over the pairs of its two smallest classes.
"""

from __future__ import annotations

from math import cos, inf
from typing import Iterator, NamedTuple

import numpy as np

from .triples import _band_chunks, _next_bound, AngleIndex, BestTriples
from ..compiled import kernels
from ..geometry.metrics import alpha_max_of_angles, RHO_TIE
from ..geometry.slabs import misses_corners, pair_corners, SLAB_TOL, Slabs, TWO_PI
from ..tolerances import ANGLE_EPS, QUICK_CROSS_MIN, RADIUS_RTOL, TIE_BAND

__all__ = ['DirectionClasses', 'most_robust_in_band', 'most_robust_near']

#: A product is listed and every triple slab-tested (the reference's own arithmetic) when it
#: holds at most this many times the pairs and thirds one radius test of a search visits
#: (``n_p n_q + n_w``, its classes by size); a larger one is searched (:class:`_Product`).
#: A search step: results agree either way.
LIST_FACTOR = 16
#: A search lists what is left of its product once the pairs still alive times the third
#: class's sites are at most this many.  A search step.
LIST_MAX = 1 << 14
#: Site triples of small products slab-tested together (one vectorised batch).
LIST_CHUNK = 1 << 16
#: Class triples listed per sub-band of ``alpha_max`` (about; a sub-band holds at least the
#: next level).  A search step.
BAND_TARGET = 1 << 16
#: Triples handed back by a search that ends on many equal radii (symmetric parts): a few of
#: the pairs still alive, each with the thirds that reach them.
WITNESS_PAIRS = 64


class DirectionClasses:
    """
    The sites of a part grouped by normal angle (equal on the ANGLE_GRID), in increasing angle.

    Attributes
    ----------
    angles : (K,) float array
        The class angles, increasing (radians, in [0, 2 pi)).
    of_site : (n,) int array
        The class of each site.
    members : (n,) int array
        The sites, class by class (``members[ptr[c]:ptr[c + 1]]`` are class c's).
    ptr : (K + 1,) int array
        Class boundaries in ``members``.
    index : AngleIndex
        The classes as points of the circle, for listing class triples by ``alpha_max``.

    """

    def __init__(self, angles: np.ndarray):
        self.angles, inverse = np.unique(angles, return_inverse=True)
        self.of_site = inverse.astype(np.int64)
        self.members = np.argsort(self.of_site, kind='stable')
        size = np.bincount(self.of_site, minlength=len(self.angles))
        self.ptr = np.concatenate(([0], np.cumsum(size)))
        self.index = AngleIndex(self.angles)

    def sites(self, c: int) -> np.ndarray:
        """Sites of class c (ascending)."""
        out: np.ndarray = self.members[self.ptr[c]:self.ptr[c + 1]]
        return out

    def size(self, C: np.ndarray) -> np.ndarray:
        """Count the sites of each class in C (any shape)."""
        out: np.ndarray = self.ptr[C + 1] - self.ptr[C]
        return out


def most_robust_in_band(slabs: Slabs, g_lo: float, g_hi: float,
                        stats: dict[str, int] | None = None,
                        ) -> tuple[float, np.ndarray, np.ndarray]:
    """
    Make the reference's choice among the feasible triples with ``alpha_max`` in [g_lo, g_hi].

    As :func:`~grasp3_core.three_finger.triples.best_in_band`, at a cost that does not grow
    with the number of tied triples: class triples come in sub-bands of increasing
    ``alpha_max`` (about :data:`BAND_TARGET` each), until one lies below every tie of the
    best found.  A small product (at most LIST_MAX triples) is listed and slab-tested; a
    large one is searched (:class:`_Product`) for a triple more robust than every kept triple
    of at least its ``rho_con``, the only way it can change the choice.

    Parameters
    ----------
    slabs : Slabs
        The contact sites (local frame).
    g_lo, g_hi : float
        The band of ``alpha_max`` (radians).
    stats : dict, optional
        Receives counts: ``tie_classes`` (class triples examined), ``tie_tested`` (site
        triples slab-tested), ``tie_searches`` (products searched), ``tie_tests`` (radius
        tests of those searches).

    Returns
    -------
    rho_star : float
        The largest ``rho_con`` of a feasible force-closure triple of the band, 0.0 if none.
    triples : (m, 3) int array
        The choice first (largest radius among the ties, as the reference chooses), then
        other optimal triples kept.
    radii : (m,) float array
        Their inscribed radii (local units, the reference's values).

    """
    classes = DirectionClasses(slabs.angles)
    top = np.pi - slabs.closure_eps
    st = stats if stats is not None else {}
    for key in ('tie_classes', 'tie_tested', 'tie_searches', 'tie_tests'):
        st[key] = 0
    best = BestTriples(prune=False)     # order-free: keeps what can still be the choice
    kern = kernels()
    for band in _sub_bands(classes, g_lo, min(g_hi, top), top):
        if len(best.T) and cos(band.lo / 2) < best.best_rho - RHO_TIE:
            break                       # every later class triple is below the ties
        listing = _compiled_band if kern is not None else _numpy_band
        large: list[tuple[np.ndarray, np.ndarray]] = []
        for T, t_alpha, big, big_alpha in listing(slabs, classes, band, st):
            best.add(slabs, T, t_alpha)
            large.append((big, big_alpha))
        if not large:
            continue
        C = np.concatenate([c for c, _ in large])
        alpha = np.concatenate([a for _, a in large])
        for t in np.argsort(alpha, kind='stable'):
            rho = float(np.cos(alpha[t] / 2))      # the reference's arithmetic
            if len(best.T) and rho < best.best_rho - RHO_TIE:
                break
            # a kept triple of rho_con at least this one's and a larger radius beats all of
            # the product whenever they tie with the best: search above its radius only
            beaten = best.R[best.rho >= rho]
            floor = max(SLAB_TOL, float(beaten.max())) if len(beaten) else SLAB_TOL
            a, b, c = (int(x) for x in C[t])
            product = _Product(slabs, classes, (a, b, c))
            T = product.best_above(floor)
            st['tie_searches'] += 1
            st['tie_tests'] += product.tests
            st['tie_tested'] += len(T)
            best.add(slabs, T, np.full(len(T), alpha[t]))
    return best.result()


def most_robust_near(slabs: Slabs, alpha: float,
                     stats: dict[str, int] | None = None) -> tuple[float, np.ndarray, np.ndarray]:
    """
    :func:`most_robust_in_band` around an optimal ``alpha_max`` known to the grid's precision.

    The band reaches TIE_BAND below ``alpha`` and TIE_BAND above the width of RHO_TIE in
    ``alpha_max`` (at most ``2.31 RHO_TIE`` for ``alpha >= 2 pi / 3``): every triple tied with
    an optimum at ``alpha`` lies in it.
    """
    return most_robust_in_band(slabs, alpha - TIE_BAND, alpha + 2.5 * RHO_TIE + TIE_BAND, stats)


class _SubBand(NamedTuple):
    """A sub-band of ``alpha_max``: [lo, hi) (from ``g_lo`` if first, to ``hi`` if final)."""

    lo: float
    hi: float
    first: bool
    final: bool
    top: float


def _sub_bands(classes: DirectionClasses, g_lo: float, g_hi: float,
               top: float) -> Iterator[_SubBand]:
    """
    Yield sub-bands of increasing ``alpha_max``, about BAND_TARGET class triples each.

    A sub-band holds at least the next level of ``alpha_max``; a class triple belongs to the
    sub-band of its computed ``alpha_max``, so none comes twice.
    """
    index = classes.index
    lo = g_lo
    c_lo = index.count_within(lo)
    first = True
    while True:
        hi, final = _next_bound(index, lo, c_lo, g_hi, BAND_TARGET)
        yield _SubBand(lo, hi, first, final, top)
        if final:
            return
        lo, c_lo, first = hi, index.count_within(hi), False


_Listed = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _numpy_band(slabs: Slabs, classes: DirectionClasses, band: _SubBand,
                st: dict[str, int]) -> Iterator[_Listed]:
    """
    Yield a sub-band's class triples in bounded chunks (the compiled listing's reference).

    Each item: the small products' site triples the corner test keeps (rows ascending) with
    their ``alpha_max``, and the large products' class triples with theirs.
    """
    A = classes.angles
    for C in _band_chunks(classes.index, band.lo, band.hi):
        alpha = alpha_max_of_angles(A[C[:, 0]], A[C[:, 1]], A[C[:, 2]])
        ok = alpha < band.top
        if not band.first:
            ok &= alpha >= band.lo
        if not band.final:
            ok &= alpha < band.hi
        C, alpha = C[ok], alpha[ok]
        st['tie_classes'] += len(C)
        n = np.sort(classes.size(C), axis=1)
        small = n.prod(axis=1) <= LIST_FACTOR * (n[:, 0] * n[:, 1] + n[:, 2])
        none = np.zeros((0, 3), dtype=np.int64), np.zeros(0)
        for T, t_alpha in _products(classes, C[small], alpha[small]):
            # rows in counter-clockwise order, gaps below pi: the corner test applies
            near = ~misses_corners(slabs, pair_corners(slabs, T[:, 0], T[:, 1]), T[:, 2])
            st['tie_tested'] += int(near.sum())
            yield (np.sort(T[near], axis=1), t_alpha[near]) + none
        yield none + (C[~small], alpha[~small])


def _compiled_band(slabs: Slabs, classes: DirectionClasses, band: _SubBand,
                   st: dict[str, int]) -> Iterator[_Listed]:
    """:func:`_numpy_band` by the C++ listing (``_kernels.band_classes``), the same triples."""
    kern = kernels()
    A = classes.angles
    A2 = np.concatenate((A, A + TWO_PI))
    ux = np.ascontiguousarray(slabs.u[:, 0])
    uy = np.ascontiguousarray(slabs.u[:, 1])
    p = 0
    while p < len(A):
        (p, i, j, k, alpha, a, b, c, big_alpha, count,
         _) = kern.band_classes(A, A2, band.lo, band.hi, ANGLE_EPS, band.top, band.first,
                                band.final, classes.ptr, classes.members, ux, uy, slabs.lo,
                                slabs.hi, LIST_FACTOR, SLAB_TOL, QUICK_CROSS_MIN, p,
                                LIST_CHUNK)
        st['tie_classes'] += int(count)
        st['tie_tested'] += len(i)
        yield (np.sort(np.column_stack((i, j, k)), axis=1), alpha,
               np.column_stack((a, b, c)), big_alpha)


def _products(classes: DirectionClasses, C: np.ndarray,
              alpha: np.ndarray) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """
    Yield every site triple of the products of the class triples C, with its ``alpha_max``.

    In batches of about LIST_CHUNK triples; each row's sites in the order of its classes.
    """
    n = classes.size(C)
    size = n.prod(axis=1)
    ends = np.cumsum(size)
    first = 0
    while first < len(C):
        stop = max(first + 1, int(np.searchsorted(ends, ends[first] - size[first] + LIST_CHUNK,
                                                  'right')))
        part = slice(first, stop)
        rep = np.repeat(np.arange(first, stop), size[part])
        r = np.arange(len(rep)) - np.repeat(ends[part] - size[part] - (ends[first] - size[first]),
                                            size[part])
        n1, n2 = n[rep, 1], n[rep, 2]
        idx = (r // (n1 * n2), (r // n2) % n1, r % n2)
        cols = [classes.members[classes.ptr[C[rep, x]] + idx[x]] for x in range(3)]
        yield np.column_stack(cols), alpha[rep]
        first = stop


class _Product:
    """
    One class product, set up for the radius test (docs/sweep.md, "Tie-break").

    With the best-conditioned pair of class directions as basis, ``u_g = a u_e + b u_f``;
    a site t of the class in role e, f or g gets the centre ``v = s m`` and the half-width
    ``w(r) = |s| (h - r)`` (``s`` = a, b, -1; points: ``h - r`` is 0), and a triple has a
    radius of at least r iff its three intervals ``[v - w(r), v + w(r)]`` sum to one that
    holds 0, and no segment is narrower than r.  Pairs come from the two smallest classes,
    the third class is one merged union of intervals.  The search runs in C++
    (``grasp3_core._kernels.search_product``) when the extension imports, else here.
    """

    def __init__(self, slabs: Slabs, classes: DirectionClasses,
                 trio: tuple[int, int, int]) -> None:
        sites = [classes.sites(c) for c in trio]
        U = np.array([slabs.u[s[0]] for s in sites])
        cross = [abs(U[x, 0] * U[y, 1] - U[x, 1] * U[y, 0]) for x, y in ((0, 1), (1, 2), (2, 0))]
        e, f = ((0, 1), (1, 2), (2, 0))[int(np.argmax(cross))]
        g = 3 - e - f
        det = U[e, 0] * U[f, 1] - U[e, 1] * U[f, 0]
        sign = np.empty(3)
        sign[e] = (U[g, 0] * U[f, 1] - U[g, 1] * U[f, 0]) / det
        sign[f] = (U[e, 0] * U[g, 1] - U[e, 1] * U[g, 0]) / det
        sign[g] = -1.0
        mid, half = slabs.mid, slabs.half_width
        self.sites = [sites[x] for x in np.argsort([len(s) for s in sites], kind='stable')]
        order = np.argsort([len(s) for s in sites], kind='stable')
        #: per role (p, q, w: the classes by size) the arrays (v, w(0), rate, cap)
        self.roles = []
        for x in order:
            h = half[sites[x]]
            seg = h > 0
            self.roles.append((sign[x] * mid[sites[x]], abs(sign[x]) * h, abs(sign[x]) * seg,
                               np.where(seg, h, inf)))
        self.tests = 0      # radius tests made
        caps = [float(np.max(np.where(half[s] > 0, half[s], -inf))) for s in sites]
        self.r_max = min(c if c > -inf else inf for c in caps)
        # three point sites (no radius: concurrent within SLAB_TOL or not) are listed
        pts = [s[half[s] <= 0] for s in sites]
        i, j, k = np.meshgrid(*pts, indexing='ij')
        self.point_triples = np.sort(np.column_stack((i.ravel(), j.ravel(), k.ravel())),
                                     axis=1).astype(np.int64)

    def best_above(self, floor: float) -> np.ndarray:
        """
        Site triples holding the product's largest radius, if it exceeds ``floor``.

        The triples of three point sites are always among them (their feasibility is
        concurrency, not a radius).
        """
        kern = kernels()
        if kern is not None:
            (vp, wp, kp, cp), (vq, wq, kq, cq), (vw, ww, kw, cw) = self.roles
            lo, pi, pj, tests = kern.search_product(vp, wp, kp, cp, vq, wq, kq, cq, vw, ww,
                                                    kw, cw, floor, self.r_max, LIST_MAX,
                                                    RADIUS_RTOL)
            self.tests += int(tests)
        else:
            lo, pi, pj = self._search(floor)
        if not len(pi) or not np.isfinite(self.r_max):
            return self.point_triples
        if len(pi) * len(self.sites[2]) > LIST_MAX:
            pi, pj = pi[:WITNESS_PAIRS], pj[:WITNESS_PAIRS]
        return np.concatenate((self._thirds_of(lo, pi, pj), self.point_triples))

    def _pairs(self, pi: np.ndarray, pj: np.ndarray) -> tuple[np.ndarray, ...]:
        """Compute the pairs' interval centres, half-widths at 0, rates and caps."""
        (vp, wp, kp, cp), (vq, wq, kq, cq) = self.roles[:2]
        return vp[pi] + vq[pj], wp[pi] + wq[pj], kp[pi] + kq[pj], np.minimum(cp[pi], cq[pj])

    def _third(self, r: float, segments_only: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Merge the third class's intervals at radius r into sorted disjoint ends."""
        v, w, k, cap = self.roles[2]
        ok = cap >= r
        if segments_only:
            ok &= k > 0
        lo = (-v[ok] - w[ok]) + k[ok] * r
        hi = (-v[ok] + w[ok]) - k[ok] * r
        if not len(lo):
            return lo, hi
        o = np.argsort(lo, kind='stable')
        lo, hi = lo[o], np.maximum.accumulate(hi[o])
        start = np.ones(len(lo), dtype=bool)
        start[1:] = lo[1:] > hi[:-1]
        ends = np.flatnonzero(np.append(start[1:], True))
        return lo[start], hi[ends]

    def test(self, r: float, pi: np.ndarray, pj: np.ndarray) -> np.ndarray:
        """Mask over the pairs (pi, pj): which reach a triple of radius >= r."""
        self.tests += 1
        V, W0, K, cap = self._pairs(pi, pj)
        out = np.zeros(len(pi), dtype=bool)
        for segments_only in (False, True):    # two point sites meet segments only
            sel = np.flatnonzero(((K == 0) == segments_only) & (cap >= r))
            if not len(sel):
                continue
            starts, ends = self._third(r, segments_only)
            if not len(starts):
                continue
            half = W0[sel] - K[sel] * r
            lo, hi = V[sel] - half, V[sel] + half
            at = np.searchsorted(ends, lo, 'left')
            hit = at < len(ends)
            hit[hit] = starts[at[hit]] <= hi[hit]
            out[sel[hit]] = True
        return out

    def _search(self, floor: float) -> tuple[float, np.ndarray, np.ndarray]:
        """Search in Python (the C++ kernel's reference): ``(lo, pairs alive at lo)``."""
        n_p, n_q, n_w = (len(s) for s in self.sites)
        pi = np.repeat(np.arange(n_p), n_q)
        pj = np.tile(np.arange(n_q), n_p)
        lo = float(np.nextafter(floor, inf))
        ok = self.test(lo, pi, pj)
        pi, pj = pi[ok], pj[ok]
        if not len(pi) or not np.isfinite(self.r_max):
            return floor, pi[:0], pj[:0]
        hi = self.r_max
        while len(pi) * n_w > LIST_MAX and hi - lo > RADIUS_RTOL * hi:
            mid = 0.5 * (lo + hi)
            ok = self.test(mid, pi, pj)
            if ok.any():
                lo, pi, pj = mid, pi[ok], pj[ok]
            else:
                hi = mid
        return lo, pi, pj

    def _thirds_of(self, r: float, pi: np.ndarray, pj: np.ndarray) -> np.ndarray:
        """List the site triples (rows ascending) of the pairs with every third reaching r."""
        P, Q, Wc = self.sites
        v, w, k_w, cap = self.roles[2]
        k = np.flatnonzero(cap >= r)
        lo_k = (-v[k] - w[k]) + k_w[k] * r
        hi_k = (-v[k] + w[k]) - k_w[k] * r
        V, W0, K, _ = self._pairs(pi, pj)
        half = W0 - K * r
        lo, hi = V - half, V + half
        meet = (lo_k[None, :] <= hi[:, None]) & (hi_k[None, :] >= lo[:, None])
        meet &= ~((K == 0)[:, None] & (k_w[k] == 0)[None, :])
        a, b = np.nonzero(meet)
        T = np.column_stack((P[pi[a]], Q[pj[a]], Wc[k[b]]))
        out: np.ndarray = np.sort(T, axis=1)
        return out
