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
Conversions of ``locate_part``: the observation's chart, and a worker's answer into messages.

The observed outline is located in a 2-D chart of its plane (:func:`located_chart`); the
worker answers with the JSON of ``grasp3 locate --json``
(:class:`grasp3_ros.known_parts.Located`); :func:`location_view` maps it back into the frame
(the pose, the outlines, each hand's best grasp as the other tasks' spatial grasps) and
:func:`location_to_msg` makes the ``grasp3/msg/PartLocation``. docs/ros.md, "Known parts".
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import json
import math
from typing import Any

from geometry_msgs.msg import Point, Point32, Polygon, Pose, Pose2D, Quaternion
from grasp3_core import GraspResult, GripperGrasp, GripperOptions, GripperPlan
from grasp3_core.errors import InvalidParameterError
from grasp3_core.polygon import PlanarPolygon
from grasp3_core.three_finger.friction import FrictionQuality
from grasp3_ros.conversions import (failed_grasp, grasp_in_space, grasp_to_msg,
                                    quaternion_from_matrix, SpatialGrasp)
from grasp3_ros.gripper_conversions import (gripper_grasp_to_msg, gripper_in_space,
                                            SpatialGripperGrasp)
from grasp3_ros.known_parts import Located
import numpy as np

__all__ = ['GRIPPER_HANDS', 'LocationView', 'failed_location', 'located_chart',
           'location_summary', 'location_to_msg', 'location_view', 'pose_in_space']

#: The hands whose grasps have a message of their own (``grasp3/GripperGrasp``).
GRIPPER_HANDS = ('parallel', 'three-jaw')
#: Smallest |cos| of the angle between a request's ``up`` and the plane normal: below it
#: ``up`` lies (almost) in the plane and names no side.
UP_MIN_COSINE = 1e-6
#: The score's fields (grasp3/PartScore), in order.
SCORE_FIELDS = ('cost', 'rms', 'inliers', 'coverage', 'max_gap', 'noise', 'tolerance',
                'median', 'margin', 'pose_margin')


def located_chart(plane: PlanarPolygon, up: Any = None) -> PlanarPolygon:
    """
    Give the chart of a polygon's plane a part is located in (its ``xy`` are located).

    A polygon parallel to the frame's xy-plane keeps the frame's own ``(x, y)`` (so a pose is
    the frame's, as ``grasp3 locate`` on the same points), others the fitted plane's
    ``(u, v)`` about its origin. The chart is seen from the side of its normal: by default
    +z of the frame; a ``up`` vector (a ``Vector3``, None or zero: the default) on the other
    side turns it over (``v`` and the normal reversed), else a part would be seen mirrored.

    Raises
    ------
    InvalidParameterError
        ``up`` not finite, or in the plane (it names no side).

    """
    axes, origin = plane.axes, plane.origin
    if np.array_equal(axes, np.eye(3)):
        origin = np.array([0.0, 0.0, float(origin[2])])
    if up is not None:
        u = np.array([up.x, up.y, up.z], dtype=np.float64)
        if not np.isfinite(u).all():
            raise InvalidParameterError(f'up has a non-finite coordinate ({u[0]:g}, {u[1]:g}, '
                                        f'{u[2]:g})')
        length = float(np.linalg.norm(u))
        if length > 0.0:
            cosine = float(u @ axes[2]) / length
            if abs(cosine) < UP_MIN_COSINE:
                raise InvalidParameterError(
                    f"up ({u[0]:g}, {u[1]:g}, {u[2]:g}) lies in the polygon's plane: it must "
                    "point to the side the part's top face looks to")
            if cosine < 0.0:
                axes = axes * np.array([[1.0], [-1.0], [-1.0]])
    xy = (plane.points - origin) @ axes[:2].T
    return replace(plane, origin=origin, axes=axes, xy=xy)


def pose_in_space(pose: dict[str, Any], chart: PlanarPolygon) -> Pose:
    """
    Give a located pose (``{"x", "y", "theta", "flipped"}`` in ``chart``) as a frame pose.

    Position: the model origin; x axis: the model's x axis; z axis: the chart's normal, or
    its opposite when flipped: the rotation maps model points ``(x, y, 0)`` onto the part.
    """
    c, s = math.cos(pose['theta']), math.sin(pose['theta'])
    f = -1.0 if pose['flipped'] else 1.0
    x, y = chart.direction_to_space([[c, s], [-s * f, c * f]])
    R = np.column_stack([x, y, np.cross(x, y)])
    q = quaternion_from_matrix(R)
    p = chart.to_space([pose['x'], pose['y']])[0]
    return Pose(position=Point(x=float(p[0]), y=float(p[1]), z=float(p[2])),
                orientation=Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]),
                                       w=float(q[3])))


def _grasp_result(plan: dict[str, Any], vertices: Any) -> GraspResult:
    """Give the core's result of a three-finger plan's JSON (its best grasp)."""
    feasible = bool(plan['feasible'])
    center = plan.get('center')
    return GraspResult(
        feasible=feasible, edges=tuple(int(e) for e in plan['edges']),
        contacts=np.asarray(plan['contacts'], dtype=float).reshape(-1, 2),
        normals=np.asarray(plan['normals'], dtype=float).reshape(-1, 2),
        center=None if center is None else np.asarray(center, dtype=float),
        forces=np.asarray(plan['forces'], dtype=float), alpha_max=float(plan['alpha_max']),
        rho_con=float(plan['rho_con']), rho_max=float(plan['rho_max']),
        tolerance=float(plan['tolerance']), algorithm=str(plan.get('algorithm', '')),
        vertices=np.asarray(vertices, dtype=float).reshape(-1, 2))


def _gripper_plan(plan: dict[str, Any], options: GripperOptions) -> GripperPlan:
    """Give the core's plan of a gripper plan's JSON (its best grasp only)."""
    best = None
    if plan['feasible']:
        arc, shift, rho = plan.get('theta_arc'), plan.get('center_shift'), plan.get('rho_con')
        best = GripperGrasp(
            hand=plan['hand'], edges=tuple(int(e) for e in plan['edges']),
            contacts=np.asarray(plan['contacts'], dtype=float),
            normals=np.asarray(plan['normals'], dtype=float),
            closing=np.asarray(plan['closing'], dtype=float), epsilon=float(plan['epsilon']),
            margins=np.asarray(plan['margins'], dtype=float),
            intervals=np.asarray(plan['intervals'], dtype=float),
            position=np.asarray(plan['gripper_pose']['position'], dtype=float),
            yaw=float(plan['gripper_pose']['yaw']), opening=float(plan['opening']),
            robustness=float(plan['robustness']),
            theta_arc=None if arc is None else np.asarray(arc, dtype=float),
            center_shift=None if shift is None else float(shift),
            rho_con=None if rho is None else float(rho))
    return GripperPlan(best=best, certified=bool(plan['certified']), gap=float(plan['gap']),
                       n_vertices=int(plan.get('n_vertices', 0)), options=options)


@dataclass(frozen=True)
class LocationView:
    """
    A worker's answer mapped into the frame: what the message and the markers show.

    ``outline``: the located model's outline (k, 3), or with no part the best candidate's,
    or None; ``origin``, ``x_axis``: the located model frame's origin and unit x axis (None
    with no part); ``three``: the three-finger grasp (None: no such plan) and its friction
    report; ``grippers``: (hand, grasp or None, its plan) per gripper hand.
    """

    located: Located
    chart: PlanarPolygon
    outline: np.ndarray | None
    origin: np.ndarray | None
    x_axis: np.ndarray | None
    three: SpatialGrasp | None
    friction: FrictionQuality | None
    grippers: tuple[tuple[str, SpatialGripperGrasp | None, GripperPlan], ...]

    @property
    def part(self) -> str:
        """Give the located model's id, '' when none fits."""
        return self.located.location['part'] or ''


def location_view(located: Located, chart: PlanarPolygon) -> LocationView:
    """Map a worker's answer, located in ``chart``, into the frame."""
    d = located.location
    grasps = d['grasps']
    on = d['outline'] if d['planned_on'] == 'model' else chart.xy
    outline = d['outline'] if d['part'] is not None else located.candidate_outline
    three, friction = None, None
    if 'three-finger' in grasps:
        plan = grasps['three-finger']
        three = grasp_in_space(_grasp_result(plan, on), chart)
        if plan.get('friction'):
            friction = FrictionQuality(**plan['friction'])
    grippers = []
    for hand in located.hands:
        if hand in GRIPPER_HANDS and hand in grasps:
            options = GripperOptions(**{**located.hands[hand], 'hand': hand})
            plan = _gripper_plan(grasps[hand], options)
            best = None if plan.best is None else gripper_in_space(plan.best, chart)
            grippers.append((hand, best, plan))
    origin = x_axis = None
    if d['part'] is not None:
        p = d['pose']
        origin = chart.to_space([p['x'], p['y']])[0]
        x_axis = chart.direction_to_space([math.cos(p['theta']), math.sin(p['theta'])])[0]
    return LocationView(located, chart, None if outline is None else chart.to_space(outline),
                        origin, x_axis, three, friction, tuple(grippers))


def _score(msg: Any, score: dict[str, Any] | None) -> None:
    for name in SCORE_FIELDS:
        value = None if score is None else score.get(name)
        setattr(msg, name, math.nan if value is None else float(value))


def _check(hand: str, plan: dict[str, Any] | None) -> Any:
    """Give the ``grasp3/GraspCheck`` of a hand's moved plan (its best grasp)."""
    from grasp3.msg import GraspCheck    # generated by rosidl
    msg = GraspCheck(hand=hand, max_distance=math.nan, normal_error=math.nan)
    if plan is not None and hand == 'fixture':
        plan = (plan.get('fixtures') or [None])[0]
    check = None if plan is None else plan.get('check')
    if check:
        msg.checked = True
        msg.max_distance = float(check['max_distance'])
        msg.within_tolerance = bool(check['within_tolerance'])
        msg.observed = bool(check['observed'])
        if check.get('normal_error') is not None:
            msg.normal_error = float(check['normal_error'])
        msg.force_closure = bool(check.get('force_closure', False))
    return msg


def _polygon(points: np.ndarray | None) -> Polygon:
    pts: Any = [] if points is None else points
    return Polygon(points=[Point32(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in pts])


def location_to_msg(view: LocationView, header: Any) -> Any:
    """Give the ``grasp3/msg/PartLocation`` of a located (or not) part, in ``header``'s frame."""
    from grasp3.msg import PartLocation    # generated by rosidl
    d, chart = view.located.location, view.chart
    msg = PartLocation(header=header, part=view.part, planned_on=d['planned_on'] or '',
                       n_models=int(d['n_models']), location_json=json.dumps(d))
    _score(msg.score, d['score'])
    for c in d['candidates']:
        msg.candidates.append(c['part'])
        msg.candidate_costs.append(float(c['score']['cost']))
    if d['part'] is not None:
        msg.pose, msg.flipped = pose_in_space(d['pose'], chart), bool(d['pose']['flipped'])
        msg.plane_pose = Pose2D(x=d['pose']['x'], y=d['pose']['y'], theta=d['pose']['theta'])
        msg.equivalent_poses = [pose_in_space(p, chart) for p in d['equivalent_poses']]
        msg.equivalent_flipped = [bool(p['flipped']) for p in d['equivalent_poses']]
        msg.model_outline = _polygon(view.outline)
    located = d['planned_on'] == 'model'
    msg.checks = [_check(h, d['grasps'].get(h) if located else None) for h in view.located.hands]
    if view.three is not None:
        msg.three_finger = grasp_to_msg(view.three, header, view.friction)
    else:
        msg.three_finger = failed_grasp(header)
    msg.grippers = [gripper_grasp_to_msg(best, plan, header) for _, best, plan in view.grippers]
    return msg


def failed_location(header: Any = None) -> Any:
    """Give the ``location`` of a failed answer: nothing computed, every float NaN."""
    from grasp3.msg import PartLocation    # generated by rosidl
    msg = PartLocation()
    if header is not None:
        msg.header = header
    _score(msg.score, None)
    msg.three_finger = failed_grasp(header)
    nan = math.nan
    msg.plane_pose = Pose2D(x=nan, y=nan, theta=nan)
    msg.pose.position = Point(x=nan, y=nan, z=nan)
    return msg


def location_summary(view: LocationView) -> str:
    """
    Give the one-line message of an answer.

    ``part bracket at (0.1, 0.2) m, theta 0.5 rad: cost 0.012, inliers 0.98, coverage 0.97``
    (``, flipped``); with no part: ``no model fits (best: bracket, cost 0.6, inliers 0.3,
    coverage 0.2)``, and ``; planned on the observed outline`` with plan_unknown.
    """
    d = view.located.location
    s = d['score']
    fit = '' if s is None else (f"cost {s['cost']:.4g}, inliers {s['inliers']:.3f}, "
                                f"coverage {s['coverage']:.3f}")
    if d['part'] is None:
        best = d['candidates'][0]['part'] if d['candidates'] else None
        line = (f'no model of {d["n_models"]} fits'
                + (f' (best: {best}, {fit})' if best is not None else ''))
    else:
        p = d['pose']
        line = (f"part {d['part']} at ({p['x']:.6g}, {p['y']:.6g}), theta {p['theta']:.6g} rad"
                f"{', flipped' if p['flipped'] else ''}: {fit}")
    if d['planned_on'] == 'observation':
        line += '; planned on the observed outline'
    return line
