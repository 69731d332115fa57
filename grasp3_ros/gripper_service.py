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
The ``plan_gripper_grasp`` service's two steps around the node's one service path.

:func:`prepare` turns a request into the worker's task (:func:`grasp3_core.plan_gripper` on
the polygon's plane, options from :func:`~grasp3_ros.gripper_conversions.
gripper_options_from_request`), :func:`finish` fills the response from the plan, and
:func:`markers` draws it; the node (``Grasp3Node._serve_task``) counts the request in flight,
runs it under ``plan_timeout`` and ``worker_memory_mb`` and answers every failure.
docs/ros.md, "Services" and "Grippers".
"""

from __future__ import annotations

from typing import Any

from grasp3_core import GripperPlan, plan_gripper
from grasp3_core.polygon import PlanarPolygon
from grasp3_ros.gripper_conversions import (failed_gripper_grasp, gripper_in_space,
                                            gripper_messages, gripper_options_from_request,
                                            gripper_summary)
from grasp3_ros.markers import gripper_markers

__all__ = ['failed', 'finish', 'markers', 'prepare']


def prepare(request: Any, plane: PlanarPolygon, settings: Any):
    """Give the worker's task: ``(plan_gripper, (plane.xy, options), plane)``."""
    options = gripper_options_from_request(request, settings)
    return plan_gripper, (plane.xy, options), plane


def finish(plan: GripperPlan, plane: PlanarPolygon, response: Any, header: Any) -> str:
    """Fill the response of a finished plan (grasps in ``header``'s frame); give its message."""
    response.grasp, response.grasps, _ = gripper_messages(plan, plane, header)
    response.truncated = bool(plan.truncated)
    return gripper_summary(plan, len(response.grasps))


def failed(response: Any, header: Any) -> None:
    """Make ``response`` the answer of a failure: the grasp's floats NaN, in ``header``."""
    response.grasp = failed_gripper_grasp(header)


def markers(plan: GripperPlan, plane: PlanarPolygon, header: Any, scale: float) -> Any:
    """Give the plan's ``grasp_markers`` array (:func:`grasp3_ros.markers.gripper_markers`)."""
    best = None if plan.best is None else gripper_in_space(plan.best, plane)
    return gripper_markers(best, plane, plan.options, header, scale=scale)
