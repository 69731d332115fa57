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
The certified branch and bound shared by the gripper planners (``docs/grippers.md``).

Each candidate (an edge pair or triple) owns a box of grasp parameters; a hand rates boxes
(epsilon at the centre, an upper bound over the box, which rules can hold) and the search
refines the most promising, best first, until every box is dropped: certified to
``EPSILON_CERTIFY``.  A :class:`~grasp3_core.anytime.Budget` (work bound, deadline, progress)
may stop it early, uncertified, with a gap.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .._arrays import BoolArray, FloatArray, IntArray
from ..anytime import Budget
from ..tolerances import (EPSILON_CERTIFY, EPSILON_MAX, EPSILON_TIE, GRIPPER_MAX_EVALUATIONS,
                          GRIPPER_MAX_LIVE_CELLS, PEAK_GAP, SEARCH_BATCH, SEARCH_STEP_BOXES,
                          SPLIT_WAYS, WIDE_SPLIT_BOXES)

__all__ = ['CellValues', 'SearchResult', 'branch_and_bound']


@dataclass
class CellValues:
    """
    A hand's verdict on a batch of boxes (all arrays of length B).

    ``eps``: epsilon at the centre where ``feasible``, else any upper bound of it;
    ``lip``: a bound on how much epsilon rises from the centre anywhere in the box;
    ``feasible``: the centre passes every rule evaluated; ``excluded``: no point of the box
    can; ``clear``: the costly rules (clearance on non-convex parts) hold on the whole box, so
    its halves need not test them again (they inherit it); ``sure``: every rule evaluated
    holds on the whole box; ``work``: segment-edge tests spent.
    """

    eps: FloatArray
    lip: FloatArray
    feasible: BoolArray
    excluded: BoolArray
    clear: BoolArray
    sure: BoolArray | None = None
    work: int = 0


Cheap = Callable[[IntArray, FloatArray, FloatArray], CellValues]
Costly = Callable[[IntArray, FloatArray, FloatArray], CellValues]
Tight = Callable[[IntArray, FloatArray, FloatArray], FloatArray]
Probe = Callable[[IntArray, FloatArray, FloatArray], tuple[FloatArray, FloatArray]]


@dataclass
class SearchResult:
    """
    Best value and parameters per candidate (-inf: none found), certification, work.

    ``certified`` is False when the budget stopped the search (``timed_out`` tells the
    deadline from the work bound); ``gap`` then bounds how much any grasp not found may beat
    the best value (0 when certified).
    """

    value: FloatArray
    params: FloatArray
    certified: bool
    gap: float
    evaluations: int
    levels: int
    work: int = 0
    timed_out: bool = False


def _kth_largest(values: FloatArray, k: int) -> float:
    if k > len(values):
        return -np.inf
    if k == 1:
        return float(values.max())
    return float(np.partition(values, len(values) - k)[len(values) - k])


class _Pool:
    """Live boxes: candidate, centre, half-widths, cheap verdict, clearance, tight bound."""

    fields = ('c', 'x', 'h', 'eps', 'bound', 'feasible', 'clear', 'tight')

    def __init__(self, c: IntArray, x: FloatArray, h: FloatArray, eps: FloatArray,
                 bound: FloatArray, feasible: BoolArray, clear: BoolArray,
                 tight: BoolArray | None = None) -> None:
        self.c, self.x, self.h, self.eps, self.bound, self.feasible, self.clear = (
            c, x, h, eps, bound, feasible, clear)
        self.tight = np.zeros(len(c), dtype=bool) if tight is None else tight

    def take(self, keep: IntArray | BoolArray | slice) -> '_Pool':
        return _Pool(*(getattr(self, f)[keep] for f in self.fields))

    @staticmethod
    def join(*pools: '_Pool') -> '_Pool':
        return _Pool(*(np.concatenate([getattr(p, f) for p in pools]) for f in _Pool.fields))


class _Best:
    """The best value and parameters found per candidate, and the work counts."""

    def __init__(self, n_cand: int, dim: int, keep: int, floor: float = -np.inf) -> None:
        self.value = np.full(n_cand, -np.inf)
        self.params = np.zeros((n_cand, dim))
        self.keep, self.floor = keep, floor
        self.evaluations = self.work = self.levels = 0
        self._threshold: float | None = None          # known until a value changes

    def threshold(self) -> float:
        """Return what a box must beat to matter: the K-th best (or floor) less the tie band."""
        if self._threshold is None:
            kth = max(_kth_largest(self.value, self.keep), self.floor)
            self._threshold = kth - EPSILON_TIE - EPSILON_CERTIFY
        return self._threshold

    def alive(self, c: IntArray, bound: FloatArray) -> BoolArray:
        """Tell which boxes may still hold a better grasp of their candidate or the listing."""
        out: BoolArray = bound > np.maximum(self.value[c] + EPSILON_CERTIFY, self.threshold())
        return out

    def record(self, b: _Pool, feasible: BoolArray) -> None:
        """Keep, per candidate, the best feasible centre of the refined boxes ``b``."""
        idx = np.flatnonzero(feasible)
        if not len(idx):
            return
        c = b.c[idx]
        if len(c) > 1 and not bool(np.all(c[1:] > c[:-1])):     # else one box per candidate
            idx = _top_per_candidate(idx, b.c, b.eps)
            c = b.c[idx]
        better = b.eps[idx] > self.value[c]
        if bool(better.any()):
            self.value[c[better]] = b.eps[idx][better]
            self.params[c[better]] = b.x[idx][better]
            self._threshold = None

    def top(self) -> float | None:
        v = float(self.value.max()) if len(self.value) else -np.inf
        return v if np.isfinite(v) else None


def _top_per_candidate(idx: IntArray, c: IntArray, key: FloatArray) -> IntArray:
    """Keep of the boxes ``idx`` the one of largest ``key`` per candidate, by candidate."""
    idx = idx[np.lexsort((-key[idx], c[idx]))]
    out: IntArray = idx[np.r_[True, c[idx][1:] != c[idx][:-1]]]
    return out


def _rate(cheap: Cheap, c: IntArray, x: FloatArray, h: FloatArray, clear: BoolArray,
          parent: FloatArray, chunk: int, budget: Budget,
          best: _Best | None = None) -> tuple[_Pool, int]:
    """
    Rate boxes by the cheap rules and drop those they exclude; bounds at most the parent's.

    With ``best`` (every rule is cheap: convex parts), feasible centres are recorded at once.
    Rated in chunks; once the deadline passes, the boxes left keep their parent's bound
    (a valid bound: they lie in it) and are not rated, so the gap stays true.
    """
    pools, rated = [], 0
    for a in range(0, len(c), chunk):
        s = slice(a, a + chunk)
        if a and budget.expired():
            n = len(c) - a
            pools.append(_Pool(c[a:], x[a:], h[a:], np.full(n, -np.inf), parent[a:],
                               np.zeros(n, dtype=bool), clear[a:]))
            break
        cv = cheap(c[s], x[s], h[s])
        rated += len(cv.eps)
        pool = _Pool(c[s], x[s], h[s], cv.eps, np.minimum(cv.eps + cv.lip, parent[s]),
                     cv.feasible, clear[s])
        if best is not None:
            best.record(pool, pool.feasible)
        pools.append(pool.take(~cv.excluded))
    if not pools:
        z = np.zeros(0)
        return _Pool(c, x, h, z, z, np.zeros(0, dtype=bool), clear), 0
    return _Pool.join(*pools), rated


def branch_and_bound(cand: IntArray, lo: FloatArray, hi: FloatArray, n_cand: int,
                     cheap: Cheap, costly: Costly | None, tight: Tight | None = None, *,
                     keep: int = 1, budget: Budget | None = None, chunk: int = 65536,
                     batch: int = SEARCH_BATCH, floor: float = -np.inf,
                     probe: Probe | None = None) -> SearchResult:
    """
    Maximise epsilon over the union of the candidates' boxes, certified, best first.

    Parameters
    ----------
    cand : (B,) int array
        Candidate of each initial box (0 <= cand < n_cand).
    lo, hi : (B, d) float arrays
        The boxes (closed; ``lo <= hi``; zero widths allowed).
    n_cand : int
        Number of candidates.
    cheap : callable
        ``cheap(cand, centre, half_width) -> CellValues``: epsilon, a quick bound of its rise
        over the box (``lip``) and the O(1) rules (everything but clearance), for every box.
    costly : callable or None
        ``costly(cand, centre, half_width) -> CellValues``: the clearance rules (``feasible``,
        ``excluded``, ``clear``, ``work``), only for the boxes the search refines and only
        until a box is certified clear; None on convex parts (no clearance can fail).
    tight : callable or None
        ``tight(cand, centre, half_width) -> bound``: a tighter upper bound of epsilon over
        each box, dearer than ``lip``: computed only for the boxes about to be refined.
    keep : int
        Certify the best ``keep`` candidates' values and every value within the tie band
        of the K-th (the listing applies the tie rule before cutting at K).
    budget : Budget or None
        Work bound (boxes rated plus segment-edge tests), deadline and progress reports;
        default: ``GRIPPER_MAX_EVALUATIONS``, no deadline.
    chunk : int
        Boxes per call of ``cheap`` (memory bound; the deadline is checked between calls).
    batch : int
        Boxes refined per step where clearance is costly: the ``batch`` of largest bound.
    floor : float
        A known epsilon at most the K-th best of all candidates (a piece of a split search:
        from the other pieces): boxes below it (less the tie band) are dropped.
    probe : callable or None
        ``probe(cand, centre, half_width) -> (point, model)``: a point of each box where a
        model of epsilon peaks, and the model's value there.  Where the model beats the best
        value of the box's candidate by more than ``EPSILON_CERTIFY``, the point is rated
        exactly (every rule) and kept if feasible, so that the best values reach a flat ridge's
        top at once and the boxes along it are dropped (``docs/grippers.md``, "Peaks").

    Returns
    -------
    SearchResult

    """
    budget = budget or Budget('gripper', GRIPPER_MAX_EVALUATIONS)
    if budget.deadline is not None:        # smaller calls, so that the deadline is met
        chunk = min(chunk, 8 * SEARCH_STEP_BOXES)
    best = _Best(n_cand, lo.shape[1], keep, floor)
    x0, h0 = 0.5 * (lo + hi), 0.5 * (hi - lo)
    none = np.zeros(len(cand), dtype=bool)
    rules = _Rules(cheap, costly, tight, chunk, best if costly is None else None, probe)
    pool, best.evaluations = _rate(cheap, cand, x0, h0, none, np.full(len(cand), EPSILON_MAX),
                                   chunk, budget, rules.complete)
    best.work = best.evaluations
    certified = True
    while True:
        pool = pool.take(best.alive(pool.c, pool.bound))
        budget.report(best.top(), _most(pool.bound), best.work)
        if not len(pool.c):
            break
        if budget.spent(best.work) or len(pool.c) > GRIPPER_MAX_LIVE_CELLS:
            certified = False
            break
        best.levels += 1
        refined, pool = _take_best(pool, costly is None, batch)
        pool = _step(refined, pool, rules, best, budget)
    top = best.top()
    gap = 0.0
    if not certified and len(pool.c):
        gap = max(_most(pool.bound) - (0.0 if top is None else max(top, 0.0)), 0.0)
    budget.report(top, _most(pool.bound), best.work, True)
    return SearchResult(value=best.value, params=best.params, certified=certified, gap=gap,
                        evaluations=best.evaluations, levels=best.levels, work=best.work,
                        timed_out=budget.timed_out)


@dataclass
class _Rules:
    """A hand's three raters, the rating chunk, and where feasible centres are recorded."""

    cheap: Cheap
    costly: Costly | None
    tight: Tight | None
    chunk: int
    complete: '_Best | None'              # every rule is cheap: record centres at rating
    probe: Probe | None = None


def _step(refined: _Pool, pool: _Pool, rules: _Rules, best: _Best, budget: Budget) -> _Pool:
    """
    Refine the boxes ``refined`` and add their rated children to ``pool``.

    With a deadline in slices of ``SEARCH_STEP_BOXES``, so that a step never runs long; the
    slices left when it passes go back to the pool as they are (their bounds stand).
    """
    size = len(refined.c) if budget.deadline is None else SEARCH_STEP_BOXES
    for a in range(0, len(refined.c), max(size, 1)):
        b = refined.take(slice(a, a + size))
        if a and budget.expired():
            return _Pool.join(pool, refined.take(slice(a, None)))
        if rules.tight is not None:
            b = _tighten(b, rules.tight, best)
        if rules.probe is not None and len(b.c):
            _try_peaks(b, rules, best)
        kids = _refine(b, rules.costly, best)
        rated, n = _rate(rules.cheap, *kids, rules.chunk, budget, rules.complete)
        best.evaluations += n
        best.work += n
        pool = _Pool.join(pool, rated)
    return pool


def _most(bound: FloatArray) -> float:
    return float(bound.max()) if len(bound) else -np.inf


def _tighten(b: _Pool, tight: Tight, best: _Best) -> _Pool:
    """Apply the tight bound to the boxes ``b`` that lack it; drop those it rules out."""
    todo = np.flatnonzero(~b.tight)
    if len(todo):
        b.bound[todo] = np.minimum(b.bound[todo], tight(b.c[todo], b.x[todo], b.h[todo]))
        b.tight[todo] = True
        best.work += len(todo)
    return b.take(best.alive(b.c, b.bound))


def _try_peaks(b: _Pool, rules: _Rules, best: _Best) -> None:
    """
    Rate the peaks of the boxes ``b`` near their candidate's best; keep the feasible ones.

    Of the boxes whose bound is within ``PEAK_GAP`` of the best value (or the threshold),
    the one of largest bound per candidate is probed, and its peak rated if the model beats
    that value by more than ``EPSILON_CERTIFY``: at most one more rating per candidate and
    step, counted as work.
    """
    assert rules.probe is not None
    base = np.maximum(np.where(b.feasible, b.eps, -np.inf), best.value[b.c])
    base = np.maximum(base, best.threshold())
    near = np.flatnonzero(b.bound - base < PEAK_GAP)
    if len(near) > 1:                     # one box per candidate: the one of largest bound
        near = _top_per_candidate(near, b.c, b.bound)
    if not len(near):
        return
    x, model = rules.probe(b.c[near], b.x[near], b.h[near])
    keep = model > base[near] + EPSILON_CERTIFY
    todo = near[keep]
    if not len(todo):
        return
    c, x = b.c[todo], x[keep]
    h = np.zeros_like(x)
    cv = rules.cheap(c, x, h)
    feasible = cv.feasible.copy()
    if rules.costly is not None and bool(feasible.any()):
        k = np.flatnonzero(feasible)
        cc = rules.costly(c[k], x[k], h[k])
        feasible[k] &= cc.feasible
        best.work += cc.work
    best.evaluations += len(todo)
    best.work += len(todo)
    best.record(_Pool(c, x, h, cv.eps, cv.eps, feasible, np.zeros(len(c), dtype=bool)),
                feasible)


def _take_best(pool: _Pool, convex: bool, batch: int) -> tuple[_Pool, _Pool]:
    """
    Split off the boxes to refine now: all on convex parts, else the largest bounds.

    Where clearance is costly a growing share of the pool per step (``batch`` or an eighth),
    so that pool upkeep stays a small part of the work.
    """
    size = len(pool.c) if convex else max(batch, len(pool.c) // 8)
    if len(pool.c) <= size:
        return pool, pool.take(np.zeros(len(pool.c), dtype=bool))
    top = np.zeros(len(pool.c), dtype=bool)
    top[np.argpartition(-pool.bound, size)[:size]] = True
    return pool.take(top), pool.take(~top)


def _refine(b: _Pool, costly: Costly | None,
            best: _Best) -> tuple[IntArray, FloatArray, FloatArray, BoolArray, FloatArray]:
    """
    Test the costly rules on boxes ``b``, record their feasible centres, split the survivors.

    Returns the children ``(cand, centre, half_width, clear, parent_bound)`` to rate.
    """
    feasible, excluded, clear = b.feasible.copy(), np.zeros(len(b.c), bool), b.clear.copy()
    todo = np.flatnonzero(~clear) if costly is not None else np.zeros(0, dtype=np.intp)
    if costly is not None and len(todo):
        cv = costly(b.c[todo], b.x[todo], b.h[todo])
        feasible[todo] &= cv.feasible
        excluded[todo] = cv.excluded
        clear[todo] = cv.clear
        best.work += cv.work
    best.record(b, feasible)
    alive = ~excluded & best.alive(b.c, b.bound) & (b.h.max(axis=1) > 0)
    b, clear = b.take(alive), clear[alive]
    return _split(b, clear, SPLIT_WAYS if len(b.c) <= WIDE_SPLIT_BOXES else 2)


def _split(b: _Pool, clear: BoolArray, ways: int
           ) -> tuple[IntArray, FloatArray, FloatArray, BoolArray, FloatArray]:
    """
    Split each box into equal parts.

    Halves along its widest side, or, when few boxes are refined (their count bounds the
    number of steps), ``ways`` parts along every side at least half as wide as the widest,
    so that the certificate needs fewer steps.
    """
    B, d = b.h.shape
    widest = b.h.max(axis=1, keepdims=True)
    if ways == 2:
        f = np.where(np.arange(d)[None, :] == np.argmax(b.h, axis=1)[:, None], 2, 1)
    else:
        f = np.where((b.h >= 0.5 * widest) & (b.h > 0), ways, 1)
    count = np.prod(f, axis=1)
    rows = np.repeat(np.arange(B), count)
    q = np.arange(len(rows)) - np.repeat(np.cumsum(count) - count, count)
    h = b.h[rows] / f[rows]
    x = b.x[rows] - b.h[rows] + h
    for k in range(d):
        digit = q % f[rows, k]
        q = q // f[rows, k]
        x[:, k] += 2 * h[:, k] * digit
    return b.c[rows], x, h, clear[rows], b.bound[rows]
