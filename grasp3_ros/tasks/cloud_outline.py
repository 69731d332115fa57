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
The ``cloud`` topic's task: a segmented point cloud's outline, extracted and planned.

The node reads the cloud's x, y, z (:func:`grasp3_ros.cloud.read_xyz`); one worker task
extracts the outline with the ``cloud_*`` parameters and plans it
(:func:`grasp3_core.runner.tasks.plan_points`); the outline, the grasp and its markers are
published in the cloud's frame. docs/ros.md, "Point clouds".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from grasp3_core import plan, PlanOptions
from grasp3_core.runner.tasks import plan_points
from grasp3_ros.cloud import read_xyz
from grasp3_ros.conversions import polygon_msg_from_points
from grasp3_ros.tasks.plan_grasp import PlanGraspTask
from grasp3_ros.tasks.protocol import (Answer, check_frame, CloudOutline, Inputs, Job, PlanTask,
                                       Refused)

__all__ = ['CloudRequest', 'CloudTask', 'TopicAnswer']


@dataclass
class CloudRequest:
    """A cloud to plan, as a request: the ``cloud`` topic's results are always published."""

    cloud: Any
    publish: bool = True


@dataclass
class TopicAnswer:
    """The answer of a topic's plan: logged when it fails, never sent."""

    success: bool = False
    message: str = ''


class CloudTask(PlanTask):
    """:func:`~grasp3_core.runner.tasks.plan_points` of a cloud's points."""

    name = 'cloud'
    worker_modules = (plan_points.__module__,)

    def header_of(self, request: CloudRequest) -> Any:
        return request.cloud.header

    def prepare(self, request: CloudRequest, inputs: Inputs) -> Job:
        cloud, s = request.cloud, inputs.settings
        check_frame('cloud', cloud.header.frame_id)
        points = read_xyz(cloud, s.cloud_point_limit)
        if len(points) < 3:
            raise Refused(f'cloud has {len(points)} finite points of '
                          f'{cloud.width * cloud.height} (an outline needs 3)')
        extract = {'plane': list(s.cloud_plane) if any(s.cloud_plane) else None,
                   'noise': s.cloud_noise or None, 'hull': s.cloud_hull,
                   'max_points': s.cloud_max_points, 'max_vertices': s.max_vertices}
        options = PlanOptions(algorithm=s.algorithm, max_vertices=s.max_vertices,
                              max_grasps=s.max_grasps)
        return Job(cloud.header, plan_points, (points, extract, options), s)

    def finish(self, value: Any, job: Job, response: Any) -> Answer:
        outline, result = value
        return Answer(f'outline of {len(outline.vertices)} vertices planned')

    def noted(self, value: Any, job: Job) -> dict[str, Any]:
        """Keep the outline: ``locate_part`` of an empty polygon locates it (cloud_enabled)."""
        return {'outline': CloudOutline(job.header, value[0])}

    def messages(self, value: Any, job: Job, *, markers: bool) -> dict[str, Any]:
        outline, result = value
        msg = polygon_msg_from_points(outline.plane.points)
        msg.header = job.header
        grasp_job = Job(job.header, plan, (), job.settings, context=(outline.plane, []))
        return {'outline': msg, **PlanGraspTask().messages(result, grasp_job, markers=markers)}
