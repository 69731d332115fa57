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
The part's symmetries acting on the candidates: one search per orbit, the images listed.

When every symmetry of the part (:func:`~grasp3_core.polygon.symmetry.symmetries_of`) maps
the candidates onto the candidates, an m-set and its images have one epsilon: the search
starts from one candidate per orbit (sets containing it and no earlier orbit), and the
listing adds the images (``docs/fingers.md``, "Symmetry").
"""

from __future__ import annotations

import numpy as np

from .candidates import Candidates
from .search import Root
from .._arrays import IntArray
from ..polygon import Polygon
from ..polygon.symmetry import symmetries_of
from ..tolerances import SYMMETRY_TOL

__all__ = ['candidate_permutations', 'orbit_roots', 'set_images']


def candidate_permutations(polygon: Polygon, c: Candidates) -> IntArray | None:
    """
    Return how each symmetry of the part permutes the candidates, (G, k), identity first.

    None when the part has none, or when some symmetry maps a candidate to no candidate
    (within :data:`~grasp3_core.tolerances.SYMMETRY_TOL` along its edge).
    """
    sym = symmetries_of(polygon)
    if sym.order == 1 or not len(c):
        return None
    P = polygon.local
    D = np.roll(P, -1, axis=0) - P
    ell = np.hypot(D[:, 0], D[:, 1])
    T = D / ell[:, None]
    s = np.einsum('ij,ij->i', c.local - P[c.edge], T[c.edge])          # offset on the edge
    order = np.lexsort((s, c.edge))
    key_e, key_s = c.edge[order], s[order]
    per_edge = int(np.bincount(c.edge).max())
    out = []
    for f, t in sym.elements():
        e2 = sym.apply(f, t, c.edge)
        s2 = ell[e2] - s if f else s
        start = np.searchsorted(key_e, e2)
        hit = np.full(len(c), -1, dtype=np.intp)
        for q in range(per_edge):                  # the few candidates of the image's edge
            at = np.minimum(start + q, len(key_e) - 1)
            same = (hit < 0) & (key_e[at] == e2) & (np.abs(key_s[at] - s2) <= SYMMETRY_TOL)
            hit[same] = order[at[same]]
        if np.any(hit < 0) or len(np.unique(hit)) != len(c):
            return None
        out.append(hit)
    return np.array(out, dtype=np.intp)


def orbit_roots(perms: IntArray) -> list[Root]:
    """
    Return one search root per orbit of candidates.

    Each root chooses its orbit's least candidate and excludes the earlier orbits: every
    m-set has an image below exactly the root of the first orbit it meets.
    """
    k = perms.shape[1]
    orbit = perms.min(axis=0)                     # the orbit's least member, per candidate
    roots: list[Root] = []
    banned = np.zeros(k, dtype=bool)
    for r in np.unique(orbit).tolist():
        allowed = ~banned.copy()
        allowed[r] = False
        roots.append(((int(r),), allowed))
        banned |= orbit == r
    return roots


def set_images(sets: list[tuple[int, ...]], perms: IntArray) -> dict[tuple[int, ...],
                                                                     tuple[int, ...]]:
    """Map every image (sorted indices) of each set to the set it is an image of."""
    out: dict[tuple[int, ...], tuple[int, ...]] = {}
    for S in sets:
        img = np.sort(perms[:, list(S)], axis=1)
        for row in img.tolist():
            out.setdefault(tuple(row), S)
    return out
