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

"""The O(n^2 log n) arrangement sweep (paper, section V), exact.

The algorithm, as in the paper
------------------------------
* The line arrangement of the slab boundaries: per edge ``ab`` the normal
  lines at ``a`` and at ``b`` (see "Gaps filled" 1 for the edge's own line).
* Every cell C has an active set ``active(C)``: the unit-circle points q(e)
  of the edges whose open slab contains C.  ``rho*`` is the largest residual
  radius of a triple of active points, over all cells.
* Cells are visited so that consecutive cells differ by the slabs of the
  lines between them; the active set is kept in angular order in a balanced
  structure (:class:`~grasp3_core.three_finger.active_set.ActiveSet`).
* Only the global best ``rho~`` is kept.  A deletion cannot create a better
  triple; after an addition of q the sorted pair radii above ``rho~`` are
  tested in increasing order, each in O(log n): with ``G`` the largest gap
  allowed by the radius tested, q's leftmost partner LP (farthest active
  point clockwise within G) and rightmost partner RP (farthest
  counter-clockwise within G) must be mutually visible, i.e. the gap from RP
  counter-clockwise to LP is at most G.  All tests but the last per addition
  succeed, and each radius succeeds at most once: O(n^2 log n) in all.

Gaps filled (where the paper is silent or loose), and why it is correct
------------------------------------------------------------------------
1. *The edge's own line is left out.*  The paper's arrangement has three
   lines per edge, but ``slab(e) = HP(a, ab) ∩ HP(b, ab)`` is bounded only by
   the two normal lines: crossing an edge line changes no active set, so the
   cells it splits have equal active sets and the maximum over cells is the
   same without it.  (The forbidden-region variant, section VI.A, keeps it
   for the same reason: it is inert.)
2. *Traversal by zone walks.*  The paper says "visit the cells" without a
   method.  We walk along every distinct arrangement line L on its *upper*
   side (w.r.t. a generic direction g with no arrangement line parallel or
   perpendicular to it), sorting L's crossings.  Every bounded cell has a
   unique lowest vertex v; of the two cell edges at v, at least one lies on a
   line whose upper side holds the cell (if both rays from v leave at angles
   phi1 < phi2 in (0, pi) from the rightward direction, the first line works
   when phi1 < pi/2, the second when phi2 > pi/2).  So each bounded cell is
   visited.  An unbounded cell contains a ray, so all its active slabs are
   parallel to the ray: at most two antipodal points, no force closure,
   rho = 0; those cells need no visit.  Each walk starts in the unbounded
   cell at the far end of L, whose active set (slabs parallel to L) is built
   directly and has rho = 0, so restarting keeps the invariant "rho~ is the
   best over visited cells".  There are O(n) lines and O(n) crossings per
   line: O(n^2) cell visits, O(n^2 log n) with the sorts and updates.
3. *Active sets along L.*  A slab not parallel to L meets L in an open
   interval; it is active on the upper side exactly between the interval's
   ends.  A slab parallel to L is active all along L if L is strictly inside
   it, or if L is one of its boundary lines and the slab lies above L.
4. *Degeneracies.*  Coincident lines (rectangles, parallel edges sharing a
   normal line) are merged into one line, snapping offsets closer than
   :data:`~grasp3_core.geometry.SLAB_TOL`; several lines through one point
   (regular polygons) give crossings at equal positions along L, grouped
   within a relative tolerance, and inside a group all deletions are applied
   before all additions (the paper's rule), each addition tested as it is
   applied: every intermediate active set is a subset of the next cell's, so
   no spurious triple appears, and the last addition of any new triple sees
   its two partners.  A slab meeting L in an interval shorter than the
   tolerance never becomes active (as open sets they only touch).  Equal
   normals (parallel edges with the same inner side, collinear edges) share
   one point of the circle, kept with its multiplicity.
5. *The radius values.*  ``alpha_max`` of the optimal triple is the
   angular distance of two of its points, so the candidate radii are the
   pair values ``cos(phi/2)`` for pairwise angular distances ``phi`` in
   [2*pi/3, pi); sorted once, O(n^2 log n).
6. *Which optimal triple.*  The walk finds the optimal value and one
   optimal triple.  To report the same grasp as the reference solver
   (largest positional tolerance among ties), the triples with
   ``alpha_max <= alpha*`` are then listed by their normals
   (:class:`~grasp3_core.three_finger.triples.AngleIndex`) when there are at most
   :func:`_budget` of them; otherwise the walk's triple is reported.

Output-sensitive shortcuts (exact; worst case unchanged)
--------------------------------------------------------
First, circular parts (paper VI.B): when all open slabs share a point (found
by a small LP), every edge is active there and the optimum is the best
triple of all normals, found in O(n) after a sort.  Otherwise, before walking, the triples whose normals alone would beat a bound G are
listed best-first in growing batches (at most O(n^2) triples in all) and
checked directly for a common slab point.  If one is feasible, the best of
them is the optimum: every better triple has a smaller ``alpha_max`` and is
in the batch.  If the batch already holds every force-closure triple and
none is feasible, the polygon has no grasp.  Otherwise the walk runs.  The
shortcut costs O(n^2) per batch and O(n^2 log n) at worst, so the sweep
stays O(n^2 log n); on typical parts (good normals in all directions) it
ends the search after a few thousand triples.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from math import cos, pi

import numpy as np

from .active_set import ActiveSet
from ..geometry.slabs import SLAB_TOL, TWO_PI, Slabs, slab_chebyshev_radius
from ..geometry.metrics import alpha_max_of_angles
from ..polygon import Polygon
from ..result import GraspResult, grasp_from_triple, no_grasp
from .triples import AngleIndex, best_feasible_within

__all__ = ['solve_sweep', 'sweep_optimal_triples']

_KEY_EPS = 1e-12      # normal directions closer than this are one point of the circle
_DIR_EPS = 1e-12      # arrangement lines with directions closer than this are parallel
_GAP_EPS = 1e-12      # slack of the threshold test on angles
_T_EPS = 1e-9         # crossings along a line closer than this (relative) coincide
_MIN_ALPHA = 2 * pi / 3
_CIRCULAR_MIN_N = 64  # smallest n for which the circular test runs first


def _budget(n: int) -> int:
    """Most triples the shortcut and the final tie-break may list: O(n^2)."""
    return max(4096, 2 * n * n)


def _clusters(values: np.ndarray, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """Group sorted-order neighbours closer than eps.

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


def _direction_keys(angles: np.ndarray) -> tuple[np.ndarray, list[float]]:
    """One key per distinct normal direction, keys in increasing angle.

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
    return labels, first.tolist()


def _pair_thresholds(key_angles: list[float], closure_eps: float) -> np.ndarray:
    """Candidate values of alpha_max, decreasing (rho increasing): pair gaps in [2pi/3, pi)."""
    A = np.asarray(key_angles)
    a, b = np.triu_indices(len(A), 1)
    d = A[b] - A[a]
    gap = np.minimum(d, TWO_PI - d)
    gap = gap[(gap >= _MIN_ALPHA - 1e-9) & (gap < pi - closure_eps)]
    gap = np.unique(gap)
    return gap[::-1]


def _generic_direction(u: np.ndarray) -> np.ndarray:
    """A unit vector g no arrangement line is parallel or perpendicular to.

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


class _Lines:
    """The distinct normal lines of the arrangement, grouped by direction class.

    Line l is ``{x : w[l]·x = c[l]}`` with unit normal ``w[l]``, ``w·g > 0``;
    its upper side is ``w·x > c``.  ``up[l]``: the edges whose slab is bounded
    by line l and lies above it; ``own[l]``: all edges with a boundary on it;
    ``cls[l]``: its direction class (edges in one class are parallel).
    """

    def __init__(self, slabs: Slabs):
        u, lo, hi = slabs.u, slabs.lo, slabs.hi
        n = len(lo)
        g = _generic_direction(u)
        sgn = np.where(u @ g > 0, 1.0, -1.0)
        W = u * sgn[:, None]
        psi = np.arctan2(g[0] * W[:, 1] - g[1] * W[:, 0], W @ g)
        self.edge_class, _ = _clusters(psi, _DIR_EPS)
        # each edge's slab along its class normal w: (span_lo, span_hi)
        self.span_lo = np.minimum(sgn * lo, sgn * hi)
        self.span_hi = np.maximum(sgn * lo, sgn * hi)
        # line entries: both boundary lines of a segment site, the one line of a point site
        point = hi <= lo
        seg = np.flatnonzero(~point)
        pts = np.flatnonzero(point)
        edges2 = np.concatenate((seg, seg, pts))
        offs2 = np.concatenate((sgn[seg] * lo[seg], sgn[seg] * hi[seg], sgn[pts] * lo[pts]))
        up2 = np.concatenate((sgn[seg] > 0, sgn[seg] < 0, np.zeros(len(pts), dtype=bool)))
        on2 = np.concatenate((np.zeros(2 * len(seg), dtype=bool), np.ones(len(pts), dtype=bool)))
        w, c, cls, self.up, self.on, self.own = [], [], [], [], [], []
        for k in range(int(self.edge_class.max()) + 1):
            members = np.flatnonzero(self.edge_class[edges2] == k)
            lab, _ = _clusters(offs2[members], SLAB_TOL)
            for m in range(int(lab.max()) + 1):
                sel = members[lab == m]
                w.append(W[edges2[sel[0]]])
                c.append(offs2[sel].mean())
                cls.append(k)
                self.up.append(edges2[sel][up2[sel]].tolist())
                self.on.append(edges2[sel][on2[sel]].tolist())
                self.own.append(set(edges2[sel].tolist()))
        self.w = np.array(w)
        self.c = np.array(c)
        self.cls = np.array(cls)

    def __len__(self) -> int:
        return len(self.c)

    def zones(self, slabs: Slabs, chunk: int = 1 << 20):
        """Yield the walks along the lines: the upper side of each, and, for
        lines carrying point sites, the line itself.

        Yields ``(start, events, cells)``: ``start`` the sites active all
        along the walk; ``events`` the crossings in walking order as ints,
        ``e`` for the addition of site e and ``e + m`` for its deletion
        (m sites); ``cells`` the number of faces visited.  At a shared
        crossing the order is: deletions, then (walks on a line) the point
        sites crossing there, added and then removed again, then additions.

        Upper side: ``start`` is the parallel slabs containing the line and
        the slabs above it bounded by it; point sites never hold a 2-D cell.
        On the line: ``start`` is the parallel slabs containing it and its
        point sites; the faces are the open pieces of the line and the
        crossing points, where other point sites are active.
        """
        u, lo, hi = slabs.u, slabs.lo, slabs.hi
        n = len(lo)
        rows = max(1, chunk // (2 * n))
        point = hi <= lo
        DEL, PASS_ADD, PASS_DEL, ADD = 0, 1, 2, 3
        kind_in = np.where(point, PASS_ADD, ADD)
        kind_out = np.where(point, PASS_DEL, DEL)
        for s in range(0, len(self), rows):
            w, c, k = self.w[s:s + rows], self.c[s:s + rows], self.cls[s:s + rows]
            m = len(c)
            same = self.edge_class[None, :] == k[:, None]
            d = np.column_stack((w[:, 1], -w[:, 0]))
            a = d @ u.T                       # u_f · d: speed of u_f·x along the line
            b = c[:, None] * (w @ u.T)        # u_f · x at the line's foot c*w
            with np.errstate(divide='ignore', invalid='ignore'):
                t1 = (lo[None, :] - b) / a
                t2 = (hi[None, :] - b) / a
            tin = np.where(same, np.inf, np.minimum(t1, t2))
            tout = np.where(same, np.inf, np.maximum(t1, t2))
            ts = np.concatenate((tin, tout), axis=1)
            order = np.argsort(ts, axis=1, kind='stable')
            tsorted = np.take_along_axis(ts, order, axis=1)
            brk = np.ones(ts.shape, dtype=np.int64)
            with np.errstate(invalid='ignore'):
                brk[:, 1:] = np.diff(tsorted, axis=1) > _T_EPS * np.maximum(
                    1.0, np.abs(tsorted[:, 1:]))
            gid = np.empty_like(brk)
            np.put_along_axis(gid, order, np.cumsum(brk, axis=1), axis=1)
            gin, gout = gid[:, :n], gid[:, n:]
            # segments crossing in more than a point; point sites crossing at all
            seg_live = (gin < gout) & ~same & ~point[None, :]
            pt_live = ~same & point[None, :] & np.isfinite(tin)
            inside = same & (self.span_lo[None, :] < c[:, None]) & (c[:, None] < self.span_hi[None, :])
            kinds = np.concatenate((kind_in, kind_out))
            for walk_on in (False, True):
                if walk_on and not any(self.on[s + r] for r in range(m)):
                    continue
                live = seg_live | pt_live if walk_on else seg_live
                live2 = np.concatenate((live, live), axis=1)
                key = np.where(live2, 4 * gid + kinds[None, :], np.iinfo(np.int64).max)
                seq = np.argsort(key, axis=1, kind='stable')
                nlive = 2 * live.sum(axis=1)
                gseq = np.take_along_axis(gid, seq, axis=1)
                for r in range(m):
                    if walk_on and not self.on[s + r]:
                        continue
                    L = int(nlive[r])
                    own = self.own[s + r]
                    start = [e for e in np.flatnonzero(inside[r]).tolist() if e not in own]
                    start += self.on[s + r] if walk_on else self.up[s + r]
                    groups = int(np.count_nonzero(np.diff(gseq[r, :L]))) + 1 if L else 0
                    cells = 1 + (2 * groups if walk_on else groups)
                    yield start, seq[r, :L].tolist(), cells


def sweep_optimal_triples(slabs: Slabs, *, shortcut: bool = True,
                          stats: dict | None = None) -> tuple[float, np.ndarray, np.ndarray]:
    """Optimal value and triple(s) of the arrangement sweep.

    Returns ``(rho_star, triples, radii)`` like
    :func:`grasp3_core.three_finger.brute.brute_optimal_triples`: all optimal triples
    when they could be listed within budget (see module docs), else the
    single triple the walk found.  ``stats`` (a dict) receives operation
    counts: ``lines``, ``cells``, ``events``, ``tests_passed``,
    ``tests_failed``, ``shortcut_triples``, ``path``.
    """
    st = stats if stats is not None else {}
    n = len(slabs.lo)
    st.update(lines=0, cells=0, events=0, tests_passed=0, tests_failed=0, shortcut_triples=0)
    if n < 3:
        st['path'] = 'none'
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    index = AngleIndex(slabs.angles)
    if shortcut:
        # the LP costs a few ms whatever n; below _CIRCULAR_MIN_N the listing is cheaper
        found = _circular(slabs, index) if n >= _CIRCULAR_MIN_N else None
        if found is not None:
            st['path'] = 'circular'
            return found
        found = _shortcut(slabs, index, st)
        if found is not None:
            st['path'] = 'shortcut'
            return found
    st['path'] = 'walk'
    rho, triple = _walk(slabs, st)
    if triple is None:
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    # report the reference solver's choice among ties when they can be listed
    alpha = float(alpha_max_of_angles(*slabs.angles[list(triple)]))
    if index.count_within(alpha) <= _budget(n):
        r2, T, R = best_feasible_within(slabs, index, alpha)
        if len(T):
            return r2, T, R
    T = np.array([sorted(triple)])
    R = slab_chebyshev_radius(slabs, T[:, 0], T[:, 1], T[:, 2])
    return rho, T, R


def _circular(slabs: Slabs, index: AngleIndex):
    """Paper VI.B: if all open slabs share a point, every edge is active there.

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
    return best_feasible_within(slabs, index, alpha)


def _shortcut(slabs: Slabs, index: AngleIndex, st: dict):
    """Best-first listing of triples by their normals; None if it cannot decide."""
    n = len(slabs.lo)
    top = pi - slabs.closure_eps
    batch = 16 * n
    while True:
        if index.count_within(top) <= batch:
            G = top
        else:
            lo, hi = _MIN_ALPHA, top
            if index.count_within(lo) > batch:
                G = None
            else:
                for _ in range(40):
                    mid = 0.5 * (lo + hi)
                    if index.count_within(mid) <= batch:
                        lo = mid
                    else:
                        hi = mid
                G = lo
        if G is not None:
            st['shortcut_triples'] += index.count_within(G)
            rho, T, R = best_feasible_within(slabs, index, G)
            if len(T):
                return rho, T, R
            if G >= top:
                return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
        if batch >= _budget(n):
            return None
        batch = min(8 * batch, _budget(n))


def _walk(slabs: Slabs, st: dict):
    """The zone walks of the arrangement with the amortised threshold test.

    Returns ``(rho_star, (e1, e2, e3))`` or ``(0.0, None)``.
    """
    n = len(slabs.lo)
    key_of, A = _direction_keys(slabs.angles)
    K = len(A)
    keys = key_of.tolist()
    TH = _pair_thresholds(A, slabs.closure_eps).tolist()
    nth = len(TH)
    lines = _Lines(slabs)
    ip = -1                 # TH[ip] is the alpha_max of rho~; -1: nothing yet
    best = None
    passed = failed = cells = events = 0

    for start, seq, ncell in lines.zones(slabs):
        cells += ncell
        events += len(seq)
        active = ActiveSet(K)
        members: list = [None] * K
        for e in start:
            ke = keys[e]
            active.add(ke)
            if members[ke] is None:
                members[ke] = set()
            members[ke].add(e)
        for e in seq:
            if e >= n:                       # deletion: rho~ cannot improve
                e -= n
                ke = keys[e]
                active.remove(ke)
                members[ke].discard(e)
                continue
            ke = keys[e]
            active.add(ke)
            mk = members[ke]
            if mk is None:
                mk = members[ke] = set()
            mk.add(e)
            theta = A[ke]
            while ip + 1 < nth:              # threshold tests, increasing radius
                G = TH[ip + 1] + _GAP_EPS
                lp = active.next_from(bisect_left(A, (theta - G) % TWO_PI))
                if lp != ke:
                    rp = active.prev_from(bisect_right(A, (theta + G) % TWO_PI) - 1)
                    if rp != ke and (A[lp] - A[rp]) % TWO_PI <= G:
                        ip += 1
                        passed += 1
                        best = (e, next(iter(members[lp])), next(iter(members[rp])))
                        continue
                failed += 1
                break
    st.update(lines=len(lines), cells=cells, events=events,
              tests_passed=passed, tests_failed=failed)
    if best is None:
        return 0.0, None
    return cos(TH[ip] / 2), best


def solve_sweep(polygon: Polygon, *, shortcut: bool = True) -> GraspResult:
    """Optimal grasp of a validated polygon by the arrangement sweep.

    ``shortcut=False`` runs the paper's walk alone (for tests and benchmarks).
    """
    slabs = polygon.slabs()
    stats: dict = {}
    rho, triples, _ = sweep_optimal_triples(slabs, shortcut=shortcut, stats=stats)
    if len(triples) == 0:
        return no_grasp(polygon, 'sweep', stats)
    return grasp_from_triple(polygon, slabs, triples[0], 'sweep', stats)
