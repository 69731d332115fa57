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

The sweep supplies the optimum ``rho*``; every optimal triple attains ``alpha* = 2 arccos(rho*)``
at a *limiting pair* of unit-circle points, with a third point visible to both, so listing the
limiting pairs, their visible thirds and testing the slabs lists every optimum (the paper's
enumeration step; its binary search over the pair radii is not monotone as printed). The
epsilon band is every feasible triple with ``rho_con >= rho* - eps``; top-k is the band down to
force closure. Both stream best first (:func:`~.triples.feasible_best_first`), so a capped
listing costs the levels up to its last triple. O(n^2 log n) + O(m) for m candidates. Why it
is exact and what it costs: docs/sweep.md, "All optimal grasps, the epsilon band, the k best".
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
