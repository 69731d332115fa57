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
Exact output-sensitive paths in front of the walk (docs/sweep.md, "Shortcuts").

Circular parts (paper VI.B), the equilateral level (triples at 120 degrees, searched by
direction classes), and a best-first listing of triples by their normals that gives up
within its budget.  Each returns the sweep's answer, or None when the walk must decide.
"""

from __future__ import annotations

from math import cos, inf, pi, ulp
from typing import Any

import numpy as np

from .ties import most_robust_near
from .triples import AngleIndex, BestTriples
from ..geometry.metrics import alpha_max_of_angles, RHO_TIE
from ..geometry.slabs import Slabs
from ..tolerances import THRESHOLD_SLACK, TIE_BAND

__all__ = ['EQUILATERAL_DONE', 'circular_optimum', 'equilateral_optimum', 'listed_optimum']

Found = tuple[float, np.ndarray, np.ndarray]

#: The least ``alpha_max`` of any triple (three normals spaced 120 degrees apart).
MIN_ALPHA = 2 * pi / 3
#: Below every candidate ``alpha_max`` (the grid's rounding included).
LOW_ALPHA = MIN_ALPHA - THRESHOLD_SLACK
#: Rounds of the listing with at least this many triples are listed in levels of sites
#: (:func:`_add_round`).  A search step: results do not depend on it.
LEVEL_MIN = 1 << 16
#: The same for a round that is one level of ``alpha_max`` (ties by the thousand: the widest
#: sites usually hold a triple that beats the rest).
TIE_LEVEL_MIN = 1 << 12
#: Bisection for a round's ``rho_con`` ceiling: at most this many steps, and it stops once the
#: bracket is this narrow (radians; the bisection then adds at most RHO_TIE / 16 to the
#: ceiling's slack, besides the listing's ANGLE_EPS).  A search step.
CEILING_STEPS = 50
CEILING_WIDTH = RHO_TIE / 8
#: Bisection steps for a round's bound, at most (it stops within a factor 2 of the round's
#: aim, or when the bracket cannot be split): enough to resolve near-ties down to the angle
#: grid (a part perturbed by 1e-7 of an edge crowds 10^6 triples into 3e-7 rad; 20 steps
#: resolved only 1e-6 rad, and the whole crowd became one round).  A search step.
ROUND_STEPS = 64


def circular_optimum(slabs: Slabs, st: dict[str, Any]) -> Found | None:
    """
    Paper VI.B: if all open slabs share a point, every site is active there.

    Then ``rho_star`` is that of the best triple of all normals (O(n) after the sort,
    :func:`~grasp3_core.three_finger.circular.best_triple_on_circle`), and the reference's
    choice among its ties comes from :func:`~.ties.most_robust_near`.  None when the slabs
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
    return most_robust_near(slabs, alpha, st)


#: Within this ``alpha_max`` no triple is feasible when :func:`equilateral_optimum` finds
#: none (its band reaches higher): the listing need not list those triples again.
EQUILATERAL_DONE = MIN_ALPHA + TIE_BAND


def equilateral_optimum(slabs: Slabs, index: AngleIndex, st: dict[str, Any]) -> Found | None:
    """
    Find the optimum if a feasible triple has its normals 120 degrees apart (none is better).

    Parts whose edges take few directions tie there by the million (a split triangle of
    n = 3000: 10^9 triples), which the class search of :func:`~.ties.most_robust_near` decides
    at the cost of its class triples.  None when no feasible triple lies at that level
    (then none lies within EQUILATERAL_DONE).
    """
    if index.count_within(EQUILATERAL_DONE) == 0:
        return None
    found = most_robust_near(slabs, MIN_ALPHA, st)
    return found if len(found[1]) else None


def listed_optimum(slabs: Slabs, index: AngleIndex, st: dict[str, Any], budget: int,
                   prune: bool = True, total: int | None = None,
                   after: float | None = None) -> Found | None:
    """
    Best-first listing of triples by their normals; None if it cannot decide within budget.

    Rounds of growing bounds G_1 < G_2 < ...: round k tests the triples with ``alpha_max``
    in (G_{k-1}, G_k] (aimed at FIRST_ROUND_PER_SITE * n triples first, twice as many each
    round after; counted first, in O(n log n), so a round that would pass ``budget`` listed
    triples is not started; no triple is tested twice).  It ends when a feasible triple is
    found whose ``rho_con`` beats every untested triple by more than the tie tolerance, or
    when all force-closure triples were tested (no grasp).  With ``prune``, the tie-break
    is a branch and bound on the radius (:class:`~.triples.BestTriples`, :func:`_add_round`);
    if that cannot prove its choice, the rounds are listed again without it.  ``total``:
    ``index.count_within(pi - closure_eps)``, if the caller has it.  ``after``: a bound
    within which no triple is feasible (known to the caller), not listed again.
    """
    from .cost_model import FIRST_ROUND_PER_SITE
    n = len(slabs.lo)
    top = pi - slabs.closure_eps
    best = BestTriples(prune)
    prev: float | None = after  # the previous round's bound
    done = index.count_within(after) if after is not None else 0    # triples within it
    batch = FIRST_ROUND_PER_SITE * n
    if total is None:
        total = index.count_within(top)
    while True:
        left = budget - best.examined
        want = done + min(batch, left)
        count = total
        level, floor = False, prev
        bound: float | None
        if total <= want:
            bound = top
        else:
            lo, hi = (prev if prev is not None else MIN_ALPHA), top
            count = index.count_within(lo) if prev is None else done
            if count > want:
                # only in the first round: the ties at 2 pi / 3 alone pass the aim; they are a
                # round (listed in levels when large, within the budget)
                bound, level = (lo, True) if prev is None else (None, False)
            else:
                for _ in range(ROUND_STEPS):
                    mid = 0.5 * (lo + hi)
                    if mid <= lo or mid >= hi:
                        break
                    within = index.count_within(mid)
                    if within <= want:
                        lo, count = mid, within
                        if 2 * (within - done) >= want - done:
                            break       # within a factor 2 of the aim: a round's size
                    else:
                        hi = mid
                bound = lo
                if count == done:
                    # the next level of alpha_max alone passes the aim: it is the round
                    # (a round of no new triples would only repeat the search)
                    bound, count, level, floor = hi, index.count_within(hi), True, lo
        if bound is not None and (prev is None or bound > prev):
            fits = count == done or _add_round(slabs, index, best, bound, prev, done, count,
                                               budget, level, floor)
            if not fits:
                return None     # the round would pass the budget: walk instead
            st['shortcut_triples'] = best.examined
            st['shortcut_tested'] = best.tested
            done = count
            prev = bound
            if bound >= top or (len(best.T)
                                and best.best_rho - RHO_TIE > cos(bound / 2) + 4 * RHO_TIE):
                if not best.exact:
                    return listed_optimum(slabs, index, st, budget, prune=False, total=total,
                                          after=after)
                return best.result()
        elif batch >= left:
            return None     # no round fits in what is left of the budget: walk instead
        batch *= 2


def _add_round(slabs: Slabs, index: AngleIndex, best: BestTriples, bound: float,
               prev: float | None, count_prev: int, count_bound: int, budget: int,
               level: bool = False, floor: float | None = None) -> bool:
    """
    Hand one round's triples (``alpha_max`` in (prev, bound]) to ``best``, widest sites first.

    A large round is listed in levels of sites by decreasing half-width (the n/8 widest,
    n/4, n/2, all; each level lists only triples it adds).  A triple's radius is at most its
    smallest half-width, so once a kept triple of radius r is surely tied with every triple
    of the round (its ``rho_con`` within RHO_TIE of the round's ceiling, :func:`_round_ceiling`),
    the triples with a site narrower than r cannot be the choice and are not listed (recorded
    with :meth:`~.triples.BestTriples.skip_all`).  ``count_prev`` and ``count_bound`` are the
    counts within ``prev`` and ``bound``; ``level``: the round is one level of ``alpha_max``
    (levels of sites from TIE_LEVEL_MIN triples instead of LEVEL_MIN); ``floor``: a bound of
    at least ``prev`` whose count is still ``count_prev``, where the ceiling's bisection may
    start.  Returns False, listing nothing more, when the next listing would take
    ``best.examined`` past ``budget``.
    """
    listed = 0      # triples of the round listed so far (those within the seen sites)

    def listing(sites: np.ndarray, seen: np.ndarray | None) -> bool:
        nonlocal listed
        if len(sites) == n:
            sub, count, local = index, count_bound - count_prev, slabs
        else:
            sub = AngleIndex(slabs.angles[sites])
            local = slabs.subset(sites)
            below = sub.count_within(prev) if prev is not None else 0
            count = sub.count_within(bound) - below
        if best.examined + count - listed > budget:
            return False
        for T, alpha in sub.triples_and_alpha_within(bound, exclude=prev, slabs=local):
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
    if not best.prune or count_bound - count_prev < (TIE_LEVEL_MIN if level else LEVEL_MIN):
        return listing(np.arange(n), None)
    ceiling = _round_ceiling(index, floor if floor is not None else prev, count_prev, bound)
    half = slabs.half_width
    width = np.where(half > 0, half, np.inf)
    ranked = np.sort(width)[::-1]
    seen = np.zeros(n, dtype=bool)
    size = max(3, n // 8)
    while True:
        narrowest = float(ranked[size - 1]) if size < n else -inf
        sites = np.flatnonzero(width >= narrowest)
        if not listing(sites, seen if seen.any() else None):
            return False
        seen[sites] = True
        if narrowest == -inf:
            return True
        radius = best.sure_radius(ceiling)
        if radius > 0:
            if radius < narrowest and not listing(np.flatnonzero(width >= radius), seen):
                return False
            best.skip_all(ceiling, radius)
            return True
        size *= 2


def _round_ceiling(index: AngleIndex, prev: float | None, count_prev: int,
                   bound: float) -> float:
    """
    Upper bound on the ``rho_con`` of the triples new in a round (``alpha_max`` in (prev, bound]).

    Bisects for the largest bound g whose count is still ``count_prev``: every new triple
    then has a gap above ``g + ANGLE_EPS`` in the listing's arithmetic, so its computed
    ``alpha_max`` exceeds g (the two differ by a few ulps).  The first round starts below
    2 pi / 3, under which no triple lies.
    """
    lo = prev if prev is not None else LOW_ALPHA
    if index.count_within(lo) != count_prev:
        return 1.0
    hi = bound
    for _ in range(CEILING_STEPS):
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi or hi - lo <= CEILING_WIDTH:
            break
        if index.count_within(mid) == count_prev:
            lo = mid
        else:
            hi = mid
    ceiling = cos(lo / 2)
    return ceiling + 8 * ulp(ceiling)
