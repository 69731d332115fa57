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
Conversions of the ``plan_gripper_grasp`` service: request → options, gripper plans → messages.

Data flows one way, as for three fingers (:mod:`grasp3_ros.conversions`): the request's
polygon is fitted into its plane (:func:`~grasp3_ros.conversions.planar_polygon_from_msg`),
:func:`gripper_options_from_request` gives the core's :class:`grasp3_core.GripperOptions`
(request fields left at 0 or empty take the node's ``gripper_*`` parameters),
:func:`grasp3_core.plan_gripper` plans ``plane.xy`` in a worker, :func:`gripper_in_space` maps
each grasp back into the message frame and :func:`gripper_grasp_to_msg` makes the
``grasp3/msg/GripperGrasp``. The geometry and the field conventions: docs/ros.md ("Grippers")
and docs/grippers.md.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any

from geometry_msgs.msg import Point, Pose
from grasp3_core import GripperGrasp, GripperOptions, GripperPlan
from grasp3_core._values import FrozenArrays
from grasp3_core.grippers import check_gripper_options
from grasp3_core.polygon import PlanarPolygon
from grasp3_ros.conversions import listed as listed_tail, pose_from_contact
import numpy as np

__all__ = ['HAND_CODES', 'SpatialGripperGrasp', 'failed_gripper_grasp', 'gripper_grasp_to_msg',
           'gripper_in_space', 'gripper_messages', 'gripper_options_from_request',
           'gripper_summary']

#: ``GripperGrasp.hand`` of each hand name (the message's HAND_* constants).
HAND_CODES = {'parallel': 0, 'three-jaw': 1}


@dataclass(frozen=True, eq=False)
class SpatialGripperGrasp(FrozenArrays):
    """
    A core gripper grasp mapped into the message frame (see :func:`gripper_in_space`).

    A value like the core's results: read-only arrays, ``==`` by value; not hashable.

    Attributes
    ----------
    result : GripperGrasp
        The core's grasp, in plane coordinates.
    plane : PlanarPolygon
        The polygon it was planned for.
    contacts : (k, 3) array
        Contact points in the frame [m], jaw order (k = 2 or 3).
    closing : (k, 3) array
        Unit closing directions (the way each jaw pushes), in the plane.
    position : (3,) array
        The grasp centre [m].
    x_axis : (3,) array
        The gripper's unit x axis (jaw 1's closing direction); its z axis is ``plane.normal``.
    intervals : (2k, 3) array
        Ends of the jaws' robustness intervals, two per jaw, jaw order [m].
    theta_arc : (2,) array
        Three-jaw: the feasible turn about the pose's z axis, relative to the pose [rad];
        parallel: NaN.

    """

    result: GripperGrasp
    plane: PlanarPolygon
    contacts: np.ndarray
    closing: np.ndarray
    position: np.ndarray
    x_axis: np.ndarray
    intervals: np.ndarray
    theta_arc: np.ndarray

    _array_fields = ('contacts', 'closing', 'position', 'x_axis', 'intervals', 'theta_arc')


def _unit_rows(d: np.ndarray) -> np.ndarray:
    out: np.ndarray = d / np.linalg.norm(d, axis=1, keepdims=True)
    return out


def gripper_options_from_request(request: Any, settings: Any) -> GripperOptions:
    """
    Return the checked :class:`grasp3_core.GripperOptions` of a ``PlanGripperGrasp`` request.

    Defaults (srv/PlanGripperGrasp.srv says the same): ``hand`` empty, ``mu``, ``finger_radius``
    0 take ``settings.gripper_*``; ``max_opening`` 0 takes ``gripper_max_opening`` and then
    ``min_opening`` 0 takes ``gripper_min_opening`` (with a ``max_opening`` given, 0 is no lower
    bound); the same for the radii. ``top_k`` is the listing, cut at ``max_grasps``.

    Parameters
    ----------
    request : grasp3.srv.PlanGripperGrasp.Request
        The request (its polygon is not read here).
    settings : grasp3_ros.params.Settings
        The node's parameters: the ``gripper_*`` defaults, ``max_grasps``, ``max_vertices``.

    Raises
    ------
    UnknownHandError, InvalidGripperError, InvalidParameterError
        :func:`grasp3_core.grippers.check_gripper_options`'s specific one-line refusals
        (``mu`` negative or not finite, a minimum above its maximum, ...).

    """
    def length(value: float, default: float) -> float:
        return default if value == 0.0 else value

    max_opening = float(request.max_opening)
    max_radius = float(request.max_radius)
    options = GripperOptions(
        hand=str(request.hand) or settings.gripper_hand,
        mu=length(float(request.mu), settings.gripper_mu),
        finger_radius=length(float(request.finger_radius), settings.gripper_finger_radius),
        min_opening=(float(request.min_opening) if max_opening != 0.0
                     else length(float(request.min_opening), settings.gripper_min_opening)),
        max_opening=length(max_opening, settings.gripper_max_opening),
        min_radius=(float(request.min_radius) if max_radius != 0.0
                    else length(float(request.min_radius), settings.gripper_min_radius)),
        max_radius=length(max_radius, settings.gripper_max_radius),
        top=int(request.top_k), max_grasps=settings.max_grasps,
        max_vertices=settings.max_vertices)
    check_gripper_options(options)
    return options


def gripper_in_space(grasp: GripperGrasp, plane: PlanarPolygon) -> SpatialGripperGrasp:
    """Map a core gripper grasp planned on ``plane.xy`` back into the message frame."""
    if grasp.theta_arc is not None:
        lo = math.remainder(float(grasp.theta_arc[0]) - grasp.yaw, 2.0 * math.pi)
        arc = np.array([lo, lo + float(grasp.theta_arc[1] - grasp.theta_arc[0])])
    else:
        arc = np.full(2, math.nan)
    return SpatialGripperGrasp(
        result=grasp, plane=plane, contacts=plane.to_space(grasp.contacts),
        closing=_unit_rows(plane.direction_to_space(grasp.closing)),
        position=plane.to_space(grasp.position)[0],
        x_axis=_unit_rows(plane.direction_to_space(grasp.x_axis))[0],
        intervals=plane.to_space(np.asarray(grasp.intervals).reshape(-1, 2)), theta_arc=arc)


def _point(p: np.ndarray) -> Point:
    return Point(x=float(p[0]), y=float(p[1]), z=float(p[2]))


def _empty(msg: Any, value: float) -> Any:
    """Fill ``msg`` as a grasp that is not there: no contacts, floats ``value``."""
    msg.feasible = False
    msg.gripper_pose = Pose()          # the identity at the frame origin
    msg.epsilon = msg.opening = msg.robustness = value
    msg.theta_arc = [math.nan, math.nan]
    msg.center_shift = msg.rho_con = math.nan
    return msg


def failed_gripper_grasp(header: Any = None) -> Any:
    """Return the ``grasp`` of a failed answer: nothing computed, every float NaN."""
    from grasp3.msg import GripperGrasp as GripperGraspMsg   # generated by rosidl
    msg = _empty(GripperGraspMsg(), math.nan)
    if header is not None:
        msg.header = header
    msg.mu = msg.gap = math.nan
    msg.gripper_pose.position.x = msg.gripper_pose.position.y = math.nan
    msg.gripper_pose.position.z = math.nan
    return msg


def gripper_grasp_to_msg(grasp: SpatialGripperGrasp | None, plan: GripperPlan,
                         header: Any) -> Any:
    """
    Return the ``grasp3/msg/GripperGrasp`` of one grasp of ``plan`` (None: no feasible grasp).

    The plan gives the hand, ``mu``, ``certified`` and ``gap`` (the same for every grasp of
    one plan); the frame and stamp are ``header``'s. The poses: position, x axis as
    :class:`SpatialGripperGrasp` says, z axis the plane normal (REP 103).
    """
    from grasp3.msg import GripperGrasp as GripperGraspMsg   # generated by rosidl
    msg = GripperGraspMsg()
    msg.header = header
    hand = plan.options.hand
    msg.hand, msg.hand_name = HAND_CODES[hand], hand
    msg.mu = float(plan.options.mu)
    msg.certified, msg.gap = bool(plan.certified), float(plan.gap)
    if grasp is None:
        return _empty(msg, 0.0)
    r, normal = grasp.result, grasp.plane.normal
    msg.feasible = True
    msg.gripper_pose = pose_from_contact(grasp.position, grasp.x_axis, normal)
    msg.opening = float(r.opening)
    msg.contacts = [pose_from_contact(c, d, normal)
                    for c, d in zip(grasp.contacts, grasp.closing)]
    msg.edges = [int(e) for e in r.edges]
    msg.epsilon = float(r.epsilon)
    msg.margins = [float(m) for m in r.margins]
    msg.intervals = [_point(p) for p in grasp.intervals]
    msg.robustness = float(r.robustness)
    msg.theta_arc = [float(a) for a in grasp.theta_arc]
    msg.center_shift = math.nan if r.center_shift is None else float(r.center_shift)
    msg.rho_con = math.nan if r.rho_con is None else float(r.rho_con)
    return msg


def gripper_summary(plan: GripperPlan, listed: int) -> str:
    """
    Give the one-line message of a successful answer.

    E.g. ``parallel grasp on edges [0, 2], epsilon 0.248069, opening 0.04 m``, then
    ``; not certified (time limit, gap 0.0123)`` when the search stopped at its time limit
    (or ``work bound``) first, and with a listing
    ``; 3 grasps listed`` (`` (truncated at max_grasps 2)`` when cut).
    """
    o, best = plan.options, plan.best
    stop = 'time limit' if plan.stats.get('timed_out') else 'work bound'
    if best is not None:
        message = (f'{o.hand} grasp on edges {[int(e) for e in best.edges]}, '
                   f'epsilon {best.epsilon:.6f}, opening {best.opening:.6g} m')
    elif not plan.certified:
        message = f'no feasible {o.hand} grasp found before the {stop}'
    elif o.hand == 'parallel':
        message = (f'no feasible parallel grasp exists for this polygon with mu {o.mu:g}, '
                   f'finger radius {o.finger_radius:g} m and opening in '
                   f'[{o.min_opening:g}, {o.max_opening:g}] m')
    else:
        message = (f'no feasible three-jaw grasp exists for this polygon with mu {o.mu:g}, '
                   f'finger radius {o.finger_radius:g} m and radius in '
                   f'[{o.min_radius:g}, {o.max_radius:g}] m')
    if not plan.certified:
        message += f'; not certified ({stop}, gap {plan.gap:.3g})'
    if o.top:
        message += listed_tail(listed, 'grasp', plan.truncated, o.max_grasps)
    return message


def gripper_messages(plan: GripperPlan, plane: PlanarPolygon, header: Any):
    """
    Return ``(grasp, grasps, best)`` of a plan: the best grasp's message, the listing's.

    ``best`` is the best grasp in the frame (:class:`SpatialGripperGrasp`, for the markers),
    None when the polygon has no feasible grasp.
    """
    best = None if plan.best is None else gripper_in_space(plan.best, plane)
    grasps = [gripper_grasp_to_msg(gripper_in_space(g, plane), plan, header)
              for g in plan.grasps]
    return gripper_grasp_to_msg(best, plan, header), grasps, best
