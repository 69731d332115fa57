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
The ``plan_fingers`` task: m = 4..6 frictionless fingers on candidate points (paper VI.D).

The request's polygon, candidates and keep-out polygons are mapped into the polygon's plane
(:func:`fingers_options_from_request`), :func:`grasp3_core.plan_fingers` runs on it, and
:func:`fill_response` maps the plan back: contact poses with x along the push direction and z
along the plane normal, in the input frame. docs/ros.md, "Services"; docs/fingers.md.
"""

from __future__ import annotations

from typing import Any

from grasp3.action import PlanFingers as PlanFingersAction
from grasp3.srv import PlanFingers
from grasp3_core import FingerOptions, FingerPlan, plan_fingers
from grasp3_core.errors import InvalidCandidateError
from grasp3_core.polygon import PlanarPolygon
from grasp3_ros.conversions import (keep_out_in_plane, listed as listed_tail, points_in_plane,
                                    pose_from_contact)
from grasp3_ros.markers import finger_markers
from grasp3_ros.tasks.anytime import AnytimeTask, timed_out_of
from grasp3_ros.tasks.protocol import Answer, Inputs, Job, plane_of_request
import numpy as np

__all__ = ['FingersTask', 'fill_response', 'fingers_options_from_request', 'snap_to_edges']


def snap_to_edges(xy: np.ndarray, edges: list[int], polygon_xy: np.ndarray,
                  tolerance: float) -> np.ndarray:
    """
    Project in-plane candidate points within ``tolerance`` [m] of their edge's line onto it.

    ``Point32`` polygons are float32: a candidate computed on the caller's float64 part is
    off the rounded edge by about 1e-7 of the coordinates.  Points farther than ``tolerance``,
    or naming an edge that does not exist, are left for the core to refuse.
    """
    out = np.array(xy, dtype=np.float64, copy=True)
    n = len(polygon_xy)
    for i, e in enumerate(edges):
        if not 0 <= e < n:
            continue
        a, b = polygon_xy[e], polygon_xy[(e + 1) % n]
        d = b - a
        length2 = float(d @ d)
        if length2 <= 0:
            continue
        t = float((out[i] - a) @ d) / length2
        foot = a + t * d
        if float(np.hypot(*(out[i] - foot))) <= tolerance:
            out[i] = foot
    return out


def fingers_options_from_request(request: Any, plane: PlanarPolygon, *, tolerance: float,
                                 max_vertices: int, max_grasps: int, m: int = 4,
                                 default_spacing: float = 0.0) -> FingerOptions:
    """
    Return the core's :class:`~grasp3_core.FingerOptions` of a ``PlanFingers`` request.

    Values are passed on unchecked (the core refuses them with a specific error), except that
    the candidate points and edges must be lists of one length.  ``request.m`` 0 takes ``m``;
    ``request.spacing`` 0 with no candidates takes ``default_spacing`` (0 there too: neither
    is asked for, which the core refuses).

    Raises
    ------
    InvalidCandidateError, InvalidKeepOutError, NonPlanarError
        Mismatched candidate lists, or points not finite or off the polygon's plane.

    """
    keep_out = keep_out_in_plane(request.keep_out, plane, tolerance)
    candidates = None
    explicit = bool(request.candidate_points or request.candidate_edges)
    asked = float(request.spacing)
    if asked == 0.0 and not explicit:
        asked = float(default_spacing)
    spacing = None if asked == 0.0 else asked
    if spacing is None and explicit:
        pts, edges = list(request.candidate_points), [int(e) for e in request.candidate_edges]
        if len(pts) != len(edges):
            raise InvalidCandidateError(
                f'{len(pts)} candidate_points but {len(edges)} candidate_edges')
        P = np.array([(p.x, p.y, p.z) for p in pts], dtype=np.float64).reshape(-1, 3)
        xy = snap_to_edges(points_in_plane(P, plane, tolerance, what='candidate points'),
                           edges, plane.xy, tolerance)
        candidates = [(e, (float(x), float(y))) for e, (x, y) in zip(edges, xy)]
    return FingerOptions(
        m=int(request.m) or int(m), spacing=spacing, candidates=candidates,
        finger_radius=float(request.finger_radius),
        keep_out=tuple(keep_out), top=int(request.top_k), max_grasps=max_grasps,
        max_vertices=max_vertices)


def _stop(plan: FingerPlan) -> str:
    return 'time limit' if timed_out_of(plan) else 'work bound'


def fill_response(response: Any, plan: FingerPlan, plane: PlanarPolygon) -> Any:
    """Fill a ``PlanFingers`` response with a plan solved on ``plane.xy`` (success true)."""
    response.success = True
    response.form_closure = plan.feasible
    response.certified = bool(plan.certified)
    response.gap = float(plan.gap)
    response.timed_out = timed_out_of(plan)
    response.truncated = bool(plan.truncated)
    response.n_candidates = int(plan.n_candidates)
    listed = plan.grasps
    response.listed_epsilon = [float(g.epsilon) for g in listed]
    response.listed_candidates = [int(c) for g in listed for c in g.candidates]
    g = plan.best
    if g is None:
        response.epsilon = float('nan')
        response.message = (f'no {plan.options.m} of the {plan.n_candidates} candidates hold '
                            'the part in form closure' if plan.certified else
                            f'no form closure found with {plan.options.m} of the '
                            f'{plan.n_candidates} candidates before the '
                            f'{_stop(plan)} (not certified, gap {plan.gap:.3g})')
        return response
    normals = plane.direction_to_space(g.normals)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    response.contacts = [pose_from_contact(p, n, plane.normal)
                         for p, n in zip(plane.to_space(g.contacts), normals)]
    response.edges = [int(e) for e in g.edges]
    response.candidates = [int(c) for c in g.candidates]
    response.epsilon = float(g.epsilon)
    response.forces = [float(f) for f in g.forces]
    response.disturbance = [float(d) for d in g.disturbance]
    response.message = (f'form closure with {plan.options.m} fingers on edges {list(g.edges)}, '
                        f'epsilon {g.epsilon:.6f}'
                        + ('' if plan.certified else
                           f' (not certified: {_stop(plan)}, gap {plan.gap:.3g})'))
    if plan.options.top:
        response.message += listed_tail(len(listed), 'set', plan.truncated,
                                        plan.options.max_grasps)
    return response


class FingersTask(AnytimeTask):
    """:func:`grasp3_core.plan_fingers` of the request's polygon and candidates."""

    name = 'plan_fingers'
    service = PlanFingers
    action = PlanFingersAction
    worker_modules = (plan_fingers.__module__,)

    def prepare(self, request: Any, inputs: Inputs) -> Job:
        """
        Make the job; a request's zeros take the node's ``fingers_*``.

        ``m`` 0 is ``fingers_m``; ``spacing`` 0 without candidates is ``fingers_spacing``, whose
        default 0 leaves such a request refused: it names neither.
        """
        polygon, plane = plane_of_request(request, inputs)
        s = inputs.settings
        options = fingers_options_from_request(
            request, plane, tolerance=s.planarity_tolerance, max_vertices=s.max_vertices,
            max_grasps=s.max_grasps, m=s.fingers_m, default_spacing=s.fingers_spacing)
        return self.anytime_job(polygon.header, plan_fingers, plane.xy, options, request, s,
                                context=plane)

    def finish(self, value: FingerPlan, job: Job, response: Any) -> Answer:
        fill_response(response, value, job.context)
        return Answer(response.message, certified=bool(value.certified), gap=float(value.gap))

    def failed(self, response: Any, header: Any) -> None:
        response.epsilon = float('nan')

    def markers(self, value: FingerPlan, job: Job) -> Any:
        return finger_markers(value, job.context, job.header, scale=job.settings.marker_scale)
