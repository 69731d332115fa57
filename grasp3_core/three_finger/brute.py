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
The exact O(n^3) reference solver (paper, section IV).

Every edge triple (i < j < k) is examined: its normals' ``rho_con`` and whether its three open
slabs intersect (the largest inscribed disk has positive radius). The optimum is the largest
``rho_con`` over feasible force-closure triples; among optimal ones (equal within
:data:`~grasp3_core.tolerances.RHO_TIE`) the one of largest positional tolerance, then the
lexicographically smallest. Vectorised per first index; the run time depends only on n.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from .triples import best_feasible
from .._arrays import FloatArray, IntArray
from ..geometry.slabs import Slabs
from ..polygon import Polygon
from ..result import best_grasp, GraspResult

__all__ = ['all_triples', 'brute_optimal_triples', 'solve_brute']


#: Least number of triples in a chunk of :func:`all_triples` (but the last): the first indices
#: are grouped until their triples reach it, so that a small part is rated in one numpy pass.
BRUTE_CHUNK = 1 << 15


def all_triples(n: int) -> Iterator[IntArray]:
    """
    Yield every edge triple i < j < k of an n-gon, ascending, in chunks of whole first indices.

    A chunk holds the triples of consecutive first indices, at least ``BRUTE_CHUNK`` of them
    (but the last) and at most ``BRUTE_CHUNK + n^2 / 2``: memory O(BRUTE_CHUNK + n^2).
    """
    if n < 3:
        return
    jj, kk = np.triu_indices(n, 1)                # the pairs j < k, by ascending j
    after = np.searchsorted(jj, np.arange(1, n + 1))  # pairs with j > i start at after[i]
    count = len(jj) - after[:n - 2]                   # triples of first index i
    i = 0
    while i < n - 2:
        stop = int(np.searchsorted(np.cumsum(count[i:]), BRUTE_CHUNK)) + i + 1
        stop = min(stop, n - 2)
        rows = np.repeat(np.arange(i, stop), count[i:stop])
        first = np.cumsum(count[i:stop]) - count[i:stop]
        pick = np.arange(len(rows)) - np.repeat(first, count[i:stop]) + after[rows]
        yield np.column_stack((rows, jj[pick], kk[pick]))
        i = stop


def brute_optimal_triples(slabs: Slabs) -> tuple[float, IntArray, FloatArray]:
    """
    All feasible force-closure edge triples of maximal ``rho_con``, by exhaustion.

    Parameters
    ----------
    slabs : Slabs
        The sites (edges, or sub-segments of them), local frame.

    Returns
    -------
    rho_star : float
        Largest ``rho_con`` of a feasible force-closure triple, 0.0 if none.
    triples : (m, 3) int array
        Optimal site triples (within RHO_TIE), ``triples[0]`` the reference's choice (the
        largest tolerance, then lexicographically first); none when there is no grasp.
    radii : (m,) float array
        Their inscribed-disk radii, local units.

    """
    return best_feasible(slabs, all_triples(len(slabs.lo)))


def solve_brute(polygon: Polygon) -> GraspResult:
    """
    Optimal grasp of a validated polygon by exhaustive search over edge triples.

    Parameters
    ----------
    polygon : Polygon
        A validated polygon (:func:`~grasp3_core.validate_polygon`).

    Returns
    -------
    GraspResult
        The optimal grasp in input coordinates (``feasible = False`` if none), ``algorithm
        'brute'``, with the counts ``triples`` and ``optimal_triples`` in ``stats``.

    """
    slabs = polygon.slabs()
    rho, triples, _ = brute_optimal_triples(slabs)
    n = polygon.n
    stats = {'triples': n * (n - 1) * (n - 2) // 6, 'optimal_triples': len(triples)}
    return best_grasp(polygon, slabs, triples, 'brute', stats)
