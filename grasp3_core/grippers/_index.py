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
A uniform grid of a part's edges: the clearance tests look only at the edges near a segment.

Built once per part (O(n + cells), each edge registered in every cell its segment passes
through); a query lists, for many segments at once, a superset of the edges within a given
distance of each (the cells the segment's square-expanded band crosses), vectorised with
numpy.  :func:`near_clearance` is the smallest signed separation from those edges, capped
(in C++ when the extension is built, the same values): ``docs/grippers.md``, "Edge index",
says why a capped clearance decides every rule exactly.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .._arrays import BoolArray, FloatArray, IntArray
from ..compiled import chosen, kernels
from ..geometry.segments import point_segment_distance, segment_separation
from ..tolerances import DIRECT_EDGES, GRID_CELLS_PER_EDGE, INDEX_PAD, INDEX_QUERY_CHUNK, TINY

__all__ = ['EdgeGrid', 'near_clearance', 'ragged', 'region_clear', 'skip_rows', 'zonotope']


def ragged(start: IntArray, count: IntArray) -> tuple[IntArray, IntArray]:
    """Return ``(row, value)``: row ``r`` repeated with values ``start[r] + 0 .. count[r] - 1``."""
    count = np.maximum(count, 0)
    row = np.repeat(np.arange(len(count)), count)
    first = np.cumsum(count) - count
    value = np.arange(int(count.sum())) - np.repeat(first, count) + np.repeat(start, count)
    return row.astype(np.intp), value.astype(np.intp)


class EdgeGrid:
    """
    Edges of a closed polygon ``P`` (edge e joins ``P[e]`` to ``P[(e + 1) % n]``) in a grid.

    Square cells of side ``cell`` cover the bounding box (about ``GRID_CELLS_PER_EDGE * n``
    cells); cell ``(ix, iy)`` lists every edge passing through it (CSR: ``start``, ``edges``).
    """

    def __init__(self, P: FloatArray) -> None:
        self.P = P
        self.Q = np.roll(P, -1, axis=0)
        self.lo, self.hi = np.minimum(self.P, self.Q), np.maximum(self.P, self.Q)
        n = len(P)
        lo, hi = P.min(axis=0), P.max(axis=0)
        span = float(max(hi[0] - lo[0], hi[1] - lo[1]))
        side = max(1, int(math.ceil(math.sqrt(GRID_CELLS_PER_EDGE * n))))
        self.cell = span / side if span > 0 else 1.0
        self.origin = lo - INDEX_PAD * self.cell
        self.nx = int(math.floor((hi[0] - self.origin[0]) / self.cell)) + 2
        self.ny = int(math.floor((hi[1] - self.origin[1]) / self.cell)) + 2
        q, c = self._cells(self.P, self.Q, np.full(n, INDEX_PAD * self.cell))
        order = np.argsort(c, kind='stable')
        self.edges: IntArray = q[order]
        counts = np.bincount(c, minlength=self.nx * self.ny)
        self.start: IntArray = np.concatenate(([0], np.cumsum(counts))).astype(np.intp)
        self._compiled: Any = None

    def compiled(self) -> Any:
        """Return this grid in the C++ extension (``_kernels.ClearanceGrid``, once), or None."""
        if self._compiled is None:
            k = kernels()
            if k is None:
                return None
            self._compiled = k.ClearanceGrid(
                self.P, self.Q, self.lo, self.hi, self.edges, self.start,
                float(self.origin[0]), float(self.origin[1]), self.cell, self.nx, self.ny,
                INDEX_PAD * self.cell, TINY)
        return self._compiled

    def _cells(self, S0: FloatArray, S1: FloatArray, r: FloatArray) -> tuple[IntArray, IntArray]:
        """
        Return ``(segment, cell)`` pairs: every cell meeting segment ``S0S1`` grown by ``r``.

        The segment grown by the square ``[-r, r]^2`` (which contains its r-disk band) is
        walked along its major axis: for each column (row) of cells, the rows (columns) its
        band covers there.  Cells outside the grid are dropped (no edge is there).
        """
        out_q: list[IntArray] = []
        out_c: list[IntArray] = []
        D = S1 - S0
        xmajor = np.abs(D[:, 0]) >= np.abs(D[:, 1])
        for axis in (0, 1):
            sel = np.flatnonzero(xmajor if axis == 0 else ~xmajor)
            if not len(sel):
                continue
            u, v = axis, 1 - axis
            a0, a1 = S0[sel, u] - self.origin[u], S1[sel, u] - self.origin[u]
            b0, b1 = S0[sel, v] - self.origin[v], S1[sel, v] - self.origin[v]
            rr = r[sel]
            nu = self.nx if u == 0 else self.ny
            nv = self.ny if u == 0 else self.nx
            lo_u = np.floor((np.minimum(a0, a1) - rr) / self.cell).astype(np.intp)
            hi_u = np.floor((np.maximum(a0, a1) + rr) / self.cell).astype(np.intp)
            lo_u, hi_u = np.clip(lo_u, 0, nu - 1), np.clip(hi_u, 0, nu - 1)
            row, col = ragged(lo_u, hi_u - lo_u + 1)
            # segment points whose u lies within r of this column: their v range
            du = a1[row] - a0[row]
            safe = np.where(du != 0, du, 1.0)
            ta = (col * self.cell - rr[row] - a0[row]) / safe
            tb = ((col + 1) * self.cell + rr[row] - a0[row]) / safe
            t0 = np.clip(np.minimum(ta, tb), 0.0, 1.0)
            t1 = np.clip(np.maximum(ta, tb), 0.0, 1.0)
            t0 = np.where(du != 0, t0, 0.0)
            t1 = np.where(du != 0, t1, 1.0)
            va = b0[row] + t0 * (b1[row] - b0[row])
            vb = b0[row] + t1 * (b1[row] - b0[row])
            lo_v = np.floor((np.minimum(va, vb) - rr[row]) / self.cell).astype(np.intp)
            hi_v = np.floor((np.maximum(va, vb) + rr[row]) / self.cell).astype(np.intp)
            lo_v, hi_v = np.clip(lo_v, 0, nv - 1), np.clip(hi_v, 0, nv - 1)
            k, w = ragged(lo_v, hi_v - lo_v + 1)
            cu, cv = col[k], w
            ix, iy = (cu, cv) if u == 0 else (cv, cu)
            out_q.append(sel[row[k]])
            out_c.append(ix * self.ny + iy)
        if not out_q:
            return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
        return np.concatenate(out_q), np.concatenate(out_c)

    def near(self, S0: FloatArray, S1: FloatArray, r: FloatArray,
             unique: bool = True) -> tuple[IntArray, IntArray]:
        """
        Return ``(segment, edge)`` pairs (unique and sorted, or with repeats): edges near.

        Every edge at distance ``<= r`` from segment ``S0S1`` (and every edge crossing it) is
        listed for that segment; others may be.
        """
        q, c = self._cells(S0, S1, r + INDEX_PAD * self.cell)
        k, pos = ragged(self.start[c], self.start[c + 1] - self.start[c])
        if not unique:
            return q[k], self.edges[pos]
        key = np.sort(q[k] * len(self.P) + self.edges[pos])
        key = key[np.r_[True, key[1:] != key[:-1]]] if len(key) else key
        return (key // len(self.P)).astype(np.intp), (key % len(self.P)).astype(np.intp)


def near_clearance(grid: EdgeGrid, S0: FloatArray, S1: FloatArray, cap: FloatArray,
                   skip: list[IntArray], crossings: list[tuple[IntArray, IntArray]] | None = None,
                   compiled: bool | None = None) -> tuple[FloatArray, IntArray, int]:
    """
    Smallest signed separation of segments ``S0S1`` from the edges not in ``skip``, capped.

    Returns ``(min(separation, cap), witness, work)``: ``witness`` the edge attaining it
    (-1 where the cap is returned), ``work`` the number of segment-edge pairs looked at.
    Exact wherever the true value is below ``cap`` (every edge within ``cap`` is tested).
    The pairs from the grid are first filtered by their bounding boxes: boxes ``cap`` or
    more apart hold segments at least ``cap`` apart (disjoint boxes: no crossing).  With
    ``crossings`` (a list), every ``(segment, edge)`` pair that crosses or touches
    (separation <= 0) is appended to it, each once or more.  The grid's query runs in C++
    when the extension is built (``compiled=None``; True requires it, False is numpy): the
    same pairs, values, witnesses (the largest edge index attaining the minimum) and work;
    on parts of at most ``DIRECT_EDGES`` edges every edge is measured (:func:`_all_edges`,
    also in C++: its witness is the first edge attaining the minimum).
    """
    B = len(S0)
    out = np.array(cap, dtype=float, copy=True)
    wit = np.full(B, -1, dtype=np.intp)
    direct = len(grid.P) <= DIRECT_EDGES        # few edges: all of them, in one call
    native = chosen(compiled, grid.compiled, 'clearance kernel')
    if native is not None:
        query = native.all_edges if direct else native.near_clearance
        sep, found, work, cq, ce = query(
            np.ascontiguousarray(S0, dtype=float), np.ascontiguousarray(S1, dtype=float),
            out, skip_rows(skip, B), crossings is not None)
        if crossings is not None:
            crossings.append((cq.astype(np.intp), ce.astype(np.intp)))
        return sep, found.astype(np.intp), int(work)
    if direct:
        return _all_edges(grid, S0, S1, out, wit, skip, crossings)
    work = 0
    lo, hi = np.minimum(S0, S1), np.maximum(S0, S1)
    for a in range(0, B, INDEX_QUERY_CHUNK):
        b = min(a + INDEX_QUERY_CHUNK, B)
        q, e = grid.near(S0[a:b], S1[a:b], np.maximum(cap[a:b], 0.0))
        keep = np.ones(len(q), dtype=bool)
        for sk in skip:
            keep &= e != sk[a:b][q]
        q, e = q[keep], e[keep]
        work += len(q)
        gx = np.maximum(lo[a:b, 0][q] - grid.hi[e, 0], grid.lo[e, 0] - hi[a:b, 0][q])
        gy = np.maximum(lo[a:b, 1][q] - grid.hi[e, 1], grid.lo[e, 1] - hi[a:b, 1][q])
        gx, gy = np.maximum(gx, 0.0), np.maximum(gy, 0.0)
        c = cap[a:b][q]
        near = gx * gx + gy * gy < c * c
        q, e = q[near], e[near]
        if not len(q):
            continue
        sep = segment_separation(S0[a:b][q], S1[a:b][q], grid.P[e], grid.Q[e])
        if crossings is not None:
            hit = sep <= 0
            crossings.append((a + q[hit], e[hit]))
        local = out[a:b]                       # a view: repeats of an edge change nothing
        np.minimum.at(local, q, sep)
        hit = sep <= local[q]
        wit[a + q[hit]] = e[hit]
    return out, wit, work


def _all_edges(grid: EdgeGrid, S0: FloatArray, S1: FloatArray, out: FloatArray,
               wit: IntArray, skip: list[IntArray],
               crossings: list[tuple[IntArray, IntArray]] | None
               ) -> tuple[FloatArray, IntArray, int]:
    """:func:`near_clearance` against every edge (B x n pairs at once): for small parts."""
    n = len(grid.P)
    sep = segment_separation(S0[:, None, :], S1[:, None, :], grid.P[None], grid.Q[None])
    cols = np.arange(n)[None, :]
    for sk in skip:
        sep = np.where(cols == sk[:, None], np.inf, sep)
    if crossings is not None:
        q, e = np.nonzero(sep <= 0)
        crossings.append((q.astype(np.intp), e.astype(np.intp)))
    best = np.argmin(sep, axis=1)
    low = sep[np.arange(len(S0)), best]
    hit = low < out
    out = np.where(hit, low, out)
    wit = np.where(hit, best, wit)
    return out, wit.astype(np.intp), len(S0) * n


def region_clear(grid: EdgeGrid, V: FloatArray, skip: list[IntArray], R: float,
                 strict: bool, compiled: bool | None = None) -> BoolArray:
    """
    Tell whether every edge not in ``skip`` keeps off the convex polygons ``V`` (B, m, 2).

    Off means: no point of the edge inside the polygon and a separation from its sides
    ``> R`` (``strict``) or ``>= R``.  Candidate edges come from the grid near the segment
    joining the polygon's two farthest vertices, grown by the other vertices' distance from
    it (which covers the polygon: it is their convex hull).  In C++ when the extension is
    built (``compiled`` as in :func:`near_clearance`): the same edges and tests.
    """
    B = len(V)
    # cover: the segment between the two farthest vertices, grown by the others' distance
    D = np.linalg.norm(V[:, :, None, :] - V[:, None, :, :], axis=-1).reshape(B, -1)
    far = np.argmax(D, axis=1)
    rows = np.arange(B)
    S0, S1 = V[rows, far // V.shape[1]], V[rows, far % V.shape[1]]
    reach = point_segment_distance(V, S0[:, None], S1[:, None]).max(axis=1) + R
    area = sum(_cross2(V[:, k], V[:, (k + 1) % V.shape[1]]) for k in range(V.shape[1]))
    native = chosen(compiled, grid.compiled, 'region test')
    if native is not None and B:
        out: BoolArray = native.region_clear(
            np.ascontiguousarray(V, dtype=float), np.sign(area).astype(float), S0, S1, reach,
            skip_rows(skip, B), float(R), bool(strict), len(grid.P) <= DIRECT_EDGES)
        return out
    if len(grid.P) <= DIRECT_EDGES:             # few edges: every one
        q = np.repeat(np.arange(B), len(grid.P)).astype(np.intp)
        e = np.tile(np.arange(len(grid.P)), B).astype(np.intp)
    else:
        q, e = grid.near(S0, S1, reach)
    keep = np.ones(len(q), dtype=bool)
    for sk in skip:
        keep &= e != sk[q]
    q, e = q[keep], e[keep]
    ok = np.ones(B, dtype=bool)
    if not len(q):
        return ok
    m = V.shape[1]
    E0, E1 = grid.P[e], grid.Q[e]
    sep = np.full(len(q), np.inf)
    orient = np.sign(area)[q]
    inside = np.ones(len(q), dtype=bool)
    for k in range(m):
        A, C = V[q, k], V[q, (k + 1) % m]
        sep = np.minimum(sep, segment_separation(A, C, E0, E1))
        inside &= orient * _cross2(C - A, E0 - A) > 0
    bad = inside | ((sep <= R) if strict else (sep < R))
    ok[q[bad]] = False
    return ok


def skip_rows(skip: list[IntArray], B: int) -> IntArray:
    """Give the skipped edges as the kernels take them: an int64 row per entry, (k, B)."""
    out: IntArray = (np.stack(skip) if skip else np.zeros((0, B))).astype(np.int64)
    return out


def _cross2(a: FloatArray, b: FloatArray) -> FloatArray:
    out: FloatArray = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def zonotope(base: FloatArray, g1: FloatArray, g2: FloatArray, g3: FloatArray) -> FloatArray:
    """
    Return the hexagon ``base + [0,1] g1 + [0,1] g2 + [0,1] g3`` (B, 6, 2), counter-clockwise.

    The generators are turned into the upper half-plane and sorted by angle; the vertices
    are the running sums from the lowest corner (a convex polygon, possibly degenerate).
    """
    G = np.stack((g1, g2, g3), axis=1)                                  # (B, 3, 2)
    c = base + 0.5 * G.sum(axis=1)
    h = 0.5 * G
    flip = (h[..., 1] < 0) | ((h[..., 1] == 0) & (h[..., 0] < 0))
    h = np.where(flip[..., None], -h, h)
    order = np.argsort(np.arctan2(h[..., 1], h[..., 0]), axis=1)
    h = np.take_along_axis(h, order[..., None], axis=1)
    v0 = c - h.sum(axis=1)
    V = [v0]
    for k in range(3):
        V.append(V[-1] + 2 * h[:, k])
    for k in range(2):
        V.append(V[-1] - 2 * h[:, k])
    out: FloatArray = np.stack(V, axis=1)
    return out
