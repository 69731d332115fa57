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
listing is cut at the node's ``max_grasps``); the search runs in a worker process of the
node's :class:`~grasp3_core.runner.Runner` under ``plan_timeout`` and ``worker_memory_mb``
like every plan, and the answer is flattened into the response's parallel arrays (layout in
the ``.srv``).  Bad requests are answered ``success: false`` with the core's message; the
node's threads only convert and wait.  ``docs/fixtures.md``, "ROS".
"""

from __future__ import annotations

from typing import Any

from geometry_msgs.msg import Point, Pose2D, Vector3
from grasp3.srv import PlanFixture
from grasp3_core import FixtureOptions, FixturePlan, Grasp3Error, plan_fixture
from grasp3_core.fixtures import (check_fixture_options, DEFAULT_CLAMP_RADIUS,
                                  DEFAULT_CLAMP_TRAVEL, DEFAULT_PIN_RADIUS, DEFAULT_PITCH,
                                  DEFAULT_PLATE)
from grasp3_ros.conversions import planar_polygon_from_msg
from grasp3_ros.params import settings_of
import numpy as np

__all__ = ['fill_response', 'fixture_options_from_request', 'in_plane_points',
           'serve_fixture']


def fixture_options_from_request(request: PlanFixture.Request, max_vertices: int,
                                 max_grasps: int) -> FixtureOptions:
    """
    Return the request's checked options: a zero field is its default (the ``.srv``).

    Raises :class:`~grasp3_core.errors.InvalidFixtureError` for a bad value.
    """
    def pick(value: float, default: float) -> float:
        return float(value) if value != 0 else default
    options = FixtureOptions(
        pitch=pick(request.pitch, DEFAULT_PITCH),
        pin_radius=pick(request.pin_radius, DEFAULT_PIN_RADIUS),
        plate=(int(request.plate_width) or DEFAULT_PLATE[0],
               int(request.plate_height) or DEFAULT_PLATE[1]),
        clamp_travel=pick(request.clamp_travel, DEFAULT_CLAMP_TRAVEL),
        clamp_radius=pick(request.clamp_radius, DEFAULT_CLAMP_RADIUS),
        top=max(1, int(request.top_k)), max_grasps=max_grasps, max_vertices=max_vertices)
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


def serve_fixture(node: Any, request: PlanFixture.Request,
                  response: PlanFixture.Response) -> PlanFixture.Response:
    """
    Answer one request through ``node``'s runner (a :class:`grasp3_ros.node.Grasp3Node`).

    Counts as in flight for the node's shutdown (answered ``node shutting down`` then).
    """
    with node._inflight_lock:
        node._inflight += 1
    try:
        response.success, response.message = _serve(node, request, response)
    except Exception as exc:   # noqa: BLE001 -- answered and logged, never fatal
        node.get_logger().error(f'plan_fixture internal error: {type(exc).__name__}: {exc}')
        response.success, response.message = False, f'internal error: {type(exc).__name__}'
    finally:
        with node._inflight_lock:
            node._inflight -= 1
    return response


class _Job:
    """What the node's failure messages read: the settings of the request."""

    def __init__(self, settings: Any) -> None:
        self.settings = settings


def _serve(node: Any, request: PlanFixture.Request,
           response: PlanFixture.Response) -> tuple[bool, str]:
    from grasp3_ros.node import SHUTDOWN_MESSAGE
    if node._closing.is_set():
        return False, SHUTDOWN_MESSAGE
    polygon = request.polygon
    if not polygon.header.frame_id:
        return False, 'polygon header.frame_id is empty: say which frame its points are in'
    settings = settings_of(node)
    try:
        plane = planar_polygon_from_msg(polygon, settings.planarity_tolerance)
        options = fixture_options_from_request(request, settings.max_vertices,
                                               settings.max_grasps)
    except Grasp3Error as exc:
        return False, str(exc)
    task = node._runner.submit(plan_fixture, in_plane_points(plane), options,
                               timeout=settings.plan_timeout,
                               memory_mb=settings.worker_memory_mb)
    task.wait(None)
    outcome = task.outcome
    assert outcome is not None
    if not outcome.ok or node._closing.is_set():
        return False, node._failure_message(outcome, _Job(settings))
    assert outcome.value is not None
    fill_response(response, outcome.value)
    return True, _summary(outcome.value)
