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
Anytime answers of the gripper, fingers and fixture tasks: the time limit, reports and flags.

A request's ``time_limit`` (0: the node's ``plan_timeout`` less :func:`margin_of`) goes into
the plan's options; past it the planner answers its best so far with ``certified`` false and
its ``gap``, well before the runner's hard stop at ``plan_timeout``. Its progress reports
stream as the goal's ``best`` and ``gap``. docs/anytime.md; docs/ros.md, "Anytime answers".
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Callable

from grasp3_core.anytime import Progress as CoreProgress, reporting
from grasp3_core.checks import check_real
from grasp3_core.errors import InvalidParameterError
from grasp3_ros.tasks.protocol import Job, PlanTask, Progress

__all__ = ['ANYTIME_MARGIN', 'ANYTIME_SHARE', 'AnytimeTask', 'margin_of', 'time_limit_of',
           'timed_out_of']

#: Seconds.  What the default time limit leaves of ``plan_timeout`` for the answer after the
#: deadline: the planner's last check and the building of its result (measured: within 0.2 s
#: of the deadline, docs/anytime.md, "Latency"), pickling it back, and the worker's start.
ANYTIME_MARGIN = 0.5
#: Dimensionless.  Most of a short ``plan_timeout`` the margin takes (``plan_timeout`` 0.2 s:
#: a time limit of 0.1 s), so that every timeout leaves the search some time.
ANYTIME_SHARE = 0.5


def margin_of(plan_timeout: float) -> float:
    """Give what the default time limit leaves of ``plan_timeout`` [s] for the answer."""
    return min(ANYTIME_MARGIN, ANYTIME_SHARE * plan_timeout)


def time_limit_of(requested: float, plan_timeout: float) -> float:
    """
    Give a plan's time limit [s]: the request's, at most ``plan_timeout`` less its margin.

    ``requested`` 0 takes that most; a negative or non-finite one raises
    :class:`~grasp3_core.errors.InvalidParameterError` (the request's ``success: false``).
    """
    asked = check_real(requested, 'time_limit', minimum=0.0, error=InvalidParameterError)
    most = plan_timeout - margin_of(plan_timeout)
    return most if asked == 0.0 else min(asked, most)


def timed_out_of(plan: Any) -> bool:
    """Tell whether an uncertified plan stopped at its time limit (not its work bound)."""
    return not plan.certified and bool(plan.stats.get('timed_out', False))


class AnytimeTask(PlanTask):
    """A task whose planner takes a time limit and reports its best so far while it runs."""

    def anytime_job(self, header: Any, planner: Callable[..., Any], vertices: Any,
                    options: Any, request: Any, settings: Any, context: Any = None) -> Job:
        """
        Make the job of ``planner(vertices, options)`` under the request's time limit.

        The worker runs it through :func:`grasp3_core.anytime.reporting`, so that its progress
        reports reach :meth:`progress` through the runner's report channel; the server may
        run it as pieces instead (``Job.split``; docs/anytime.md, "Split plans in the node").
        """
        limit = time_limit_of(request.time_limit, settings.plan_timeout)
        options = dataclasses.replace(options, time_limit=limit)
        return Job(header, reporting, (planner, vertices, options), settings, context=context,
                   report=True, split=(vertices, options))

    def progress(self, report: CoreProgress, job: Job) -> Progress:
        """Give the best epsilon so far (NaN before the first) and how much more may exist."""
        best = math.nan if report.best is None else float(report.best)
        return Progress(best=best, gap=float(report.gap))
