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
Point-set helpers of outline extraction: grid downsampling, spacing, neighbours, components.

Each has a stated cost bound (docs/inputs.md, "Bounds"): downsampling keeps at most
``max_points`` points; the neighbour pairs within ``r`` of points at most ``PER_CELL`` per cell
of side ``r / NEIGHBOUR_CELLS`` number at most ``PER_CELL * (2 NEIGHBOUR_CELLS + 2)^2`` per
point; the connected components take a few linear passes over them (FastSV-style).
"""

from __future__ import annotations

import numpy as np
import shapely

from .._arrays import FloatArray, IntArray

__all__ = ['NEIGHBOUR_CELLS', 'PER_CELL', 'components', 'grid_downsample', 'neighbour_pairs',
           'spacing']

#: Count.  The neighbour radius is at most this many grid cells (so that each point has at
#: most ``PER_CELL * (2 * NEIGHBOUR_CELLS + 2)**2`` neighbours: the pair count stays linear).
NEIGHBOUR_CELLS = 6
#: Count.  Points kept per cell of that grid: a uniform sample (a cell of 2/3 spacing holds
#: one or two) loses none of its boundary points; a dense clump is thinned to this.
PER_CELL = 4


def grid_downsample(points: FloatArray, cell: float, max_points: int,
                    per_cell: int = 1) -> tuple[FloatArray, float]:
    """
    Keep at most ``per_cell`` points per square grid cell, coarsening until ``max_points``.

    Parameters
    ----------
    points : (m, 2) float64 array
        In-plane points.
    cell : float
        First cell side (> 0); doubled until at most ``max_points`` points are kept.
    max_points : int
        Largest number of points returned (>= 1).
    per_cell : int
        Points kept per occupied cell (the first ones, in input order).

    Returns
    -------
    kept : (k, 2) float64 array
        Input points (never averages: the kept set's hull lies inside the input's), in input
        order, ``k <= max_points``; all of them when no cell holds more than ``per_cell``.
    cell : float
        The cell side used.

    """
    if len(points) == 0:
        return points, cell
    low = points.min(axis=0)
    while True:
        keys = np.floor((points - low) / cell).astype(np.int64)
        # One integer key per cell; the span is bounded because the cell grows with the extent.
        span = int(keys[:, 1].max()) + 1
        flat = keys[:, 0] * span + keys[:, 1]
        order = np.argsort(flat, kind='stable')
        sorted_keys = flat[order]
        starts = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
        rank = np.arange(len(flat)) - np.repeat(starts, np.diff(np.r_[starts, len(flat)]))
        keep = np.sort(order[rank < per_cell])
        if len(keep) <= max_points:
            kept: FloatArray = points[keep]
            return kept, cell
        cell *= 2.0


def spacing(points: FloatArray) -> float:
    """
    Return the median distance of a point to its nearest other point.

    Parameters
    ----------
    points : (m, 2) float64 array
        In-plane points.

    Returns
    -------
    float
        The median nearest-neighbour distance (0 for fewer than 2 points).

    """
    if len(points) < 2:
        return 0.0
    geoms = shapely.points(points)
    tree = shapely.STRtree(geoms)
    _, dist = tree.query_nearest(geoms, exclusive=True, return_distance=True, all_matches=False)
    return float(np.median(dist))


def neighbour_pairs(points: FloatArray, radius: float) -> tuple[IntArray, IntArray]:
    """
    Return the ordered pairs ``(i, j)``, ``i != j``, of points at most ``radius`` apart.

    Parameters
    ----------
    points : (m, 2) float64 array
        In-plane points.
    radius : float
        The neighbour distance [same unit].

    Returns
    -------
    i, j : (p,) int64 arrays
        Both ``(i, j)`` and ``(j, i)`` are listed; the caller bounds their number (one point
        per grid cell of at least ``radius / NEIGHBOUR_CELLS``).

    """
    geoms = shapely.points(points)
    tree = shapely.STRtree(geoms)
    i, j = tree.query(geoms, predicate='dwithin', distance=radius)
    other = i != j
    return i[other].astype(np.int64), j[other].astype(np.int64)


def components(m: int, i: IntArray, j: IntArray) -> IntArray:
    """
    Label the connected components of the graph on ``m`` nodes with the edges ``(i, j)``.

    Hooking of parents and nodes to the smallest grandparent label of a neighbour, then full
    shortcutting, until nothing changes (the labels only decrease, so it ends; on paths and
    grids of 20,000 nodes it takes about ten rounds).

    Parameters
    ----------
    m : int
        Number of nodes.
    i, j : (p,) int arrays
        The edges (both directions listed).

    Returns
    -------
    (m,) int array
        The smallest node index of each node's component.

    Examples
    --------
    >>> components(4, np.array([0, 1]), np.array([1, 0])).tolist()
    [0, 0, 2, 3]

    """
    f = np.arange(m)
    while True:
        gf = f[f]
        new = f.copy()
        np.minimum.at(new, f[i], gf[j])
        np.minimum.at(new, i, gf[j])
        new = np.minimum(new, gf)
        while True:
            jumped = new[new]
            if np.array_equal(jumped, new):
                break
            new = jumped
        if np.array_equal(new, f):
            out: IntArray = f
            return out
        f = new
