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
The ``locate_part`` task: which known part an observed outline is, where, and its grasps there.

The node's ``catalogue`` (a file of ``grasp3 catalogue build``) is read by each worker once
(:mod:`grasp3_ros.known_parts`); a request sends only the observed outline, in the chart of
its plane (:func:`~grasp3_ros.location_conversions.located_chart`), or the latest cloud's
outline. docs/ros.md, "Known parts"; docs/catalogue.md.
"""

from __future__ import annotations

from typing import Any

from grasp3.action import LocatePart as LocatePartAction
from grasp3.srv import LocatePart
from grasp3_core.checks import check_real
from grasp3_ros.known_parts import file_key, locate_part, Located
from grasp3_ros.location_conversions import (failed_location, located_chart, location_summary,
                                             location_to_msg, location_view)
from grasp3_ros.markers import location_markers
from grasp3_ros.params import catalogue_path
from grasp3_ros.tasks.protocol import Answer, Inputs, Job, plane_of_request, PlanTask, Refused
from grasp3_ros.tasks.quick import quick_locate

__all__ = ['NO_CATALOGUE', 'LocatePartTask']

#: The answer of a request to a node without a catalogue.
NO_CATALOGUE = ("no catalogue: set the node's parameter catalogue to a file of grasp3 catalogue "
                'build (-p catalogue:=/path/parts.json at start-up, or ros2 param set)')


class LocatePartTask(PlanTask):
    """:meth:`grasp3_core.Catalogue.locate` of the request's outline in the node's catalogue."""

    name = 'locate_part'
    service = LocatePart
    action = LocatePartAction
    worker_modules = (locate_part.__module__,)

    def prepare(self, request: Any, inputs: Inputs) -> Job:
        s = inputs.settings
        if not s.catalogue:
            raise Refused(NO_CATALOGUE)
        path = catalogue_path(s.catalogue)
        size = file_key(path)[0]
        noise = check_real(float(request.noise), 'noise', minimum=0.0) or s.catalogue_noise
        if not request.polygon.polygon.points and s.cloud_enabled:
            seen = inputs.outline()
            header, chart, floor = seen.header, seen.outline.plane, float(seen.outline.noise)
        else:
            polygon, plane = plane_of_request(request, inputs)
            header, chart, floor = polygon.header, located_chart(plane, request.up), 0.0
        plan_unknown = bool(request.plan_unknown) or s.catalogue_plan_unknown
        options = {'noise': noise or None, 'min_noise': max(s.catalogue_min_noise, floor),
                   'max_noise': s.catalogue_max_noise or None,
                   'min_inliers': s.catalogue_min_inliers,
                   'min_coverage': s.catalogue_min_coverage,
                   'plan_unknown': plan_unknown,
                   'max_vertices': s.max_vertices}
        return Job(header, locate_part, (path, chart.xy, options), s, context=chart,
                   quick=quick_locate(size, plan_unknown))

    def finish(self, value: Located, job: Job, response: Any) -> Answer:
        view = location_view(value, job.context)
        response.location = location_to_msg(view, job.header)
        return Answer(location_summary(view))

    def failed(self, response: Any, header: Any) -> None:
        response.location = failed_location(header)

    def markers(self, value: Located, job: Job) -> Any:
        return location_markers(location_view(value, job.context), job.header,
                                scale=job.settings.marker_scale)
