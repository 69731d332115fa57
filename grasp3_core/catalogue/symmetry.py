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
The symmetry group of an outline: the rotations (and reflections) mapping it onto itself.

A finite group of planar isometries fixing the centroid is cyclic (``C_k``: k rotations) or
dihedral (``D_k``: k rotations and k mirror axes).  Found by vertex correspondence within a
tolerance, after dropping straight vertices, then snapped to exact angles ``2 pi m / k``.
docs/catalogue.md, "Symmetry".
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from .pose import Pose
from .shape import area_centroid
from .._arrays import FloatArray, IntArray
from ..tolerances import TINY

__all__ = ['drop_straight_vertices', 'symmetry_group']


def drop_straight_vertices(V: npt.ArrayLike, tol: float) -> FloatArray:
    """
    Return the ring ``V`` without its straight vertices.

    A vertex is straight when it lies within ``tol`` of the segment joining its neighbours;
    they are removed in rounds of non-adjacent local minima, so that no chain of nearly
    straight vertices is dropped by drift.  At least three vertices stay.

    >>> drop_straight_vertices([[0, 0], [1, 0], [2, 0], [2, 1]], 1e-9).tolist()
    [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0]]
    """
    P = np.asarray(V, dtype=float)
    while len(P) > 3:
        dev = _deviation(P)
        n = len(P)
        prev, nxt = np.roll(dev, 1), np.roll(dev, -1)
        idx = np.arange(n)
        # A local minimum (ties to the lower index) within tol; never two neighbours at once.
        pick = (dev <= tol) & ((dev < prev) | ((dev == prev) & (idx > 0))) & (dev <= nxt)
        pick &= ~(np.roll(pick, 1) & (idx > 0))
        if not pick.any():
            break
        keep = ~pick
        if keep.sum() < 3:
            keep[np.flatnonzero(pick)[:3 - int(keep.sum())]] = True
        P = P[keep]
    return P


def _deviation(P: FloatArray) -> FloatArray:
    """Distance of each vertex from the segment joining its two neighbours."""
    A, B = np.roll(P, 1, axis=0), np.roll(P, -1, axis=0)
    D = B - A
    dd = np.einsum('ij,ij->i', D, D)
    t = np.clip(np.einsum('ij,ij->i', P - A, D) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    out: FloatArray = np.hypot(*(P - A - t[:, None] * D).T)
    return out


def symmetry_group(V: npt.ArrayLike, tol: float, *, flips: bool) -> tuple[Pose, ...]:
    """
    Return the symmetries of the ring ``V`` (n, 2) as poses of its frame onto itself.

    The identity first, then the rotations, then (with ``flips``) the reflections.

    A motion is a symmetry when it maps every vertex (straight ones dropped within ``tol``)
    to within ``tol`` of the vertex it corresponds to, keeping the boundary's cyclic order
    (rotations) or reversing it (reflections).  The group found is snapped to exact angles:
    rotations by ``2 pi m / k`` about the area centroid, mirror axes ``pi / k`` apart.

    Parameters
    ----------
    V : (n, 2) array_like
        A simple polygon's vertices, in order.
    tol : float
        How close a symmetry must map every vertex (``V``'s units).
    flips : bool
        Also find the reflections.

    Returns
    -------
    tuple of Pose
        The k rotations (identity first), then with ``flips`` the k reflections, if any.

    Examples
    --------
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> len(symmetry_group(square, 1e-9, flips=False)), len(symmetry_group(square, 1e-9,
    ...                                                                    flips=True))
    (4, 8)

    """
    P = np.asarray(V, dtype=float)
    _, c = area_centroid(P)
    Q = drop_straight_vertices(P, tol) - c
    r = np.hypot(Q[:, 0], Q[:, 1])
    ref = int(np.argmax(r))
    radius = float(r[ref])
    angle_tol = tol / max(radius, TINY)
    k = _cyclic_order(Q, r, ref, tol, angle_tol)
    group = [_rotation(2 * math.pi * m / k, c) for m in range(k)]
    if flips:
        axes = _mirror_axes(Q, r, ref, tol)
        beta = _snapped_axis(axes, k, angle_tol)
        if beta is not None:
            group += [_reflection(beta + math.pi * m / k, c) for m in range(k)]
    return tuple(group)


def _candidates(r: FloatArray, ref: int, tol: float) -> IntArray:
    """Vertices as far from the centroid as the reference vertex, within ``tol``."""
    out: IntArray = np.flatnonzero(np.abs(r - r[ref]) <= tol)
    return out


def _cyclic_order(Q: FloatArray, r: FloatArray, ref: int, tol: float, angle_tol: float) -> int:
    """Return k: the largest cyclic group ``C_k`` of rotations mapping ``Q`` onto itself."""
    phi = math.atan2(Q[ref, 1], Q[ref, 0])
    found = []
    for j in _candidates(r, ref, tol):
        theta = math.atan2(Q[j, 1], Q[j, 0]) - phi
        R = _rot(theta)
        moved = Q @ R.T
        if np.max(np.hypot(*(moved - np.roll(Q, -(int(j) - ref), axis=0)).T)) <= tol:
            found.append(theta % (2 * math.pi))
    angles = np.array(found)
    for k in range(len(found), 1, -1):
        steps = 2 * math.pi * np.arange(k) / k
        gap = np.abs(np.remainder(angles[None, :] - steps[:, None] + math.pi, 2 * math.pi)
                     - math.pi)
        if np.all(gap.min(axis=1) <= angle_tol):
            return k
    return 1


def _mirror_axes(Q: FloatArray, r: FloatArray, ref: int, tol: float) -> list[float]:
    """Angles (mod pi) of the mirror axes through the centroid that map ``Q`` onto itself."""
    phi = math.atan2(Q[ref, 1], Q[ref, 0])
    axes = []
    for j in _candidates(r, ref, tol):
        beta = 0.5 * (phi + math.atan2(Q[j, 1], Q[j, 0]))
        M = _mirror(beta)
        moved = Q @ M.T
        # vertex ref + i goes to vertex j - i: the reversed ring, rolled
        target = np.roll(Q[::-1], (int(j) + ref + 1) % len(Q), axis=0)
        if np.max(np.hypot(*(moved - target).T)) <= tol:
            axes.append(beta % math.pi)
    return axes


def _snapped_axis(axes: list[float], k: int, angle_tol: float) -> float | None:
    """Return the first of k mirror axes ``pi / k`` apart if all k were found, else None."""
    if not axes:
        return None
    a = np.array(axes)
    # circular mean of the axes reduced modulo pi / k (the angle times 2k is then one point)
    z = np.exp(2j * k * a).mean()
    beta0 = (math.atan2(z.imag, z.real) / (2 * k)) % (math.pi / k)
    steps = (beta0 + math.pi * np.arange(k) / k)
    gap = np.abs(np.remainder(a[None, :] - steps[:, None] + math.pi / 2, math.pi) - math.pi / 2)
    if np.all(gap.min(axis=1) <= angle_tol):
        return float(beta0)
    return None


def _rot(theta: float) -> FloatArray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def _mirror(beta: float) -> FloatArray:
    c, s = math.cos(2 * beta), math.sin(2 * beta)
    return np.array([[c, s], [s, -c]])


def _rotation(theta: float, c: FloatArray) -> Pose:
    R = _rot(theta)
    return Pose.from_matrix(R, c - R @ c)


def _reflection(beta: float, c: FloatArray) -> Pose:
    M = _mirror(beta)
    return Pose.from_matrix(M, c - M @ c)
