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
The exact m-finger optimiser: branch and bound over candidate sets by covering the sphere.

``eps(T) >= t`` iff the caps ``{z : z.w_j >= t}`` of T cover the sphere; the search branches
on a grid direction the chosen wrenches leave uncovered (its covering candidates are the
children, each excluding the ones before), prunes by coverage counts, evaluates the last two
levels at once, and raises t to the K-th best less the tie band.  Roots (one per symmetry
orbit, or the pieces of a split search) and a :class:`~grasp3_core.anytime.Budget` bound it.
Proof, bounds and costs: docs/fingers.md.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import heapq
import math

import numpy as np
import numpy.typing as npt

from .._arrays import BoolArray, FloatArray, IntArray
from ..anytime import Budget
from ..geometry.wrenches import hull_quality_many
from ..tolerances import (EPSILON_TIE, FINGER_CLOSURE_MIN, FINGER_COVER_SLACK,
                          FINGER_DIRECTIONS, FINGER_MAX_EVALUATIONS)

__all__ = ['Root', 'SearchResult', 'search_sets', 'sphere_directions', 'split_roots']

#: m-sets evaluated per call of hull_quality_many (memory: about 1 kB per set at m = 6).
_LEAF_BATCH = 16384
#: The same under a deadline, checked between calls: about 0.05 s of CPU a call at m = 6
#: (one pair block of a 400-candidate node queues 10^5 sets, 1 s of evaluations).
_LEAF_BATCH_TIMED = 4096
#: Words per block of the pair test (memory: 8 bytes each).
_PAIR_BLOCK = 1 << 21
#: m-sets queued before they are evaluated together (per-call overhead against a threshold
#: that rises a little later).
_FLUSH = 512


def _pack(B: BoolArray) -> npt.NDArray[np.uint64]:
    """Pack the columns of a (u, k) bool array into (k, words) uint64 bit sets."""
    words = (B.shape[0] + 63) // 64
    padded = np.zeros((B.shape[1], words * 64), dtype=bool)
    padded[:, :B.shape[0]] = B.T
    out: npt.NDArray[np.uint64] = np.packbits(padded, axis=1).view(np.uint64)
    return out


def sphere_directions(count: int) -> FloatArray:
    """
    Return ``count`` unit vectors spread evenly over the sphere (a Fibonacci lattice).

    Deterministic, with the six axis directions appended (pure forces and pure torques).

    >>> D = sphere_directions(10)
    >>> D.shape, bool(np.allclose(np.linalg.norm(D, axis=1), 1))
    ((16, 3), True)
    """
    j = np.arange(count) + 0.5
    z = 1.0 - 2.0 * j / count
    phi = math.pi * (3.0 - math.sqrt(5.0)) * j
    r = np.sqrt(1.0 - z * z)
    grid = np.column_stack((r * np.cos(phi), r * np.sin(phi), z))
    out: FloatArray = np.vstack((grid, np.eye(3), -np.eye(3)))
    return out


@dataclass
class SearchResult:
    """
    What the search found: the kept m-sets (sorted index tuples) with their epsilon.

    ``sets`` holds every set found with an epsilon at least the threshold in force at the
    end (the K-th best less the tie band, at least the closure minimum), unsorted.
    ``certified`` is False when the work bound stopped the search; ``bound`` is then an upper
    bound of the epsilon of every set not examined (else -inf).  ``evaluations`` counts nodes
    expanded plus m-sets evaluated.
    """

    sets: dict[tuple[int, ...], float] = field(default_factory=dict)
    evaluations: int = 0
    nodes: int = 0
    certified: bool = True
    bound: float = -math.inf
    timed_out: bool = False


#: A root of the search: a chosen set and the candidates its completions may still use.
Root = tuple[tuple[int, ...], BoolArray]


class _Search:
    """State of one branch and bound (see the module docstring)."""

    def __init__(self, W: FloatArray, m: int, keep: int, budget: Budget,
                 floor: float = -math.inf) -> None:
        self.W, self.m, self.keep, self.budget = W, m, keep, budget
        self.k = len(W)
        self.M = sphere_directions(FINGER_DIRECTIONS) @ W.T            # (d, k)
        self.result = SearchResult()
        self.best: list[float] = []                                    # min-heap of the K best
        self.threshold = max(FINGER_CLOSURE_MIN, floor - EPSILON_TIE)
        self.cover = self.M >= self.threshold - FINGER_COVER_SLACK
        self.pending: list[IntArray] = []
        self.queued = 0
        self._rest: list[Root] = []                                    # roots not yet run
        self._rest_bound: float | None = None
        self._dropped = -math.inf          # a bound of the queued sets the deadline dropped

    def _raise_threshold(self) -> None:
        if len(self.best) < self.keep:
            return
        t = max(FINGER_CLOSURE_MIN, self.best[0] - EPSILON_TIE)
        if t > self.threshold:
            self.threshold = t
            self.cover = self.M >= t - FINGER_COVER_SLACK
            self.result.sets = {s: v for s, v in self.result.sets.items() if v >= t}

    def _evaluate(self, sets: IntArray) -> None:
        """Queue m-sets (rows, ascending indices) for evaluation, in batches of ``_FLUSH``."""
        self.result.evaluations += len(sets)
        self.pending.append(sets)
        self.queued += len(sets)
        if self.queued >= _FLUSH or len(self.best) < self.keep:     # a threshold first
            self.flush()

    def flush(self) -> None:
        """Evaluate the queued sets' exact epsilon and keep those above the threshold."""
        if not self.pending:
            return
        sets = np.concatenate(self.pending)
        self.pending, self.queued = [], 0
        batch = _LEAF_BATCH if self.budget.deadline is None else _LEAF_BATCH_TIMED
        for start in range(0, len(sets), batch):
            if self.budget.expired():
                self._drop(sets[start:])
                return
            chunk = sets[start:start + batch]
            values = hull_quality_many(self.W[chunk])
            for b in np.flatnonzero(values > self.threshold).tolist():
                v = float(values[b])
                if v < self.threshold:      # raised by an earlier set of this chunk
                    continue
                self.result.sets[tuple(int(x) for x in chunk[b])] = v
                if len(self.best) < self.keep:
                    heapq.heappush(self.best, v)
                elif v > self.best[0]:
                    heapq.heapreplace(self.best, v)
                self._raise_threshold()

    def _drop(self, sets: IntArray) -> None:
        """
        Leave queued sets unevaluated (past the deadline), keeping a bound of their epsilon.

        eps(T) <= min over the grid of max_{j in T} u . w_j, and the same over the union of
        the sets' members is at least as large: one bound for all of them.
        """
        self.result.certified = False
        members = np.unique(sets)
        self._dropped = max(self._dropped, float(self.M[:, members].max(axis=1).min()))

    def _last_two(self, S: tuple[int, ...], allowed: BoolArray, CU: BoolArray,
                  kids: IntArray) -> None:
        """
        Evaluate every completion ``S + {c, d}``, c in ``kids``, covering the grid (r = 2).

        Child i may not use kids 0..i (each pair once).  A pair covers every uncovered
        direction iff no direction is missed by both: the missed directions are packed into
        64-bit words and tested with one AND per word, a block of kids at a time (the
        deadline is checked between blocks).
        """
        self.result.evaluations += len(kids)
        cols = np.flatnonzero(allowed)
        if not len(cols):
            return
        rank = np.full(self.k, len(kids), dtype=np.int64)
        rank[kids] = np.arange(len(kids))
        missed = _pack(~CU)                                # (k, words)
        head = np.array(S, dtype=np.int64)
        mc = missed[cols]
        block = max(1, _PAIR_BLOCK // (len(cols) * max(1, missed.shape[1])))
        for start in range(0, len(kids), block):
            if start and self.budget.expired():
                self.result.certified = False
                return
            kb = kids[start:start + block]
            ok = ~np.any(missed[kb][:, None, :] & mc[None, :, :], axis=2)
            ok &= rank[cols][None, :] > np.arange(start, start + len(kb))[:, None]
            ii, dd = np.nonzero(ok)
            if len(ii):
                sets = np.column_stack((np.tile(head, (len(ii), 1)), kb[ii], cols[dd]))
                self._evaluate(np.sort(sets, axis=1))

    def _children(self, S: tuple[int, ...], allowed: BoolArray) -> IntArray | None:
        """Expand a node: evaluate its last level, or return the children to branch on."""
        self.result.nodes += 1
        self.result.evaluations += 1
        r = self.m - len(S)
        cover = self.cover
        covered = cover[:, list(S)].any(axis=1) if S else np.zeros(len(cover), dtype=bool)
        CU = cover[~covered]
        if r == 1:
            last = np.flatnonzero(allowed & CU.all(axis=0))
            head = np.tile(np.array(S, dtype=np.int64), (len(last), 1))
            self._evaluate(np.sort(np.column_stack((head, last)), axis=1))
            return None
        if not len(CU):
            kids = np.flatnonzero(allowed)
            if r == 2:
                self._last_two(S, allowed, CU, kids)
                return None
            return kids
        CA = CU[:, allowed]
        counts = CA.sum(axis=1)
        if counts.min() == 0:
            return None
        per = np.sort(CA.sum(axis=0))[::-1]
        if per[:r].sum() < len(CU):
            return None
        row = int(np.argmin(counts))
        kids = np.flatnonzero(allowed & CU[row])
        z = self.M[np.flatnonzero(~covered)[row]]
        out: IntArray = kids[np.argsort(-z[kids], kind='stable')]
        if r == 2:
            self._last_two(S, allowed, CU, out)
            return None
        return out

    def bound(self, S: tuple[int, ...], allowed: BoolArray) -> float:
        """Upper bound of eps(S + T) over T within ``allowed``: min over the grid of h."""
        cols = list(S) + np.flatnonzero(allowed).tolist()
        if len(cols) < self.m:
            return -math.inf
        return float(self.M[:, cols].max(axis=1).min())

    def expand(self, root: Root) -> list[Root]:
        """Return the children of a root as roots (each may be searched on its own)."""
        S, allowed = root
        kids = self._children(S, allowed.copy())
        if kids is None:
            return []
        out, left = [], allowed.copy()
        for c in kids.tolist():
            left[c] = False
            out.append((S + (c,), left.copy()))
        return out

    def run(self, roots: list[Root]) -> SearchResult:
        """Search below every root in turn (depth first); stop at the budget."""
        for i, (S, allowed) in enumerate(roots):
            frames = self._root_frames(S, allowed)
            self._rest, self._rest_bound = roots[i + 1:], None
            stopped = self._depth_first(frames)
            self.flush()
            if stopped or not self.result.certified:
                self.result.certified = False
                self.result.timed_out = self.budget.timed_out
                self.result.bound = max([self.bound(Sf, a) for Sf, a, _, _ in frames]
                                        + [self.bound(Sr, ar) for Sr, ar in roots[i + 1:]]
                                        + [self._dropped])
                break
        top = max(self.result.sets.values(), default=None)
        self.budget.report(top, self.result.bound if not self.result.certified else -math.inf,
                           self.result.evaluations, force=True)
        return self.result

    def _root_frames(self, S: tuple[int, ...], allowed: BoolArray
                     ) -> list[tuple[tuple[int, ...], BoolArray, IntArray, list[int]]]:
        kids = self._children(S, allowed.copy())
        return [] if kids is None else [(S, allowed.copy(), kids, [0])]

    def _depth_first(self, stack: list[tuple[tuple[int, ...], BoolArray, IntArray, list[int]]]
                     ) -> bool:
        """Run the frames ``(chosen, allowed, children, next child)``; True: budget hit."""
        while stack:
            if self.budget.spent(self.result.evaluations):
                return True
            S, allowed, kids, pos = stack[-1]
            if pos[0] >= len(kids):
                stack.pop()
                continue
            c = int(kids[pos[0]])
            pos[0] += 1
            allowed[c] = False
            child = S + (c,)
            grand = self._children(child, allowed)
            if grand is not None:
                stack.append((child, allowed.copy(), grand, [0]))
            if self.budget.due():
                self._report(stack)
        return False

    def _report(self, stack: list[tuple[tuple[int, ...], BoolArray, IntArray, list[int]]]
                ) -> None:
        """Report the best so far and the bound of the frames and the roots left."""
        self.flush()                                  # the queued sets count as found
        if self._rest_bound is None:
            self._rest_bound = max([self.bound(Sr, ar) for Sr, ar in self._rest] + [-math.inf])
        top = max(self.result.sets.values(), default=None)
        bound = max([self.bound(Sf, a) for Sf, a, _, _ in stack]
                    + [self._rest_bound, self._dropped])
        self.budget.report(top, max(bound, -math.inf if top is None else top),
                           self.result.evaluations)


def search_sets(W: FloatArray, m: int, keep: int, max_evaluations: int | None = None,
                budget: Budget | None = None, roots: list[Root] | None = None,
                floor: float = -math.inf) -> SearchResult:
    """
    Find every m-subset of the wrenches ``W`` within the tie band of the ``keep`` best.

    Parameters
    ----------
    W : (k, 3) float array
        Unit normal wrenches of the k candidates (:mod:`grasp3_core.geometry.wrenches`).
    m : int
        Set size, 4..6 (any m >= 2 works; m <= k).
    keep : int
        How many best sets to certify (>= 1).
    max_evaluations : int or None
        Work bound (nodes expanded plus sets evaluated) when no ``budget`` is given.
    budget : Budget or None
        Work bound, deadline and progress reports (:class:`~grasp3_core.anytime.Budget`).
    roots : list of (set, allowed) or None
        Search only below these roots (a piece of a split search, or one per symmetry
        orbit); default: the whole tree.
    floor : float
        A known epsilon of the K-th best set (from other pieces): the threshold starts there.

    Returns
    -------
    SearchResult
        Sets with ``eps > FINGER_CLOSURE_MIN`` only: none when no m-set holds the part.

    """
    if budget is None:
        budget = Budget('fingers', FINGER_MAX_EVALUATIONS if max_evaluations is None
                        else max_evaluations)
    if len(W) < m:
        return SearchResult()
    search = _Search(np.asarray(W, dtype=float), m, keep, budget, floor)
    return search.run([((), np.ones(len(W), dtype=bool))] if roots is None else roots)


def split_roots(W: FloatArray, m: int, pieces: int,
                roots: list[Root] | None = None) -> list[list[Root]]:
    """
    Split the search below ``roots`` (default: the whole tree) into about ``pieces`` parts.

    Roots are expanded into their children (largest allowed set first) until there are at
    least ``4 pieces`` of them, then dealt round-robin: each part is a list of roots for
    :func:`search_sets`, and the union of the parts' sets is the whole search's.
    """
    search = _Search(np.asarray(W, dtype=float), m, 1, Budget('fingers', 1 << 62))
    todo: list[Root] = list(roots) if roots is not None else [((), np.ones(len(W), dtype=bool))]
    done: list[Root] = []
    while todo and len(todo) + len(done) < 4 * pieces:
        todo.sort(key=lambda r: -int(r[1].sum()))
        root = todo.pop(0)
        if len(root[0]) >= m - 2:
            done.append(root)
            continue
        todo.extend(search.expand(root))
    allr = done + todo
    return [allr[p::pieces] for p in range(pieces) if allr[p::pieces]]
