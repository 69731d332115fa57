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
from ..tolerances import EPSILON_CERTIFY, GRIPPER_MAX_EVALUATIONS, GRIPPER_MAX_LIVE_CELLS

__all__ = ['CellValues', 'SearchResult', 'branch_and_bound']


@dataclass
class CellValues:
    """
    A hand's verdict on a batch of boxes (all arrays of length B).

    ``eps``: epsilon at the centre where ``feasible``, else any upper bound of it;
    ``lip``: a bound on how much epsilon rises from the centre anywhere in the box;
    ``feasible``: the centre passes every rule; ``excluded``: no point of the box can;
    ``clear``: the costly rules (clearance on non-convex parts) hold on the whole box, so
    its halves need not test them again (they inherit it).
    """

    eps: FloatArray
    lip: FloatArray
    feasible: BoolArray
    excluded: BoolArray
    clear: BoolArray


Evaluate = Callable[[IntArray, FloatArray, FloatArray, BoolArray], CellValues]


@dataclass
class SearchResult:
    """Best value and parameters per candidate (-inf: none found), certification, work."""

    value: FloatArray
    params: FloatArray
    certified: bool
    gap: float
    evaluations: int
    levels: int


def _kth_largest(values: FloatArray, k: int) -> float:
    if k > len(values):
        return -np.inf
    return float(np.partition(values, len(values) - k)[len(values) - k])


def branch_and_bound(cand: IntArray, lo: FloatArray, hi: FloatArray, n_cand: int,
                     evaluate: Evaluate, *, keep: int = 1, chunk: int = 65536, cost: int = 1,
                     max_evaluations: int = GRIPPER_MAX_EVALUATIONS) -> SearchResult:
    """
    Maximise epsilon over the union of the candidates' boxes, certified.

    Parameters
    ----------
    cand : (B,) int array
        Candidate of each initial box (0 <= cand < n_cand).
    lo, hi : (B, d) float arrays
        The boxes (closed; ``lo <= hi``; zero widths allowed).
    n_cand : int
        Number of candidates.
    evaluate : callable
        ``evaluate(cand, centre, half_width, clear) -> CellValues``; ``clear`` marks boxes
        whose parent was certified clear (see :class:`CellValues`).
    keep : int
        Certify the best ``keep`` candidates' values (the top-K listing), not just the best.
    chunk : int
        Boxes per call of ``evaluate`` (memory bound).
    cost : int
        Work units per evaluated box (the number of edges when clearance is tested).
    max_evaluations : int
        Work bound (boxes times ``cost``): past it the search stops, ``certified = False``.

    Returns
    -------
    SearchResult

    """
    best = np.full(n_cand, -np.inf)
    params = np.zeros((n_cand, lo.shape[1]))
    evaluations = levels = 0
    certified, gap = True, 0.0
    clear = np.zeros(len(cand), dtype=bool)
    while len(cand):
        if ((evaluations + len(cand)) * cost > max_evaluations
                or len(cand) > GRIPPER_MAX_LIVE_CELLS):
            certified = False
            break
        x, h = 0.5 * (lo + hi), 0.5 * (hi - lo)
        parts = [evaluate(cand[a:a + chunk], x[a:a + chunk], h[a:a + chunk],
                          clear[a:a + chunk]) for a in range(0, len(cand), chunk)]
        cv = CellValues(*(np.concatenate([getattr(p, f) for p in parts])
                          for f in ('eps', 'lip', 'feasible', 'excluded', 'clear')))
        evaluations += len(cand)
        levels += 1
        idx = np.flatnonzero(cv.feasible)
        if len(idx):
            order = idx[np.lexsort((-cv.eps[idx], cand[idx]))]
            first = np.r_[True, cand[order][1:] != cand[order][:-1]]
            sel = order[first]
            c = cand[sel]
            better = cv.eps[sel] > best[c]
            best[c[better]] = cv.eps[sel][better]
            params[c[better]] = x[sel][better]
        threshold = _kth_largest(best, keep)
        bound = cv.eps + cv.lip
        alive = (~cv.excluded & (bound > np.maximum(best[cand] + EPSILON_CERTIFY, threshold))
                 & (h.max(axis=1) > 0))
        cand, x, h, bound = cand[alive], x[alive], h[alive], bound[alive]
        clear = np.concatenate((cv.clear[alive], cv.clear[alive]))
        gap = float(bound.max() - max(threshold, 0.0)) if len(cand) else 0.0
        # halve each box along its widest side
        axis = np.argmax(h, axis=1)
        rows = np.arange(len(cand))
        lo1, hi1 = x - h, x + h
        lo2, hi2 = lo1.copy(), hi1.copy()
        hi1[rows, axis] = x[rows, axis]
        lo2[rows, axis] = x[rows, axis]
        cand = np.concatenate((cand, cand))
        lo = np.concatenate((lo1, lo2))
        hi = np.concatenate((hi1, hi2))
    return SearchResult(value=best, params=params, certified=certified,
                        gap=max(gap, 0.0) if not certified else 0.0,
                        evaluations=evaluations, levels=levels)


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
