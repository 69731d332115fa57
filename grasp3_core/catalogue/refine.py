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
Robust refinement of many poses at once: batched Gauss-Newton on point-to-line residuals.

Each hypothesis moves the observed points into its model's frame; every step finds each
point's nearest point on the model's outline, weights it by Tukey's biweight at a robust
scale, and solves one 3x3 system per hypothesis (rotation about the centroid, shift).
docs/catalogue.md, "Method".
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .budget import BATCH_PAIRS, TUKEY_C
from .fit import Shape
from .pose import Pose
from .shape import nearest, Segments
from .._arrays import FloatArray, IntArray
from ..tolerances import FIT_DAMPING, FIT_NOISE_FLOOR, FIT_STEP_OF_NOISE, FIT_STEP_TOL, TINY

__all__ = ['refine']


def refine(points: FloatArray, shapes: Sequence[Shape], poses: Sequence[Pose], *,
           iterations: int, coarse: bool = False) -> list[tuple[Pose, FloatArray]]:
    """
    Refine each pose so that the observed points lie on its model's outline.

    ``poses[h]`` places ``shapes[h]``; ``points`` (k, 2) are the observation's.  Returns the
    refined poses and each one's point distances (k,).
    Gauss-Newton on the residual of each point along the direction to its nearest point of
    the outline (point-to-line on an edge, point-to-point at a corner), weighted by Tukey's
    biweight at TUKEY_C robust scales (1.4826 median distance, at least FIT_NOISE_FLOOR of
    the radius): outliers and a missing patch get no weight.  At most ``iterations`` steps;
    a hypothesis stops when a step moves its part by less than FIT_STEP_TOL of its radius
    or FIT_STEP_OF_NOISE of its scale.  ``coarse`` uses the simplified outlines.  The distances
    are those of the last step's start (the final pose moved less than its stopping bound).
    """
    H, k = len(shapes), len(points)
    batch = _Edges([s.coarse if coarse else s.segments for s in shapes], k)
    A = np.empty((H, 2, 2))
    b = np.empty((H, 2))
    for h, pose in enumerate(poses):
        inv = pose.inverse()
        A[h], b[h] = inv.matrix, inv.translation
    centers = np.stack([s.center for s in shapes])
    radii = np.array([max(s.radius, TINY) for s in shapes])
    dist = np.zeros((H, k))
    active = np.arange(H)
    for _ in range(iterations):
        if not len(active):
            break
        Q = np.einsum('hij,kj->hki', A[active], points) + b[active][:, None, :]
        d, foot, direction = batch.nearest(Q, active)
        dist[active] = d
        omega, v, scale = _steps(Q, d, foot, direction, centers[active], radii[active])
        c, s = np.cos(omega), np.sin(omega)
        R = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)
        ctr = centers[active]
        A[active] = R @ A[active]
        b[active] = np.einsum('hij,hj->hi', R, b[active] - ctr) + ctr + v
        moved = np.abs(omega) * radii[active] + np.hypot(v[:, 0], v[:, 1])
        done = moved < np.maximum(FIT_STEP_TOL * radii[active], FIT_STEP_OF_NOISE * scale)
        active = active[~done]
    out = []
    for h in range(H):
        At = A[h].T
        out.append((Pose.from_matrix(At, -At @ b[h]), dist[h]))
    return out


class _Edges:
    """The hypotheses' outlines as padded (H, m) arrays, or one by one when too many pairs."""

    def __init__(self, segs: list[Segments], k: int) -> None:
        self.segs = segs
        m = max(len(s.x) for s in segs)
        self.batched = len(segs) * k * m <= BATCH_PAIRS
        if self.batched:
            self.X, self.Y, self.DX, self.DY, self.INV = (
                np.stack([_padded(getattr(s, f), m) for s in segs])
                for f in ('x', 'y', 'dx', 'dy', 'inv'))

    def nearest(self, Q: FloatArray, rows: IntArray) -> tuple[FloatArray, FloatArray,
                                                              FloatArray]:
        """
        Return the nearest outline points of ``Q`` (h, k, 2), row i on outline ``rows[i]``.

        The distances (h, k), the feet (h, k, 2) and the directions of the edges hit
        (h, k, 2).
        """
        if not self.batched:
            parts = [nearest(Q[i], self.segs[h]) for i, h in enumerate(rows)]
            dirs = [np.column_stack([self.segs[h].dx[p[2]], self.segs[h].dy[p[2]]])
                    for h, p in zip(rows, parts)]
            return (np.stack([p[0] for p in parts]), np.stack([p[1] for p in parts]),
                    np.stack(dirs))
        X, Y, DX, DY = (a[rows][:, None, :] for a in (self.X, self.Y, self.DX, self.DY))
        ex = Q[..., 0:1] - X
        ey = Q[..., 1:2] - Y
        t = np.clip((ex * DX + ey * DY) * self.INV[rows][:, None, :], 0.0, 1.0)
        ex -= t * DX
        ey -= t * DY
        d2 = ex * ex + ey * ey
        j = np.argmin(d2, axis=2)[..., None]
        tj = np.take_along_axis(t, j, axis=2)[..., 0]
        dx, dy = (np.take_along_axis(a[rows], j[..., 0], axis=1)
                  for a in (self.DX, self.DY))
        x0, y0 = (np.take_along_axis(a[rows], j[..., 0], axis=1) for a in (self.X, self.Y))
        foot = np.stack([x0 + tj * dx, y0 + tj * dy], -1)
        return np.sqrt(np.take_along_axis(d2, j, axis=2)[..., 0]), foot, np.stack([dx, dy], -1)


def _padded(a: FloatArray, m: int) -> FloatArray:
    """Return ``a`` padded to length ``m`` with its last element (a repeated edge)."""
    return a if len(a) == m else np.concatenate([a, np.full(m - len(a), a[-1])])


def _steps(Q: FloatArray, dist: FloatArray, foot: FloatArray, direction: FloatArray,
           centers: FloatArray, radii: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """One weighted Gauss-Newton step per hypothesis: ``(omega (H,), v (H, 2), scale (H,))``."""
    floor = FIT_NOISE_FLOOR * radii[:, None]
    E = Q - foot
    length = np.maximum(np.hypot(direction[..., 0], direction[..., 1]), TINY)
    normal = np.stack([-direction[..., 1], direction[..., 0]], -1) / length[..., None]
    far = dist > floor
    u = np.where(far[..., None], E / np.where(far, dist, 1.0)[..., None], normal)
    r = np.einsum('hki,hki->hk', u, E)
    scale = np.maximum(1.4826 * np.median(dist, axis=1), floor[:, 0])
    z = dist / (TUKEY_C * scale[:, None])
    w = np.where(z < 1, (1 - z * z) ** 2, 0.0)
    X = Q - centers[:, None, :]
    J = np.stack([(u[..., 1] * X[..., 0] - u[..., 0] * X[..., 1]) / radii[:, None],
                  u[..., 0], u[..., 1]], -1)
    Jw = J * w[..., None]
    M = np.einsum('hki,hkj->hij', Jw, J)
    M += (FIT_DAMPING * np.trace(M, axis1=1, axis2=2) + TINY)[:, None, None] * np.eye(3)
    x = np.linalg.solve(M, -np.einsum('hki,hk->hi', Jw, r)[..., None])[..., 0]
    return x[:, 0] / radii, x[:, 1:], scale
