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
Which points are the object's: the table fitted and removed, or a given support plane.

Works in the extraction's local units (the cloud shifted to its median and divided by its
robust size, so that a few far strays decide nothing). Modes and thresholds: docs/inputs.md.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .support import fit_support_plane, support_plane_from_coefficients, SupportPlane
from .._arrays import BoolArray, FloatArray
from ..errors import OutlineError
from ..polygon.plane import in_plane_axes

__all__ = ['HEIGHT_SIGMAS', 'PLANE_THRESHOLD_RELATIVE', 'PLANE_THRESHOLD_SIGMAS',
           'object_above_table', 'object_on_plane', 'robust_extent']

#: Dimensionless (times the cloud's robust size).  Inlier band of the RANSAC table fit, and the
#: least height of an object above it, when no ``noise`` is given.
PLANE_THRESHOLD_RELATIVE = 0.01
#: Inlier band of the table fit when ``noise`` is given, in noise standard deviations.
PLANE_THRESHOLD_SIGMAS = 3.0
#: Least height of the object above the table, in the table's noise deviations (and at
#: least the inlier band), when no ``min_height`` is given.
HEIGHT_SIGMAS = 5.0
#: Fraction.  The robust size is the diagonal of the box between these quantiles (and their
#: complements) of each coordinate: fewer strays than this fraction cannot move it.
ROBUST_QUANTILE = 0.01


def robust_extent(P: FloatArray) -> float:
    """
    Return the diagonal of the box between the 1 % and 99 % quantiles of each coordinate.

    Parameters
    ----------
    P : (n, d) float64 array
        Points.

    Returns
    -------
    float
        The robust size; the full bounding-box diagonal when the quantile box is flat (most
        points coincide), 0 when all points do.

    """
    if len(P) == 0:
        return 0.0
    lo, hi = np.quantile(P, [ROBUST_QUANTILE, 1.0 - ROBUST_QUANTILE], axis=0)
    size = float(np.linalg.norm(hi - lo))
    return size if size > 0.0 else float(np.linalg.norm(np.ptp(P, axis=0)))


def _flipped(plane: SupportPlane) -> SupportPlane:
    return SupportPlane(normal=-plane.normal, offset=-plane.offset, inliers=plane.inliers,
                        noise=plane.noise)


def _surrounded(table: SupportPlane, P: FloatArray, off: BoolArray) -> float:
    """
    Fraction of the off-plane points whose projection lies in the inliers' quantile box.

    The box of the inliers' 1-99 % quantiles (in the plane's axes), not their hull: strays
    inside the band would stretch a hull over the whole cloud.
    """
    axes = in_plane_axes(table.normal)
    xy = P[off] @ axes[:2].T
    if not len(xy) or not np.any(table.inliers):
        return 0.0
    lo, hi = np.quantile(P[table.inliers] @ axes[:2].T,
                         [ROBUST_QUANTILE, 1.0 - ROBUST_QUANTILE], axis=0)
    return float(np.mean(np.all((xy >= lo) & (xy <= hi), axis=1)))


def _table(P: FloatArray, threshold: float, band: float | None,
           ransac: dict[str, int]) -> SupportPlane:
    """Fit the table: the dominant plane, or the next one when that one surrounds more."""
    table = fit_support_plane(P, threshold=threshold, **ransac)
    band = max(threshold, HEIGHT_SIGMAS * table.noise) if band is None else band
    off = np.abs(table.distance(P)) > band
    # The table surrounds the object: the off-plane points project inside its inliers' hull.
    # A large top face (as many points as the table) can be the dominant plane instead: then
    # the table is the dominant plane of the remaining points.
    if np.count_nonzero(off) >= 3 and _surrounded(table, P, off) < 0.5:
        other = fit_support_plane(P[off], threshold=threshold, **ransac)
        inliers = np.abs(other.distance(P)) <= threshold
        other = SupportPlane(normal=other.normal, offset=other.offset, inliers=inliers,
                             noise=other.noise)
        if _surrounded(other, P, np.abs(other.distance(P)) > band) > _surrounded(table, P, off):
            table = other
    return table


def object_above_table(P: FloatArray, noise: float | None, min_height: float | None,
                       ransac: dict[str, int]) -> tuple[SupportPlane, BoolArray, float]:
    """
    Fit the table (RANSAC), orient its normal to the object, and pick the object's points.

    Parameters
    ----------
    P : (n, 3) float64 array
        The cloud in local units (robust size about 1).
    noise, min_height : float or None
        As :func:`grasp3_core.extract_outline`'s, in local units.
    ransac : dict
        ``iterations``, ``max_points`` and ``seed`` of :func:`fit_support_plane`.

    Returns
    -------
    table : SupportPlane
        Its normal points to the object (the side with more points off the table).
    obj : (n,) bool array
        The points more than the band above the table.
    noise : float
        The given noise, or the table's.

    """
    extent = robust_extent(P)
    threshold = PLANE_THRESHOLD_SIGMAS * noise if noise else PLANE_THRESHOLD_RELATIVE * extent
    table = _table(P, threshold, min_height, ransac)
    band = max(threshold, HEIGHT_SIGMAS * table.noise) if min_height is None else min_height
    h = table.distance(P)
    if np.count_nonzero(h < -band) > np.count_nonzero(h > band):
        table, h = _flipped(table), -h
    obj = h > band
    if np.count_nonzero(obj) < 3:
        raise OutlineError(
            f'no object above the support plane: {int(np.count_nonzero(obj))} of {len(P)} '
            'points are above the fitted plane by more than its inlier band (for a cloud of '
            'the object alone, give its support plane)')
    return table, obj, table.noise if noise is None else noise


def object_on_plane(P: FloatArray, plane: npt.ArrayLike, noise: float | None,
                    min_height: float | None,
                    ransac: dict[str, int]) -> tuple[SupportPlane, BoolArray, float]:
    """
    Take every point (or those above ``min_height``) of a cloud of the object alone.

    Parameters
    ----------
    P : (n, 3) float64 array
        The cloud in local units.
    plane : (4,) array-like of float
        ``[a, b, c, d]`` in local units; its normal is turned towards the points' median.
    noise, min_height : float or None
        As :func:`grasp3_core.extract_outline`'s, in local units.
    ransac : dict
        ``iterations``, ``max_points`` and ``seed`` of :func:`fit_support_plane`.

    Returns
    -------
    support : SupportPlane
        The given plane, normal towards the object.
    obj : (n,) bool array
        The object's points.
    noise : float
        The given noise, or that of the object's own dominant plane (its top face).

    """
    support = support_plane_from_coefficients(plane)
    h = support.distance(P)
    if np.median(h) < 0:
        support, h = _flipped(support), -h
    obj = np.ones(len(P), dtype=bool) if min_height is None else h > min_height
    if np.count_nonzero(obj) < 3:
        raise OutlineError(f'only {int(np.count_nonzero(obj))} points are more than '
                           'min_height above the given plane (an outline needs 3)')
    if noise is None:
        extent = robust_extent(P[obj])
        if extent == 0.0:
            raise OutlineError('all points coincide')
        own = fit_support_plane(P[obj], threshold=PLANE_THRESHOLD_RELATIVE * extent, **ransac)
        noise = own.noise
    return support, obj, noise
