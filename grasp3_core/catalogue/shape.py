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
Shape measures of outlines for recognition: area, centroid, angular signature, samples.

The angular signature is the area (and polar moment) of the part in each of ``B`` wedges around
its centroid, computed exactly per edge; its Fourier magnitudes are the rotation- and
mirror-invariant descriptor of the index, its circular correlation gives candidate rotations.
Derivation and why region integrals (not boundary ones): docs/catalogue.md, "Method".
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Sequence

import numpy as np
import numpy.typing as npt

from .._arrays import FloatArray, IntArray
from ..tolerances import TINY

__all__ = ['Segments', 'Signature', 'area_centroid', 'nearest', 'resample', 'ring_segments',
           'segments_of', 'signature', 'signatures']


def ring_segments(V: npt.ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Return the edges of the closed ring ``V`` (n, 2): start points and end points (n, 2)."""
    P = np.asarray(V, dtype=float)
    return P, np.roll(P, -1, axis=0)


def area_centroid(V: npt.ArrayLike) -> tuple[float, FloatArray]:
    """
    Return the signed area (> 0 counter-clockwise) and the area centroid of the ring ``V``.

    Computed about the vertex mean (for rounding); the centroid of a zero-area ring is the
    vertex mean.

    >>> a, c = area_centroid([[0, 0], [2, 0], [2, 1], [0, 1]])
    >>> a, c.tolist()
    (2.0, [1.0, 0.5])
    """
    P = np.asarray(V, dtype=float)
    m = P.mean(axis=0)
    A, B = ring_segments(P - m)
    cross = A[:, 0] * B[:, 1] - A[:, 1] * B[:, 0]
    area = 0.5 * float(cross.sum())
    if abs(area) <= TINY:
        return area, m
    c = ((A + B) * cross[:, None]).sum(axis=0) / (6.0 * area)
    return area, m + c


@dataclass(frozen=True)
class Signature:
    """
    The angular signature of a region around its centroid.

    ``area[k]`` is the area of the part inside the wedge of directions
    ``[2 pi k / B, 2 pi (k + 1) / B)`` from ``center``, and ``moment[k]`` its polar moment
    ``∫ r^2 dA`` there; both sum to the totals (``total_area``, ``total_moment``).  Signed as
    the ring's orientation, then divided by it, so both orientations give the same signature.
    """

    center: FloatArray
    area: FloatArray
    moment: FloatArray
    total_area: float
    total_moment: float


def signature(V: npt.ArrayLike, bins: int) -> Signature:
    """
    Return the angular :class:`Signature` of the ring ``V`` (n, 2) in ``bins`` wedges.

    Exact: each edge ``ab`` adds, to every wedge its directions cross, the area between the
    two rays on its line, ``d (l2 - l1) / 2`` (``d`` the signed distance of the line from the
    centre, ``l`` the position along it), and the moment ``[d^3 l + d l^3 / 3] / 4``.  Work
    O(n + bins x the winding of the boundary around the centre).

    >>> s = signature([[-1, -1], [1, -1], [1, 1], [-1, 1]], 4)
    >>> s.area.round(12).tolist(), round(s.total_moment, 12)
    ([1.0, 1.0, 1.0, 1.0], 2.666666666667)
    """
    centers, area, moment = signatures([np.asarray(V, dtype=float)], bins)
    return Signature(center=centers[0], area=area[0], moment=moment[0],
                     total_area=float(area[0].sum()), total_moment=float(moment[0].sum()))


def signatures(rings: Sequence[FloatArray],
               bins: int) -> tuple[FloatArray, FloatArray, FloatArray]:
    """
    Return the centroids, area signatures and moment signatures of N rings: (N, 2), (N, B).

    As :func:`signature` computes them, for many rings in one vectorised pass.
    """
    n = np.array([len(r) for r in rings])
    start = np.concatenate([[0], np.cumsum(n)[:-1]])
    rid = np.repeat(np.arange(len(rings)), n)
    P = np.concatenate(rings)
    nxt = np.arange(len(P)) + 1
    nxt[start + n - 1] = start
    mean = np.column_stack([np.bincount(rid, P[:, c]) for c in (0, 1)]) / n[:, None]
    A, B = P - mean[rid], P[nxt] - mean[rid]
    cross = A[:, 0] * B[:, 1] - A[:, 1] * B[:, 0]
    area = 0.5 * np.bincount(rid, cross, minlength=len(rings))
    safe = np.where(np.abs(area) > TINY, area, 1.0)
    c = mean + np.column_stack([np.bincount(rid, (A[:, q] + B[:, q]) * cross,
                                            minlength=len(rings)) for q in (0, 1)]) \
        / (6.0 * safe[:, None]) * (np.abs(area) > TINY)[:, None]
    A, B = P - c[rid], P[nxt] - c[rid]
    D = B - A
    length = np.hypot(D[:, 0], D[:, 1])
    t = D / np.maximum(length, TINY)[:, None]
    d = A[:, 0] * t[:, 1] - A[:, 1] * t[:, 0]             # signed distance of the edge line
    phi_a = np.arctan2(A[:, 1], A[:, 0])
    delta = np.arctan2(A[:, 0] * B[:, 1] - A[:, 1] * B[:, 0],
                       A[:, 0] * B[:, 0] + A[:, 1] * B[:, 1])   # turn from a to b, (-pi, pi]
    keep = np.flatnonzero(np.abs(d) * length > TINY)
    lo = np.mod(np.where(delta >= 0, phi_a, phi_a + delta), 2 * math.pi)[keep]
    span = np.abs(delta)[keep]
    w = 2 * math.pi / bins
    k0 = np.floor(lo / w).astype(np.intp)
    count = np.floor((lo + span) / w).astype(np.intp) - k0 + 1
    piece = np.repeat(np.arange(len(lo)), count)
    k = k0[piece] + (np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count))
    x1 = np.maximum(lo[piece], k * w)
    x2 = np.minimum(lo[piece] + span[piece], (k + 1) * w)
    sel = keep[piece]
    l1 = _position(x1, t[sel], d[sel])
    l2 = _position(x2, t[sel], d[sel])
    ds = d[sel]
    # Along the edge's direction l increases, so the piece's signed area is d |l2 - l1| / 2
    # (negative where the boundary turns clockwise around the centre).
    da = 0.5 * ds * np.abs(l2 - l1)
    dm = 0.25 * ds * np.abs(ds ** 2 * (l2 - l1) + (l2 ** 3 - l1 ** 3) / 3.0)
    cell = rid[sel] * bins + k % bins
    sign = np.where(area < 0, -1.0, 1.0)[:, None]
    size = len(rings) * bins
    return (c, sign * np.bincount(cell, da, minlength=size).reshape(len(rings), bins),
            sign * np.bincount(cell, dm, minlength=size).reshape(len(rings), bins))


def _position(x: FloatArray, t: FloatArray, d: FloatArray) -> FloatArray:
    """Position along each edge line (from its foot) where the ray at angle ``x`` meets it."""
    ux, uy = np.cos(x), np.sin(x)
    # The ray r u meets the line {p : p x t = d} at r = d / (u x t); there l = r u . t.
    cross = ux * t[:, 1] - uy * t[:, 0]
    r = d / np.where(np.abs(cross) > TINY, cross, TINY)
    out: FloatArray = r * (ux * t[:, 0] + uy * t[:, 1])
    return out


def resample(V: npt.ArrayLike, count: int) -> tuple[FloatArray, FloatArray]:
    """
    Return ``count`` points evenly spaced by arc length along the ring ``V``, and weights.

    Each weight is a point's share of the perimeter (they sum to it).  The first point is
    vertex 0.

    >>> P, w = resample([[0, 0], [1, 0], [1, 1], [0, 1]], 8)
    >>> P.tolist()[:3], float(w.sum())
    ([[0.0, 0.0], [0.5, 0.0], [1.0, 0.0]], 4.0)
    """
    A, B = ring_segments(V)
    length = np.hypot(*(B - A).T)
    cum = np.concatenate(([0.0], np.cumsum(length)))
    total = float(cum[-1])
    s = np.arange(count) * (total / count)
    e = np.clip(np.searchsorted(cum, s, side='right') - 1, 0, len(length) - 1)
    f = (s - cum[e]) / np.maximum(length[e], TINY)
    out: FloatArray = A[e] + f[:, None] * (B[e] - A[e])
    return out, np.full(count, total / count)


@dataclass(frozen=True, eq=False)
class Segments:
    """
    The edges of a ring, grouped for nearest-point queries.

    Edge ``i`` runs from ``(x[i], y[i])`` along ``(dx[i], dy[i])``; ``inv[i]`` is the
    reciprocal of its squared length (contiguous arrays, one per coordinate, for speed).
    The edges are grouped in runs of ``run`` consecutive edges, each with its bounding box
    ``lo``, ``hi`` (r, 2).
    """

    x: FloatArray
    y: FloatArray
    dx: FloatArray
    dy: FloatArray
    inv: FloatArray
    run: int
    lo: FloatArray
    hi: FloatArray

    @property
    def lengths(self) -> FloatArray:
        """Return the length of every edge, an (m,) array."""
        out: FloatArray = np.hypot(self.dx, self.dy)
        return out


#: Count.  Edges per run of :class:`Segments`, and runs searched per query before the
#: exactness check (docs/catalogue.md, "Speed").
_RUN = 16
_RUNS_SEARCHED = 3


def segments_of(V: npt.ArrayLike) -> Segments:
    """Return the :class:`Segments` of the ring ``V`` (n, 2)."""
    S0, S1 = ring_segments(V)
    D = S1 - S0
    m = len(S0)
    runs = -(-m // _RUN)
    pad = np.concatenate([np.arange(m), np.full(runs * _RUN - m, m - 1)]).reshape(runs, _RUN)
    lo = np.minimum(S0[pad], S1[pad]).min(axis=1)
    hi = np.maximum(S0[pad], S1[pad]).max(axis=1)
    return Segments(x=S0[:, 0].copy(), y=S0[:, 1].copy(), dx=D[:, 0].copy(), dy=D[:, 1].copy(),
                    inv=1.0 / np.maximum(D[:, 0] ** 2 + D[:, 1] ** 2, TINY), run=_RUN,
                    lo=lo, hi=hi)


def _closest(qx: FloatArray, qy: FloatArray, ax: FloatArray, ay: FloatArray, dx: FloatArray,
             dy: FloatArray, inv: FloatArray) -> tuple[FloatArray, IntArray, FloatArray]:
    """
    Return each point's least squared distance to the edges, its column and its ``t``.

    Points ``(qx, qy)`` (k, 1), edges ``a + t d`` for ``t`` in [0, 1] (k or 1, j).
    """
    ex = qx - ax
    ey = qy - ay
    t = np.clip((ex * dx + ey * dy) * inv, 0.0, 1.0)
    ex -= t * dx
    ey -= t * dy
    d2 = ex * ex + ey * ey
    j = np.argmin(d2, axis=1)
    r = np.arange(len(j))
    return d2[r, j], j, t[r, j]


def _feet(segs: Segments, seg: IntArray, t: FloatArray) -> FloatArray:
    return np.column_stack([segs.x[seg] + t * segs.dx[seg], segs.y[seg] + t * segs.dy[seg]])


def nearest(Q: FloatArray, segs: Segments,
            chunk: int = 1 << 15) -> tuple[FloatArray, FloatArray, IntArray]:
    """
    Return each point's nearest point on ``segs``: distances, feet and edges.  Exact.

    For the points ``Q`` (k, 2): the distances (k,), the feet (k, 2) and the edges (k,; ties
    to the lowest index).

    Few edges: every edge, in blocks of about ``chunk`` pairs.  Many: each point searches
    the runs of edges whose boxes are nearest (a lower bound of the distance); a point whose
    answer is not nearer than the next box's bound searches every edge.  Work O(k (r + 48))
    when the bound holds, O(k m) at worst.

    >>> d, f, s = nearest(np.array([[0.5, 2.0]]), segments_of([[0, 0], [1, 0], [1, 1]]))
    >>> d.tolist(), f.tolist(), s.tolist()
    ([1.118033988749895], [[1.0, 1.0]], [1])
    """
    Q = np.asarray(Q, dtype=float)
    runs = len(segs.lo)
    if runs <= 2 * _RUNS_SEARCHED:
        return _nearest_all(Q, segs, np.arange(len(Q)), chunk)
    qx, qy = Q[:, 0:1], Q[:, 1:2]
    ex = np.maximum(np.maximum(segs.lo[:, 0] - qx, qx - segs.hi[:, 0]), 0.0)
    ey = np.maximum(np.maximum(segs.lo[:, 1] - qy, qy - segs.hi[:, 1]), 0.0)
    bound = ex * ex + ey * ey
    order = np.argpartition(bound, _RUNS_SEARCHED, axis=1)
    r = np.arange(len(Q))
    nxt = bound[r, order[:, _RUNS_SEARCHED]]
    chosen = np.sort(order[:, :_RUNS_SEARCHED], axis=1)       # ties to the lowest index
    idx = np.minimum((chosen[:, :, None] * segs.run + np.arange(segs.run)).reshape(len(Q), -1),
                     len(segs.x) - 1)
    d2, j, t = _closest(qx, qy, segs.x[idx], segs.y[idx], segs.dx[idx], segs.dy[idx],
                        segs.inv[idx])
    seg = idx[r, j]
    dist, foot = np.sqrt(d2), _feet(segs, seg, t)
    redo = np.flatnonzero(d2 >= nxt)
    if len(redo):
        dist[redo], foot[redo], seg[redo] = _nearest_all(Q, segs, redo, chunk)
    return dist, foot, seg


def _nearest_all(Q: FloatArray, segs: Segments, rows: IntArray,
                 chunk: int) -> tuple[FloatArray, FloatArray, IntArray]:
    """:func:`nearest` of ``Q[rows]`` over every edge, in blocks of about ``chunk`` pairs."""
    step = max(1, chunk // max(1, len(segs.x)))
    d2 = np.empty(len(rows))
    seg = np.empty(len(rows), dtype=np.intp)
    t = np.empty(len(rows))
    for a in range(0, len(rows), step):
        b = slice(a, a + step)
        q = Q[rows[b]]
        d2[b], seg[b], t[b] = _closest(q[:, 0:1], q[:, 1:2], segs.x, segs.y, segs.dx, segs.dy,
                                       segs.inv)
    return np.sqrt(d2), _feet(segs, seg, t), seg
