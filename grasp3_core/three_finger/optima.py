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
All optimal grasps, the epsilon band, and the k best (paper, section VI.C).

The sweep gives the optimum ``rho*`` and one optimal triple.  Every optimal
triple has ``alpha_max = alpha* = 2 arccos(rho*)``, attained as the arc
between two of its unit-circle points (the *limiting pair*: their chord is
tangent to the circle of radius ``rho*``), with the third point mutually
visible to both.  Enumerating the limiting pairs of that arc and, for each,
the visible thirds, then testing the three slabs, lists all optimal triples:
this is the paper's enumeration step of VI.C.  The paper finds ``rho*`` by a
binary search over the sorted pair radii, each step enumerating the triples
of one radius; as printed, that predicate ("some feasible triple has exactly
radius rho_i") is not monotone in i, so here the sweep supplies ``rho*``
(O(n^2 log n), like the search) and the enumeration runs once.

Cost: O(n^2 log n) for the sweep plus O(m) for the m candidate triples of
the band (limiting pairs times their visible thirds).  For a convex polygon
the paper counts O(n) limiting pairs per radius, so O(n^2) candidates and
O(n^2 log n) in all; for a general polygon O(n^2) pairs, O(n^3) at worst.

The epsilon band lists every feasible triple with ``rho_con >= rho* - eps``
(band of arcs [alpha*, 2 arccos(rho* - eps)]); top-k lists the band up to
force closure.  Both stream best first
(:func:`~grasp3_core.three_finger.triples.feasible_best_first`: sub-bands of
increasing ``alpha_max``, each tie level yielded once it is complete), so a
capped listing (``limit``, ``k``) costs the candidates of the levels up to its
last triple, not the whole band.  Exact: triples with ``alpha_max < alpha*``
are all infeasible (``rho*`` is optimal), and every triple of a later
sub-band is worse than every triple yielded before it.
"""

from __future__ import annotations

from math import acos, pi
from typing import Iterator

import numpy as np

from .triples import AngleIndex, feasible_best_first
from .._arrays import FloatArray, IntArray
from ..geometry.slabs import Slabs
from ..result import no_triples
from ..tolerances import BAND_RHO_SLACK, BAND_SLACK, RHO_TIE

__all__ = ['optimal_band', 'top_triples']

_Listing = tuple[IntArray, FloatArray, FloatArray]


def _alpha(rho: float) -> float:
    return 2.0 * acos(min(1.0, max(0.0, rho)))


def _first(chunks: Iterator[_Listing], limit: int | None) -> _Listing:
    """Concatenate the best-first chunks, stopping as soon as ``limit`` triples are in."""
    parts: list[_Listing] = []
    got = 0
    for chunk in chunks:
        parts.append(chunk)
        got += len(chunk[0])
        if limit is not None and got >= limit:
            break
    if not parts:
        return no_triples()
    T = np.concatenate([p[0] for p in parts])
    rho = np.concatenate([p[1] for p in parts])
    R = np.concatenate([p[2] for p in parts])
    if limit is not None:
        T, rho, R = T[:limit], rho[:limit], R[:limit]
    return T, rho, R


def _from_best(chunks: Iterator[_Listing], eps: float) -> Iterator[_Listing]:
    """
    Keep, of best-first chunks, the triples within ``eps`` (plus slack) of the best one.

    The first chunk holds the top ``rho_con`` level whole (the order's tie
    classes), so its largest ``rho_con`` is the best; a chunk's levels all lie
    below the previous chunk's, so once one is cut the rest are below.
    """
    floor = None
    for T, rho, R in chunks:
        if floor is None and len(rho):
            floor = float(rho.max()) - eps - BAND_RHO_SLACK
        if floor is None:
            continue
        keep = rho >= floor
        if keep.any():
            yield T[keep], rho[keep], R[keep]
        if not keep.all():
            return


def optimal_band(slabs: Slabs, rho_star: float, eps: float = 0.0, limit: int | None = None,
                 stats: dict[str, int] | None = None) -> _Listing:
    """
    Every feasible triple with ``rho_con >= rho_star - eps``, best first.

    Parameters
    ----------
    slabs : Slabs
        The contact sites.
    rho_star : float
        The optimum (from the sweep or the reference); 0 means no grasp.
    eps : float
        Width of the band below the optimum (0: the optimal triples only,
        up to the solvers' tie tolerance).
    limit : int or None
        List only the first ``limit`` triples of that order (exactly those);
        the cost is then the candidates of the best ``alpha_max`` levels up to
        the last one listed, not the whole band.
    stats : dict or None
        Receives ``candidates`` (triples examined by their normals) and ``bands``.

    Returns
    -------
    (triples, rho, radii) sorted best first (decreasing ``rho_con`` level,
    then decreasing radius, then lexicographically); empty when ``rho_star == 0``.

    """
    if not rho_star > 0:
        return no_triples()
    a_star = _alpha(rho_star)
    top = pi - slabs.closure_eps
    a_hi = min(top, _alpha(rho_star - eps) + BAND_SLACK) if eps > 0 else a_star + BAND_SLACK
    # the sweep's rho_star may sit below the true optimum by less than RHO_TIE (skipped ties,
    # triples.BestTriples): the band's own best, listed first, sets the threshold
    rho_min = rho_star - RHO_TIE - max(eps, 0.0) - BAND_RHO_SLACK
    chunks = feasible_best_first(slabs, AngleIndex(slabs.angles), a_star - BAND_SLACK, a_hi,
                                 rho_min=rho_min, want=2 * (limit or 0), stats=stats)
    T, rho, R = _first(_from_best(chunks, max(eps, 0.0)), limit)
    return T, rho, R


def top_triples(slabs: Slabs, rho_star: float, k: int,
                stats: dict[str, int] | None = None) -> _Listing:
    """
    List the k best feasible triples (fewer if the part has fewer), best first.

    Exact: the first k of the order of :func:`optimal_band` over all feasible
    force-closure triples; the cost grows with the candidates of the levels
    up to the k-th triple's (``stats`` as there).
    """
    if k < 1:
        raise ValueError(f'k must be >= 1, got {k}')
    if not rho_star > 0:
        return no_triples()
    chunks = feasible_best_first(slabs, AngleIndex(slabs.angles), _alpha(rho_star) - BAND_SLACK,
                                 pi - slabs.closure_eps, want=2 * k, stats=stats)
    return _first(chunks, k)
