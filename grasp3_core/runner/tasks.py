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
Tasks that run in the runner's workers besides :func:`grasp3_core.plan` (importable by name).

:func:`plan_points`: outline extraction and plan of one point cloud in one task, so that both
are bounded by the task's deadline and memory limit (the ROS node's ``cloud`` topic). The
points travel to the worker as one float64 array; only the outline and the plan come back.
"""

from __future__ import annotations

from typing import Any

from .._arrays import FloatArray
from ..outline import extract_outline, Outline
from ..plan import Plan, plan, PlanOptions

__all__ = ['plan_points']


def plan_points(points: FloatArray, extract: dict[str, Any],
                options: PlanOptions) -> tuple[Outline, Plan]:
    """
    Extract the outline of ``points`` and plan it: ``(outline, plan)``.

    Parameters
    ----------
    points : (n, 3) float64 array
        The object's cloud (with the table, or alone with ``extract['plane']``), in its frame.
    extract : dict
        Keyword arguments of :func:`grasp3_core.extract_outline` (``plane``, ``noise``,
        ``hull``, ``max_points``, ``max_vertices``, ...).
    options : PlanOptions
        The plan's options; the plan is solved on ``outline.vertices``, in the support plane's
        in-plane coordinates (``outline.plane.to_space`` maps results back to the frame).

    Raises
    ------
    Grasp3Error
        :class:`grasp3_core.OutlineError` for a cloud with no outline, or the planner's error.

    Examples
    --------
    >>> import numpy as np
    >>> g = np.mgrid[0:1:41j, 0:1:41j].reshape(2, -1).T
    >>> triangle = g[g[:, 1] <= 1 - g[:, 0]]
    >>> outline, result = plan_points(np.column_stack([triangle, np.ones(len(triangle))]),
    ...                               {'plane': [0, 0, 1, 0], 'hull': 'convex'}, PlanOptions())
    >>> len(outline.vertices), result.best.feasible
    (3, True)

    """
    outline = extract_outline(points, **extract)
    return outline, plan(outline.vertices, options)
