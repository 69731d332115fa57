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
Candidate contacts of the m-finger planner: preselected points on the edges' open interiors.

Two sources, one result (:class:`Candidates`): :func:`generate_candidates` samples the
feasible sites of every edge (paper VI.A) at a spacing ``s``, ``q = max(1, floor(l / s))``
points at the centres of ``q`` equal cells of a site of length ``l`` (never on a vertex or a
keep-out boundary); :func:`explicit_candidates` checks points the caller gives. Order:
generated ones by site, then along the edge; explicit ones as given. docs/fingers.md,
"Candidates".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
import math

import numpy as np
import numpy.typing as npt

from .options import Candidate
from .._arrays import FloatArray, IntArray
from .._values import FrozenArrays
from ..errors import InvalidCandidateError, TooManyCandidatesError
from ..geometry.slabs import Slabs
from ..polygon import Polygon
from ..polygon.sites import feasible_sites
from ..tolerances import CANDIDATE_ON_EDGE_TOL, CONTACT_INSET, POINT_SITE_TOL, REPEAT_TOL

__all__ = ['Candidates', 'explicit_candidates', 'generate_candidates']


@dataclass(frozen=True, eq=False)
class Candidates(FrozenArrays):
    """
    k candidate contacts of one part.

    Attributes
    ----------
    edge : (k,) int array
        The edge of each candidate (edge i joins input vertex i to vertex (i + 1) % n).
    local : (k, 2) float array
        The points in the polygon's local frame (:class:`~grasp3_core.polygon.Polygon`).
    normals : (k, 2) float array
        Unit inner normals of their edges (the push directions of frictionless fingers).
    points : (k, 2) float array
        The points in input coordinates.

    """

    edge: IntArray
    local: FloatArray
    normals: FloatArray
    points: FloatArray

    _array_fields = ('edge', 'local', 'normals', 'points')

    def __len__(self) -> int:
        """Return the number of candidates k."""
        return len(self.edge)


def _make(polygon: Polygon, edges: Slabs, edge: IntArray, s: FloatArray) -> Candidates:
    """Candidates at the offsets ``s`` (``u·x``, local units) along their edges' lines."""
    P = polygon.local
    u = edges.u[edge]
    local = P[edge] + (s - edges.lo[edge])[:, None] * u
    return Candidates(edge=edge, local=local, normals=edges.normals[edge],
                      points=polygon.to_world(local))


def generate_candidates(polygon: Polygon, spacing: float, *, finger_radius: float = 0.0,
                        keep_out: Sequence[npt.ArrayLike] = (),
                        max_candidates: int) -> Candidates:
    """
    Sample every feasible site of the boundary at ``spacing`` (offsets: module docstring).

    Parameters
    ----------
    polygon : Polygon
        The validated part.
    spacing : float
        Input units, > 0 (checked by the caller).
    finger_radius : float
        Input units, >= 0: no candidate nearer than this to an end of its edge.
    keep_out : sequence of polygons
        Input coordinates, closed: no candidate inside or on them.
    max_candidates : int
        Raise instead of generating more than this many.

    Returns
    -------
    Candidates
        The points, their edges and inward normals, local frame and input coordinates, in
        site order, then along each edge.

    Raises
    ------
    TooManyCandidatesError
        The spacing would give more than ``max_candidates`` candidates (counted before any
        is made, so a tiny spacing costs nothing).
    InvalidKeepOutError
        A keep-out polygon is not a valid simple polygon.

    Examples
    --------
    >>> from grasp3_core.polygon import validate_polygon
    >>> sq = validate_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
    >>> c = generate_candidates(sq, 0.5, max_candidates=100)
    >>> c.edge.tolist(), c.points[:2].tolist()
    ([0, 0, 1, 1, 2, 2, 3, 3], [[0.25, 0.0], [0.75, 0.0]])

    """
    sites = feasible_sites(polygon, keep_out, finger_radius)
    step = spacing / polygon.scale
    length = sites.hi - sites.lo
    with np.errstate(over='ignore'):
        cells = np.maximum(1.0, np.floor(length / step))
    total = float(cells.sum())
    if total > max_candidates:
        raise TooManyCandidatesError(
            f'spacing {spacing:g} gives {total:.0f} candidates, more than max_candidates '
            f'{max_candidates}; use a larger spacing')
    q = cells.astype(np.int64)
    site = np.repeat(np.arange(len(q)), q)
    first = np.cumsum(q) - q
    j = np.arange(int(q.sum())) - first[site]
    s = sites.lo[site] + (j + 0.5) * (length[site] / q[site])
    return _make(polygon, polygon.slabs(), sites.edge[site], s)


def explicit_candidates(polygon: Polygon, candidates: Sequence[Candidate], *,
                        finger_radius: float = 0.0, keep_out: Sequence[npt.ArrayLike] = (),
                        max_candidates: int) -> Candidates:
    """
    Check and place explicit candidates: each point on its edge's open interior.

    Parameters
    ----------
    polygon : Polygon
        The validated part.
    candidates : sequence of ``(edge, (x, y))``
        Normalised entries (:func:`~grasp3_core.fingers.options.normalize_candidates`), input
        coordinates.  A point within
        :data:`~grasp3_core.tolerances.CANDIDATE_ON_EDGE_TOL` (local units) of its edge's line
        is projected onto it.
    finger_radius : float
        As for :func:`generate_candidates`; a candidate nearer an end is an error, not
        dropped silently.
    keep_out : sequence of polygons
        As for :func:`generate_candidates`; a candidate in one is an error.
    max_candidates : int
        Largest accepted count.

    Returns
    -------
    Candidates
        The checked points in the caller's order, local frame and input coordinates.

    Raises
    ------
    TooManyCandidatesError
        More than ``max_candidates`` entries.
    InvalidCandidateError
        An edge index out of range, a point off its edge's line, at or beyond an end of the
        edge, nearer than ``finger_radius`` to an end or in a keep-out polygon, or two
        candidates at the same point.

    """
    if len(candidates) > max_candidates:
        raise TooManyCandidatesError(
            f'{len(candidates)} candidates, more than max_candidates {max_candidates}')
    n = polygon.n
    edges = polygon.slabs()
    sites = feasible_sites(polygon, keep_out, finger_radius)
    P = polygon.local
    edge = np.zeros(len(candidates), dtype=np.int64)
    s = np.zeros(len(candidates))
    for i, (e, xy) in enumerate(candidates):
        if e >= n:
            raise InvalidCandidateError(
                f'candidate {i}: edge {e} does not exist (the polygon has edges 0..{n - 1})')
        q = polygon.to_local(np.array(xy, dtype=float))
        u = edges.u[e]
        d = q - P[e]
        off = float(d[0] * u[1] - d[1] * u[0])
        t = float(d @ u)
        length = float(edges.hi[e] - edges.lo[e])
        if not math.isfinite(off) or abs(off) > CANDIDATE_ON_EDGE_TOL:
            raise InvalidCandidateError(
                f'candidate {i}: point {list(xy)} is not on edge {e} '
                f'(off its line by {abs(off) * polygon.scale:.3g})')
        if not (CONTACT_INSET < t < length - CONTACT_INSET):
            raise InvalidCandidateError(
                f'candidate {i}: point {list(xy)} is not inside edge {e} (on or beyond an end '
                'of the open edge)')
        here = float(edges.lo[e]) + t
        mine = sites.edge == e
        lo, hi = sites.lo[mine], sites.hi[mine]
        point = hi - lo <= POINT_SITE_TOL
        inside = np.where(point, np.abs(here - lo) <= POINT_SITE_TOL, (lo < here) & (here < hi))
        if not np.any(inside):
            raise InvalidCandidateError(
                f'candidate {i}: point {list(xy)} on edge {e} is forbidden (nearer than the '
                'finger radius to an end of the edge, or in a keep-out polygon)')
        edge[i], s[i] = e, here
    out = _make(polygon, edges, edge, s)
    if len(out) > 1:
        order = np.lexsort((out.local[:, 1], out.local[:, 0]))
        gap = np.hypot(*np.diff(out.local[order], axis=0).T)
        same = np.flatnonzero(gap <= REPEAT_TOL)
        if len(same):
            a, b = sorted((int(order[same[0]]), int(order[same[0] + 1])))
            raise InvalidCandidateError(f'candidates {a} and {b} are the same point')
    return out
