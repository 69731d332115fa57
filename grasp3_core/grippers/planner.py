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
One gripper request: validate, search every candidate, assemble the gripper poses.

:func:`plan_gripper` is the gripper counterpart of :func:`grasp3_core.plan` (three fingers
stay there, unchanged).  The search certifies the best ``max(1, top)`` candidates' epsilon to
:data:`~grasp3_core.tolerances.EPSILON_CERTIFY`; ties within
:data:`~grasp3_core.tolerances.EPSILON_TIE` go to the larger robustness.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from . import parallel_jaw, three_jaw
from ._part import Part, part_of, wrenches_many
from .options import check_gripper_options, GripperOptions
from .results import GripperGrasp, GripperPlan
from .._arrays import FloatArray, IntArray
from ..geometry.wrenches import hull_quality
from ..polygon import Polygon, validate_polygon
from ..tolerances import EPSILON_TIE

__all__ = ['plan_gripper']


def plan_gripper(vertices: object, options: GripperOptions | None = None) -> GripperPlan:
    """
    Plan the optimal grasp(s) of a simple polygon for a parallel-jaw or three-jaw gripper.

    Raises the specific :class:`~grasp3_core.errors.Grasp3Error` subclass for a bad polygon
    or parameter (:func:`~grasp3_core.grippers.options.check_gripper_options`).

    Examples
    --------
    A 4 cm square in an 8.5 cm parallel gripper is squeezed across its middle:

    >>> sq = [[0, 0], [0.04, 0], [0.04, 0.04], [0, 0.04]]
    >>> p = plan_gripper(sq, GripperOptions(hand='parallel', mu=0.5))
    >>> p.best.edges, round(p.best.epsilon, 6), round(p.best.opening, 9)
    ((0, 2), 0.248069, 0.04)

    """
    o = options or GripperOptions()
    check_gripper_options(o)
    t0 = time.perf_counter()
    polygon = vertices if isinstance(vertices, Polygon) else validate_polygon(
        vertices, max_vertices=o.max_vertices)
    part = part_of(polygon, o)
    keep = max(1, min(o.top, o.max_grasps))
    if o.hand == 'parallel':
        pi, pj, res = parallel_jaw.search_parallel(part, keep)
        cand: tuple[IntArray, IntArray] | three_jaw.Triples = (pi, pj)
        n_cand = len(pi)
    else:
        cand, res = three_jaw.search_three_jaw(part, keep)
        n_cand = len(cand.E)
    found = np.flatnonzero(np.isfinite(res.value))
    stats: dict[str, Any] = {'candidates': int(n_cand), 'evaluations': res.evaluations,
                             'levels': res.levels, 'convex': part.convex}
    if not len(found):
        return GripperPlan(best=None, certified=res.certified, gap=res.gap,
                           n_vertices=polygon.n, options=o,
                           stats={**stats, 'time_s': time.perf_counter() - t0})
    vmax = float(res.value[found].max())
    tied = found[res.value[found] >= vmax - EPSILON_TIE]
    order = found[np.argsort(-res.value[found], kind='stable')]
    listed = order[:keep] if o.top else order[:0]
    build = np.unique(np.concatenate((tied, listed)))
    grasps = dict(zip(build.tolist(), _assemble(part, o.hand, cand, res.params, build)))
    best = max((grasps[int(c)] for c in tied), key=lambda g: (g.robustness, g.epsilon))
    top: tuple[GripperGrasp, ...] = ()
    if o.top:
        items = sorted((grasps[int(c)] for c in listed),
                       key=lambda g: (-round(g.epsilon / EPSILON_TIE), -g.robustness))
        top = tuple(items)
    truncated = bool(o.top > o.max_grasps and len(found) > o.max_grasps)
    return GripperPlan(best=best, grasps=top, truncated=truncated, certified=res.certified,
                       gap=res.gap, n_vertices=polygon.n, options=o,
                       stats={**stats, 'time_s': time.perf_counter() - t0})


def _assemble(part: Part, hand: str, cand: tuple[IntArray, IntArray] | three_jaw.Triples,
              params: FloatArray, which: IntArray) -> list[GripperGrasp]:
    if isinstance(cand, three_jaw.Triples):
        return three_jaw.assemble_three_jaw(part, cand.subset(which), params[which])
    return _assemble_parallel(part, cand[0][which], cand[1][which], params[which])


def _assemble_parallel(part: Part, E1: IntArray, E2: IntArray,
                       S: FloatArray) -> list[GripperGrasp]:
    poly = part.polygon
    margins, _ = parallel_jaw.parallel_rules(part, E1, E2, S, np.zeros_like(S))
    iv = parallel_jaw.contact_intervals(part, E1, E2, S)
    out = []
    for b in range(len(E1)):
        i, j = int(E1[b]), int(E2[b])
        p = np.array([part.A[i] + S[b, 0] * part.T[i], part.A[j] + S[b, 1] * part.T[j]])
        n = part.N[[i, j]]
        d = (p[1] - p[0]) / np.linalg.norm(p[1] - p[0])
        W = wrenches_many(part, p[None], n[None])[0]
        ends = np.array([[part.A[e] + t * part.T[e] for t in iv[b, k]]
                         for k, e in enumerate((i, j))])
        lengths = (iv[b, :, 1] - iv[b, :, 0]) * poly.scale
        out.append(GripperGrasp(
            hand='parallel', edges=(i, j), contacts=poly.to_world(p), normals=n,
            closing=np.array([d, -d]), epsilon=hull_quality(W),
            margins=np.array([margins['cone1'][b], margins['cone2'][b]]),
            intervals=poly.to_world(ends), position=poly.to_world(p.mean(axis=0)),
            yaw=math.atan2(d[1], d[0]), opening=float(np.linalg.norm(p[1] - p[0])) * poly.scale,
            robustness=float(lengths.min())))
    return out
