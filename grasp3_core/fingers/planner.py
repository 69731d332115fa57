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
One m-finger request: validate, place the candidates, search exactly, assemble the contacts.

:func:`plan_fingers` is the m-finger counterpart of :func:`grasp3_core.plan` (paper VI.D,
"preselected points"): the frictionless epsilon of the m unit normal wrenches, the same
definition as the grippers' (:mod:`grasp3_core.geometry.wrenches`), maximised exactly over
all m-subsets of the candidates by :func:`~grasp3_core.fingers.search.search_sets`.
"""

from __future__ import annotations

from dataclasses import replace
import time

import numpy as np

from .candidates import Candidates, explicit_candidates, generate_candidates
from .forces import resisting_forces
from .options import check_finger_options, FingerOptions, normalize_candidates
from .results import FingerGrasp, FingerPlan
from .search import search_sets
from .._arrays import FloatArray
from ..geometry.wrenches import hull_quality, normal_wrenches, part_frame
from ..polygon import Polygon, validate_polygon
from ..tolerances import EPSILON_TIE

__all__ = ['candidate_wrenches', 'place_candidates', 'plan_fingers']


def place_candidates(polygon: Polygon, o: FingerOptions) -> Candidates:
    """Generate or check the candidates of the (checked) options ``o`` on ``polygon``."""
    if o.spacing is not None:
        return generate_candidates(polygon, float(o.spacing), finger_radius=o.finger_radius,
                                   keep_out=o.keep_out, max_candidates=o.max_candidates)
    return explicit_candidates(polygon, normalize_candidates(o.candidates),
                               finger_radius=o.finger_radius, keep_out=o.keep_out,
                               max_candidates=o.max_candidates)


def candidate_wrenches(polygon: Polygon, c: Candidates) -> FloatArray:
    """
    Return the (k, 3) unit normal wrenches ``[n, ((p - g) x n) / L]`` of the candidates.

    ``g`` is the area centroid and ``L`` the part radius (:func:`~grasp3_core.geometry.\
wrenches.part_frame`), taken in the local frame: the wrenches do not change when the part is
    moved, turned or scaled.
    """
    frame = part_frame(polygon.local)
    if not len(c):
        return np.zeros((0, 3))
    return normal_wrenches(c.local, c.normals, frame.centroid, frame.radius)


def plan_fingers(vertices: object, options: FingerOptions) -> FingerPlan:
    """
    Plan the optimal m-finger frictionless grasp of a polygon on preselected points.

    Raises the specific :class:`~grasp3_core.errors.Grasp3Error` subclass for a bad polygon
    or parameter (:func:`~grasp3_core.fingers.options.check_finger_options`, the candidate
    checks of :mod:`grasp3_core.fingers.candidates`).

    Examples
    --------
    Four fingers on a unit square, candidates every 0.25:

    >>> p = plan_fingers([[0, 0], [1, 0], [1, 1], [0, 1]], FingerOptions(m=4, spacing=0.25))
    >>> p.feasible, p.certified, p.n_candidates, round(p.best.epsilon, 6)
    (True, True, 16, 0.363803)
    >>> bool(np.all(p.best.forces >= 0)), round(float(p.best.forces.sum() * p.best.epsilon), 9)
    (True, 1.0)

    """
    o = options
    check_finger_options(o)
    t0 = time.perf_counter()
    polygon = vertices if isinstance(vertices, Polygon) else validate_polygon(
        vertices, max_vertices=o.max_vertices)
    cands = place_candidates(polygon, o)
    # a value: keep-out polygons as tuples (validated by the candidates' sites above)
    keep_out = tuple(tuple((float(x), float(y)) for x, y in np.asarray(k, dtype=float))
                     for k in o.keep_out)
    stored = replace(o, keep_out=keep_out, candidates=None if o.candidates is None
                     else normalize_candidates(o.candidates))
    W = candidate_wrenches(polygon, cands)
    limit = min(o.top, o.max_grasps)
    keep = max(1, limit) + (1 if o.top > o.max_grasps else 0)
    res = search_sets(W, o.m, keep, o.max_evaluations)
    stats = {'evaluations': res.evaluations, 'nodes': res.nodes}
    found = sorted(res.sets.items(), key=lambda kv: (-kv[1], kv[0]))

    def make(best: FingerGrasp | None, grasps: tuple[FingerGrasp, ...] = (),
             truncated: bool = False, gap: float = 0.0) -> FingerPlan:
        return FingerPlan(best=best, grasps=grasps, truncated=truncated,
                          certified=res.certified, gap=gap, n_vertices=polygon.n,
                          candidate_points=cands.points, candidate_edges=cands.edge,
                          options=stored, stats={**stats, 'time_s': time.perf_counter() - t0})

    if not found:
        return make(None, gap=0.0 if res.certified else max(0.0, res.bound))
    top_value = found[0][1]
    winner = min(s for s, v in found if v >= top_value - EPSILON_TIE)
    best = _assemble(polygon, cands, W, winner)
    grasps: tuple[FingerGrasp, ...] = ()
    if o.top:
        rest = [s for s, _ in found if s != winner][:max(0, limit - 1)]
        grasps = (best,) + tuple(_assemble(polygon, cands, W, s) for s in rest)
    truncated = bool(o.top > o.max_grasps and len(found) > o.max_grasps)
    gap = 0.0 if res.certified else max(0.0, res.bound - found[0][1])
    return make(best, grasps, truncated, gap)


def _assemble(polygon: Polygon, c: Candidates, W: FloatArray, chosen: tuple[int, ...]
              ) -> FingerGrasp:
    idx = list(chosen)
    Wm = W[idx]
    forces, disturbance, residual = resisting_forces(Wm)
    return FingerGrasp(candidates=tuple(chosen), edges=tuple(int(e) for e in c.edge[idx]),
                       contacts=c.points[idx], normals=c.normals[idx],
                       epsilon=hull_quality(Wm), wrenches=Wm, forces=forces,
                       disturbance=disturbance, residual=residual)
