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
The plane of 3-D polygon points: fitting, in-plane coordinates and the map back.

A polygon whose points are 3-D (a ROS ``PolygonStamped``, a segmented point cloud's outline) is
solved in its own plane: points in a plane parallel to the frame's xy-plane (all z equal) keep
the frame's x and y; points in any other plane are fitted by SVD (total least squares) and solved
in an orthonormal in-plane basis. Points farther from the plane than a tolerance are refused with
:class:`grasp3_core.NonPlanarError`. All geometry is float64 and relative to a local origin (the
points' centroid).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .validation import check_finite
from .._arrays import FloatArray
from .._values import FrozenArrays
from ..errors import NonPlanarError
from ..tolerances import AXIS_TOL

__all__ = ['PlanarPolygon', 'in_plane_axes', 'plane_of_points', 'points_in_plane']


@dataclass(frozen=True, eq=False)
class PlanarPolygon(FrozenArrays):
    """
    A polygon's 3-D points, the plane they lie in, and their 2-D coordinates in it.

    A value: the arrays are read-only copies, ``==`` compares them by value
    (see :class:`~grasp3_core._values.FrozenArrays`); not hashable.

    Attributes
    ----------
    points : (n, 3) float64 array
        The points in the message frame [m], message order.
    origin : (3,) float64 array
        Local origin in the plane (the points' centroid, projected onto the plane).
    axes : (3, 3) float64 array
        Rows ``u, v, n``: an orthonormal right-handed basis; ``u, v`` span the plane and ``n``
        is its unit normal. For a plane parallel to the frame's xy-plane it is the identity.
    xy : (n, 2) float64 array
        In-plane coordinates ``((p - origin)·u, (p - origin)·v)``: what the core solves.
        Orientation (clockwise or not) is the input's: the core accepts both.
    deviation : float
        Largest distance of a point from the plane [m] (0 for an exactly flat polygon).

    """

    points: FloatArray
    origin: FloatArray
    axes: FloatArray
    xy: FloatArray
    deviation: float

    _array_fields = ('points', 'origin', 'axes', 'xy')

    @property
    def normal(self) -> FloatArray:
        """Return the unit normal of the plane (the z axis of the contact poses)."""
        out: FloatArray = self.axes[2]
        return out

    def to_space(self, xy: npt.ArrayLike) -> FloatArray:
        """Map in-plane points (k, 2) back to the message frame (k, 3)."""
        Q = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        out: FloatArray = self.origin + Q @ self.axes[:2]
        return out

    def to_plane(self, points: npt.ArrayLike) -> FloatArray:
        """In-plane coordinates (k, 2) of frame points (k, 3): their orthogonal projection."""
        P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        out: FloatArray = (P - self.origin) @ self.axes[:2].T
        return out

    def distance(self, points: npt.ArrayLike) -> FloatArray:
        """Signed distances (k,) of frame points (k, 3) from the plane [m]."""
        P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        out: FloatArray = (P - self.origin) @ self.axes[2]
        return out

    def direction_to_space(self, d: npt.ArrayLike) -> FloatArray:
        """Map in-plane directions (k, 2) to directions in the message frame (k, 3)."""
        D = np.asarray(d, dtype=np.float64).reshape(-1, 2)
        out: FloatArray = D @ self.axes[:2]
        return out


def in_plane_axes(normal: FloatArray) -> FloatArray:
    """Rows u, v, n: u is the frame's x axis projected into the plane (y if x is normal)."""
    n = normal / np.linalg.norm(normal)
    # Sign convention: the normal points to +z; a vertical plane's to its largest component.
    ref = n[2] if n[2] != 0.0 else n[np.argmax(np.abs(n))]
    if ref < 0:
        n = -n
    for axis in (np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])):
        u = axis - np.dot(axis, n) * n
        if np.linalg.norm(u) > AXIS_TOL:
            break
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    out: FloatArray = np.vstack([u, v, n])
    return out


def plane_of_points(points: npt.ArrayLike, tolerance: float) -> PlanarPolygon:
    """
    Fit the plane of 3-D polygon points, within ``tolerance`` [m].

    Parameters
    ----------
    points : (n, 3) array-like of float
        Polygon points in boundary order, message frame.
    tolerance : float
        Largest accepted distance of a point from the plane [m].

    Returns
    -------
    PlanarPolygon
        All z equal: the frame's own axes (identity), z kept. Otherwise the SVD plane through
        the centroid, with ``u`` along the frame's x axis projected into it.

    Raises
    ------
    NonFiniteCoordinateError
        A coordinate is NaN or infinite (named by point index).
    NonPlanarError
        A point lies farther than ``tolerance`` from the fitted plane.

    Examples
    --------
    >>> pp = plane_of_points([[0, 0, 1], [1, 0, 1], [0, 1, 1]], tolerance=1e-6)
    >>> pp.axes.tolist(), float(pp.origin[2]), pp.deviation
    ([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], 1.0, 0.0)

    """
    P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    check_finite(P, 'point')
    if len(P) == 0:
        return PlanarPolygon(P, np.zeros(3), np.eye(3), np.zeros((0, 2)), 0.0)
    centroid = P.mean(axis=0)
    local = P - centroid
    if len(P) < 3 or np.ptp(P[:, 2]) == 0.0:
        # Parallel to the frame's xy-plane (or too few points for a plane: the core says so).
        axes = np.eye(3)
        deviation = 0.0 if len(P) < 3 else float(np.abs(local[:, 2]).max())
    else:
        # Total least squares plane: the normal is the right singular vector of the smallest
        # singular value of the centred points.
        _, _, vt = np.linalg.svd(local, full_matrices=False)
        axes = in_plane_axes(vt[2])
        dist = local @ axes[2]
        far = int(np.argmax(np.abs(dist)))
        deviation = float(abs(dist[far]))
        if deviation > tolerance:
            raise NonPlanarError(
                f'points are not planar: point {far} is {deviation:.6g} m from the fitted '
                f'plane (planarity_tolerance is {tolerance:.6g} m)')
    return PlanarPolygon(points=P, origin=centroid, axes=axes, xy=local @ axes[:2].T,
                         deviation=deviation)


def points_in_plane(points: npt.ArrayLike, plane: PlanarPolygon, tolerance: float, *,
                    what: str = 'points') -> FloatArray:
    """
    In-plane coordinates (k, 2) of frame points (k, 3) that lie on ``plane``.

    Parameters
    ----------
    points : (k, 3) array-like of float
        Points in the message frame [m].
    plane : PlanarPolygon
        The polygon's plane (its local origin and axes are used, as for the polygon).
    tolerance : float
        Largest accepted distance of a point from the plane [m].
    what : str
        How the error messages name the point set (e.g. ``'keep-out polygon 0'``).

    Returns
    -------
    (k, 2) float array
        The points' in-plane coordinates ``((p - origin)·u, (p - origin)·v)`` [m], those of
        ``plane.xy``.

    Raises
    ------
    NonFiniteCoordinateError
        A coordinate is NaN or infinite.
    NonPlanarError
        A point lies farther than ``tolerance`` from the plane (the farthest one is named).

    """
    P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    check_finite(P, 'point', context=f'{what}: ')
    if len(P):
        dist = np.abs(plane.distance(P))
        far = int(np.argmax(dist))
        if dist[far] > tolerance:
            raise NonPlanarError(
                f"{what}: point {far} is {dist[far]:.6g} m from the polygon's plane "
                f'(planarity_tolerance is {tolerance:.6g} m)')
    return plane.to_plane(P)
