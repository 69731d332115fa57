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
Signed separation of segments and a polygon's edges: the clearance tests of the hands.

``segment_separation(A, B)`` is the signed distance from the origin to the boundary of the
Minkowski difference ``A - B`` (a parallelogram): the distance between the segments when they
are disjoint, minus the depth of their crossing when they cross.  It is 1-Lipschitz in the
endpoints, so a planner can bound it over a whole cell of grasps (``docs/grippers.md``,
"Clearance").  Used for the jaws' approach paths and the squeezed chord of a parallel jaw.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .._arrays import BoolArray, FloatArray, IntArray
from ..tolerances import TINY

__all__ = ['is_convex_polygon', 'point_segment_distance', 'segment_separation',
           'separation_from_edges']


def point_segment_distance(X: npt.ArrayLike, A: npt.ArrayLike, B: npt.ArrayLike) -> FloatArray:
    """
    Distance from points ``X`` to closed segments ``AB`` (broadcast over leading axes).

    >>> float(point_segment_distance([0, 1], [-1, 0], [1, 0]))
    1.0
    """
    X, A, B = (np.asarray(v, dtype=float) for v in (X, A, B))
    D = B - A
    dd = np.einsum('...k,...k->...', D, D)
    t = np.clip(np.einsum('...k,...k->...', X - A, D) / np.maximum(dd, TINY), 0.0, 1.0)
    out: FloatArray = np.linalg.norm(X - A - t[..., None] * D, axis=-1)
    return out


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    out: FloatArray = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def segment_separation(A0: npt.ArrayLike, A1: npt.ArrayLike, B0: npt.ArrayLike,
                       B1: npt.ArrayLike) -> FloatArray:
    """
    Signed separation of closed segments ``A0A1`` and ``B0B1`` (broadcast over leading axes).

    Positive: their distance; zero: they touch; negative: they cross, and the value is minus
    the distance from the origin to the boundary of the parallelogram ``{a - b}`` (the shortest
    translation of one segment that separates them).  Parallel segments never cross (their
    difference has no interior): the value is their distance, ``>= 0``.

    >>> float(segment_separation([0, 0], [2, 0], [1, 1], [1, 3]))
    1.0
    >>> float(segment_separation([0, 0], [2, 0], [1, -1], [1, 3]))
    -1.0
    """
    A0, A1, B0, B1 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (A0, A1, B0, B1)))
    ax, ay, bx, by = A0[..., 0], A0[..., 1], A1[..., 0], A1[..., 1]
    cx, cy, dx, dy = B0[..., 0], B0[..., 1], B1[..., 0], B1[..., 1]
    ux, uy, vx, vy = bx - ax, by - ay, dx - cx, dy - cy          # the two directions
    uu, vv = np.maximum(ux * ux + uy * uy, TINY), np.maximum(vx * vx + vy * vy, TINY)
    d2 = np.minimum(np.minimum(_foot2(ax - cx, ay - cy, vx, vy, vv),
                               _foot2(bx - cx, by - cy, vx, vy, vv)),
                    np.minimum(_foot2(cx - ax, cy - ay, ux, uy, uu),
                               _foot2(dx - ax, dy - ay, ux, uy, uu)))
    # origin = o + alpha u + beta w  with  o = A0 - B0, w = B0 - B1 = -v
    ox, oy = ax - cx, ay - cy
    det = -(ux * vy - uy * vx)
    ok = np.abs(det) > TINY
    safe = np.where(ok, det, 1.0)
    alpha = (-vx * oy + vy * ox) / safe
    beta = (ox * uy - oy * ux) / safe
    inside = ok & (alpha > 0) & (alpha < 1) & (beta > 0) & (beta < 1)
    depth = np.minimum(np.minimum(alpha, 1 - alpha) * np.abs(det) / np.sqrt(vv),
                       np.minimum(beta, 1 - beta) * np.abs(det) / np.sqrt(uu))
    out: FloatArray = np.where(inside, -depth, np.sqrt(d2))
    return out


def _foot2(px: FloatArray, py: FloatArray, ux: FloatArray, uy: FloatArray,
           uu: FloatArray) -> FloatArray:
    """Squared distance from points ``(px, py)`` (relative to a segment's start) to it."""
    t = np.clip((px * ux + py * uy) / uu, 0.0, 1.0)
    ex, ey = px - t * ux, py - t * uy
    out: FloatArray = ex * ex + ey * ey
    return out


def separation_from_edges(S0: FloatArray, S1: FloatArray, P: FloatArray,
                          skip: list[IntArray | None], chunk: int = 4096) -> FloatArray:
    """
    Smallest :func:`segment_separation` of segments ``S0S1`` (B, 2) from the edges of ``P``.

    Edge ``e`` joins ``P[e]`` to ``P[(e + 1) % n]``.  ``skip`` lists (B,) integer arrays of
    edges to leave out per segment (None entries are ignored).  Work O(B n), in chunks of
    ``chunk`` segments (memory O(chunk n)).  ``+inf`` when every edge is skipped.
    """
    E0, E1 = P, np.roll(P, -1, axis=0)
    n = len(P)
    out = np.empty(len(S0))
    cols = np.arange(n)
    for a in range(0, len(S0), chunk):
        b = min(a + chunk, len(S0))
        sep = segment_separation(S0[a:b, None, :], S1[a:b, None, :], E0[None], E1[None])
        drop: BoolArray = np.zeros(sep.shape, dtype=bool)
        for sk in skip:
            if sk is not None:
                drop |= cols[None, :] == np.asarray(sk)[a:b, None]
        out[a:b] = np.min(np.where(drop, np.inf, sep), axis=1) if n else np.inf
    return out


def is_convex_polygon(P: npt.ArrayLike, tol: float) -> bool:
    """
    Tell whether a simple polygon (either orientation) has no reflex vertex.

    Turns within ``tol`` (cross product of unit edge directions) of straight count as convex.

    >>> is_convex_polygon([[0, 0], [1, 0], [1, 1], [0, 1]], 0.0)
    True
    """
    V = np.asarray(P, dtype=float)
    D = np.roll(V, -1, axis=0) - V
    D = D / np.linalg.norm(D, axis=1)[:, None]
    turn = _cross(D, np.roll(D, -1, axis=0))
    orient = np.sign(np.sum(_cross(V, np.roll(V, -1, axis=0))))
    return bool(np.all(orient * turn >= -tol))
