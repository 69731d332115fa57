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

Each candidate (an edge pair or triple) owns a box of grasp parameters.  A hand's
``evaluate`` rates the centres of many boxes at once and bounds, over each whole box, how far
epsilon can rise above its centre value and whether any rule can hold there at all.  Boxes
that cannot beat the K-th best candidate, nor their own candidate's best by more than
``EPSILON_CERTIFY``, are dropped; the others are halved along their widest side.  When no box
is left, every candidate's reported best is within ``EPSILON_CERTIFY`` of its supremum (or
below the K-th best).  Work is bounded by ``GRIPPER_MAX_EVALUATIONS``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .._arrays import BoolArray, FloatArray, IntArray
from ..tolerances import (EPSILON_CERTIFY, GRIPPER_MAX_EVALUATIONS, GRIPPER_MAX_LIVE_CELLS,
                          INTERVAL_MAX_CELLS, INTERVAL_TOL, SEARCH_BATCH)

__all__ = ['CellValues', 'SearchResult', 'branch_and_bound', 'certified_range', 'feasible_range']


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


@dataclass
class SearchResult:
    """Best value and parameters per candidate (-inf: none found), certification, work."""

    value: FloatArray
    params: FloatArray
    certified: bool
    gap: float
    evaluations: int
    levels: int
    work: int = 0


def _kth_largest(values: FloatArray, k: int) -> float:
    if k > len(values):
        return -np.inf
    return float(np.partition(values, len(values) - k)[len(values) - k])


class _Pool:
    """Live boxes: candidate, centre, half-widths, cheap verdict, inherited clearance."""

    def __init__(self, c: IntArray, x: FloatArray, h: FloatArray, eps: FloatArray,
                 bound: FloatArray, feasible: BoolArray, clear: BoolArray) -> None:
        self.c, self.x, self.h, self.eps, self.bound, self.feasible, self.clear = (
            c, x, h, eps, bound, feasible, clear)

    def take(self, keep: IntArray | BoolArray) -> '_Pool':
        return _Pool(self.c[keep], self.x[keep], self.h[keep], self.eps[keep],
                     self.bound[keep], self.feasible[keep], self.clear[keep])

    @staticmethod
    def join(a: '_Pool', b: '_Pool') -> '_Pool':
        return _Pool(*(np.concatenate((getattr(a, f), getattr(b, f)))
                       for f in ('c', 'x', 'h', 'eps', 'bound', 'feasible', 'clear')))


def _rate(cheap: Cheap, c: IntArray, x: FloatArray, h: FloatArray, clear: BoolArray,
          chunk: int) -> tuple[_Pool, int]:
    """Rate boxes by the cheap rules and drop those they exclude."""
    parts = [cheap(c[a:a + chunk], x[a:a + chunk], h[a:a + chunk])
             for a in range(0, len(c), chunk)]
    if not parts:
        z = np.zeros(0)
        return _Pool(c, x, h, z, z, np.zeros(0, dtype=bool), clear), 0
    eps = np.concatenate([p.eps for p in parts])
    lip = np.concatenate([p.lip for p in parts])
    feas = np.concatenate([p.feasible for p in parts])
    excl = np.concatenate([p.excluded for p in parts])
    pool = _Pool(c, x, h, eps, eps + lip, feas, clear)
    return pool.take(~excl), len(c)


def branch_and_bound(cand: IntArray, lo: FloatArray, hi: FloatArray, n_cand: int,
                     cheap: Cheap, costly: Costly | None, *, keep: int = 1,
                     chunk: int = 65536, batch: int = SEARCH_BATCH,
                     max_evaluations: int = GRIPPER_MAX_EVALUATIONS) -> SearchResult:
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
        ``cheap(cand, centre, half_width) -> CellValues``: epsilon, its Lipschitz bound and
        the O(1) rules (everything but clearance), for every box rated.
    costly : callable or None
        ``costly(cand, centre, half_width) -> CellValues``: the clearance rules (``feasible``,
        ``excluded``, ``clear``, ``work``), only for the boxes the search refines and only
        until a box is certified clear; None on convex parts (no clearance can fail).
    keep : int
        Certify the best ``keep`` candidates' values (the top-K listing), not just the best.
    chunk : int
        Boxes per call of ``cheap`` (memory bound).
    batch : int
        Boxes refined per step: the ``batch`` live boxes of largest upper bound.
    max_evaluations : int
        Work bound (boxes rated plus segment-edge tests): past it the search stops with
        ``certified = False``.

    Returns
    -------
    SearchResult

    """
    best = np.full(n_cand, -np.inf)
    params = np.zeros((n_cand, lo.shape[1]))
    levels = 0
    certified = True
    x0, h0 = 0.5 * (lo + hi), 0.5 * (hi - lo)
    pool, evaluations = _rate(cheap, cand, x0, h0, np.zeros(len(cand), dtype=bool), chunk)
    work = evaluations
    threshold = -np.inf
    while True:
        threshold = _kth_largest(best, keep)
        pool = pool.take(pool.bound > np.maximum(best[pool.c] + EPSILON_CERTIFY, threshold))
        if not len(pool.c):
            break
        if work > max_evaluations or len(pool.c) > GRIPPER_MAX_LIVE_CELLS:
            certified = False
            break
        levels += 1
        # best first where clearance is costly (a growing share of the pool per step, so
        # that pool upkeep stays a small part of the work); all at once on convex parts
        size = len(pool.c) if costly is None else max(batch, len(pool.c) // 8)
        if len(pool.c) > size:
            top = np.zeros(len(pool.c), dtype=bool)
            top[np.argpartition(-pool.bound, size)[:size]] = True
            b, pool = pool.take(top), pool.take(~top)
        else:
            b, pool = pool, pool.take(np.zeros(len(pool.c), dtype=bool))
        feasible, excluded, clear = b.feasible.copy(), np.zeros(len(b.c), bool), b.clear.copy()
        todo = np.flatnonzero(~clear) if costly is not None else np.zeros(0, dtype=np.intp)
        if costly is not None and len(todo):
            cv = costly(b.c[todo], b.x[todo], b.h[todo])
            feasible[todo] &= cv.feasible
            excluded[todo] = cv.excluded
            clear[todo] = cv.clear
            work += cv.work
        idx = np.flatnonzero(feasible)
        if len(idx):
            order = idx[np.lexsort((-b.eps[idx], b.c[idx]))]
            first = np.r_[True, b.c[order][1:] != b.c[order][:-1]]
            sel = order[first]
            c = b.c[sel]
            better = b.eps[sel] > best[c]
            best[c[better]] = b.eps[sel][better]
            params[c[better]] = b.x[sel][better]
        threshold = _kth_largest(best, keep)
        alive = (~excluded & (b.bound > np.maximum(best[b.c] + EPSILON_CERTIFY, threshold))
                 & (b.h.max(axis=1) > 0))
        b, clear = b.take(alive), clear[alive]
        # halve each box along its widest side
        axis = np.argmax(b.h, axis=1)
        rows = np.arange(len(b.c))
        h = b.h.copy()
        h[rows, axis] *= 0.5
        xa, xb = b.x.copy(), b.x.copy()
        xa[rows, axis] -= h[rows, axis]
        xb[rows, axis] += h[rows, axis]
        kids, n_rated = _rate(cheap, np.concatenate((b.c, b.c)), np.concatenate((xa, xb)),
                              np.concatenate((h, h)), np.concatenate((clear, clear)), chunk)
        evaluations += n_rated
        work += n_rated
        pool = _Pool.join(pool, kids)
    gap = 0.0
    if not certified and len(pool.c):
        gap = max(float(pool.bound.max()) - max(threshold, 0.0), 0.0)
    return SearchResult(value=best, params=params, certified=certified, gap=gap,
                        evaluations=evaluations, levels=levels, work=work)


def feasible_range(feasible: Callable[[IntArray, FloatArray], BoolArray], x0: FloatArray,
                   lo: FloatArray, hi: FloatArray, steps: int, bisections: int) -> FloatArray:
    """
    Find the interval around each feasible ``x0[b]`` in ``[lo[b], hi[b]]`` where rules hold.

    ``feasible(ids, x)`` tells for parameters ``x`` of grasps ``ids``.  Each side is scanned
    in ``steps`` equal steps up to the first failing sample, whose boundary with the last
    passing one is then bisected ``bisections`` times; a gap narrower than a step may be
    missed (the interval is then too long by at most one step).  Returns (B, 2).
    """
    B = len(x0)
    out = np.column_stack((x0, x0)).astype(float)
    ids = np.arange(B)
    for side, end in ((0, lo), (1, hi)):
        t = np.linspace(0.0, 1.0, steps + 1)[1:]
        X = x0[:, None] + (end - x0)[:, None] * t[None, :]                 # (B, steps)
        ok = feasible(np.repeat(ids, steps), X.ravel()).reshape(B, steps)
        bad = ~ok
        first = np.where(bad.any(axis=1), np.argmax(bad, axis=1), steps)
        good = np.where(first > 0, X[ids, np.maximum(first - 1, 0)], x0)
        fail = np.where(first < steps, X[ids, np.minimum(first, steps - 1)], np.nan)
        todo = first < steps
        g, f = good.copy(), fail.copy()
        for _ in range(bisections):
            if not todo.any():
                break
            m = 0.5 * (g + f)
            okm = np.zeros(B, dtype=bool)
            okm[todo] = feasible(ids[todo], m[todo])
            g = np.where(todo & okm, m, g)
            f = np.where(todo & ~okm, m, f)
        out[:, side] = np.where(todo, g, end)
    return out


Rate = Callable[[IntArray, FloatArray, FloatArray], CellValues]


def certified_range(rate: Rate, x0: FloatArray, lo: FloatArray, hi: FloatArray,
                    tol: float = INTERVAL_TOL,
                    max_cells: int = INTERVAL_MAX_CELLS) -> FloatArray:
    """
    Find, around each feasible ``x0[b]`` in ``[lo[b], hi[b]]``, the interval where rules hold.

    ``rate(ids, centre, half_width)`` rates cells of grasps ``ids`` (:class:`CellValues`;
    ``sure``: every rule holds on the whole cell).  Each side is walked outwards in cells
    that are certified ``sure`` (so no gap, however narrow, can hide inside the reported
    interval): a certified cell is accepted and the next one tried twice as long, any other
    is halved, until the cell is shorter than ``tol`` or the end is reached.  The reported
    end is then within ``tol`` of the point where some rule's margin first comes within its
    Lipschitz bound of failing, which is the rule's boundary except at a tangency (the
    interval is then too short, never too long).  At most ``max_cells`` cells per side.
    Returns (B, 2).
    """
    B = len(x0)
    out = np.column_stack((x0, x0)).astype(float)
    for side, end in ((0, lo), (1, hi)):
        sgn = -1.0 if side == 0 else 1.0
        e = x0.astype(float).copy()
        w = np.abs(end - e)
        steps = np.zeros(B, dtype=np.intp)
        active = w > 0
        while active.any():
            ids = np.flatnonzero(active)
            cv = rate(ids, e[ids] + sgn * 0.5 * w[ids], 0.5 * w[ids])
            assert cv.sure is not None
            ok = cv.sure
            step = ids[ok]
            e[step] = np.where(np.abs(end[step] - e[step]) <= w[step], end[step],
                               e[step] + sgn * w[step])
            w[step] = np.minimum(2 * w[step], np.abs(end[step] - e[step]))
            w[ids[~ok]] *= 0.5
            steps[ids] += 1
            active = (w >= tol) & (w > 0) & (steps < max_cells)
        out[:, side] = e
    return out
