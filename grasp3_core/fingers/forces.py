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
Contact forces of a form-closure grasp against its worst unit disturbance.

The worst unit disturbance of m unit normal wrenches with hull H (origin inside) is
``d = -nu``, nu the outward unit normal of the facet of H nearest the origin (at distance
epsilon): resisting it needs ``sum f_j w_j = nu`` with ``f >= 0``, and the least total force
that does so is ``1 / epsilon``, reached on that facet's vertices.  Solved exactly by trying
every set of three wrenches (m <= 6: at most 20 small systems); docs/fingers.md.
"""

from __future__ import annotations

import itertools

import numpy as np

from .._arrays import FloatArray
from ..tolerances import FORCE_RESIDUAL_TOL, HULL_TOL

__all__ = ['nearest_facet', 'resisting_forces']


def nearest_facet(W: FloatArray) -> tuple[FloatArray, float]:
    """
    Return ``(nu, offset)``: the outward unit normal and offset of the facet nearest the origin.

    Facets are the planes through three of the points with every point on one side (within
    :data:`~grasp3_core.tolerances.HULL_TOL` of the spread); ties go to the first triple in
    lexicographic order.  The origin must be inside the hull (offset > 0).

    >>> W = np.vstack((np.eye(3), -np.eye(3)))
    >>> nu, off = nearest_facet(W)
    >>> np.round(nu * 3 ** 0.5, 9).tolist(), round(off * 3 ** 0.5, 9)
    ([1.0, 1.0, 1.0], 1.0)
    """
    spread = float(np.max(np.linalg.norm(W - W.mean(axis=0), axis=1)))
    tol = HULL_TOL * spread
    best: tuple[FloatArray, float] | None = None
    for a, b, c in itertools.combinations(range(len(W)), 3):
        n = np.cross(W[b] - W[a], W[c] - W[a])
        length = float(np.linalg.norm(n))
        if length <= HULL_TOL * spread ** 2:
            continue
        n = n / length
        off = float(n @ W[a])
        side = W @ n - off
        if np.all(side <= tol):
            cand = (n, off)
        elif np.all(side >= -tol):
            cand = (-n, -off)
        else:
            continue
        if best is None or cand[1] < best[1]:
            best = cand
    if best is None or best[1] <= 0:
        raise ValueError('the origin is not inside the hull of the wrenches')
    return best


def resisting_forces(W: FloatArray) -> tuple[FloatArray, FloatArray, float]:
    """
    Return ``(forces, disturbance, residual)`` of m wrenches holding the part.

    ``forces`` (m,) are >= 0 with ``sum_j forces[j] W[j] = -disturbance``, the least total
    force doing so (``1 / epsilon``); ``disturbance`` (3,) is the worst unit disturbance
    wrench ``-nu`` (:func:`nearest_facet`); ``residual`` the norm of the balance's error,
    at most ``FORCE_RESIDUAL_TOL`` times the forces' scale ``max(1, sum f max|w|)``: the
    rounding of a solve grows with its solution, and near-flat sets (small epsilon) need
    large forces.

    >>> W = np.vstack((np.eye(3), -np.eye(3)))
    >>> f, d, res = resisting_forces(W)
    >>> np.round(f * 3 ** 0.5, 9).tolist(), res < 1e-12
    ([1.0, 1.0, 1.0, 0.0, 0.0, 0.0], True)
    """
    nu, _ = nearest_facet(W)
    m = len(W)
    best: FloatArray | None = None
    for trio in itertools.combinations(range(m), 3):
        A = W[list(trio)].T                     # columns: the three wrenches
        scale = float(np.abs(A).max())
        # a flat triple (collinear wrenches) spans no facet; its determinant, the facet's
        # offset times its area, is small also when the origin is near the facet (small
        # epsilon), which is no reason to skip it
        area = float(np.linalg.norm(np.cross(A[:, 1] - A[:, 0], A[:, 2] - A[:, 0])))
        if area <= HULL_TOL * scale ** 2 or float(np.linalg.det(A)) == 0.0:
            continue
        f3 = np.linalg.solve(A, nu)
        # rounding grows with the forces (their sum is 1 / epsilon): relative tolerances
        size = max(1.0, float(np.abs(f3).max()))
        if np.any(f3 < -FORCE_RESIDUAL_TOL * size):
            continue
        f = np.zeros(m)
        f[list(trio)] = np.maximum(f3, 0.0)
        if best is None or f.sum() < best.sum() - FORCE_RESIDUAL_TOL * size:
            best = f
    if best is None:
        raise ValueError('no non-negative forces balance the worst disturbance')
    residual = float(np.linalg.norm(best @ W - nu))
    allowed = FORCE_RESIDUAL_TOL * max(1.0, float(best.sum()) * float(np.abs(W).max()))
    if residual > allowed:
        raise ValueError(f'the contact forces leave a residual of {residual:.3g}')
    return best, -nu, residual
