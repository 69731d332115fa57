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
The O(n^2 log n) arrangement sweep (paper, section V), exact.

The paper's walk: the cells of the arrangement of the slab boundary lines are
visited by zone walks along every line, the active set kept in angular order
(:class:`~grasp3_core.three_finger.active_set.ActiveSet`), and after each
addition the candidate radii above the best so far are tested in increasing
order, each in O(log n).  In front of it, exact output-sensitive shortcuts:
circular parts (VI.B) and a best-first listing of triples by their normals,
which gives up early when it would cost more than the walk.  Whichever path
decides, the reported triple is the reference's choice among the optimal ones
(largest ``tolerance``).  The walk runs compiled (the C++ extension
:mod:`grasp3_core._kernels`, built at install) when it is there, else in pure
Python; both are the same algorithm.  Memory is O(n) plus bounded chunks.
Derivation, the gaps the paper leaves and why each step is correct:
docs/sweep.md; the kernels: docs/kernels.md.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
import importlib
import logging
from math import acos, cos, inf, pi, ulp
from typing import Any, Iterator

import numpy as np

from .active_set import ActiveSet
from .triples import AngleIndex, best_in_band, BestTriples
from ..geometry.metrics import alpha_max_of_angles, RHO_TIE
from ..geometry.slabs import slab_chebyshev_radius, SLAB_TOL, Slabs, TWO_PI
from ..polygon import Polygon
from ..result import grasp_from_triple, GraspResult, no_grasp
from ..tolerances import BAND_SLACK, DIR_EPS, GAP_EPS, KEY_EPS, T_EPS, THRESHOLD_SLACK

__all__ = ['KERNELS', 'solve_sweep', 'sweep_optimal_triples']

_log = logging.getLogger('grasp3_core')
_Found = tuple[float, np.ndarray, np.ndarray]
_Walked = tuple[float, 'tuple[int, int, int] | None']

#: Walk implementations: ``'auto'`` (compiled whenever the extension imports, else Python),
#: ``'compiled'``, ``'python'``.
KERNELS = ('auto', 'compiled', 'python')

# Tolerances (named once, with units, in grasp3_core/tolerances.py).
_KEY_EPS = KEY_EPS
_DIR_EPS = DIR_EPS
_GAP_EPS = GAP_EPS
_T_EPS = T_EPS
_BAND_SLACK = BAND_SLACK      # radians around the walk's alpha*: the tie-break's band
_MIN_ALPHA = 2 * pi / 3
_LOW_ALPHA = _MIN_ALPHA - THRESHOLD_SLACK   # smallest candidate alpha_max
_CIRCULAR_MIN_N = 64  # smallest n for which the circular test runs first
_CHUNK = 1 << 18      # crossings generated per chunk of lines
#: Bounds on how far the compiled band's ``rho_con`` and radius may differ from the
#: reference's values (the same arithmetic; a few ulps): margins of its filters.
_RHO_MARGIN = RHO_TIE / 8
_R_MARGIN = SLAB_TOL / 4
#: The shortcut's budget: triples it may list per crossing the walk would cross.  A listed
#: triple costs about 0.2 us in numpy (most are dropped by the corner test, few slab-tested),
#: a crossing of the walk about 0.25 us compiled and 2 us in Python: a failed shortcut adds
#: at most about 20 % (compiled) or 50 % (Python) to the walk.
_TRIPLES_PER_CROSSING = {'compiled': 0.25, 'python': 5.0}
#: Rounds of the shortcut with at least this many triples are listed in levels of sites
#: (:func:`_add_round`); a search step: results do not depend on it.
_LEVEL_MIN = 1 << 16
#: The same for a round that is one level of ``alpha_max`` (ties by the thousand: the widest
#: sites usually hold a triple that beats the rest).
_TIE_LEVEL_MIN = 1 << 12
#: Bisection for a round's ``rho_con`` ceiling: at most this many steps, and it stops once the
#: bracket is this narrow (radians; the bisection then adds at most RHO_TIE / 16 to the
#: ceiling's slack, besides the listing's ANGLE_EPS).  A search step: results do not depend on it.
_CEILING_STEPS = 50
_CEILING_WIDTH = RHO_TIE / 8
#: Bisection steps for a round's bound (within about 1e-6 rad: a level of many tied
#: triples makes the count jump, and a round then ends just below it).  A search step.
_ROUND_STEPS = 20


def _budget(n: int) -> int:
    """Most triples the shortcut may test: O(n^2), whatever the walk would cost."""
    return max(4096, 3 * n * n)


def _clusters(values: np.ndarray, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """
    Group sorted-order neighbours closer than eps.

    Returns ``(label per value, order)``: labels 0.. in increasing value order.
    """
    order = np.argsort(values, kind='stable')
    v = values[order]
    new = np.empty(len(v), dtype=bool)
    new[0] = True
    new[1:] = np.diff(v) > eps
    lab_sorted = np.cumsum(new) - 1
    labels = np.empty(len(v), dtype=np.int64)
    labels[order] = lab_sorted
    return labels, order


def _direction_keys(angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    One key per distinct normal direction, keys in increasing angle.

    Returns ``(key of each edge, angle of each key)``.  Directions within
    _KEY_EPS are merged, also across the 0 / 2*pi seam.
    """
    labels, order = _clusters(angles, _KEY_EPS)
    K = int(labels.max()) + 1
    first = np.full(K, np.inf)
    np.minimum.at(first, labels, angles)
    if K > 1 and angles[order[0]] + TWO_PI - angles[order[-1]] <= _KEY_EPS:
        labels = np.where(labels == K - 1, 0, labels)
        K -= 1
        first = first[:K]
    return labels, first


def _pair_thresholds(key_angles: np.ndarray, closure_eps: float) -> np.ndarray:
    """
    List the candidate values of alpha_max: pair gaps in [2pi/3, pi), decreasing.

    O(K^2) memory: the Python walk's reference list (the compiled walk draws
    the same values from a heap, the extension's ``ThresholdHeap``).
    """
    A = np.asarray(key_angles)
    a, b = np.triu_indices(len(A), 1)
    d = A[b] - A[a]
    gap = np.minimum(d, TWO_PI - d)
    gap = gap[(gap >= _LOW_ALPHA) & (gap < pi - closure_eps)]
    gap = np.unique(gap)
    return gap[::-1]


def _generic_direction(u: np.ndarray) -> np.ndarray:
    """
    Pick a unit vector g no arrangement line is parallel or perpendicular to.

    The normal lines of edge e have direction perpendicular to u[e]; g is
    put in the middle of the widest angular gap (mod pi) between all line
    directions and their perpendiculars.
    """
    phi = np.arctan2(u[:, 1], u[:, 0]) % pi
    forb = np.sort(np.concatenate((phi, (phi + pi / 2) % pi)))
    gaps = np.diff(np.concatenate((forb, [forb[0] + pi])))
    m = int(np.argmax(gaps))
    ang = forb[m] + gaps[m] / 2
    return np.array([np.cos(ang), np.sin(ang)])


def _csr(lists: list[list[int]]) -> tuple[np.ndarray, np.ndarray]:
    ptr = np.zeros(len(lists) + 1, dtype=np.int64)
    ptr[1:] = np.cumsum([len(x) for x in lists])
    idx = np.fromiter((e for x in lists for e in x), dtype=np.int64, count=int(ptr[-1]))
    return ptr, idx


class _Zones:
    """
    One chunk of zone walks, as arrays.

    Row r starts with the sites ``sidx[sptr[r]:sptr[r+1]]`` active, then
    crosses ``seq[r, :nlive[r]]`` in order (site e added, ``e + m`` removed).
    """

    __slots__ = ('seq', 'nlive', 'sptr', 'sidx', 'cells')

    def __init__(self, seq: np.ndarray, nlive: np.ndarray, sptr: np.ndarray, sidx: np.ndarray,
                 cells: int):
        self.seq, self.nlive, self.sptr, self.sidx, self.cells = seq, nlive, sptr, sidx, cells


def _line_entries(slabs: Slabs) -> tuple[np.ndarray, ...]:
    """
    List the arrangement's line entries: both boundary lines of a segment site, one of a point.

    Returns ``(sgn, W, edge_class, edges2, offs2, up2, on2)``: per edge the
    sign turning u into its class normal ``W = sgn u`` (``W·g > 0``) and its
    direction class; per entry its edge, its offset along W, whether the
    edge's slab lies above that line, and whether it is a point site.
    """
    u, lo, hi = slabs.u, slabs.lo, slabs.hi
    g = _generic_direction(u)
    sgn = np.where(u @ g > 0, 1.0, -1.0)
    W = u * sgn[:, None]
    psi = np.arctan2(g[0] * W[:, 1] - g[1] * W[:, 0], W @ g)
    edge_class, _ = _clusters(psi, _DIR_EPS)
    point = hi <= lo
    seg = np.flatnonzero(~point)
    pts = np.flatnonzero(point)
    edges2 = np.concatenate((seg, seg, pts))
    offs2 = np.concatenate((sgn[seg] * lo[seg], sgn[seg] * hi[seg], sgn[pts] * lo[pts]))
    up2 = np.concatenate((sgn[seg] > 0, sgn[seg] < 0, np.zeros(len(pts), dtype=bool)))
    on2 = np.concatenate((np.zeros(2 * len(seg), dtype=bool), np.ones(len(pts), dtype=bool)))
    return sgn, W, edge_class, edges2, offs2, up2, on2


def count_crossings(slabs: Slabs) -> int:
    """
    :meth:`_Lines.crossings` without building the lines: vectorised, O(n log n).

    The lines of a class are its entries' offsets grouped as :func:`_clusters`
    groups them (sorted neighbours within SLAB_TOL).
    """
    _, _, edge_class, edges2, offs2, _, on2 = _line_entries(slabs)
    cls2 = edge_class[edges2]
    o = np.lexsort((offs2, cls2))
    c, v, on = cls2[o], offs2[o], on2[o]
    new = np.ones(len(o), dtype=bool)
    new[1:] = (c[1:] != c[:-1]) | (np.diff(v) > SLAB_TOL)
    line = np.cumsum(new) - 1
    has_on = np.bincount(line, weights=on) > 0
    size = np.bincount(edge_class)
    per_line = 2 * (len(edge_class) - size[c[new]])
    return int(per_line.sum() + per_line[has_on].sum())


class _Lines:
    """
    The distinct normal lines of the arrangement, grouped by direction class.

    Line l is ``{x : w[l]·x = c[l]}`` with unit normal ``w[l]``, ``w·g > 0``;
    its upper side is ``w·x > c``.  ``up[l]``: the edges whose slab is bounded
    by line l and lies above it; ``on[l]``: the point sites on it; ``own``:
    all edges with a boundary on it (CSR); ``cls[l]``: its direction class
    (edges in one class are parallel).
    """

    def __init__(self, slabs: Slabs):
        lo, hi = slabs.lo, slabs.hi
        sgn, W, self.edge_class, edges2, offs2, up2, on2 = _line_entries(slabs)
        # each edge's slab along its class normal w: (span_lo, span_hi)
        self.span_lo = np.minimum(sgn * lo, sgn * hi)
        self.span_hi = np.maximum(sgn * lo, sgn * hi)
        w: list[np.ndarray] = []
        c: list[float] = []
        cls: list[int] = []
        up: list[list[int]] = []
        on: list[list[int]] = []
        own: list[list[int]] = []
        for k in range(int(self.edge_class.max()) + 1):
            members = np.flatnonzero(self.edge_class[edges2] == k)
            lab, _ = _clusters(offs2[members], SLAB_TOL)
            for m in range(int(lab.max()) + 1):
                sel = members[lab == m]
                w.append(W[edges2[sel[0]]])
                c.append(float(offs2[sel].mean()))
                cls.append(k)
                up.append(edges2[sel][up2[sel]].tolist())
                on.append(edges2[sel][on2[sel]].tolist())
                own.append(sorted(set(edges2[sel].tolist())))
        self.w = np.array(w)
        self.c = np.array(c)
        self.cls = np.array(cls)
        self.up_ptr, self.up_idx = _csr(up)
        self.on_ptr, self.on_idx = _csr(on)
        self.own_ptr, self.own_idx = _csr(own)
        self.has_on = np.diff(self.on_ptr) > 0
        self.class_size = np.bincount(self.edge_class)

    def __len__(self) -> int:
        return len(self.c)

    def crossings(self) -> int:
        """Count the crossings the walks meet, at most (two per non-parallel slab and line)."""
        m = len(self.edge_class)
        per_line = 2 * (m - self.class_size[self.cls])
        return int(per_line.sum() + per_line[self.has_on].sum())

    def zones(self, slabs: Slabs, chunk: int = _CHUNK) -> Iterator[_Zones]:
        """
        Yield the walks along the lines, a chunk of lines at a time (bounded arrays).

        The upper side of each line, and, for lines carrying point sites, the
        line itself.  At a shared crossing the order is: deletions, then
        (walks on a line) the point sites crossing there, added and then
        removed again, then additions.

        Upper side: the walk starts with the parallel slabs containing the
        line and the slabs above it bounded by it; point sites never hold a
        2-D cell.  On the line: the parallel slabs containing it and its point
        sites; the faces are the open pieces of the line and the crossing
        points, where other point sites are active.
        """
        u, lo, hi = slabs.u, slabs.lo, slabs.hi
        n = len(lo)
        rows = _chunk_rows(n, chunk)
        point = hi <= lo
        DEL, PASS_ADD, PASS_DEL, ADD = 0, 1, 2, 3
        kinds = np.concatenate((np.where(point, PASS_ADD, ADD), np.where(point, PASS_DEL, DEL)))
        big = np.iinfo(np.int64).max
        for s in range(0, len(self), rows):
            w, c, k = self.w[s:s + rows], self.c[s:s + rows], self.cls[s:s + rows]
            m = len(c)
            same = self.edge_class[None, :] == k[:, None]
            d = np.column_stack((w[:, 1], -w[:, 0]))
            # elementwise, not a matrix product (BLAS may fuse): the C++ kernel's arithmetic
            a = d[:, :1] * u[:, 0] + d[:, 1:] * u[:, 1]   # u_f · d: speed of u_f·x along the line
            b = c[:, None] * (w[:, :1] * u[:, 0] + w[:, 1:] * u[:, 1])   # u_f · x at c*w
            with np.errstate(divide='ignore', invalid='ignore'):
                t1 = (lo[None, :] - b) / a
                t2 = (hi[None, :] - b) / a
            ts = np.concatenate((np.where(same, np.inf, np.minimum(t1, t2)),
                                 np.where(same, np.inf, np.maximum(t1, t2))), axis=1)
            finite_in = np.isfinite(ts[:, :n])
            del t1, t2, a, b
            order = np.argsort(ts, axis=1, kind='stable')
            tsorted = np.take_along_axis(ts, order, axis=1)
            brk = np.ones(ts.shape, dtype=np.int64)
            with np.errstate(invalid='ignore'):
                brk[:, 1:] = np.diff(tsorted, axis=1) > _T_EPS * np.maximum(
                    1.0, np.abs(tsorted[:, 1:]))
            del tsorted, ts
            gid = np.empty_like(brk)
            np.put_along_axis(gid, order, np.cumsum(brk, axis=1), axis=1)
            del brk, order
            gin, gout = gid[:, :n], gid[:, n:]
            # segments crossing in more than a point; point sites crossing at all
            seg_live = (gin < gout) & ~same & ~point[None, :]
            pt_live = ~same & point[None, :] & finite_in
            inside = (same & (self.span_lo[None, :] < c[:, None])
                      & (c[:, None] < self.span_hi[None, :]))
            # own boundary lines are not "inside" their own slab
            lr = np.arange(s, s + m)
            cnt_own = np.diff(self.own_ptr)[lr]
            own_rows = np.repeat(np.arange(m), cnt_own)
            own_cols = self.own_idx[np.concatenate(
                [np.arange(self.own_ptr[x], self.own_ptr[x + 1]) for x in lr])] if m else []
            inside[own_rows, own_cols] = False
            for walk_on in (False, True):
                sel = np.flatnonzero(self.has_on[lr]) if walk_on else np.arange(m)
                if not len(sel):
                    continue
                live = (seg_live | pt_live)[sel] if walk_on else seg_live
                live2 = np.concatenate((live, live), axis=1)
                key = np.where(live2, 4 * gid[sel] + kinds[None, :], big)
                seq = np.argsort(key, axis=1, kind='stable')
                nlive = 2 * live.sum(axis=1)
                keys_sorted = np.take_along_axis(key, seq, axis=1)
                valid = np.arange(2 * n)[None, :] < nlive[:, None]
                groups = np.count_nonzero(
                    (np.diff(keys_sorted // 4, axis=1) != 0) & valid[:, 1:], axis=1)
                groups = np.where(nlive > 0, groups + 1, 0)
                cells = int(np.sum(1 + (2 * groups if walk_on else groups)))
                # start sets: parallel slabs containing the line, then up (or on) lists
                ri, ei = np.nonzero(inside[sel])
                lines = lr[sel]
                ptr, idx = (self.on_ptr, self.on_idx) if walk_on else (self.up_ptr, self.up_idx)
                extra_cnt = ptr[lines + 1] - ptr[lines]
                extra_rows = np.repeat(np.arange(len(sel)), extra_cnt)
                extra = idx[np.concatenate(
                    [np.arange(ptr[x], ptr[x + 1]) for x in lines])] if len(lines) else idx[:0]
                rows_all = np.concatenate((ri, extra_rows))
                sidx = np.concatenate((ei, extra)).astype(np.int64)
                o = np.argsort(rows_all, kind='stable')
                sidx = sidx[o]
                sptr = np.zeros(len(sel) + 1, dtype=np.int64)
                sptr[1:] = np.cumsum(np.bincount(rows_all, minlength=len(sel)))
                yield _Zones(seq, nlive, sptr, sidx, cells)


def sweep_optimal_triples(slabs: Slabs, *, shortcut: bool = True, kernel: str = 'auto',
                          stats: dict[str, Any] | None = None,
                          ) -> tuple[float, np.ndarray, np.ndarray]:
    """
    Optimal value and triple(s) of the arrangement sweep.

    Returns ``(rho_star, triples, radii)`` like
    :func:`grasp3_core.three_finger.brute.brute_optimal_triples`: ``triples[0]``
    is the reference's choice (the optimal triple of largest tolerance, then
    lexicographically first), possibly followed by other optimal triples.
    ``kernel`` is one of :data:`KERNELS`.  ``stats`` (a dict) receives
    operation counts: ``lines``, ``cells``, ``events``, ``tests_passed``,
    ``tests_failed``, ``shortcut_triples``, ``tie_triples``, ``path``,
    ``kernel``.
    """
    if kernel not in KERNELS:
        raise ValueError(f'kernel must be one of {KERNELS}, got {kernel!r}')
    st = stats if stats is not None else {}
    n = len(slabs.lo)
    st.update(lines=0, cells=0, events=0, tests_passed=0, tests_failed=0, shortcut_triples=0,
              tie_triples=0)
    if n < 3:
        st['path'] = 'none'
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    index = AngleIndex(slabs.angles)
    if shortcut:
        # the LP costs a few ms whatever n; below _CIRCULAR_MIN_N the listing is cheaper
        found = _circular(slabs, index, st) if n >= _CIRCULAR_MIN_N else None
        if found is not None:
            st['path'] = 'circular'
            return found
        total = index.count_within(pi - slabs.closure_eps)
        if total <= 16 * n:
            budget = total      # the first round lists them all: no need to price the walk
        else:
            crossings = count_crossings(slabs)
            impl = _predict_kernel(kernel, crossings)
            budget = max(16 * n, int(crossings * _TRIPLES_PER_CROSSING[impl]))
            # the ties at the least possible alpha_max (2 pi / 3): when the optimum is there
            # the walk lists them too, for the tie-break (lattice-direction parts: n^3 / 108)
            budget += index.count_within(_MIN_ALPHA + _BAND_SLACK)
            budget = min(budget, _budget(n))
        found = _shortcut(slabs, index, st, budget, total=total)
        if found is not None:
            st['path'] = 'shortcut'
            return found
    st['path'] = 'walk'
    lines = _Lines(slabs)
    impl = _choose_kernel(kernel, lines.crossings())
    st['kernel'] = impl
    walk = _walk_compiled if impl == 'compiled' else _walk_python
    alpha, triple = walk(slabs, lines, st)
    if triple is None:
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    # the reference's choice among the ties: list the band of alpha* (output-sensitive)
    best = BestTriples()
    best.add(slabs, np.array([sorted(triple)], dtype=np.int64))
    band = index.count_within(alpha + _BAND_SLACK) - index.count_within(alpha - _BAND_SLACK)
    st['band_triples'] = band
    if impl == 'compiled':
        rho, T, R = _band_compiled(slabs, index, alpha - _BAND_SLACK, alpha + _BAND_SLACK, st)
    else:
        rho, T, R = best_in_band(slabs, index, alpha - _BAND_SLACK, alpha + _BAND_SLACK)
    st['tie_triples'] = len(T)
    if len(T) and rho >= best.best_rho - RHO_TIE:
        return rho, T, R
    T = np.array([sorted(triple)])
    return cos(alpha / 2), T, slab_chebyshev_radius(slabs, T[:, 0], T[:, 1], T[:, 2])


_KERNEL_MODULE = __name__.rsplit('.', 2)[0] + '._kernels'
_kernel_module: Any = None
_kernel_failed = False


def _load_kernel() -> Any:
    """Import the C++ extension (:mod:`grasp3_core._kernels`); None, logged once, if it fails."""
    global _kernel_module, _kernel_failed
    if _kernel_module is None and not _kernel_failed:
        try:
            _kernel_module = importlib.import_module(_KERNEL_MODULE)
        except ImportError as exc:
            _kernel_failed = True
            _log.warning('grasp3: compiled sweep kernels unavailable (%s); using the Python '
                         'walk', exc)
    return _kernel_module


def _predict_kernel(kernel: str, crossings: int) -> str:
    """Predict the walk :func:`_choose_kernel` picks (importing the extension: about 1 ms)."""
    if kernel == 'python' or _load_kernel() is None:
        return 'python'
    return 'compiled'


def _choose_kernel(kernel: str, crossings: int) -> str:
    """
    Choose the walk: compiled whenever the extension imports, unless ``kernel='python'``.

    ``kernel='compiled'`` without the extension raises RuntimeError.
    """
    impl = _predict_kernel(kernel, crossings)
    if impl == 'python' and kernel == 'compiled':
        raise RuntimeError('the compiled sweep kernels are unavailable (grasp3_core._kernels '
                           'was not built)')
    return impl


def _circular(slabs: Slabs, index: AngleIndex, st: dict[str, Any]) -> _Found | None:
    """
    Paper VI.B: if all open slabs share a point, every edge is active there.

    Then rho* is the best triple of all normals (O(n) after the sort,
    :func:`~grasp3_core.three_finger.circular.best_triple_on_circle`); the ties are listed
    by their normals to report the reference's choice.  None when the slabs
    share no point.
    """
    from .centered import common_slab_point
    from .circular import best_triple_on_circle
    if common_slab_point(slabs) is None:
        return None
    best = best_triple_on_circle(slabs.angles, closure_eps=slabs.closure_eps)
    if best is None:
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    alpha = float(alpha_max_of_angles(*slabs.angles[list(best[1])]))
    rho, T, R = best_in_band(slabs, index, alpha - _BAND_SLACK, alpha + _BAND_SLACK)
    st['tie_triples'] = len(T)
    return rho, T, R


def _shortcut(slabs: Slabs, index: AngleIndex, st: dict[str, Any],
              budget: int, prune: bool = True, total: int | None = None) -> _Found | None:
    """
    Best-first listing of triples by their normals; None if it cannot decide.

    Rounds of growing bounds G_1 < G_2 < ...: round k tests the triples with
    ``alpha_max`` in (G_{k-1}, G_k] (aimed at 16 n triples first, twice as many
    each round after; counted first, in O(n log n), so a round
    that would pass ``budget`` triples is not started; no triple is tested
    twice).  It ends when a feasible triple is found whose ``rho_con`` beats
    every untested triple by more than the tie tolerance, or when all
    force-closure triples were tested (no grasp).  With ``prune``, the
    tie-break is a branch and bound on the radius (:class:`~.triples.BestTriples`,
    :func:`_add_round`); if that cannot prove its choice, the rounds are
    listed again without it.  ``total``: ``index.count_within(pi -
    closure_eps)``, if the caller has it.
    """
    n = len(slabs.lo)
    top = pi - slabs.closure_eps
    best = BestTriples(prune)
    done = 0                  # triples within G_prev
    G_prev: float | None = None
    batch = 16 * n
    if total is None:
        total = index.count_within(top)
    while True:
        left = budget - best.examined
        want = done + min(batch, left)
        count = total
        level, floor = False, G_prev
        if total <= want:
            G: float | None = top
        else:
            lo, hi = (G_prev if G_prev is not None else _MIN_ALPHA), top
            count = index.count_within(lo) if G_prev is None else done
            if count > want:
                # only in the first round: the ties at 2 pi / 3 alone pass the aim; they are a
                # round (listed in levels when large, within the budget)
                G, level = (lo, True) if G_prev is None else (None, False)
            else:
                for _ in range(_ROUND_STEPS):
                    mid = 0.5 * (lo + hi)
                    c = index.count_within(mid)
                    if c <= want:
                        lo, count = mid, c
                        if 2 * (c - done) >= want - done:
                            break       # within a factor 2 of the aim: a round's size
                    else:
                        hi = mid
                G = lo
                if count == done:
                    # the next level of alpha_max alone passes the aim: it is the round
                    # (a round of no new triples would only repeat the search)
                    G, count, level, floor = hi, index.count_within(hi), True, lo
        if G is not None and (G_prev is None or G > G_prev):
            fits = count == done or _add_round(slabs, index, best, G, G_prev, done, count,
                                               budget, level, floor)
            if not fits:
                return None     # the round would pass the budget: walk instead
            st['shortcut_triples'] = best.examined
            st['shortcut_tested'] = best.tested
            done = count
            G_prev = G
            if G >= top or (len(best.T) and best.best_rho - RHO_TIE > cos(G / 2) + 4 * RHO_TIE):
                if not best.exact:
                    return _shortcut(slabs, index, st, budget, prune=False, total=total)
                return best.result()
        elif batch >= left:
            return None     # no round fits in what is left of the budget: walk instead
        batch *= 2


def _add_round(slabs: Slabs, index: AngleIndex, best: BestTriples, G: float,
               G_prev: float | None, c_prev: int, c_G: int, budget: int,
               level: bool = False, floor: float | None = None) -> bool:
    """
    Hand one round's triples (``alpha_max`` in (G_prev, G]) to ``best``, widest sites first.

    A large round is listed in levels of sites by decreasing half-width
    (the n/8 widest, n/4, n/2, all; each level lists only triples it adds).
    A triple's radius is at most its smallest half-width, so once a kept
    triple of radius r is surely tied with every triple of the round (its
    ``rho_con`` within RHO_TIE of the round's ceiling, :func:`_round_ceiling`),
    the triples with a site narrower than r cannot be the choice and are
    not listed (recorded with :meth:`~.triples.BestTriples.skip_all`).
    ``c_prev`` and ``c_G`` are the counts within G_prev and G; ``level``: the round
    is one level of ``alpha_max`` (levels of sites from :data:`_TIE_LEVEL_MIN`
    triples instead of :data:`_LEVEL_MIN`); ``floor``: a bound of at least
    G_prev whose count is still ``c_prev``, where the ceiling's bisection may
    start.  Returns False,
    listing nothing more, when the next listing would take ``best.examined``
    past ``budget``.
    """
    listed = 0      # triples of the round listed so far (those within the seen sites)

    def listing(sites: np.ndarray, seen: np.ndarray | None) -> bool:
        nonlocal listed
        if len(sites) == n:
            sub, count, local = index, c_G - c_prev, slabs
        else:
            sub = AngleIndex(slabs.angles[sites])
            local = slabs.subset(sites)
            c0 = sub.count_within(G_prev) if G_prev is not None else 0
            count = sub.count_within(G) - c0
        if best.examined + count - listed > budget:
            return False
        for T, alpha in sub.triples_and_alpha_within(G, exclude=G_prev, slabs=local):
            assert alpha is not None
            T = sites[T]
            if seen is not None:
                new = ~seen[T].all(axis=1)
                T, alpha = T[new], alpha[new]
            if len(T):
                best.add(slabs, T, alpha, listed=0)
        # the budget counts the round's fresh triples as listed, before the corner test
        best.examined += count - listed
        listed = count
        return True

    n = index.n
    if not best.prune or c_G - c_prev < (_TIE_LEVEL_MIN if level else _LEVEL_MIN):
        return listing(np.arange(n), None)
    ceiling = _round_ceiling(index, floor if floor is not None else G_prev, c_prev, G)
    h = slabs.half_width
    key = np.where(h > 0, h, np.inf)
    ranked = np.sort(key)[::-1]
    seen = np.zeros(n, dtype=bool)
    size = max(3, n // 8)
    while True:
        tau = float(ranked[size - 1]) if size < n else -inf
        sites = np.flatnonzero(key >= tau)
        if not listing(sites, seen if seen.any() else None):
            return False
        seen[sites] = True
        if tau == -inf:
            return True
        r = best.sure_radius(ceiling)
        if r > 0:
            if r < tau and not listing(np.flatnonzero(key >= r), seen):
                return False
            best.skip_all(ceiling, r)
            return True
        size *= 2


def _round_ceiling(index: AngleIndex, G_prev: float | None, c_prev: int, G: float) -> float:
    """
    Upper bound on the ``rho_con`` of the triples new in a round (``alpha_max`` in (G_prev, G]).

    Bisects for the largest bound g whose count is still ``c_prev``: every
    new triple then has a gap above ``g + ANGLE_EPS`` in the listing's
    arithmetic, so its computed ``alpha_max`` exceeds g (the two differ by a
    few ulps).  The first round starts below 2 pi / 3, under which no triple
    lies.
    """
    a = G_prev if G_prev is not None else _LOW_ALPHA
    if index.count_within(a) != c_prev:
        return 1.0
    b = G
    for _ in range(_CEILING_STEPS):
        m = 0.5 * (a + b)
        if m <= a or m >= b or b - a <= _CEILING_WIDTH:
            break
        if index.count_within(m) == c_prev:
            a = m
        else:
            b = m
    c = cos(a / 2)
    return c + 8 * ulp(c)


def _join(active: ActiveSet, members: list[set[int] | None], key: int, e: int) -> None:
    """Add site e to the active set under its direction key (the walk's insertion)."""
    active.add(key)
    mk = members[key]
    if mk is None:
        mk = members[key] = set()
    mk.add(e)


def _walk_python(slabs: Slabs, lines: _Lines, st: dict[str, Any]) -> _Walked:
    """
    Walk the zones with the amortised threshold test, in plain Python (the reference).

    Returns ``(alpha_star, (e1, e2, e3))`` or ``(pi, None)``.
    """
    n = len(slabs.lo)
    key_arr, A_arr = _direction_keys(slabs.angles)
    A = A_arr.tolist()
    K = len(A)
    keys = key_arr.tolist()
    TH = _pair_thresholds(A_arr, slabs.closure_eps).tolist()
    nth = len(TH)
    ip = -1                 # TH[ip] is the alpha_max of rho~; -1: nothing yet
    best = None
    passed = failed = cells = events = 0

    for z in lines.zones(slabs):
        cells += z.cells
        sptr, sidx = z.sptr.tolist(), z.sidx.tolist()
        for r in range(len(z.nlive)):
            seq = z.seq[r, :z.nlive[r]].tolist()
            events += len(seq)
            active = ActiveSet(K)
            members: list[set[int] | None] = [None] * K
            for e in sidx[sptr[r]:sptr[r + 1]]:
                _join(active, members, keys[e], e)
            for e in seq:
                if e >= n:                       # deletion: rho~ cannot improve
                    e -= n
                    ke = keys[e]
                    active.remove(ke)
                    mk = members[ke]
                    assert mk is not None
                    mk.discard(e)
                    continue
                ke = keys[e]
                _join(active, members, ke, e)
                theta = A[ke]
                while ip + 1 < nth:              # threshold tests, increasing radius
                    G = TH[ip + 1] + _GAP_EPS
                    lp = active.next_from(bisect_left(A, (theta - G) % TWO_PI))
                    if lp != ke:
                        rp = active.prev_from(bisect_right(A, (theta + G) % TWO_PI) - 1)
                        if rp != ke and (A[lp] - A[rp]) % TWO_PI <= G:
                            ip += 1
                            passed += 1
                            ml, mr = members[lp], members[rp]
                            assert ml is not None and mr is not None
                            best = (e, min(ml), min(mr))
                            continue
                    failed += 1
                    break
    st.update(lines=len(lines), cells=cells, events=events,
              tests_passed=passed, tests_failed=failed)
    if best is None:
        return pi, None
    return TH[ip], best


def _chunk_rows(n: int, chunk: int = _CHUNK) -> int:
    """Lines per chunk of zone walks: about ``chunk`` crossings (two per site and line)."""
    return max(1, chunk // (2 * n))


def _arrangement(kern: Any, slabs: Slabs, lines: _Lines) -> Any:
    """Copy the lines and slabs into the extension's ``Arrangement`` (O(n + lines))."""
    return kern.Arrangement(
        slabs.u, slabs.lo, slabs.hi, lines.edge_class, lines.span_lo, lines.span_hi, lines.w,
        lines.c, lines.cls, lines.up_ptr, lines.up_idx, lines.on_ptr, lines.on_idx,
        lines.own_ptr, lines.own_idx, _T_EPS)


def _walk_compiled(slabs: Slabs, lines: _Lines, st: dict[str, Any]) -> _Walked:
    """
    Walk the zones in C++ (:mod:`grasp3_core._kernels`): each line's crossings, order, walk.

    The same arithmetic, events and order as :meth:`_Lines.zones` and
    :func:`_walk_python`, one line at a time (O(n) memory); docs/kernels.md.
    """
    kern = _load_kernel()
    key_arr, A = _direction_keys(slabs.angles)
    walk = kern.Walk(key_arr, A, pi - slabs.closure_eps, _LOW_ALPHA, _GAP_EPS)
    cells, events = walk.lines(_arrangement(kern, slabs, lines), _chunk_rows(len(slabs.lo)))
    st.update(lines=len(lines), cells=cells, events=events,
              tests_passed=walk.passed, tests_failed=walk.failed)
    if walk.best is None:
        return pi, None
    alpha, triple = walk.best
    return float(alpha), triple


def _band_compiled(slabs: Slabs, index: AngleIndex, g_lo: float, g_hi: float,
                   st: dict[str, Any]) -> tuple[float, np.ndarray, np.ndarray]:
    """
    :func:`~.triples.best_in_band` with the compiled kernel valuing the band.

    Two compiled passes over the band (``band_values`` of :mod:`grasp3_core._kernels`, each
    triple once): the first finds the smallest ``alpha_max`` (no slab test),
    the second values the triples and passes on only those that can still be
    the reference's choice (near the best surely feasible one, and not of
    smaller radius than one surely optimal); their exact values and the
    choice among them are then computed as everywhere else
    (:class:`~.triples.BestTriples`).  The returned ``rho_star`` is the
    largest among those survivors (within RHO_TIE of the band's best).
    """
    from .triples import _ANGLE_EPS
    kern = _load_kernel()
    assert kern is not None
    A = index.sorted
    A2 = np.concatenate((A, A + TWO_PI))
    mid = np.ascontiguousarray(slabs.mid, dtype=float)
    h = np.ascontiguousarray(slabs.half_width, dtype=float)
    u = np.ascontiguousarray(slabs.u, dtype=float)
    order = index.order.astype(np.int64)
    top = pi - slabs.closure_eps
    state = np.array([np.inf, np.inf, top, -np.inf])
    out = np.empty((1 << 12, 3), dtype=np.int64)
    args = (A, A2, order, u, mid, h, g_lo, g_hi, _ANGLE_EPS, top, SLAB_TOL, RHO_TIE,
            _RHO_MARGIN, _R_MARGIN)
    kern.band_values(*args, 0.0, False, 0, state, out)
    if not state[kern.B_ALPHA_ALL] < top:
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    # every optimum's rho_con is at most that of the band's smallest alpha_max
    sure = cos(float(state[kern.B_ALPHA_ALL]) / 2) - RHO_TIE + _RHO_MARGIN
    alpha_sure = 2 * acos(min(1.0, sure)) - _RHO_MARGIN
    best = BestTriples(prune=False)   # the survivors are few: test them all
    p = 0
    while p < index.n:
        p2, cnt = kern.band_values(*args, alpha_sure, True, p, state, out)
        p2, cnt = int(p2), int(cnt)
        if cnt:
            best.add(slabs, out[:cnt].copy())
        elif p2 == p:
            out = np.empty((2 * len(out), 3), dtype=np.int64)   # one p fills the buffer
        p = p2
    st['tie_feasible'] = best.examined
    return best.result()


def solve_sweep(polygon: Polygon, *, shortcut: bool = True, kernel: str = 'auto') -> GraspResult:
    """
    Optimal grasp of a validated polygon by the arrangement sweep.

    ``shortcut=False`` runs the paper's walk alone (for tests and benchmarks);
    ``kernel`` picks the walk's implementation (:data:`KERNELS`).
    """
    slabs = polygon.slabs()
    stats: dict[str, Any] = {}
    rho, triples, _ = sweep_optimal_triples(slabs, shortcut=shortcut, kernel=kernel,
                                            stats=stats)
    if len(triples) == 0:
        return no_grasp(polygon, 'sweep', stats)
    return grasp_from_triple(polygon, slabs, triples[0], 'sweep', stats)
