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
The ``plan_fixture`` task: modular fixtures (three locator pins and a clamp) on a lattice plate.

The request becomes checked :class:`grasp3_core.FixtureOptions` (zero fields take the node's
``fixture_*``; :func:`fixture_options_from_request`), :func:`grasp3_core.plan_fixture`
searches, and :func:`fill_response` flattens the answer into the response's parallel arrays
(layout in the ``.srv``). docs/ros.md, "Services"; docs/fixtures.md, "ROS".
"""

from __future__ import annotations

from typing import Any

from geometry_msgs.msg import Point, Pose2D, Vector3
from grasp3.action import PlanFixture as PlanFixtureAction
from grasp3.srv import PlanFixture
from grasp3_core import FixtureOptions, FixturePlan, plan_fixture
from grasp3_core.fixtures import check_fixture_options
from grasp3_ros.conversions import counted, listed
from grasp3_ros.markers import fixture_markers
from grasp3_ros.tasks.anytime import AnytimeTask, timed_out_of
from grasp3_ros.tasks.protocol import Answer, Inputs, Job, plane_of_request
import numpy as np

__all__ = ['FixtureTask', 'fill_response', 'fixture_options_from_request', 'in_plane_points']


def fixture_options_from_request(request: PlanFixture.Request, settings: Any) -> FixtureOptions:
    """
    Return the request's checked options: a zero field takes the node's ``fixture_*``.

    ``settings`` (:class:`grasp3_ros.params.Settings`) also gives ``max_vertices`` and
    ``max_grasps``; the parameters' defaults are the core's (the ``.srv`` states them).

    Raises :class:`~grasp3_core.errors.InvalidFixtureError` for a bad value.
    """
    def pick(value: float, default: float) -> float:
        return float(value) if value != 0 else default
    options = FixtureOptions(
        pitch=pick(request.pitch, settings.fixture_pitch),
        pin_radius=pick(request.pin_radius, settings.fixture_pin_radius),
        plate=(int(request.plate_width) or int(settings.fixture_plate[0]),
               int(request.plate_height) or int(settings.fixture_plate[1])),
        clamp_travel=pick(request.clamp_travel, settings.fixture_clamp_travel),
        clamp_radius=pick(request.clamp_radius, settings.fixture_clamp_radius),
        top=max(1, int(request.top_k)), max_grasps=settings.max_grasps,
        max_vertices=settings.max_vertices)
    check_fixture_options(options)
    return options


def in_plane_points(plane: Any) -> np.ndarray:
    """
    Return the polygon's in-plane coordinates the pose refers to.

    For a polygon parallel to its frame's xy-plane these are the points' own ``(x, y)``;
    otherwise the fitted plane's ``(u, v)`` about the plane's projected origin.
    """
    xy = np.asarray(plane.xy, dtype=float)
    if np.allclose(plane.axes, np.eye(3)):
        return xy + np.asarray(plane.origin, dtype=float)[:2]
    return xy


def fill_response(response: PlanFixture.Response, plan: FixturePlan) -> None:
    """Flatten the plan's fixtures into the response's parallel arrays."""
    response.count = int(plan.count)
    response.complete = bool(plan.complete)
    response.truncated = bool(plan.truncated)
    response.certified = bool(plan.complete)
    response.gap = float(plan.gap)
    response.timed_out = timed_out_of(plan)
    for f in plan.fixtures:
        response.poses.append(Pose2D(x=float(f.pose[0]), y=float(f.pose[1]),
                                     theta=float(f.pose[2])))
        response.epsilons.append(float(f.epsilon))
        for e, (i, j) in zip(f.locator_edges, f.locator_holes.tolist()):
            response.locator_edges.append(int(e))
            response.locator_i.append(int(i))
            response.locator_j.append(int(j))
        response.clamp_edges.append(int(f.clamp_edge))
        response.clamp_i.append(int(f.clamp_hole[0]))
        response.clamp_j.append(int(f.clamp_hole[1]))
        response.clamp_directions.append(f.direction_name)
        response.travels.append(float(f.travel))
        for p, n in zip(f.contacts.tolist(), f.normals.tolist()):
            response.contacts.append(Point(x=p[0], y=p[1], z=0.0))
            response.normals.append(Vector3(x=n[0], y=n[1], z=0.0))


def _summary(plan: FixturePlan) -> str:
    if plan.complete:
        state = ''
    elif timed_out_of(plan):
        state = f' (search incomplete: time limit; not certified, gap {plan.gap:.3g})'
    else:
        state = (' (search incomplete: work limit or degenerate poses; not certified, gap '
                 f'{plan.gap:.3g})')
    if not plan.feasible:
        if not plan.complete:
            return 'no fixture found' + state
        return 'no fixture: no three locators and clamp hold this part on this plate'
    return (f"{counted(plan.count, 'fixture')}, best epsilon {plan.fixtures[0].epsilon:.6f}"
            + listed(len(plan.fixtures), 'fixture', plan.truncated, plan.options.max_grasps)
            + state)


class FixtureTask(AnytimeTask):
    """:func:`grasp3_core.plan_fixture` of the request's polygon on the request's plate."""

    name = 'plan_fixture'
    service = PlanFixture
    action = PlanFixtureAction
    worker_modules = (plan_fixture.__module__,)

    def prepare(self, request: Any, inputs: Inputs) -> Job:
        polygon, plane = plane_of_request(request, inputs)
        options = fixture_options_from_request(request, inputs.settings)
        return self.anytime_job(polygon.header, plan_fixture, in_plane_points(plane), options,
                                request, inputs.settings)

    def finish(self, value: FixturePlan, job: Job, response: Any) -> Answer:
        fill_response(response, value)
        return Answer(_summary(value), certified=bool(value.complete), gap=float(value.gap))

    def markers(self, value: FixturePlan, job: Job) -> Any:
        return fixture_markers(value, job.header, scale=job.settings.marker_scale)
