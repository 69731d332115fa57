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

from ._bounds import epsilon_bound, force_bound, tetrahedron_peak
from ._index import EdgeGrid, near_clearance, region_clear, skip_rows
from ._intervals import certified_range
from ._part import (angle_window, chord_directions_meet, force_hulls, Part, sorted_angles,
                    torque_slopes, wrenches_many)
from ._search import branch_and_bound, CellValues, SearchResult
from .._arrays import BoolArray, FloatArray, IntArray
from ..anytime import Budget
from ..compiled import chosen, kernels
from ..geometry.segments import segment_separation
from ..geometry.sums import dot
from ..geometry.wrenches import hull_quality_many
from ..tolerances import (CHAIN_SHRINK, CHAIN_SHRINK_STEPS, CLEARANCE_CAP_CELLS, DIRECT_EDGES,
                          HULL_TOL, INDEX_PAD, POINT_TIP_CLEAR, TINY)

__all__ = ['candidate_pairs', 'contact_intervals', 'contacts', 'parallel_bound', 'parallel_cheap',
           'parallel_clearance', 'parallel_peak', 'parallel_rules', 'search_parallel']

_HALF_PI = 0.5 * math.pi

#: Pieces of the chord and of the approach paths (from the contact outward), tested in turn
#: on parts of more than ``DIRECT_EDGES`` edges: a box blocked near its contacts (most, on
#: spiky parts) is excluded before the rest is looked at (random stars of 1000 vertices: about
#: 3x fewer segment-edge tests).  Each end of a piece is ``(base, k)``: the fraction
#: ``base + k a`` of the segment, where ``a`` is ``CHORD_END_SHARE`` of the chord or
#: ``CHORD_END_CELLS`` grid cells, whichever is shorter (long chords across dense teeth are
#: blocked within a cell of a contact: a 1000-vertex sawtooth 5.2 -> 2.9 million tests).  A
#: cost heuristic: the margin is the minimum over the pieces, whatever they are.
CLEARANCE_STAGES = ((((0.0, 0), (0.0, 1)), ((1.0, -1), (1.0, 0)), ((0.0, 1), (1.0, -1))),
                    (((0.0, 0), (0.1, 0)), ((0.1, 0), (0.35, 0)), ((0.35, 0), (1.0, 0))))
CHORD_END_CELLS = 1.0
CHORD_END_SHARE = 0.15


def candidate_pairs(part: Part, plain: bool = False) -> tuple[IntArray, IntArray]:
    """
    Edge pairs (i < j) that can hold a closing line inside both friction cones.

    Necessary and sufficient for the directions alone: the angle between ``n_i`` and
    ``-n_j`` is below ``2 atan(mu)``; both edges must also be longer than two finger radii.
    O(n log n + K) for K pairs: a window over the edges sorted by normal angle.  Unless
    ``plain``, pairs are also dropped when no chord between their edges' allowed parts points
    into both cones (:func:`~._part.chord_directions_meet`; necessary for rule 2).
    """
    ang = np.arctan2(part.N[:, 1], part.N[:, 0])
    usable = part.ell >= 2 * part.R
    w = 2 * part.a
    # the rotating sweep: partners j with angle(n_j) within w of angle(-n_i), by bisection on
    # the sorted angles (a window per edge, all at once)
    ext, eidx = sorted_angles(ang)
    pi, pj = angle_window(ang, ext, eidx, np.arange(len(ang)), math.pi, w)
    keep = pj > pi
    pi, pj = pi[keep], pj[keep]
    # strict angle test and usable edges
    c = np.einsum('ij,ij->i', part.N[pi], -part.N[pj])
    ok = (np.arccos(np.clip(c, -1.0, 1.0)) < w) & usable[pi] & usable[pj]
    pi, pj = pi[ok].astype(np.intp), pj[ok].astype(np.intp)
    if plain:
        return pi, pj
    # some chord p1 -> p2 must point into both cones: the arc of d within a of n_i and -n_j
    opp = np.arctan2(-part.N[:, 1], -part.N[:, 0])
    ci = ang[pi]
    delta = np.arctan2(np.sin(opp[pj] - ci), np.cos(opp[pj] - ci))
    ok = chord_directions_meet(part, pi, pj, ci + 0.5 * delta, part.a - 0.5 * np.abs(delta))
    return pi[ok], pj[ok]


class _Geometry:
    """Contacts, closing direction, opening and the boxes' Lipschitz factors of a batch."""

    def __init__(self, part: Part, E1: IntArray, E2: IntArray, S: FloatArray,
                 H: FloatArray) -> None:
        self.p1 = part.A[E1] + S[:, :1] * part.T[E1]
        self.p2 = part.A[E2] + S[:, 1:] * part.T[E2]
        self.n1, self.n2 = part.N[E1], part.N[E2]
        v = self.p2 - self.p1
        self.op = np.hypot(v[:, 0], v[:, 1])
        self.d = v / np.where(self.op > 0, self.op, 1.0)[:, None]
        self.dv = H[:, 0] + H[:, 1]
        self.hmax = H.max(axis=1)
        self.lip_ang = _angle_lipschitz(self.op, self.dv)


def parallel_cheap(part: Part, E1: IntArray, E2: IntArray, S: FloatArray, H: FloatArray,
                   epsilon: bool = True, compiled: bool | None = None
                   ) -> tuple[dict[str, FloatArray], CellValues]:
    """
    Rate parallel grasps by every rule but clearance: cones, opening, and epsilon.

    ``S`` (B, 2) are edge positions (local units from each edge's start vertex), ``H`` (B, 2)
    the half-widths of the boxes around them (0 for single grasps).  Margins are > 0 (cones)
    or >= 0 (opening) when a rule holds; each comes with a Lipschitz bound over the box
    (``docs/grippers.md``, "Bounds").  Without ``epsilon`` only the rules are rated
    (``eps`` is zero).  The contacts, chord and epsilon are computed in C++ when the
    extension is built (``compiled`` as in :func:`parallel_bound`): the same values.
    """
    native = chosen(compiled, kernels, 'parallel-jaw kernel')
    if native is not None:
        op, cross1, dot1, cross2, dot2, eps = native.parallel_grasps(
            *_part_args(part), E1, E2, S, epsilon, HULL_TOL, TINY)
        dv, hmax = H[:, 0] + H[:, 1], H.max(axis=1)
        lip_ang = _angle_lipschitz(op, dv)
    else:
        g = _Geometry(part, E1, E2, S, H)
        d, n1, n2, op, dv, hmax, lip_ang = g.d, g.n1, g.n2, g.op, g.dv, g.hmax, g.lip_ang
        cross1 = np.abs(n1[:, 0] * d[:, 1] - n1[:, 1] * d[:, 0])
        cross2 = np.abs(n2[:, 0] * d[:, 1] - n2[:, 1] * d[:, 0])
        dot1, dot2 = dot(n1, d), -dot(n2, d)
        eps = np.zeros(len(E1))
        if epsilon:
            eps = hull_quality_many(wrenches_many(part, np.stack((g.p1, g.p2), axis=1),
                                                  np.stack((n1, n2), axis=1)), compiled=False)
    m1 = np.where(op > 0, part.a - np.arctan2(cross1, dot1), -np.pi)
    m2 = np.where(op > 0, part.a - np.arctan2(cross2, dot2), -np.pi)
    margins = {'cone1': m1, 'cone2': m2, 'open_hi': part.open_hi - op,
               'open_lo': op - part.open_lo}
    feasible = (m1 > 0) & (m2 > 0) & (margins['open_hi'] >= 0) & (margins['open_lo'] >= 0)
    excluded = ((m1 + lip_ang <= 0) | (m2 + lip_ang <= 0) | (margins['open_hi'] + dv < 0)
                | (margins['open_lo'] + dv < 0))
    sure = ((m1 - lip_ang > 0) & (m2 - lip_ang > 0) & (margins['open_hi'] - dv >= 0)
            & (margins['open_lo'] - dv >= 0))
    return margins, CellValues(eps=eps, lip=math.cos(part.a) * hmax / part.L,
                               feasible=feasible, excluded=excluded,
                               clear=np.ones(len(E1), dtype=bool), sure=sure)


def _angle_lipschitz(op: FloatArray, dv: FloatArray) -> FloatArray:
    """Return how far the chord's direction may turn over a box (radians; inf if it may flip)."""
    opmin = op - dv
    out: FloatArray = np.where(opmin > 0, _HALF_PI * dv / np.where(opmin > 0, opmin, 1.0),
                               np.inf)
    return out


def _part_args(part: Part) -> tuple[FloatArray, FloatArray, FloatArray, float, float, float,
                                    float, float]:
    """Return the part's edges and frame as the C++ kernels take them."""
    return (part.A, part.T, part.N, float(part.g[0]), float(part.g[1]), part.L,
            math.cos(part.a), math.sin(part.a))


def contacts(part: Part, E1: IntArray, E2: IntArray, S: FloatArray
             ) -> tuple[FloatArray, FloatArray]:
    """Return the contacts ``(B, 2, 2)`` at edge positions ``S`` of pairs ``(E1, E2)``, normals."""
    p = np.stack((part.A[E1] + S[:, :1] * part.T[E1], part.A[E2] + S[:, 1:] * part.T[E2]),
                 axis=1)
    return p, np.stack((part.N[E1], part.N[E2]), axis=1)


def parallel_bound(part: Part, E1: IntArray, E2: IntArray, S: FloatArray,
                   H: FloatArray, compiled: bool | None = None) -> FloatArray:
    """
    Bound epsilon from above over boxes of parallel grasps, tightly (second order).

    Each contact moves along its edge with its own position, so only its two cone-edge
    torques move (:func:`~._bounds.epsilon_bound`, "Bounds of epsilon" in
    ``docs/grippers.md``); also at most the forces' bound :func:`~._bounds.force_bound`.
    In C++ when the extension is built (``compiled=None``; True requires it, False is the
    numpy reference): the same values.
    """
    native = chosen(compiled, kernels, 'parallel-jaw kernel')
    if native is not None:
        bound: FloatArray = native.parallel_bound(*_part_args(part), E1, E2, S, H, HULL_TOL,
                                                  TINY)
        return bound
    W, A, N = _box_wrenches(part, E1, E2, S)
    out: FloatArray = np.minimum(epsilon_bound(W, A, H, compiled=False),
                                 force_bound(force_hulls(part, N), compiled=False))
    return out


def _box_wrenches(part: Part, E1: IntArray, E2: IntArray, S: FloatArray
                  ) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Return the centres' cone-edge wrenches, their torque slopes along ``(s1, s2)``, normals."""
    p, N = contacts(part, E1, E2, S)
    dp = np.zeros((len(E1), 2, 2, 2))
    dp[:, 0, 0], dp[:, 1, 1] = part.T[E1], part.T[E2]
    return wrenches_many(part, p, N), torque_slopes(part, N, dp), N


def parallel_clearance(part: Part, E1: IntArray, E2: IntArray, S: FloatArray,
                       H: FloatArray, compiled: bool | None = None
                       ) -> tuple[dict[str, FloatArray], CellValues]:
    """
    Rate the clearance rules of parallel grasps on a non-convex part (chord and sweeps).

    Margins from the edge grid, capped (``docs/grippers.md``, "Edge index"); a box is
    excluded by a Lipschitz bound or by a *witness edge* that every chord (sweep) of the box
    crosses (sign tests at the box's corners, "Witnesses"); clear when every margin minus
    its Lipschitz bound holds.  ``eps`` and ``lip`` are not computed here (zeros).  Each
    stage of a rule (its query and exclusions) runs in C++ when the extension is built
    (``compiled=None``; True requires it, False is the numpy reference): the same values.
    """
    B = len(E1)
    g = _Geometry(part, E1, E2, S, H)
    grid = part.grid if part.grid is not None else EdgeGrid(part.P)
    reach = CLEARANCE_CAP_CELLS * grid.cell
    travel = 0.5 * np.maximum(part.open_hi - g.op, 0.0)
    c1 = g.p1 - part.R * g.n1
    c2 = g.p2 - part.R * g.n2
    f1 = c1 - travel[:, None] * g.d
    f2 = c2 + travel[:, None] * g.d
    lip_chord = g.hmax
    lip1 = H[:, 0] + 0.5 * g.dv + 0.5 * part.open_hi * g.lip_ang
    lip2 = H[:, 1] + 0.5 * g.dv + 0.5 * part.open_hi * g.lip_ang

    def cap(lip: FloatArray) -> FloatArray:
        out: FloatArray = np.clip(lip, INDEX_PAD * grid.cell, reach)
        return out

    strict = part.R == 0
    corners = _Corners(part, E1, E2, S, H)
    native = chosen(compiled, grid.compiled, 'clearance kernel')
    z = np.zeros(B)
    factors = np.array([CHAIN_SHRINK ** -k for k in range(CHAIN_SHRINK_STEPS + 1)])
    excluded = np.zeros(B, dtype=bool)
    work = 0
    rules = ((g.p1, g.p2, lip_chord, 0.0, [E1, E2], True),
             (c1, f1, lip1, part.R, [E1], strict), (c2, f2, lip2, part.R, [E2], strict))
    # each sweep's first part against its witness edge: its start moves with its contact
    # (H_k), its direction turns by at most lip_ang, its travel shrinks by at most dv / 2
    firsts = (None, (c1, f1, H[:, 0], g.lip_ang, 0.5 * g.dv),
              (c2, f2, H[:, 1], g.lip_ang, 0.5 * g.dv))
    found = []
    for kind, (A0, A1, lip, R, skip, st) in enumerate(rules):
        # the chord first, then each sweep, only where no rule has excluded the box yet; each
        # in stages, from the contacts (most are blocked near them)
        m = np.full(B, np.inf)
        stages = (CLEARANCE_STAGES[min(kind, 1)] if part.n > DIRECT_EDGES
                  else (((0.0, 0), (1.0, 0)),))
        base = corners.anchors(kind) if native is not None else None
        for t0, t1 in stages:
            t = np.flatnonzero(~excluded)
            if not len(t):
                break
            D = A1[t] - A0[t]
            f0, f1 = _piece(t0, D, grid.cell), _piece(t1, D, grid.cell)   # (B, 1) columns
            S0, S1, c = A0[t] + f0 * D, A0[t] + f1 * D, R + cap(lip[t])
            if native is not None:
                first = firsts[kind] or (A0, A1, z, z, z)
                _, m[t], excluded[t], w = native.clearance_stage(
                    S0, S1, c, skip_rows([sk[t] for sk in skip], len(t)), t, m[t], lip[t],
                    float(R), st, strict, kind, corners.v, base, corners.q1, corners.q2,
                    corners.opmax, E1, E2, float(part.open_hi), POINT_TIP_CLEAR, factors,
                    part.n <= DIRECT_EDGES, *first)
                work += int(w)
                continue
            hits: list[tuple[IntArray, IntArray]] = []
            sep, wit, w = near_clearance(grid, S0, S1, c, [sk[t] for sk in skip], hits, False)
            work += w
            m[t] = np.minimum(m[t], sep - R)
            excluded[t] = _excluded(corners, part, m[t], lip[t], sep, wit, t, kind, st,
                                    E1, E2, firsts[kind])
            excluded[t] |= _blocked_by_any(corners, t, hits, kind, excluded[t])
        found.append(np.where(excluded, -np.inf, m))
    chord, sw1, sw2 = found
    feasible = (chord > 0) & _holds(sw1, strict) & _holds(sw2, strict)
    clear = ((chord - lip_chord > 0) & _holds(sw1 - lip1, strict)
             & _holds(sw2 - lip2, strict))
    margins = {'chord': chord, 'sweep1': sw1, 'sweep2': sw2}
    z = np.zeros(B)
    return margins, CellValues(eps=z, lip=z, feasible=feasible, excluded=excluded,
                               clear=clear, sure=clear, work=work)


def _piece(end: tuple[float, int], D: FloatArray, cell: float) -> FloatArray:
    """
    Return one end of a clearance piece as fractions ``base + k a`` of the segments ``D``.

    ``a = min(CHORD_END_SHARE, CHORD_END_CELLS * cell / |D|)`` per segment; a (B, 1) column.
    """
    base, k = end
    if k == 0:
        return np.full((len(D), 1), base)
    length = np.hypot(D[:, 0], D[:, 1])
    a = np.minimum(CHORD_END_SHARE, CHORD_END_CELLS * cell / np.where(length > 0, length, 1.0))
    out: FloatArray = (base + k * a)[:, None]
    return out


def _excluded(corners: '_Corners', part: Part, m: FloatArray, lip: FloatArray,
              sep: FloatArray, wit: IntArray, t: IntArray, kind: int, strict: bool,
              E1: IntArray, E2: IntArray,
              start: tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray] | None
              = None) -> BoolArray:
    """
    Tell which boxes ``t`` a clearance rule excludes.

    By its margin so far (``m``, at least the true one) and Lipschitz bound, or by the
    witness edge ``wit``: sign tests at the box's corners, chains (point tips), and for a
    sweep (``start``: its start, far end, the start's and the direction's Lipschitz bounds
    and the travel's) its first part against the edge (:func:`_sweep_start_blocked`).
    """
    out: BoolArray = (m + lip <= 0) if strict else (m + lip < 0)
    cross = np.flatnonzero(~out & (sep < 0) & (wit >= 0))
    if len(cross):
        out[cross] |= corners.blocked(t[cross], wit[cross], kind, False)
    if part.R == 0:
        cross = np.flatnonzero(~out & (sep <= POINT_TIP_CLEAR) & (wit >= 0))
        for first in (-1, 0):
            if len(cross):
                out[cross] |= _chain_blocks(corners, t[cross], wit[cross] + first,
                                            E1[t[cross]], E2[t[cross]], False)
                cross = cross[~out[cross]]
    if start is not None:
        cross = np.flatnonzero(~out & (wit >= 0))
        if len(cross):
            k = t[cross]
            c, f, lip_c, turn, slack = start
            out[cross] = _sweep_start_blocked(part, wit[cross], c[k], f[k], lip_c[k], turn[k],
                                              slack[k], strict)
    return out


def _sweep_start_blocked(part: Part, e: IntArray, c: FloatArray, f: FloatArray,
                         lip_c: FloatArray, turn: FloatArray, slack: FloatArray,
                         strict: bool) -> BoolArray:
    """
    Tell whether each jaw's disk, from its contact ``c`` towards ``f``, meets edge ``e`` early.

    The sweep's first part ``c -> c + L u`` (``u`` towards ``f``, ``L`` twice the edge's
    farthest reach along ``u``, at most the travel less ``slack``: inside the sweep of every
    grasp of the box) moves by at most ``lip_c + L turn``; its separation from the edge plus
    that bound at most the finger radius (below it for disk tips) blocks every grasp.  The
    whole sweep's bound has the travel's full turn instead (``docs/grippers.md``, "Bounds of
    the rules").
    """
    D = f - c
    length = np.hypot(D[:, 0], D[:, 1])
    u = D / np.where(length > 0, length, 1.0)[:, None]
    A, Bv = part.P[e], part.P[(e + 1) % part.n]
    far = np.maximum(dot(A - c, u), dot(Bv - c, u))
    L = np.minimum(2.0 * np.maximum(far, 0.0), length - slack)
    sep = segment_separation(c, c + L[:, None] * u, A, Bv) - part.R
    with np.errstate(invalid='ignore'):             # L <= 0 and an unbounded turn: unused
        lip = lip_c + L * turn
    out: BoolArray = (length > 0) & (L > 0) & ((sep + lip <= 0) if strict else (sep + lip < 0))
    return out


def _blocked_by_any(corners: '_Corners', t: IntArray, hits: list[tuple[IntArray, IntArray]],
                    kind: int, done: BoolArray) -> BoolArray:
    """
    Tell which boxes ``t`` some crossing edge blocks for every grasp (witness tests).

    The deepest crossing is tried first (:func:`_excluded`); here every other crossing edge
    of the centre's segment is a candidate witness too (a box is excluded if one passes).
    """
    out = np.zeros(len(t), dtype=bool)
    if not hits:
        return out
    q = np.concatenate([h[0] for h in hits])
    e = np.concatenate([h[1] for h in hits])
    keep = ~done[q]
    q, e = q[keep], e[keep]
    if len(q):
        # the query lists each pair once, by segment then edge: sort only if it did not
        n = corners.part.P.shape[0]
        key = q * n + e
        if not bool(np.all(key[1:] > key[:-1])):
            key = np.sort(key)
            key = key[np.r_[True, key[1:] != key[:-1]]]
        q, e = key // n, key % n
        ok = corners.blocked(t[q], e, kind, False)
        out[q[ok]] = True
    return out


class _Corners:
    """
    The four corner grasps of each box, for the witness-edge certificates.

    Every side test used is bilinear in the box's positions ``(s1, s2)`` (or affine in one
    of them), so it has one strict sign over the whole box iff it has it at the corners
    (``docs/grippers.md``, "Witnesses").
    """

    def __init__(self, part: Part, E1: IntArray, E2: IntArray, S: FloatArray,
                 H: FloatArray) -> None:
        self.part = part
        s1 = np.stack((S[:, 0] - H[:, 0], S[:, 0] + H[:, 0]), axis=1)       # (B, 2)
        s2 = np.stack((S[:, 1] - H[:, 1], S[:, 1] + H[:, 1]), axis=1)
        self.q1 = part.A[E1][:, None] + s1[..., None] * part.T[E1][:, None]   # (B, 2, 2)
        self.q2 = part.A[E2][:, None] + s2[..., None] * part.T[E2][:, None]
        self.n1, self.n2 = part.N[E1], part.N[E2]
        # corner 2a + b is (q1[a], q2[b])
        self.v = (self.q2[:, None, :, :] - self.q1[:, :, None, :]).reshape(-1, 4, 2)
        self.opmax = np.hypot(self.v[..., 0], self.v[..., 1]).max(axis=1)

    def anchors(self, kind: int) -> FloatArray:
        """Return the rule's anchors of every box (B, 2, 2), as :meth:`blocked` takes them."""
        R = self.part.R
        if kind == 2:
            out: FloatArray = self.q2 - R * self.n2[:, None]
        else:
            out = self.q1 - (R * self.n1[:, None] if kind == 1 else 0.0)
        return out

    def chain_blocks(self, t: IntArray, first: IntArray, E1: IntArray,
                     E2: IntArray) -> BoolArray:
        """Tell whether the chain of edges ``first``, ``first + 1`` blocks (see _chain_blocks)."""
        return _chain_blocks(self, t, first, E1, E2)

    def blocked(self, t: IntArray, e: IntArray, kind: int,
                compiled: bool | None = None) -> BoolArray:
        """
        Tell whether every chord (kind 0) or sweep (1, 2) of boxes ``t`` crosses edge ``e``.

        In C++ when the extension is built (``compiled=None``): the same tests, box by box.
        """
        part = self.part
        E0, E1 = part.P[e], part.P[(e + 1) % len(part.P)]
        v = self.v[t]                                                        # (m, 4, 2)
        R = part.R
        if kind == 2:
            base = self.q2[t] - R * self.n2[t][:, None]                       # (m, 2, 2)
        else:
            base = self.q1[t] - (R * self.n1[t][:, None] if kind == 1 else 0.0)
        native = chosen(compiled, kernels, 'witness test')
        if native is not None:
            out: BoolArray = native.corners_blocked(v, base, self.q2[t], E0, E1,
                                                    self.opmax[t], kind, float(part.open_hi))
            return out
        te = E1 - E0
        if kind == 2:
            anchor = np.repeat(base[:, None, :, :], 2, axis=1).reshape(-1, 4, 2)
        else:
            anchor = np.repeat(base[:, :, None, :], 2, axis=2).reshape(-1, 4, 2)
        # E0 and E1 strictly on opposite sides of every corner grasp's line
        f0 = _cross(v, E0[:, None] - anchor)
        f1 = _cross(v, E1[:, None] - anchor)
        apart = (((f0 > 0).all(axis=1) & (f1 < 0).all(axis=1))
                 | ((f0 < 0).all(axis=1) & (f1 > 0).all(axis=1)))
        gc = _cross(te[:, None], base - E0[:, None])                           # (m, 2)
        sigma = np.where((gc > 0).all(axis=1), 1.0, np.where((gc < 0).all(axis=1), -1.0, 0.0))
        if kind == 0:
            g2 = _cross(te[:, None], self.q2[t] - E0[:, None])
            other = (sigma[:, None] * g2 < 0).all(axis=1)
            out = apart & (sigma != 0) & other
            return out
        # the far end base + turn * travel * d lies strictly beyond the edge's line
        G = (sigma[:, None] * gc).max(axis=1)
        turn = -1.0 if kind == 1 else 1.0
        cmin = (-turn * sigma[:, None] * _cross(te[:, None], v)).min(axis=1)
        tmin = 0.5 * np.maximum(part.open_hi - self.opmax[t], 0.0)
        far = (sigma != 0) & (cmin > 0) & (tmin * cmin > G * self.opmax[t])
        out = apart & far
        return out


def _chain_blocks(self: '_Corners', t: IntArray, first: IntArray, E1: IntArray,
                  E2: IntArray, compiled: bool | None = None) -> BoolArray:
    """
    Tell whether every jaw line of boxes ``t`` meets the two-edge chain from edge ``first``.

    Point tips only (``R = 0``: chord and sweeps lie on one line, the jaws' span of length
    ``max_opening`` around the grasp centre).  The chain's ends strictly on opposite sides of
    every corner grasp's line (bilinear: then of every line of the box) make each line cross
    the chain, and a chain within ``max_opening / 2`` of every possible centre puts the
    crossing inside the jaws' span: some edge other than the contacted two is met.  Also
    tried on the chain cut to ``CHAIN_SHRINK^-k`` of each edge around its middle vertex
    (still boundary): a small box of lines through that vertex, some crossing one edge and
    some the other, is then excluded though the whole chain reaches past the span.  In C++
    when the extension is built (``compiled=None``), the same operations box by box.
    """
    part = self.part
    n = len(part.P)
    first = first % n
    ok = (first != E1) & (first != E2) & ((first + 1) % n != E1) & ((first + 1) % n != E2)
    V = np.stack([part.P[(first + k) % n] for k in range(3)], axis=1)          # (m, 3, 2)
    v = self.v[t]
    anchor = np.repeat(self.q1[t][:, :, None, :], 2, axis=2).reshape(-1, 4, 2)
    native = chosen(compiled, kernels, 'chain test')
    if native is not None:
        factors = np.array([CHAIN_SHRINK ** -k for k in range(CHAIN_SHRINK_STEPS + 1)])
        out: BoolArray = native.chain_blocks(V, np.ascontiguousarray(v), anchor, ok, factors,
                                             0.5 * part.open_hi)
        return out
    mid = 0.5 * (anchor + anchor + v)                                           # (m, 4, 2)
    out = np.zeros(len(t), dtype=bool)
    for k in range(CHAIN_SHRINK_STEPS + 1):
        # the chain cut down to a fraction of each edge around its middle vertex: still part
        # of the boundary, so a line that crosses it meets an edge (lines past the vertex)
        f = CHAIN_SHRINK ** -k
        W = np.stack((V[:, 1] + f * (V[:, 0] - V[:, 1]), V[:, 1],
                      V[:, 1] + f * (V[:, 2] - V[:, 1])), axis=1)
        f0 = _cross(v, W[:, None, 0] - anchor)
        f2 = _cross(v, W[:, None, 2] - anchor)
        apart = (((f0 > 0).all(axis=1) & (f2 < 0).all(axis=1))
                 | ((f0 < 0).all(axis=1) & (f2 > 0).all(axis=1)))
        far = np.hypot(*(W[:, :, None, :] - mid[:, None, :, :]).transpose(3, 0, 1, 2)).max(
            axis=(1, 2))
        out |= ok & apart & (far <= 0.5 * part.open_hi)
    return out


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    out: FloatArray = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def parallel_rules(part: Part, E1: IntArray, E2: IntArray, S: FloatArray, H: FloatArray,
                   clear: BoolArray | None = None, epsilon: bool = True,
                   compiled: bool | None = None) -> tuple[dict[str, FloatArray], CellValues]:
    """
    Rate parallel grasps by every rule: :func:`parallel_cheap`, then the clearance.

    ``clear`` marks boxes already certified clear: the clearance is not evaluated there.
    Clearance margins are ``+inf`` where not evaluated (convex parts, clear boxes).
    ``compiled`` as in :func:`parallel_cheap` and :func:`parallel_clearance`.
    """
    margins, cv = parallel_cheap(part, E1, E2, S, H, epsilon, compiled=compiled)
    B = len(E1)
    for key in ('chord', 'sweep1', 'sweep2'):
        margins[key] = np.full(B, np.inf)
    todo = np.zeros(0, dtype=np.intp) if part.convex else np.flatnonzero(
        np.ones(B, dtype=bool) if clear is None else ~clear)
    if len(todo):
        m2, cc = parallel_clearance(part, E1[todo], E2[todo], S[todo], H[todo],
                                    compiled=compiled)
        for key, val in m2.items():
            margins[key][todo] = val
        cv.feasible[todo] &= cc.feasible
        cv.excluded[todo] |= cc.excluded
        cv.clear[todo] = cc.clear
        assert cv.sure is not None
        cv.sure[todo] &= cc.clear
        cv.work = cc.work
    return margins, cv


def _holds(margin: FloatArray, strict: bool) -> BoolArray:
    """Tell where a clearance margin holds: > 0 for point tips (no touching), >= 0 for disks."""
    out: BoolArray = margin > 0 if strict else margin >= 0
    return out


def search_parallel(part: Part, pi: IntArray, pj: IntArray, keep: int,
                    budget: Budget | None = None, floor: float = -np.inf,
                    peaks: bool = True) -> SearchResult:
    """
    Run the certified search over candidate pairs (:mod:`._search`).

    Parameters
    ----------
    part : Part
        The part and the gripper's lengths (local units).
    pi, pj : (K,) int arrays
        The pairs' edges, jaw 1 on ``pi`` (``pi < pj``; :func:`candidate_pairs`).
    keep : int
        How many best pairs to certify (the listing; ties within the band are kept too).
    budget : Budget or None
        Work bound, deadline and progress reports of the search.
    floor : float
        A known epsilon at most the K-th best (a piece of a split search).
    peaks : bool
        Also rate the peak of the first-order model in boxes near their pair's best
        (:func:`parallel_peak`); False: box centres only (the plain search).

    Returns
    -------
    SearchResult
        The best epsilon and edge positions ``(s1, s2)`` per pair.

    """
    K = len(pi)
    lo = np.full((K, 2), part.inset)
    hi = np.column_stack((part.ell[pi] - part.inset, part.ell[pj] - part.inset))

    def cheap(c: IntArray, x: FloatArray, h: FloatArray) -> CellValues:
        return parallel_cheap(part, pi[c], pj[c], x, h)[1]

    def costly(c: IntArray, x: FloatArray, h: FloatArray) -> CellValues:
        return parallel_clearance(part, pi[c], pj[c], x, h)[1]

    def tight(c: IntArray, x: FloatArray, h: FloatArray) -> FloatArray:
        return parallel_bound(part, pi[c], pj[c], x, h)

    def probe(c: IntArray, x: FloatArray, h: FloatArray) -> tuple[FloatArray, FloatArray]:
        return parallel_peak(part, pi[c], pj[c], x, h)

    return branch_and_bound(np.arange(K), lo, hi, K, cheap, None if part.convex else costly,
                            tight, keep=keep, budget=budget, floor=floor,
                            probe=probe if peaks else None)


def parallel_peak(part: Part, E1: IntArray, E2: IntArray, S: FloatArray,
                  H: FloatArray) -> tuple[FloatArray, FloatArray]:
    """
    Return where in each box the first-order model of epsilon peaks, and the model's value.

    The tetrahedron of the four cone-edge wrenches at the box's centre, its faces moved to
    first order (:func:`~._bounds.tetrahedron_peak`); the point is inside the box and on the
    edges' allowed parts.  A point to try: the search rates it exactly.
    """
    W, A, _ = _box_wrenches(part, E1, E2, S)
    delta, model = tetrahedron_peak(W, A, H)
    return S + delta, model


def _unit2(v: FloatArray) -> FloatArray:
    n = np.hypot(v[:, 0], v[:, 1])
    out: FloatArray = v / np.where(n > 0, n, 1.0)[:, None]
    return out


def fans_clear(part: Part, E1: IntArray, E2: IntArray, S: FloatArray, k: int,
               h: FloatArray) -> BoolArray:
    """
    Tell whether chord and sweeps are clear for every grasp of a 1-D cell (jaw k moves).

    Jaw ``k`` runs over ``S[:, k] +- h`` with the other contact fixed.  All lines of the cell
    pass through one point (the fixed contact, shifted by ``-R n`` of the moving one for its
    sweep), so each segment family lies in a convex polygon: the chords in a triangle, the
    moving jaw's sweeps in the quadrilateral between its edge and the tangent to their far
    ends' arc, the fixed jaw's sweeps in a triangle (``docs/grippers.md``, "Intervals").
    The cell is clear when no edge comes into those polygons (:func:`._index.region_clear`).
    """
    B = len(E1)
    if part.convex:
        return np.ones(B, dtype=bool)
    grid = part.grid if part.grid is not None else EdgeGrid(part.P)
    Em, Ef = (E1, E2) if k == 0 else (E2, E1)
    sm, sf = S[:, k], S[:, 1 - k]
    pa = part.A[Em] + (sm - h)[:, None] * part.T[Em]
    pb = part.A[Em] + (sm + h)[:, None] * part.T[Em]
    q = part.A[Ef] + sf[:, None] * part.T[Ef]
    nm, nf = part.N[Em], part.N[Ef]
    strict = part.R == 0
    op_a, op_b = np.hypot(*(pa - q).T), np.hypot(*(pb - q).T)
    op_max = np.maximum(op_a, op_b)
    # least distance from q to the segment pa pb
    D = pb - pa
    t = np.clip(np.einsum('ij,ij->i', q - pa, D) / np.maximum(np.einsum('ij,ij->i', D, D),
                                                              TINY), 0.0, 1.0)
    op_min = np.hypot(*(pa + t[:, None] * D - q).T)
    chord = region_clear(grid, np.stack((pa, pb, q), axis=1), [Em, Ef], 0.0, True)
    # the moving jaw's sweeps: rays from X through its disk centres, out to rho
    X = q - part.R * nm
    ca, cb = pa - part.R * nm, pb - part.R * nm
    ua, ub = _unit2(ca - X), _unit2(cb - X)
    cos_half = np.sqrt(np.clip(0.5 * (1 + np.einsum('ij,ij->i', ua, ub)), 0.0, 1.0))
    rho = np.maximum(0.5 * (part.open_hi + op_max), op_max)
    # past |X| + 2 + R from X a sweep is far out of the part's disk (radius 1): no edge
    rho = np.minimum(rho, np.hypot(*X.T) + 2 + part.R)
    far = (rho / np.maximum(cos_half, TINY))[:, None]
    moving = region_clear(grid, np.stack((ca, cb, X + far * ub, X + far * ua), axis=1),
                          [Em], part.R, strict)
    # the fixed jaw's sweeps: from its disk centre along the closing directions, out to T
    c = q - part.R * nf
    da, db = _unit2(q - pa), _unit2(q - pb)
    cos_half = np.sqrt(np.clip(0.5 * (1 + np.einsum('ij,ij->i', da, db)), 0.0, 1.0))
    travel = np.minimum(0.5 * np.maximum(part.open_hi - op_min, 0.0), np.hypot(*c.T) + 2 + part.R)
    reach = travel / np.maximum(cos_half, TINY)
    fixed = region_clear(grid, np.stack((c, c + reach[:, None] * da, c + reach[:, None] * db),
                                        axis=1), [Ef], part.R, strict)
    ok: BoolArray = chord & moving & fixed & (cos_half > 0)
    return ok


def contact_intervals(part: Part, E1: IntArray, E2: IntArray, S: FloatArray,
                      budget: Budget | None = None) -> FloatArray:
    """
    Find each contact's robustness interval: edge positions where every rule still holds.

    With the other contact fixed; (B, 2, 2) ``[[lo1, hi1], [lo2, hi2]]``, local units.
    Certified (:func:`~._intervals.certified_range`): every position in an interval passes
    every rule (cones and opening by their Lipschitz bounds, clearance by
    :func:`fans_clear`), and each end is within ``INTERVAL_TOL`` of a rule's boundary.
    """
    out = np.zeros((len(E1), 2, 2))
    for k in (0, 1):
        def rate(ids: IntArray, x: FloatArray, h: FloatArray, k: int = k) -> CellValues:
            X = S[ids].copy()
            X[:, k] = x
            H = np.zeros_like(X)
            H[:, k] = h
            _, cv = parallel_cheap(part, E1[ids], E2[ids], X, H, epsilon=False)
            assert cv.sure is not None
            t = np.flatnonzero(cv.sure)
            if len(t):
                cv.sure[t] = fans_clear(part, E1[ids][t], E2[ids][t], X[t], k, h[t])
            return cv

        def point_ok(ids: IntArray, x: FloatArray, k: int = k) -> BoolArray:
            X = S[ids].copy()
            X[:, k] = x
            return parallel_rules(part, E1[ids], E2[ids], X, np.zeros_like(X),
                                  epsilon=False)[1].feasible

        E = E1 if k == 0 else E2
        out[:, k] = certified_range(rate, point_ok, S[:, k], np.full(len(E1), part.inset),
                                    part.ell[E] - part.inset, budget=budget)
    return out
