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
The ``plan_grasp`` task: the optimal three-finger grasp of a polygon, its variants, and markers.

Served as the ``plan_grasp`` service and action (``grasp3/srv/PlanGrasp``, the same fields as
a goal) and for each polygon on the ``polygon`` topic. docs/ros.md, "Node interface".
"""

from __future__ import annotations

from typing import Any

from grasp3.action import PlanGrasp as PlanGraspAction
from grasp3.srv import PlanGrasp
from grasp3_core import Plan, plan
from grasp3_ros.conversions import (failed_grasp, grasp_in_space, grasp_summary, grasp_to_msg,
                                    plan_options_from_request)
from grasp3_ros.markers import grasp_markers
from grasp3_ros.tasks.protocol import Answer, Inputs, Job, plane_of_request, PlanTask
from grasp3_ros.tasks.quick import quick_three_finger

__all__ = ['PlanGraspTask']


class PlanGraspTask(PlanTask):
    """:func:`grasp3_core.plan` of the request's polygon, options and keep-outs."""

    name = 'plan_grasp'
    service = PlanGrasp
    action = PlanGraspAction
    worker_modules = (plan.__module__,)

    def prepare(self, request: Any, inputs: Inputs) -> Job:
        polygon, plane = plane_of_request(request, inputs)
        s = inputs.settings
        options, keep_out = plan_options_from_request(
            request, plane, algorithm=s.algorithm, max_vertices=s.max_vertices,
            tolerance=s.planarity_tolerance, max_grasps=s.max_grasps)
        return Job(polygon.header, plan, (plane.xy, options), s, context=(plane, keep_out),
                   quick=quick_three_finger(len(plane.xy), options))

    def finish(self, value: Plan, job: Job, response: Any) -> Answer:
        response.grasp, response.grasps = self._grasps(value, job)
        return Answer(grasp_summary(response.grasp, response.grasps, value))

    def failed(self, response: Any, header: Any) -> None:
        response.grasp, response.grasps = failed_grasp(header), []

    def messages(self, value: Plan, job: Job, *, markers: bool) -> dict[str, Any]:
        plane, _ = job.context
        friction = value.friction[0] if value.friction else None
        grasp = grasp_to_msg(grasp_in_space(value.best, plane), job.header, friction)
        return {'grasp': grasp, **super().messages(value, job, markers=markers)}

    def markers(self, value: Plan, job: Job) -> Any:
        plane, keep_out = job.context
        return grasp_markers(grasp_in_space(value.best, plane), job.header,
                             scale=job.settings.marker_scale,
                             keep_out=[plane.to_space(k) for k in keep_out])

    def _grasps(self, value: Plan, job: Job) -> tuple[Any, list]:
        """Give the best grasp's message and the listing's, in the input's frame."""
        plane, _ = job.context
        friction = value.friction or (None,) * (1 + len(value.grasps))
        grasp = grasp_to_msg(grasp_in_space(value.best, plane), job.header, friction[0])
        grasps = [grasp_to_msg(grasp_in_space(g, plane), job.header, f)
                  for g, f in zip(value.grasps, friction[1:])]
        return grasp, grasps
