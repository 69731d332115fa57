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
The ``plan_gripper_grasp`` task: the best grasp of a parallel-jaw or three-jaw gripper.

The request becomes :class:`grasp3_core.GripperOptions` (a field left at 0 or empty takes the
node's ``gripper_*``; :mod:`grasp3_ros.gripper_conversions`), :func:`grasp3_core.plan_gripper`
runs on the polygon's plane under the request's time limit (:mod:`grasp3_ros.tasks.anytime`).
docs/ros.md, "Grippers".
"""

from __future__ import annotations

from typing import Any

from grasp3.action import PlanGripperGrasp as PlanGripperGraspAction
from grasp3.srv import PlanGripperGrasp
from grasp3_core import GripperPlan, plan_gripper
from grasp3_ros.gripper_conversions import (failed_gripper_grasp, gripper_in_space,
                                            gripper_messages, gripper_options_from_request,
                                            gripper_summary)
from grasp3_ros.markers import gripper_markers
from grasp3_ros.tasks.anytime import AnytimeTask, timed_out_of
from grasp3_ros.tasks.protocol import Answer, Inputs, Job, plane_of_request

__all__ = ['GripperTask']


class GripperTask(AnytimeTask):
    """:func:`grasp3_core.plan_gripper` of the request's polygon with the request's gripper."""

    name = 'plan_gripper_grasp'
    service = PlanGripperGrasp
    action = PlanGripperGraspAction
    worker_modules = (plan_gripper.__module__,)

    def prepare(self, request: Any, inputs: Inputs) -> Job:
        polygon, plane = plane_of_request(request, inputs)
        options = gripper_options_from_request(request, inputs.settings)
        return self.anytime_job(polygon.header, plan_gripper, plane.xy, options, request,
                                inputs.settings, context=plane)

    def finish(self, value: GripperPlan, job: Job, response: Any) -> Answer:
        response.grasp, response.grasps, _ = gripper_messages(value, job.context, job.header)
        response.truncated = bool(value.truncated)
        response.timed_out = timed_out_of(value)
        return Answer(gripper_summary(value, len(response.grasps)),
                      certified=bool(value.certified), gap=float(value.gap))

    def failed(self, response: Any, header: Any) -> None:
        response.grasp = failed_gripper_grasp(header)

    def markers(self, value: GripperPlan, job: Job) -> Any:
        best = None if value.best is None else gripper_in_space(value.best, job.context)
        return gripper_markers(best, job.context, value.options, job.header,
                               scale=job.settings.marker_scale)
