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
Robustness intervals: around a grasp, the longest stretch of one parameter where every rule holds.

:func:`certified_range` tiles each side with cells that are certified to pass every rule (no
gap, however narrow, can hide inside the interval), aimed at the first failing point found by
a many-point search, so that a side costs a few vectorised calls instead of one per cell;
:func:`feasible_range` is the older sampled scan (kept for comparison in the tests).
``docs/grippers.md``, "Intervals".
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ._search import CellValues
from .._arrays import BoolArray, FloatArray, IntArray
from ..anytime import Budget
from ..compiled import chosen, kernels
from ..tolerances import (INTERVAL_CHAIN_RATIO, INTERVAL_CHAIN_SHRINK, INTERVAL_LADDER,
                          INTERVAL_LADDER_STEPS, INTERVAL_MAX_CELLS, INTERVAL_MAX_ROUNDS,
                          INTERVAL_SAMPLES, INTERVAL_TOL)

__all__ = ['certified_range', 'feasible_range']

#: ``rate(ids, centre, half_width)``: the rules over cells of grasps ``ids``.
Rate = Callable[[IntArray, FloatArray, FloatArray], CellValues]
#: ``point_ok(ids, x)``: every rule holds at the single parameter values ``x``.
PointOk = Callable[[IntArray, FloatArray], BoolArray]


def certified_range(rate: Rate, point_ok: PointOk, x0: FloatArray, lo: FloatArray,
                    hi: FloatArray, tol: float = INTERVAL_TOL,
                    max_cells: int = INTERVAL_MAX_CELLS,
                    budget: Budget | None = None) -> FloatArray:
    """
    Find, around each feasible ``x0[b]`` in ``[lo[b], hi[b]]``, the interval where rules hold.

    Parameters
    ----------
    rate : callable
        ``rate(ids, centre, half_width) -> CellValues`` of cells of grasps ``ids``; its
        ``sure`` tells that every rule holds on the whole cell.
    point_ok : callable
        ``point_ok(ids, x) -> bool array``: every rule holds at ``x`` (single grasps).
    x0, lo, hi : (B,) float arrays
        The grasps' parameters (feasible) and the ends of their allowed ranges.
    tol : float
        Each reported end lies within ``tol`` of a failing point, or at ``lo`` / ``hi``.
    max_cells : int
        Most cells certified per grasp and side (time bound).
    budget : Budget or None
        Past its deadline the walk stops where it is (the interval is then too short).

    Returns
    -------
    (B, 2) float array
        ``[lo_b, hi_b]``: every point of it passes every rule (tiled by certified cells).
        An end stops short of the first failure (by more than ``tol``) only at a tangency
        of a rule (its margin stays tiny), past ``max_cells`` or ``INTERVAL_MAX_ROUNDS``
        rounds, or at a gap narrower than the point search samples (the interval is then
        too short, never too long).

    """
    out = np.column_stack((x0, x0)).astype(float)
    for side, end in ((0, lo), (1, hi)):
        out[:, side] = _side(rate, point_ok, np.asarray(x0, dtype=float),
                             np.asarray(end, dtype=float), tol, max_cells, budget)
    return out


def _side(rate: Rate, point_ok: PointOk, x0: FloatArray, end: FloatArray, tol: float,
          max_cells: int, budget: Budget | None) -> FloatArray:
    """Walk every grasp from ``x0`` towards ``end`` in rounds of certified chains of cells."""
    B = len(x0)
    e = x0.copy()
    spent = np.zeros(B, dtype=np.intp)
    width = np.abs(end - e) * INTERVAL_CHAIN_RATIO          # the next chain's first cell
    ratio = np.full(B, INTERVAL_CHAIN_RATIO)
    active = np.abs(end - e) > 0
    known = end.copy()                   # a failing point found so far (else the range's end)
    seen = np.zeros(B, dtype=bool)
    rounds = 0
    while active.any() and rounds < INTERVAL_MAX_ROUNDS and not (
            budget is not None and budget.expired()):
        rounds += 1
        ids = np.flatnonzero(active)
        # the first failure of (e, end] lies in (e, known]: a shorter search
        target, failed = _first_failure(point_ok, ids, e[ids], known[ids], tol, seen[ids])
        go = np.abs(target - e[ids]) > tol
        run, target, failed = ids[go], target[go], failed[go]
        active[ids[~go]] = False
        if len(run):
            whole, stuck = _chain(rate, run, e, target, failed, width, ratio, tol,
                                  max_cells - spent[run], spent)
            active[run[whole & (failed | (target == end[run]))]] = False
            # the next search: up to the known failure, else up to the first cell that would
            # not certify (a gap the samples missed is there: found in one search)
            ahead = np.abs(stuck - e[run]) > tol
            known[run] = np.where(failed, target, np.where(~whole & ahead, stuck, end[run]))
            seen[run] = failed
        active &= spent < max_cells
    return e


def _first_failure(point_ok: PointOk, ids: IntArray, e: FloatArray, end: FloatArray,
                   tol: float, fails: BoolArray) -> tuple[FloatArray, BoolArray]:
    """
    Find the first failing point in ``(e, end]`` to within ``tol``, by many-point search.

    ``fails`` tells where ``end`` is known to fail.  Returns ``(target, failed)``: a failing
    point with every sample before it passing (where ``failed``), else ``end`` (no sample
    failed).  ``INTERVAL_SAMPLES`` points per round: about ``log(|end - e| / tol) /
    log(INTERVAL_SAMPLES)`` rounds.
    """
    S = INTERVAL_SAMPLES
    a, b = e.copy(), end.copy()
    failed = fails.copy()
    known = fails.copy()
    todo = np.ones(len(e), dtype=bool)
    while todo.any():
        t = np.flatnonzero(todo)
        frac = np.arange(1, S + 1) / S
        X = a[t, None] + (b[t] - a[t])[:, None] * frac[None, :]          # (m, S): ends at b
        ok = point_ok(np.repeat(ids[t], S), X.ravel()).reshape(len(t), S)
        ok[known[t], -1] = False                       # b is known to fail
        bad = ~ok
        hit = bad.any(axis=1)
        j = np.argmax(bad, axis=1)
        rows = np.arange(len(t))
        prev = np.where(j > 0, X[rows, np.maximum(j - 1, 0)], a[t])
        b[t] = np.where(hit, X[rows, j], b[t])
        a[t] = np.where(hit, prev, a[t])
        failed[t] |= hit
        known[t] |= hit
        todo[t] = hit & (np.abs(b[t] - a[t]) > tol)
    return np.where(failed, b, end), failed


def _chain(rate: Rate, ids: IntArray, e: FloatArray, target: FloatArray, failed: BoolArray,
           width: FloatArray, ratio: FloatArray, tol: float, budget: IntArray,
           spent: IntArray) -> tuple[BoolArray, FloatArray]:
    """
    Certify one chain of cells per grasp from ``e[ids]`` towards ``target``; advance over it.

    The chain's cells grow from ``width`` by doubling but stay at most ``ratio`` of their
    distance to a failing target (the margins shrink near both ends), down to ``tol`` from
    it; a target that is the range's end is reached by the last cell.  A ladder of shorter
    first cells (``width / INTERVAL_LADDER^j``) is certified in the same call, for when the
    first cell fails.  The longest certified prefix is accepted; ``width`` and ``ratio`` are
    adapted for the next round.  Returns whether the whole chain was certified, and the far
    end of its first uncertified cell.
    """
    sgn = np.sign(target - e[ids])
    count, ell, lim, stop_d = _chain_lengths(np.abs(target - e[ids]), width[ids], ratio[ids],
                                             failed, tol, np.maximum(budget, 1))
    first = np.cumsum(count) - count
    rows = np.repeat(np.arange(len(ids)), count)
    start = e[ids][rows] + sgn[rows] * (stop_d - ell)
    stop = e[ids][rows] + sgn[rows] * stop_d
    last = first + count - 1
    stop[last] = np.where(failed | (stop_d[last] < np.abs(target - e[ids])), stop[last],
                          target)                       # exactly at the range's end
    J = INTERVAL_LADDER_STEPS
    lad = width[ids][:, None] * INTERVAL_LADDER ** -np.arange(1.0, J + 1.0)[None, :]
    lstop = e[ids][:, None] + sgn[:, None] * lad                         # (m, J)
    cells_start = np.concatenate((start, np.repeat(e[ids], J)))
    cells_stop = np.concatenate((stop, lstop.ravel()))
    cv = rate(np.concatenate((ids[rows], np.repeat(ids, J))), 0.5 * (cells_start + cells_stop),
              0.5 * np.abs(cells_stop - cells_start))
    assert cv.sure is not None
    sure, lsure = cv.sure[:len(rows)], cv.sure[len(rows):].reshape(len(ids), J)
    spent[ids] += count + J
    upto = count.copy()                         # cells accepted: up to the first uncertified
    k = np.arange(len(rows)) - first[rows]
    np.minimum.at(upto, rows[~sure], k[~sure])
    whole = upto == count
    moved = upto > 0
    e[ids[moved]] = stop[(first + upto - 1)[moved]]
    # the next round starts at a quarter of the failing cell, steeper if it was capped
    bad = first + np.minimum(upto, count - 1)
    stuck = stop[bad]
    width[ids] = np.where(moved, ell[bad] / INTERVAL_LADDER, width[ids])
    ratio[ids] = np.where(~whole & lim[bad], ratio[ids] / INTERVAL_CHAIN_SHRINK, ratio[ids])
    # no cell accepted: the ladder's longest certified first cell, or shorter ones next
    stay = np.flatnonzero(~moved)
    rung = np.argmax(lsure[stay], axis=1)
    got = lsure[stay, rung]
    e[ids[stay[got]]] = lstop[stay[got], rung[got]]
    width[ids[stay]] = np.where(got, 2 * lad[stay, rung], lad[stay, -1] / INTERVAL_LADDER)
    out: BoolArray = whole
    return out, stuck


def _chain_lengths(d: FloatArray, width: FloatArray, ratio: FloatArray, failed: BoolArray,
                   tol: float, budget: IntArray, compiled: bool | None = None
                   ) -> tuple[IntArray, FloatArray, BoolArray, FloatArray]:
    """
    Return each grasp's cell lengths, which were capped by ``ratio``, and their running sums.

    Lengths double from ``width`` but each is at most ``ratio`` of the distance left, down to
    ``tol`` from the target; when the target is the range's end, a last cell reaches it (a
    rule may vanish there: the cells before it still approach it geometrically).  Returns
    ``(count, lengths, capped, ends)``: the cells of all grasps in a row, grasp by grasp
    (``count`` each, at least one), ``ends`` their distances from the start.  All grasps
    step together: one round of array operations per cell of the longest chain; in C++ when
    the extension is built (``compiled=None``), grasp by grasp, the same values.
    """
    native = chosen(compiled, kernels, 'interval chains')
    if native is not None:
        got = native.chain_lengths(d, width, ratio, failed, tol, budget)
        return got[0].astype(np.intp), got[1], got[2], got[3]
    B = len(d)
    rest, w = np.array(d, dtype=float), np.array(width, dtype=float)
    n = np.zeros(B, dtype=np.intp)
    steps, caps, live = [], [], []
    while True:
        act = (n < budget - 1) & (rest > tol)
        if not act.any():
            break
        cap = ratio * rest
        step = np.minimum(w, cap)
        steps.append(step)
        caps.append(cap < w)
        live.append(act)
        rest = np.where(act, rest - step, rest)
        w = np.where(act, 2 * step, w)
        n += act
    # the range's end: a last cell reaches it; no cell at all: one of the first width
    end = ~failed & (rest > 0)
    none = (n == 0) & ~end
    steps += [rest, np.minimum(width, d)]
    caps += [np.zeros(B, dtype=bool)] * 2
    live += [end, none]
    L = np.array(live).T                                                   # (B, rounds)
    S = np.array(steps).T
    ends = np.cumsum(np.where(L, S, 0.0), axis=1)
    count: IntArray = L.sum(axis=1).astype(np.intp)
    return count, S[L], np.array(caps).T[L], ends[L]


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
