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
The line arrangement of the slab boundaries and its zone walks (paper, section V).

:class:`Lines` holds the distinct normal lines, grouped by direction; :meth:`Lines.zones`
yields, for each line, the walk along its upper side (and along the line itself when point
sites lie on it) as arrays: the start set and the crossings in event order.  The walk over
them is :mod:`.sweep`'s; the C++ extension builds the same zones itself.  docs/sweep.md.
"""

from __future__ import annotations

from math import pi
from typing import Iterator

import numpy as np

from ..geometry.slabs import SLAB_TOL, Slabs
from ..tolerances import DIR_EPS, T_EPS

__all__ = ['Lines', 'Zones', 'chunk_rows', 'count_crossings']

#: Crossings generated per chunk of lines (memory bound of :meth:`Lines.zones`).
CHUNK = 1 << 18
# event kinds at a shared crossing, in the order they are applied
_DEL, _PASS_ADD, _PASS_DEL, _ADD = 0, 1, 2, 3


def _clusters(values: np.ndarray, eps: float) -> tuple[np.ndarray, np.ndarray]:
    """
    Group sorted-order neighbours closer than eps.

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


def _generic_direction(u: np.ndarray) -> np.ndarray:
    """
    Pick a unit vector g no arrangement line is parallel or perpendicular to.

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


def chunk_rows(n: int, chunk: int = CHUNK) -> int:
    """Lines per chunk of zone walks: about ``chunk`` crossings (two per site and line)."""
    return max(1, chunk // (2 * n))


class Zones:
    """
    One chunk of zone walks, as arrays.

    Row r starts with the sites ``sidx[sptr[r]:sptr[r+1]]`` active, then
    crosses ``seq[r, :nlive[r]]`` in order (site e added, ``e + m`` removed).
    """

    __slots__ = ('seq', 'nlive', 'sptr', 'sidx', 'cells')

    def __init__(self, seq: np.ndarray, nlive: np.ndarray, sptr: np.ndarray, sidx: np.ndarray,
                 cells: int):
        self.seq, self.nlive, self.sptr, self.sidx, self.cells = seq, nlive, sptr, sidx, cells


def _line_entries(slabs: Slabs) -> tuple[np.ndarray, ...]:
    """
    List the arrangement's line entries: both boundary lines of a segment site, one of a point.

    Returns ``(sgn, W, edge_class, edges2, offs2, up2, on2)``: per edge the
    sign turning u into its class normal ``W = sgn u`` (``W·g > 0``) and its
    direction class; per entry its edge, its offset along W, whether the
    edge's slab lies above that line, and whether it is a point site.
    """
    u, lo, hi = slabs.u, slabs.lo, slabs.hi
    g = _generic_direction(u)
    sgn = np.where(u @ g > 0, 1.0, -1.0)
    W = u * sgn[:, None]
    psi = np.arctan2(g[0] * W[:, 1] - g[1] * W[:, 0], W @ g)
    edge_class, _ = _clusters(psi, DIR_EPS)
    point = hi <= lo
    seg = np.flatnonzero(~point)
    pts = np.flatnonzero(point)
    edges2 = np.concatenate((seg, seg, pts))
    offs2 = np.concatenate((sgn[seg] * lo[seg], sgn[seg] * hi[seg], sgn[pts] * lo[pts]))
    up2 = np.concatenate((sgn[seg] > 0, sgn[seg] < 0, np.zeros(len(pts), dtype=bool)))
    on2 = np.concatenate((np.zeros(2 * len(seg), dtype=bool), np.ones(len(pts), dtype=bool)))
    return sgn, W, edge_class, edges2, offs2, up2, on2


def _entry_lines(edge_class: np.ndarray, edges2: np.ndarray,
                 offs2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    Group the entries into lines: one direction class, offsets chained within SLAB_TOL.

    Returns ``(line of each entry, entries sorted by (class, offset))``; lines are numbered
    in that order.
    """
    cls2 = edge_class[edges2]
    o = np.lexsort((offs2, cls2))
    new = np.ones(len(o), dtype=bool)
    new[1:] = (cls2[o][1:] != cls2[o][:-1]) | (np.diff(offs2[o]) > SLAB_TOL)
    line = np.empty(len(o), dtype=np.int64)
    line[o] = np.cumsum(new) - 1
    return line, o


def _grouped(line: np.ndarray, values: np.ndarray, lines: int) -> tuple[np.ndarray, np.ndarray]:
    """CSR of ``values`` grouped by ``line`` (each group in the given order)."""
    o = np.argsort(line, kind='stable')
    ptr = np.zeros(lines + 1, dtype=np.int64)
    ptr[1:] = np.cumsum(np.bincount(line, minlength=lines))
    return ptr, values[o].astype(np.int64)


def count_crossings(slabs: Slabs) -> int:
    """
    :meth:`Lines.crossings` without building the lines: vectorised, O(n log n).

    The lines of a class are its entries' offsets grouped as :func:`_entry_lines`
    groups them (sorted neighbours within SLAB_TOL).
    """
    _, _, edge_class, edges2, offs2, _, on2 = _line_entries(slabs)
    cls2 = edge_class[edges2]
    o = np.lexsort((offs2, cls2))
    c, v, on = cls2[o], offs2[o], on2[o]
    new = np.ones(len(o), dtype=bool)
    new[1:] = (c[1:] != c[:-1]) | (np.diff(v) > SLAB_TOL)
    line = np.cumsum(new) - 1
    has_on = np.bincount(line, weights=on) > 0
    size = np.bincount(edge_class)
    per_line = 2 * (len(edge_class) - size[c[new]])
    return int(per_line.sum() + per_line[has_on].sum())


class Lines:
    """
    The distinct normal lines of the arrangement, grouped by direction class.

    Line l is ``{x : w[l]·x = c[l]}`` with unit normal ``w[l]``, ``w·g > 0``;
    its upper side is ``w·x > c``.  ``up[l]``: the edges whose slab is bounded
    by line l and lies above it; ``on[l]``: the point sites on it; ``own``:
    all edges with a boundary on it (CSR); ``cls[l]``: its direction class
    (edges in one class are parallel).  Lines are ordered by class, then offset.
    """

    def __init__(self, slabs: Slabs):
        lo, hi = slabs.lo, slabs.hi
        sgn, W, self.edge_class, edges2, offs2, up2, on2 = _line_entries(slabs)
        # each edge's slab along its class normal w: (span_lo, span_hi)
        self.span_lo = np.minimum(sgn * lo, sgn * hi)
        self.span_hi = np.maximum(sgn * lo, sgn * hi)
        line, _ = _entry_lines(self.edge_class, edges2, offs2)
        L = int(line.max()) + 1
        count = np.bincount(line, minlength=L)
        first = np.full(L, len(line), dtype=np.int64)
        np.minimum.at(first, line, np.arange(len(line)))     # a line's first entry
        self.w = W[edges2[first]]
        self.c = np.bincount(line, weights=offs2, minlength=L) / count
        self.cls = self.edge_class[edges2[first]]
        self.up_ptr, self.up_idx = _grouped(line[up2], edges2[up2], L)
        self.on_ptr, self.on_idx = _grouped(line[on2], edges2[on2], L)
        pairs = np.unique(np.column_stack((line, edges2)), axis=0)   # (line, edge), sorted
        self.own_ptr, self.own_idx = _grouped(pairs[:, 0], pairs[:, 1], L)
        self.has_on = np.diff(self.on_ptr) > 0
        self.class_size = np.bincount(self.edge_class)

    def __len__(self) -> int:
        return len(self.c)

    def crossings(self) -> int:
        """Count the crossings the walks meet, at most (two per non-parallel slab and line)."""
        m = len(self.edge_class)
        per_line = 2 * (m - self.class_size[self.cls])
        return int(per_line.sum() + per_line[self.has_on].sum())

    def zones(self, slabs: Slabs, chunk: int = CHUNK) -> Iterator[Zones]:
        """
        Yield the walks along the lines, a chunk of lines at a time (bounded arrays).

        The upper side of each line, and, for lines carrying point sites, the
        line itself.  At a shared crossing the order is: deletions, then
        (walks on a line) the point sites crossing there, added and then
        removed again, then additions.

        Upper side: the walk starts with the parallel slabs containing the
        line and the slabs above it bounded by it; point sites never hold a
        2-D cell.  On the line: the parallel slabs containing it and its point
        sites; the faces are the open pieces of the line and the crossing
        points, where other point sites are active.
        """
        n = len(slabs.lo)
        rows = chunk_rows(n, chunk)
        point = slabs.hi <= slabs.lo
        kinds = np.concatenate((np.where(point, _PASS_ADD, _ADD),
                                np.where(point, _PASS_DEL, _DEL)))
        for s in range(0, len(self), rows):
            lr = np.arange(s, min(s + rows, len(self)))
            gid, finite_in, same = self._crossing_groups(slabs, lr)
            gin, gout = gid[:, :n], gid[:, n:]
            # segments crossing in more than a point; point sites crossing at all
            seg_live = (gin < gout) & ~same & ~point[None, :]
            pt_live = ~same & point[None, :] & finite_in
            inside = self._inside(lr, same)
            for walk_on in (False, True):
                sel = np.flatnonzero(self.has_on[lr]) if walk_on else np.arange(len(lr))
                if len(sel):
                    live = (seg_live | pt_live)[sel] if walk_on else seg_live
                    yield self._walks(lr[sel], gid[sel], live, inside[sel], kinds, walk_on)

    def _crossing_groups(self, slabs: Slabs,
                         lr: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """
        Group each line's crossings along it: ``(group of each entry/exit, finite, parallel)``.

        Columns 0..n-1 are the sites' entries, n..2n-1 their exits; groups are numbered
        along the line, crossings within T_EPS (relative) in one group.
        """
        u, lo, hi = slabs.u, slabs.lo, slabs.hi
        n = len(lo)
        w, c, k = self.w[lr], self.c[lr], self.cls[lr]
        same = self.edge_class[None, :] == k[:, None]
        d = np.column_stack((w[:, 1], -w[:, 0]))
        # elementwise, not a matrix product (BLAS may fuse): the C++ kernel's arithmetic
        a = d[:, :1] * u[:, 0] + d[:, 1:] * u[:, 1]   # u_f · d: speed of u_f·x along the line
        b = c[:, None] * (w[:, :1] * u[:, 0] + w[:, 1:] * u[:, 1])   # u_f · x at c*w
        with np.errstate(divide='ignore', invalid='ignore'):
            t1 = (lo[None, :] - b) / a
            t2 = (hi[None, :] - b) / a
        ts = np.concatenate((np.where(same, np.inf, np.minimum(t1, t2)),
                             np.where(same, np.inf, np.maximum(t1, t2))), axis=1)
        finite_in = np.isfinite(ts[:, :n])
        del t1, t2, a, b
        order = np.argsort(ts, axis=1, kind='stable')
        tsorted = np.take_along_axis(ts, order, axis=1)
        brk = np.ones(ts.shape, dtype=np.int64)
        with np.errstate(invalid='ignore'):
            brk[:, 1:] = np.diff(tsorted, axis=1) > T_EPS * np.maximum(
                1.0, np.abs(tsorted[:, 1:]))
        del tsorted, ts
        gid = np.empty_like(brk)
        np.put_along_axis(gid, order, np.cumsum(brk, axis=1), axis=1)
        return gid, finite_in, same

    def _inside(self, lr: np.ndarray, same: np.ndarray) -> np.ndarray:
        """Which parallel slabs hold each line strictly inside (its own boundaries not)."""
        c = self.c[lr]
        inside: np.ndarray = (same & (self.span_lo[None, :] < c[:, None])
                              & (c[:, None] < self.span_hi[None, :]))
        cnt_own = np.diff(self.own_ptr)[lr]
        own_rows = np.repeat(np.arange(len(lr)), cnt_own)
        own_cols = self.own_idx[np.concatenate(
            [np.arange(self.own_ptr[x], self.own_ptr[x + 1]) for x in lr])] if len(lr) else []
        inside[own_rows, own_cols] = False
        return inside

    def _walks(self, lines: np.ndarray, gid: np.ndarray, live: np.ndarray,
               inside: np.ndarray, kinds: np.ndarray, walk_on: bool) -> Zones:
        """Build the zone walks of some lines: events in order, start sets, cells visited."""
        n = live.shape[1]
        live2 = np.concatenate((live, live), axis=1)
        key = np.where(live2, 4 * gid + kinds[None, :], np.iinfo(np.int64).max)
        seq = np.argsort(key, axis=1, kind='stable')
        nlive = 2 * live.sum(axis=1)
        keys_sorted = np.take_along_axis(key, seq, axis=1)
        valid = np.arange(2 * n)[None, :] < nlive[:, None]
        groups = np.count_nonzero(
            (np.diff(keys_sorted // 4, axis=1) != 0) & valid[:, 1:], axis=1)
        groups = np.where(nlive > 0, groups + 1, 0)
        cells = int(np.sum(1 + (2 * groups if walk_on else groups)))
        # start sets: parallel slabs containing the line, then up (or on) lists
        ri, ei = np.nonzero(inside)
        ptr, idx = (self.on_ptr, self.on_idx) if walk_on else (self.up_ptr, self.up_idx)
        extra_cnt = ptr[lines + 1] - ptr[lines]
        extra_rows = np.repeat(np.arange(len(lines)), extra_cnt)
        extra = idx[np.concatenate(
            [np.arange(ptr[x], ptr[x + 1]) for x in lines])] if len(lines) else idx[:0]
        rows_all = np.concatenate((ri, extra_rows))
        sidx = np.concatenate((ei, extra)).astype(np.int64)
        sidx = sidx[np.argsort(rows_all, kind='stable')]
        sptr = np.zeros(len(lines) + 1, dtype=np.int64)
        sptr[1:] = np.cumsum(np.bincount(rows_all, minlength=len(lines)))
        return Zones(seq, nlive, sptr, sidx, cells)
