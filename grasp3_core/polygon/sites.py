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
Forbidden regions (paper, section VI.A): the parts of the boundary a finger may touch.

Users state them as a robot knows them: keep-out polygons (input coordinates; every boundary
point inside or on one is forbidden: a clamp, a label) and a finger radius R (every contact at
least R from both ends of its edge, so that the fingertip fits). What is left of each edge is a
set of *sites*: open sub-segments, or single points where it degenerates (an edge of length
exactly 2R). The k sites replace the n edges in every solver (a site's slab holds the centres
whose foot lies in it, a line for a point site), so the sweep runs in O(k^2 log k).
"""

from __future__ import annotations

from collections.abc import Sequence
import math

import numpy as np
import numpy.typing as npt
import shapely

from .validation import Polygon, validate_polygon
from .._values import plain
from ..errors import InvalidKeepOutError, InvalidPolygonError
from ..geometry.slabs import site_slabs, Slabs
from ..tolerances import POINT_SITE_TOL

__all__ = ['InvalidKeepOutError', 'feasible_sites']


def _keep_out_union(polygon: Polygon,
                    keep_out: Sequence[npt.ArrayLike]) -> shapely.Geometry | None:
    shapes = []
    for i, ko in enumerate(keep_out):
        try:
            q = validate_polygon(ko)
        except InvalidPolygonError as exc:
            raise InvalidKeepOutError(f'keep-out polygon {i}: {exc}') from None
        shapes.append(shapely.Polygon(polygon.to_local(q.vertices)))
    return shapely.unary_union(shapes) if shapes else None


def feasible_sites(polygon: Polygon, keep_out: Sequence[npt.ArrayLike] = (),
                   finger_radius: float = 0.0) -> Slabs:
    """
    Find the sites of the boundary where fingers may be placed.

    Parameters
    ----------
    polygon : Polygon
        The validated part.
    keep_out : sequence of (m, 2) array-likes
        Keep-out polygons in input coordinates; closed (their boundary is
        forbidden too).
    finger_radius : float
        Input units; contacts keep at least this distance from both ends of
        their edge.

    Returns
    -------
    Slabs
        One entry per site, ``edge`` naming the polygon edge it lies on.
        Segments are open (``lo < u·x < hi``), points have ``lo == hi``.

    """
    try:
        radius = float(finger_radius)
    except (TypeError, ValueError):
        radius = math.nan
    if not math.isfinite(radius) or radius < 0:
        raise InvalidKeepOutError(
            f'finger radius must be a finite number >= 0, got {plain(finger_radius)}')
    edges = polygon.slabs()
    # Local units (part radius 1): no edge is longer than 2, so any R above 1 keeps no site;
    # capping it keeps lo + R and hi - R finite for a huge finger radius.
    R = min(radius / polygon.scale, 3.0)
    lo = edges.lo + R
    hi = edges.hi - R
    point = np.abs(hi - lo) <= POINT_SITE_TOL
    mid = 0.5 * (lo + hi)
    lo = np.where(point, mid, lo)
    hi = np.where(point, mid, hi)
    keep = point | (hi > lo)
    site_edge = np.flatnonzero(keep)
    s_lo, s_hi = lo[keep], hi[keep]
    union = _keep_out_union(polygon, keep_out)
    if union is None or union.is_empty:
        return site_slabs(edges, site_edge, s_lo, s_hi)
    # cut each site by the keep-out union, in the local frame
    P = polygon.local
    u = edges.u[site_edge]
    base = P[site_edge] - (edges.lo[site_edge])[:, None] * u   # the point of u·x = 0 on the line
    a = base + s_lo[:, None] * u
    b = base + s_hi[:, None] * u
    geoms = np.where(s_hi > s_lo, shapely.linestrings(np.stack((a, b), axis=1)), shapely.points(a))
    left = shapely.difference(geoms, union)
    out_e: list[int] = []
    out_lo: list[float] = []
    out_hi: list[float] = []
    for e, ue, g in zip(site_edge.tolist(), u, left):
        for part in shapely.get_parts(g):
            if part.is_empty:
                continue
            coords = shapely.get_coordinates(part)
            proj = coords @ ue
            s0, s1 = float(proj.min()), float(proj.max())
            if s1 - s0 <= POINT_SITE_TOL:
                s0 = s1 = 0.5 * (s0 + s1)
            out_e.append(e)
            out_lo.append(s0)
            out_hi.append(s1)
    return site_slabs(edges, np.array(out_e, dtype=np.int64), np.array(out_lo), np.array(out_hi))
