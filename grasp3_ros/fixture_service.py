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
The node's ``plan_fixture`` service (``grasp3/srv/PlanFixture``): modular fixtures, bounded.

The request becomes :class:`grasp3_core.FixtureOptions` (zero fields take the defaults, the
listing is cut at the node's ``max_grasps``; :func:`prepare`); the search runs in a worker
through the node's one service path (``Grasp3Node._serve_task``: in flight, bounded by
``plan_timeout`` and ``worker_memory_mb``, failures answered ``success: false`` with one
line), and :func:`finish` flattens the answer into the response's parallel arrays (layout in
the ``.srv``).  docs/ros.md, "Services"; docs/fixtures.md, "ROS".
"""

from __future__ import annotations

from typing import Any

from geometry_msgs.msg import Point, Pose2D, Vector3
from grasp3.srv import PlanFixture
from grasp3_core import FixtureOptions, FixturePlan, plan_fixture
from grasp3_core.fixtures import check_fixture_options
from grasp3_ros.markers import fixture_markers
import numpy as np

__all__ = ['failed', 'fill_response', 'finish', 'fixture_options_from_request',
           'in_plane_points', 'markers', 'prepare']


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
    state = '' if plan.complete else ' (search incomplete: work limit or degenerate poses)'
    if not plan.feasible:
        return 'no fixture: no three locators and clamp hold this part on this plate' + state
    message = (f'{plan.count} fixtures, best epsilon {plan.fixtures[0].epsilon:.6f}; '
               f'{len(plan.fixtures)} listed' + state)
    if plan.truncated:
        message += f' (truncated at max_grasps {plan.options.max_grasps})'
    return message


def prepare(request: PlanFixture.Request, plane: Any, settings: Any):
    """Give the worker's task: ``(plan_fixture, (in-plane points, options), None)``."""
    options = fixture_options_from_request(request, settings)
    return plan_fixture, (in_plane_points(plane), options), None


def finish(plan: FixturePlan, context: Any, response: PlanFixture.Response, header: Any) -> str:
    """Fill the response of a finished search; give its one-line message."""
    fill_response(response, plan)
    return _summary(plan)


def failed(response: PlanFixture.Response, header: Any) -> None:
    """Make ``response`` the answer of a failure (its defaults: nothing listed)."""


def markers(plan: FixturePlan, context: Any, header: Any, scale: float) -> Any:
    """Give the search's ``grasp_markers`` array (:func:`grasp3_ros.markers.fixture_markers`)."""
    return fixture_markers(plan, header, scale=scale)
