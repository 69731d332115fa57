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
Conversions between ROS messages and grasp3_core arrays, and the polygon's plane.

``PolygonStamped`` → :func:`planar_polygon_from_msg` (float64 points, their plane, 2-D
coordinates in it) and :func:`plan_options_from_request` (the request's keep-outs and centre
in that plane) → :func:`grasp3_core.plan` → :func:`grasp_in_space` (back into the frame) →
:func:`grasp_to_msg`. Points become float64 at once and the geometry runs about their centroid:
nothing more than ``Point32``'s float32 rounding is lost. docs/ros.md, "3-D polygons" and
"Precision far from the frame origin".
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any

from geometry_msgs.msg import Point, Point32, PolygonStamped, Pose, Quaternion

from grasp3_core import (DEFAULT_MAX_GRASPS, GraspResult, InvalidCenterError, InvalidKeepOutError,
                         NonFiniteCoordinateError, NonPlanarError, PlanOptions)
from grasp3_core._values import FrozenArrays
from grasp3_core.polygon import PlanarPolygon, plane_of_points, points_in_plane
import numpy as np

__all__ = [
    'PlanarPolygon',
    'SpatialGrasp',
    'counted',
    'listed',
    'failed_grasp',
    'plan_options_from_request',
    'grasp_in_space',
    'grasp_summary',
    'grasp_to_msg',
    'keep_out_in_plane',
    'plane_of_points',
    'planar_polygon_from_msg',
    'point_in_plane',
    'points_from_msg',
    'points_in_plane',
    'polygon_msg_from_points',
    'pose_from_contact',
    'quaternion_from_matrix',
]


@dataclass(frozen=True, eq=False)
class SpatialGrasp(FrozenArrays):
    """
    A core result mapped into the message frame (see :func:`grasp_in_space`).

    A value like the core's results: the arrays are read-only copies and ``==`` compares by
    value (:class:`grasp3_core._values.FrozenArrays`); not hashable.

    Attributes
    ----------
    result : GraspResult
        The core's result, in plane coordinates.
    plane : PlanarPolygon
        The polygon it was solved for.
    contacts : (3, 3) array, or (0, 3) when not feasible
        Contact points in the frame [m].
    normals : (3, 3) array, or (0, 3)
        Unit inward normals (finger push directions) in the frame.
    center : (3,) array or None
        Concurrency point of the normal lines in the frame [m].

    """

    result: GraspResult
    plane: PlanarPolygon
    contacts: np.ndarray
    normals: np.ndarray
    center: np.ndarray | None

    _array_fields = ('contacts', 'normals', 'center')


def points_from_msg(polygon: PolygonStamped) -> np.ndarray:
    """Return the points of a ``PolygonStamped``, an (n, 3) float64 array (float32 widened)."""
    pts = polygon.polygon.points
    return np.array([(p.x, p.y, p.z) for p in pts], dtype=np.float64).reshape(len(pts), 3)


def polygon_msg_from_points(points, frame_id: str = '', stamp=None) -> PolygonStamped:
    """
    Make a ``PolygonStamped`` of (n, 2) or (n, 3) points (z = 0 for 2-D points).

    ``Point32`` fields are float32: coordinates are rounded when the message is serialized.
    """
    arr = np.asarray(points, dtype=np.float64)
    msg = PolygonStamped()
    msg.header.frame_id = frame_id
    if stamp is not None:
        msg.header.stamp = stamp
    msg.polygon.points = [
        Point32(x=float(p[0]), y=float(p[1]), z=float(p[2]) if len(p) > 2 else 0.0)
        for p in arr]
    return msg


def planar_polygon_from_msg(polygon: PolygonStamped, tolerance: float) -> PlanarPolygon:
    """:func:`plane_of_points` of a ``PolygonStamped``'s points."""
    return plane_of_points(points_from_msg(polygon), tolerance)


def keep_out_in_plane(polygons, plane: PlanarPolygon, tolerance: float) -> list[np.ndarray]:
    """
    Keep-out ``geometry_msgs/Polygon`` messages as (m, 2) arrays in ``plane``'s coordinates.

    Each keep-out polygon's points must lie on the polygon's plane within ``tolerance``
    (:func:`points_in_plane`); their validity as polygons is the core's to check.

    Raises
    ------
    InvalidKeepOutError
        A point is not finite or lies off the plane; the message names the keep-out polygon
        and its point.

    """
    out = []
    for i, poly in enumerate(polygons):
        P = np.array([(p.x, p.y, p.z) for p in poly.points],
                     dtype=np.float64).reshape(len(poly.points), 3)
        try:
            out.append(points_in_plane(P, plane, tolerance, what=f'keep-out polygon {i}'))
        except (NonFiniteCoordinateError, NonPlanarError) as exc:
            raise InvalidKeepOutError(str(exc)) from None
    return out


def point_in_plane(point, plane: PlanarPolygon) -> np.ndarray:
    """
    In-plane coordinates (2,) of one frame point (a ``Point`` or (3,) array), projected.

    A point off the plane is projected along the plane normal (no tolerance check): a fixed
    centre only matters through the lines normal to the edges, which lie in the plane.

    Raises
    ------
    InvalidCenterError
        A coordinate is NaN or infinite.

    """
    p = np.asarray((point.x, point.y, point.z) if hasattr(point, 'x') else point,
                   dtype=np.float64).reshape(3)
    if not np.isfinite(p).all():
        raise InvalidCenterError(
            'centre has a non-finite coordinate '
            f'({float(p[0])!r}, {float(p[1])!r}, {float(p[2])!r})')
    return plane.to_plane(p)[0]


def plan_options_from_request(request, plane: PlanarPolygon, *, algorithm: str,
                              max_vertices: int, tolerance: float,
                              max_grasps: int = DEFAULT_MAX_GRASPS):
    """
    Return the core's :class:`grasp3_core.PlanOptions` for a ``PlanGrasp`` request.

    Parameters
    ----------
    request : grasp3.srv.PlanGrasp.Request or grasp3.action.PlanGrasp.Goal, or None
        The request's variants (the goal has the same fields). None (the ``polygon`` topic
        path): the plain optimal grasp.
    plane : PlanarPolygon
        The request polygon's plane: keep-out polygons and the centre are mapped into its
        coordinates, the ones the core solves ``plane.xy`` in.
    algorithm, max_vertices, max_grasps :
        The node's parameters.
    tolerance : float
        ``planarity_tolerance`` [m], for the keep-out points.

    Returns
    -------
    (PlanOptions, list of (m, 2) arrays)
        The options, and the keep-out polygons in plane coordinates (for the markers).
        Request values are passed on unchecked (a negative ``finger_radius``, a NaN ``mu``):
        the core refuses them with a specific :class:`grasp3_core.Grasp3Error`. ``mu == 0``
        means no friction report and ``torque_length == 0`` means 1.0.

    Raises
    ------
    InvalidKeepOutError
        A keep-out point is not finite or lies off the plane.
    InvalidCenterError
        ``use_center`` with a non-finite centre.

    """
    if request is None:
        return PlanOptions(algorithm=algorithm, max_vertices=max_vertices,
                           max_grasps=max_grasps), []
    keep_out = keep_out_in_plane(request.keep_out, plane, tolerance)
    center = point_in_plane(request.center, plane) if request.use_center else None
    mu = float(request.mu)
    torque_length = float(request.torque_length)
    options = PlanOptions(
        algorithm=algorithm, max_vertices=max_vertices, max_grasps=max_grasps,
        keep_out=tuple(keep_out),
        finger_radius=float(request.finger_radius),
        center=None if center is None else (float(center[0]), float(center[1])),
        all_optimal=bool(request.all_optimal), eps=float(request.eps), top=int(request.top_k),
        mu=None if mu == 0.0 else mu,
        torque_length=1.0 if torque_length == 0.0 else torque_length)
    return options, keep_out


def grasp_in_space(result: GraspResult, plane: PlanarPolygon) -> SpatialGrasp:
    """Map a core result solved on ``plane.xy`` back into the message frame."""
    if not result.feasible or result.center is None:
        return SpatialGrasp(result, plane, np.zeros((0, 3)), np.zeros((0, 3)), None)
    normals = plane.direction_to_space(result.normals)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return SpatialGrasp(result=result, plane=plane, contacts=plane.to_space(result.contacts),
                        normals=normals, center=plane.to_space(result.center)[0])


def quaternion_from_matrix(R) -> np.ndarray:
    """
    Return the unit quaternion (x, y, z, w) of a 3x3 rotation matrix, w >= 0.

    Examples
    --------
    >>> quaternion_from_matrix(np.eye(3)).tolist()
    [0.0, 0.0, 0.0, 1.0]

    """
    R = np.asarray(R, dtype=np.float64)
    # Shepperd's method: branch on the largest of the four squared components.
    t = np.trace(R)
    diag = np.diag(R)
    k = int(np.argmax([t, *diag]))
    if k == 0:
        w = np.sqrt(1.0 + t) / 2.0
        q = np.array([(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
                      (R[1, 0] - R[0, 1]) / (4 * w), w])
    else:
        i = k - 1
        j, m = (i + 1) % 3, (i + 2) % 3
        s = np.sqrt(1.0 + R[i, i] - R[j, j] - R[m, m]) * 2.0
        q = np.empty(4)
        q[i] = s / 4.0
        q[j] = (R[j, i] + R[i, j]) / s
        q[m] = (R[m, i] + R[i, m]) / s
        q[3] = (R[m, j] - R[j, m]) / s
    q /= np.linalg.norm(q)
    return (-q if q[3] < 0 else q) + 0.0     # + 0.0: no negative zeros


def pose_from_contact(position, inward_normal, plane_normal) -> Pose:
    """Contact pose: at ``position``, x axis = inward normal, z axis = plane normal."""
    x = np.asarray(inward_normal, dtype=np.float64)
    z = np.asarray(plane_normal, dtype=np.float64)
    x = x - np.dot(x, z) * z          # exactly in the plane, against rounding
    x /= np.linalg.norm(x)
    (x0, x1, x2), (z0, z1, z2) = x.tolist(), z.tolist()
    # y = z x x, written out: the same products and differences as np.cross (bit for bit),
    # without its per-call axis handling, which cost more than the rest of this function
    y0, y1, y2 = z1 * x2 - z2 * x1, z2 * x0 - z0 * x2, z0 * x1 - z1 * x0
    q = quaternion_from_matrix(np.array([[x0, y0, z0], [x1, y1, z1], [x2, y2, z2]]))
    p = np.asarray(position, dtype=np.float64)
    return Pose(position=Point(x=float(p[0]), y=float(p[1]), z=float(p[2])),
                orientation=Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]),
                                       w=float(q[3])))


def grasp_to_msg(grasp: SpatialGrasp, header, friction=None):
    """
    Return the ``grasp3/msg/Grasp`` of a grasp, in the frame and stamp of ``header``.

    When there is no force-closure grasp: ``force_closure`` false, empty ``contacts``,
    ``edges`` and ``forces``, ``center`` at the origin, ``alpha_max`` pi, radii 0.

    ``friction``: the grasp's :class:`grasp3_core.three_finger.friction.FrictionQuality`, or
    None (no friction asked, or no grasp to rate): then the five friction fields are NaN.
    """
    from grasp3.msg import Grasp   # generated by rosidl; imported late so the rest needs no build
    r = grasp.result
    msg = Grasp()
    msg.header = header
    nan = float('nan')
    msg.mu = nan if friction is None else float(friction.mu)
    msg.friction_quality = nan if friction is None else float(friction.quality)
    msg.friction_lower_bound = nan if friction is None else float(friction.lower_bound)
    msg.friction_paper_bound = nan if friction is None else float(friction.paper_bound)
    msg.torque_length = nan if friction is None else float(friction.torque_length)
    msg.force_closure = bool(r.feasible)
    msg.alpha_max = float(r.alpha_max)
    msg.rho_con = float(r.rho_con)
    msg.rho_max = float(r.rho_max)
    msg.tolerance = float(r.tolerance)
    if r.feasible:
        msg.contacts = [pose_from_contact(c, n, grasp.plane.normal)
                        for c, n in zip(grasp.contacts, grasp.normals)]
        msg.edges = [int(e) for e in r.edges]
        msg.forces = [float(f) for f in r.forces]
        c = grasp.center
        assert c is not None     # feasible: the concurrency point exists
        msg.center = Point(x=float(c[0]), y=float(c[1]), z=float(c[2]))
    return msg


def failed_grasp(header: Any = None) -> Any:
    """Return the ``grasp`` of a failed answer: nothing computed, so every float is NaN."""
    from grasp3.msg import Grasp   # generated by rosidl
    g = Grasp()
    if header is not None:
        g.header = header
    nan = math.nan
    g.alpha_max = g.rho_con = g.rho_max = g.tolerance = nan
    g.mu = g.friction_quality = g.friction_lower_bound = g.friction_paper_bound = nan
    g.torque_length = nan
    g.center.x = g.center.y = g.center.z = nan
    return g


def counted(n: int, noun: str) -> str:
    """Write a count with its noun, singular for one: ``1 grasp``, ``3 grasps``, ``0 sets``."""
    return f'{n} {noun}' if n == 1 else f'{n} {noun}s'


def listed(n: int, noun: str, truncated: bool, max_grasps: int) -> str:
    """Write a listing's tail: ``; 3 grasps listed``, `` (truncated at max_grasps 3)`` if cut."""
    cut = f' (truncated at max_grasps {max_grasps})' if truncated else ''
    return f'; {counted(n, noun)} listed{cut}'


def grasp_summary(grasp: Any, grasps: list, result: Any) -> str:
    """Give the one-line message of a ``plan_grasp`` answer: its messages and the core's Plan."""
    options = result.options
    if grasp.force_closure:
        message = (f'force-closure grasp on edges {list(grasp.edges)}, '
                   f'rho_con {grasp.rho_con:.6f}')
    elif options.keep_out or options.finger_radius or options.center is not None:
        message = ('no force-closure three-finger grasp exists for this polygon '
                   'with these keep-out polygons, finger radius or centre')
    else:
        message = 'no force-closure three-finger grasp exists for this polygon'
    if options.all_optimal or options.top:
        message += listed(len(grasps), 'grasp', result.truncated, options.max_grasps)
    return message
