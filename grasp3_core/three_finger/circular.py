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
The best triple of unit-circle points: the rotating algorithm (paper, section VI.B).

Given m directions (points of the unit circle, any order, duplicates allowed), find three
whose largest counter-clockwise gap ``alpha_max`` is smallest (``rho_con`` largest). For a
circular polygon or a fixed centre this is the whole problem (:mod:`.centered` feeds it the
active normals). Three pointers rotate forwards only: O(m) after the sort. The algorithm, its
invariant and its tie tolerance (within ``0.75 * RHO_TIE``): ``docs/circular.md``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .._values import plain
from ..geometry.metrics import alpha_max_of_angles
from ..geometry.slabs import TWO_PI
from ..tolerances import ALPHA_SLACK, FORCE_CLOSURE_EPS, RHO_TIE

__all__ = ['best_triple_on_circle']


def best_triple_on_circle(angles: npt.ArrayLike, *, closure_eps: float = FORCE_CLOSURE_EPS,
                          ) -> tuple[float, tuple[int, int, int]] | None:
    """
    Find the three directions with the smallest largest gap, in O(m) after a sort.

    Parameters
    ----------
    angles : array-like, shape (m,)
        Directions in radians (any real values; taken modulo 2*pi), any
        order, duplicates allowed.
    closure_eps : float
        Force closure needs ``alpha_max < pi - closure_eps`` (pass
        ``slabs.closure_eps`` for a polygon's normals).

    Returns
    -------
    (rho_con, (i, j, k)) or None
        The largest residual radius ``rho_con = cos(alpha_max / 2)`` over
        triples of distinct indices (``alpha_max`` = the triple's largest
        counter-clockwise gap, minimised), and such a triple (indices into
        ``angles``, ascending), as :func:`~grasp3_core.three_finger.brute.brute_optimal_triples`
        reports its optimum; None if no triple has
        ``alpha_max < pi - closure_eps`` (no force closure), in particular
        when ``m < 3``.

    Examples
    --------
    >>> import numpy as np
    >>> rho, triple = best_triple_on_circle(np.radians([0, 90, 180, 270, 45, 200]))
    >>> round(rho, 12) == round(float(np.cos(np.radians(135 / 2))), 12), triple
    (True, (2, 3, 4))
    >>> best_triple_on_circle(np.radians([0, 90, 180, 270])) is None  # a rectangle's normals
    True

    """
    raw = np.asarray(angles, dtype=float).ravel()
    if not np.all(np.isfinite(raw)):
        raise ValueError(f'angles must be finite, got {plain(raw[~np.isfinite(raw)][0])}')
    a = raw % TWO_PI
    order = np.argsort(a, kind='stable')
    s = a[order]
    keep = np.ones(len(s), dtype=bool)
    keep[1:] = s[1:] != s[:-1]          # equal directions: keep the smallest index
    order, s = order[keep], s[keep]
    m = len(s)
    if m < 3:
        return None
    A = np.concatenate((s, s + TWO_PI, s + 2 * TWO_PI)).tolist()
    limit = np.pi - float(closure_eps)
    slack = ALPHA_SLACK

    found: list[tuple[int, int, int]] = []  # (p, q, r) in sorted positions, one per p at most
    q = 1
    r = 2
    for p in range(m):
        ap = A[p]
        if q <= p:
            q = p + 1
        while True:
            g = A[q] - ap
            if g >= limit:
                break                       # no force-closure triple starts its largest gap at p
            M = 0.5 * (ap + A[q]) + np.pi
            while A[r] < M:
                r += 1
            t = r if A[r] - M <= M - A[r - 1] else r - 1
            if abs(A[t] - M) <= 1.5 * g - np.pi + slack and q < t < p + m:
                found.append((p, q % m, t % m))
                break                       # q = Q(p); it stays a lower bound for p + 1
            q += 1
    if not found:
        return None
    T = np.sort(order[np.array(found)], axis=1)
    alpha = alpha_max_of_angles(raw[T[:, 0]], raw[T[:, 1]], raw[T[:, 2]])
    ok = np.flatnonzero(alpha <= alpha.min() + RHO_TIE)
    k = ok[np.lexsort((T[ok, 2], T[ok, 1], T[ok, 0]))[0]]
    if not alpha[k] < limit:
        return None
    return float(np.cos(alpha[k] / 2)), (int(T[k, 0]), int(T[k, 1]), int(T[k, 2]))
