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

"""The best triple of unit-circle points: the rotating algorithm (paper, section VI.B).

Given m directions ``a_0..a_{m-1}`` (points of the unit circle, any order,
duplicates allowed), find three of them whose largest counter-clockwise gap
``alpha_max`` is smallest, i.e. whose residual radius
``rho_con = cos(alpha_max / 2)`` is largest (paper, section II).  When every
edge of a polygon can be touched with its normal through one point (a
*circular* polygon, or a fixed centre), this is the whole optimal-grasp
problem: :mod:`grasp3_core.three_finger.centered` feeds it the active normals.

The algorithm
-------------
Sort the angles (O(m log m)) and extend them periodically,
``a_{t+m} = a_t + 2*pi``.  Label a triple ``p < q < r < p + m`` so that the
arc from ``p`` to ``q`` is its *largest* gap ``g = a_q - a_p`` (the paper's
"limiting edge" ``u_{i-1} u_i``).  The other two gaps are at most ``g`` iff
``a_r`` lies in

    I(p, q) = [a_p + 2*pi - g,  a_q + g],

an interval centred at ``M(p, q) = (a_p + a_q) / 2 + pi`` of half-width
``(3g - 2*pi) / 2``.  Call ``(p, q)`` *feasible* if some point lies in
``I(p, q)``; then ``alpha* = min { g(p, q) : (p, q) feasible }``, and only
the point nearest ``M(p, q)`` -- one of the two neighbours of ``M`` in sorted
order -- needs testing.  For ``g < pi`` the interval lies strictly between
``a_q`` and ``a_p + 2*pi``, so that point is a third, distinct direction.

Two monotonicities make it linear:

* in q: ``I(p, q + 1) ⊇ I(p, q)`` (both ends move outwards), so for fixed p
  the feasible q form a suffix, starting at ``Q(p)``; the best triple with
  p as the start of its largest gap has ``alpha = g(p, Q(p))``;
* in p: ``I(p, q) ⊇ I(p + 1, q)`` (the lower end ``2 a_p + 2 pi - a_q`` and
  the upper end ``2 a_q - a_p`` both move inwards as ``a_p`` grows), so
  ``Q(p) <= Q(p + 1)``.

Three pointers rotate forwards only: p (the backward point of the limiting
gap) over ``0..m-1``; q (its forward point), advanced while ``(p, q)`` is
infeasible and ``g < pi - closure_eps``; and r, the first position
with ``a_r >= M(p, q)``, which only advances because ``M`` grows with both
p and q.

*Invariant*: when p is current, every ``q' < q`` is infeasible for p (for
``q' <= p`` trivially; for the others it was found infeasible for some
``p' <= p``, hence is infeasible for p), and r is the first position with
``a_r >= M(p, q)``.  So the first feasible q the inner loop reaches is
``Q(p)``, and the minimum over p of ``g(p, Q(p))`` is ``alpha*``: the
optimal triple, labelled by its largest gap, is met at its own p.  The
pointers never move backwards and stay below ``p + m`` (q) and ``p + 2m``
(r), so the work after the sort is O(m).

Ties and tolerances
-------------------
Exact ties (a regular hexagon: ``r`` exactly on an end of ``I``) are common,
so the test accepts ``|a_r - M| <= half_width + RHO_TIE / 2``: a triple
whose largest gap exceeds g by at most ``RHO_TIE / 2`` radians, which moves
``rho_con = cos(alpha / 2)`` by at most ``RHO_TIE / 4``.  The returned
triple's ``alpha_max`` is recomputed from the three input angles by
:func:`~grasp3_core.geometry.metrics.alpha_max_of_angles`, exactly as the
brute-force solvers do, and reported as ``rho_con = cos(alpha_max / 2)``.
Among the triples the rotation meets (one per p) within ``RHO_TIE`` radians
of the best, the lexicographically smallest sorted index triple wins; equal
angles are represented by their smallest index.  Altogether the returned
triple's ``alpha_max`` exceeds the exact optimum by at most ``1.5 * RHO_TIE``
radians, so its ``rho_con`` is within ``0.75 * RHO_TIE`` of the best: among
the optimal triples as :func:`grasp3_core.three_finger.triples.select_optimal` defines
them.
"""

from __future__ import annotations

import numpy as np

from ..geometry.slabs import TWO_PI
from ..geometry.metrics import FORCE_CLOSURE_EPS, RHO_TIE, alpha_max_of_angles

__all__ = ['best_triple_on_circle']

#: Slack of the interval test, radians (moves rho_con by at most RHO_TIE / 4).
_ALPHA_SLACK = 0.5 * RHO_TIE


def best_triple_on_circle(angles, *, closure_eps: float = FORCE_CLOSURE_EPS,
                          ) -> tuple[float, tuple[int, int, int]] | None:
    """The three directions with the smallest largest gap, in O(m) after a sort.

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
        raise ValueError(f'angles must be finite, got {raw[~np.isfinite(raw)][0]!r}')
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
    slack = _ALPHA_SLACK

    found = []                              # (p, q, r) in sorted positions, one per p at most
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
