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
The part as the gripper planners see it: edges, centroid and radius in the local frame.

Local frame as everywhere in grasp3_core (vertices shifted to their mean and scaled to radius
1), so that every length tolerance is relative to the part.  Torques use the *area* centroid
``g`` and ``L``, the largest vertex distance from it (:mod:`grasp3_core.geometry.wrenches`).
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

from ._index import EdgeGrid, near_clearance, ragged
from .options import GripperOptions
from .._arrays import BoolArray, FloatArray, IntArray
from ..compiled import chosen, kernels
from ..geometry.segments import is_convex_polygon
from ..geometry.wrenches import part_frame
from ..polygon import Polygon
from ..tolerances import CONTACT_INSET, CONVEX_TOL, DIRECTION_PAD

__all__ = ['Part', 'allowed_parts', 'angle_window', 'chord_directions_meet', 'cone_forces',
           'force_hulls', 'part_of', 'sorted_angles', 'torque_slopes', 'wrenches_many']


@dataclass(frozen=True)
class Part:
    """
    Edges of a validated polygon in the local frame, and the gripper's lengths in it.

    Edge e runs from ``A[e]`` along the unit ``T[e]`` for ``ell[e]``; ``N[e]`` is its unit
    inner normal.  ``R``, ``open_lo``/``open_hi`` and ``rad_lo``/``rad_hi`` are the finger
    radius, opening and radius ranges divided by the polygon's scale.
    """

    polygon: Polygon
    P: FloatArray
    T: FloatArray
    N: FloatArray
    ell: FloatArray
    g: FloatArray
    L: float
    convex: bool
    a: float
    R: float
    open_lo: float
    open_hi: float
    rad_lo: float
    rad_hi: float
    grid: EdgeGrid | None = None

    @property
    def n(self) -> int:
        """Return the number of edges."""
        return len(self.P)

    @property
    def inset(self) -> float:
        """Return the least distance of a contact from its edge's ends (local units)."""
        return max(self.R, CONTACT_INSET)

    @property
    def A(self) -> FloatArray:
        """Return the edges' start vertices (local frame)."""
        return self.P

    def clearance(self, S0: FloatArray, S1: FloatArray, cap: FloatArray,
                  *skip: IntArray) -> tuple[FloatArray, int]:
        """
        Smallest signed separation of segments ``S0S1`` from the edges not in ``skip``.

        Capped at ``cap`` (finite, > 0; exact below it) and the number of segment-edge tests,
        from the edge grid (:func:`._index.near_clearance`).
        """
        grid = self.grid if self.grid is not None else EdgeGrid(self.P)
        sep, _, work = near_clearance(grid, S0, S1, cap, list(skip))
        return sep, work


def part_of(polygon: Polygon, o: GripperOptions) -> Part:
    """Build the local-frame view of ``polygon`` for the options ``o`` (already checked)."""
    P = polygon.local
    D = np.roll(P, -1, axis=0) - P
    ell = np.hypot(D[:, 0], D[:, 1])
    T = D / ell[:, None]
    N = polygon.orientation * np.column_stack((-T[:, 1], T[:, 0]))
    frame = part_frame(P)
    s = polygon.scale
    convex = is_convex_polygon(P, CONVEX_TOL)
    return Part(polygon=polygon, P=P, T=T, N=N, ell=ell, g=np.array(frame.centroid),
                L=frame.radius, convex=convex, a=math.atan(o.mu),
                R=o.finger_radius / s, open_lo=o.min_opening / s, open_hi=o.max_opening / s,
                rad_lo=o.min_radius / s, rad_hi=o.max_radius / s,
                grid=None if convex else EdgeGrid(P))


def cone_forces(part: Part, n: FloatArray) -> FloatArray:
    """Return the friction-cone edges of contacts with unit inner normals ``n`` (..., 2, 2)."""
    c, s = math.cos(part.a), math.sin(part.a)
    perp = np.stack((-n[..., 1], n[..., 0]), axis=-1)
    out: FloatArray = np.stack((c * n + s * perp, c * n - s * perp), axis=-2)
    return out


def wrenches_many(part: Part, p: FloatArray, n: FloatArray) -> FloatArray:
    """
    Cone-edge wrenches of B grasps of k contacts: (B, k, 2) points and normals -> (B, 2k, 3).

    Torques about the area centroid, divided by ``L`` (:func:`grasp3_core.geometry.wrenches.\
cone_wrenches` for one grasp); contact k's two cone edges are rows ``2k`` and ``2k + 1``.
    """
    F = cone_forces(part, n)                                            # (B, k, 2, 2)
    r = (p - part.g)[:, :, None, :]
    tau = (r[..., 0] * F[..., 1] - r[..., 1] * F[..., 0]) / part.L
    W = np.concatenate((F, tau[..., None]), axis=-1)
    out: FloatArray = W.reshape(len(p), -1, 3)
    return out


def torque_slopes(part: Part, n: FloatArray, dp: FloatArray) -> FloatArray:
    """
    Torque slopes of the cone-edge wrenches when the contacts move: (B, 2k, d).

    ``n`` (B, k, 2) are the contacts' normals (fixed: a contact keeps its edge), ``dp``
    (B, k, d, 2) the derivative of each contact's position along each of d parameters; the
    row order is that of :func:`wrenches_many`.
    """
    F = cone_forces(part, n)                                            # (B, k, 2, 2)
    cross = (dp[:, :, None, :, 0] * F[:, :, :, None, 1]
             - dp[:, :, None, :, 1] * F[:, :, :, None, 0]) / part.L    # (B, k, 2, d)
    out: FloatArray = cross.reshape(len(n), -1, dp.shape[2])
    return out


def force_hulls(part: Part, n: FloatArray) -> FloatArray:
    """Return the cone-edge forces of B grasps of k contacts, (B, k, 2) normals -> (B, 2k, 2)."""
    out: FloatArray = cone_forces(part, n).reshape(len(n), -1, 2)
    return out


def allowed_parts(part: Part) -> tuple[FloatArray, FloatArray]:
    """Return the ends ``(S0, S1)`` of each edge's allowed part (``inset`` from its ends)."""
    S0 = part.A + part.inset * part.T
    S1 = part.A + (part.ell - part.inset)[:, None] * part.T
    return S0, S1


def chord_directions_meet(part: Part, ea: IntArray, eb: IntArray, centre: FloatArray,
                          half: FloatArray, compiled: bool | None = None) -> BoolArray:
    """
    Tell whether some chord from edge ``ea``'s allowed part to edge ``eb``'s points in an arc.

    The chords ``q - p`` (``p`` on ``ea``, ``q`` on ``eb``) fill the parallelogram
    ``D = [eb] - [ea]``; their directions are an arc narrower than pi unless D holds the
    origin (then every direction, True).  The test is whether that arc meets the open arc of
    directions ``centre +- half`` (``half < pi / 2``), with ``DIRECTION_PAD`` slack: a
    necessary condition of the friction-cone rules, so pruning by it loses nothing.  In C++
    when the extension is built (``compiled=None``; True requires it, False is numpy) but
    for the angles (numpy's ``arctan2`` for both): the same answers.
    """
    S0, S1 = allowed_parts(part)
    native = chosen(compiled, kernels, 'chord-direction test')
    if native is not None and len(ea):
        Y, X, holds = native.chord_corners(S0, S1, ea, eb, DIRECTION_PAD)
        out: BoolArray = native.chord_arcs(
            np.arctan2(Y, X), holds, np.broadcast_to(centre, ea.shape),
            np.broadcast_to(half, ea.shape), DIRECTION_PAD)
        return out
    C = 0.5 * (S0[eb] + S1[eb]) - 0.5 * (S0[ea] + S1[ea])
    hA, hB = 0.5 * (S1[eb] - S0[eb]), -0.5 * (S1[ea] - S0[ea])
    corners = [C + sa * hA + sb * hB for sa in (-1.0, 1.0) for sb in (-1.0, 1.0)]
    # the origin in D (or on its boundary): C = -alpha hA - beta hB with |alpha|, |beta| <= 1
    det = hA[:, 0] * hB[:, 1] - hA[:, 1] * hB[:, 0]
    safe = np.where(det != 0, det, 1.0)
    alpha = -(C[:, 0] * hB[:, 1] - C[:, 1] * hB[:, 0]) / safe
    beta = -(hA[:, 0] * C[:, 1] - hA[:, 1] * C[:, 0]) / safe
    slack = 1.0 + DIRECTION_PAD
    holds = (det == 0) | (np.abs(alpha) <= slack) & (np.abs(beta) <= slack)
    ref = np.arctan2(C[:, 1], C[:, 0])
    rel = np.stack([_wrap_angle(np.arctan2(c[:, 1], c[:, 0]) - ref) for c in corners])
    lo, hi = rel.min(axis=0), rel.max(axis=0)
    mid, width = ref + 0.5 * (lo + hi), 0.5 * (hi - lo)
    gap = np.abs(_wrap_angle(centre - mid))
    out = holds | (gap < half + width + DIRECTION_PAD)
    return out


def _wrap_angle(x: FloatArray) -> FloatArray:
    out: FloatArray = (x + math.pi) % (2 * math.pi) - math.pi
    return out


def sorted_angles(angle: FloatArray) -> tuple[FloatArray, IntArray]:
    """
    Return the angles sorted and repeated over three turns, and the index of each.

    ``(ext, idx)``: every window ``[t - w, t + w]`` with ``|t| <= 2 pi``, ``w < pi`` is a
    contiguous slice found by bisection (the rotating sweep over the sorted normals).
    """
    order = np.argsort(angle)
    two_pi = 2 * math.pi
    ext = np.concatenate((angle[order] - two_pi, angle[order], angle[order] + two_pi))
    idx: IntArray = np.concatenate((order, order, order)).astype(np.intp)
    return ext, idx


def angle_window(angle: FloatArray, ext: FloatArray, idx: IntArray, base: IntArray, g: float,
                 w: float) -> tuple[IntArray, IntArray]:
    """
    Return ``(row, item)`` pairs of items whose angles differ by ``g +- w``.

    For each ``base`` item, the items whose angle lies in ``angle[base] + g +- w`` (closed;
    ``w < pi``, so each pair once), from :func:`sorted_angles`, sorted.
    """
    a0 = np.searchsorted(ext, angle[base] + g - w)
    a1 = np.searchsorted(ext, angle[base] + g + w, side='right')
    row, pos = ragged(a0, a1 - a0)
    # a window narrower than a turn holds each item at most once: no duplicates to remove
    # the pairs are distinct: sorting one key each gives lexsort's order
    n = max(len(angle), 1)
    key = np.sort(base[row].astype(np.int64) * n + idx[pos])
    return (key // n).astype(np.intp), (key % n).astype(np.intp)
