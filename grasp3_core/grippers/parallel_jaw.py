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
The optimal parallel-jaw grasp (paper VI.E): two fingertips closing along one line.

A grasp is a contact ``p1`` on edge i and ``p2`` on edge j (i < j; jaw 1 at ``p1``) with
positions ``s1``, ``s2`` along the edges.  It is feasible when both contacts are at least the
finger radius from their edge's ends, the closing line ``p1 p2`` lies strictly inside both
friction cones (Nguyen 1988), the opening ``|p1 p2|`` is within its range, the open chord
runs inside the part and each fingertip disk, swept from its open position to its contact,
meets no other edge.  Epsilon is maximised over every feasible ``(s1, s2)`` of every
candidate pair by the certified branch and bound of :mod:`._search`; model, proof and costs:
``docs/grippers.md``.
"""

from __future__ import annotations

import math

import numpy as np

from ._part import chord_directions_meet, Part, wrenches_many
from ._search import branch_and_bound, CellValues, feasible_range, SearchResult
from .._arrays import BoolArray, FloatArray, IntArray
from ..geometry.wrenches import hull_quality_many
from ..tolerances import INTERVAL_BISECTIONS, INTERVAL_STEPS

__all__ = ['candidate_pairs', 'contact_intervals', 'parallel_rules', 'search_parallel']

_HALF_PI = 0.5 * math.pi


def candidate_pairs(part: Part, plain: bool = False) -> tuple[IntArray, IntArray]:
    """
    Edge pairs (i < j) that can hold a closing line inside both friction cones.

    Necessary and sufficient for the directions alone: the angle between ``n_i`` and
    ``-n_j`` is below ``2 atan(mu)``; both edges must also be longer than two finger radii.
    O(n log n + K) for K pairs: a window over the edges sorted by normal angle.  Unless
    ``plain``, pairs are also dropped when no chord between their edges' allowed parts points
    into both cones (:func:`~._part.chord_directions_meet`; necessary for rule 2).
    """
    n = len(part.N)
    ang = np.arctan2(part.N[:, 1], part.N[:, 0])
    usable = part.ell >= 2 * part.R
    order = np.argsort(ang)
    sa = ang[order]
    opp = np.arctan2(-part.N[:, 1], -part.N[:, 0])
    E1: list[IntArray] = []
    E2: list[IntArray] = []
    ext = np.concatenate((sa - 2 * math.pi, sa, sa + 2 * math.pi))
    eidx = np.concatenate((order, order, order))
    w = 2 * part.a
    for i in range(n):
        a0, a1 = np.searchsorted(ext, [opp[i] - w, opp[i] + w])
        js = np.unique(eidx[a0:a1])
        js = js[js > i]
        E1.append(np.full(len(js), i))
        E2.append(js)
    pi = np.concatenate(E1) if E1 else np.zeros(0, dtype=np.intp)
    pj = np.concatenate(E2) if E2 else np.zeros(0, dtype=np.intp)
    # strict angle test and usable edges
    c = np.einsum('ij,ij->i', part.N[pi], -part.N[pj])
    ok = (np.arccos(np.clip(c, -1.0, 1.0)) < w) & usable[pi] & usable[pj]
    pi, pj = pi[ok].astype(np.intp), pj[ok].astype(np.intp)
    if plain:
        return pi, pj
    # some chord p1 -> p2 must point into both cones: the arc of d within a of n_i and -n_j
    ci = ang[pi]
    delta = np.arctan2(np.sin(opp[pj] - ci), np.cos(opp[pj] - ci))
    ok = chord_directions_meet(part, pi, pj, ci + 0.5 * delta, part.a - 0.5 * np.abs(delta))
    return pi[ok], pj[ok]


def parallel_rules(part: Part, E1: IntArray, E2: IntArray, S: FloatArray, H: FloatArray,
                   clear: BoolArray | None = None) -> tuple[dict[str, FloatArray], CellValues]:
    """
    Rate parallel grasps: margins of every rule and the branch-and-bound verdict.

    ``S`` (B, 2) are edge positions (local units from each edge's start vertex), ``H`` (B, 2)
    the half-widths of the boxes around them (0 for single grasps).  Margins are > 0 (cones,
    chord) or >= 0 (the rest) when a rule holds; each comes with a Lipschitz bound over the
    box (``docs/grippers.md``, "Bounds").  ``clear`` marks boxes already certified clear
    (chord and sweeps hold on all of them): those rules are not evaluated again there.
    """
    p1 = part.A[E1] + S[:, :1] * part.T[E1]
    p2 = part.A[E2] + S[:, 1:] * part.T[E2]
    n1, n2 = part.N[E1], part.N[E2]
    v = p2 - p1
    op = np.hypot(v[:, 0], v[:, 1])
    d = v / np.where(op > 0, op, 1.0)[:, None]
    cross1 = np.abs(n1[:, 0] * d[:, 1] - n1[:, 1] * d[:, 0])
    cross2 = np.abs(n2[:, 0] * d[:, 1] - n2[:, 1] * d[:, 0])
    m1 = part.a - np.arctan2(cross1, np.einsum('ij,ij->i', n1, d))
    m2 = part.a - np.arctan2(cross2, -np.einsum('ij,ij->i', n2, d))
    m1 = np.where(op > 0, m1, -np.pi)
    m2 = np.where(op > 0, m2, -np.pi)
    dv = H[:, 0] + H[:, 1]
    hmax = H.max(axis=1)
    opmin = op - dv
    lip_ang = np.where(opmin > 0, _HALF_PI * dv / np.where(opmin > 0, opmin, 1.0), np.inf)
    margins = {'cone1': m1, 'cone2': m2, 'open_hi': part.open_hi - op,
               'open_lo': op - part.open_lo}
    feasible = (m1 > 0) & (m2 > 0) & (margins['open_hi'] >= 0) & (margins['open_lo'] >= 0)
    excluded = ((m1 + lip_ang <= 0) | (m2 + lip_ang <= 0) | (margins['open_hi'] + dv < 0)
                | (margins['open_lo'] + dv < 0))
    done = np.ones(len(E1), dtype=bool) if part.convex else (
        np.zeros(len(E1), dtype=bool) if clear is None else clear.copy())
    todo = np.flatnonzero(~done)
    if len(todo):
        t = todo
        chord = part.clearance(p1[t], p2[t], E1[t], E2[t])
        travel = 0.5 * np.maximum(part.open_hi - op[t], 0.0)[:, None]
        c1 = p1[t] - part.R * n1[t]
        c2 = p2[t] - part.R * n2[t]
        sw1 = part.clearance(c1, c1 - travel * d[t], E1[t]) - part.R
        sw2 = part.clearance(c2, c2 + travel * d[t], E2[t]) - part.R
        for key, val in (('chord', chord), ('sweep1', sw1), ('sweep2', sw2)):
            full = np.full(len(E1), np.inf)
            full[t] = val
            margins[key] = full
        lip1 = H[t, 0] + 0.5 * dv[t] + 0.5 * part.open_hi * lip_ang[t]
        lip2 = H[t, 1] + 0.5 * dv[t] + 0.5 * part.open_hi * lip_ang[t]
        strict = part.R == 0
        ok = (chord > 0) & _holds(sw1, strict) & _holds(sw2, strict)
        feasible[t] &= ok
        excluded[t] |= (chord + hmax[t] <= 0) | ~_holds(sw1 + lip1, strict) & (sw1 + lip1 <= 0)
        excluded[t] |= ~_holds(sw2 + lip2, strict) & (sw2 + lip2 <= 0)
        done[t] = (chord - hmax[t] > 0) & _holds(sw1 - lip1, strict) & _holds(sw2 - lip2, strict)
    W = wrenches_many(part, np.stack((p1, p2), axis=1), np.stack((n1, n2), axis=1))
    eps = hull_quality_many(W)
    return margins, CellValues(eps=eps, lip=math.cos(part.a) * hmax / part.L, feasible=feasible,
                               excluded=excluded, clear=done)


def _holds(margin: FloatArray, strict: bool) -> BoolArray:
    """Tell where a clearance margin holds: > 0 for point tips (no touching), >= 0 for disks."""
    out: BoolArray = margin > 0 if strict else margin >= 0
    return out


def search_parallel(part: Part, keep: int) -> tuple[IntArray, IntArray, SearchResult]:
    """Run the certified search over every candidate pair; see :mod:`._search`."""
    pi, pj = candidate_pairs(part)
    K = len(pi)
    lo = np.full((K, 2), part.inset)
    hi = np.column_stack((part.ell[pi] - part.inset, part.ell[pj] - part.inset))

    def evaluate(c: IntArray, x: FloatArray, h: FloatArray, clear: BoolArray) -> CellValues:
        return parallel_rules(part, pi[c], pj[c], x, h, clear)[1]

    res = branch_and_bound(np.arange(K), lo, hi, K, evaluate, keep=keep,
                           cost=1 if part.convex else len(part.P))
    return pi, pj, res


def contact_intervals(part: Part, E1: IntArray, E2: IntArray, S: FloatArray) -> FloatArray:
    """
    Find each contact's robustness interval: edge positions where every rule still holds.

    With the other contact fixed; (B, 2, 2) ``[[lo1, hi1], [lo2, hi2]]``, local units.
    """
    out = np.zeros((len(E1), 2, 2))
    for k in (0, 1):
        def ok(ids: IntArray, x: FloatArray, k: int = k) -> BoolArray:
            X = S[ids].copy()
            X[:, k] = x
            return parallel_rules(part, E1[ids], E2[ids], X, np.zeros_like(X))[1].feasible

        E = E1 if k == 0 else E2
        out[:, k] = feasible_range(ok, S[:, k], np.full(len(E1), part.inset),
                                   part.ell[E] - part.inset, INTERVAL_STEPS, INTERVAL_BISECTIONS)
    return out
