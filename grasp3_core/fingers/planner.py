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
"preselected points"): the frictionless epsilon of the m unit normal wrenches maximised
exactly over all m-subsets of the candidates (:func:`~grasp3_core.fingers.search.search_sets`,
one root per symmetry orbit), listed by the tie rule (epsilon within ``EPSILON_TIE``, then
the smaller sorted indices: :func:`grasp3_core.ranking.tie_order`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import partial
import time
from typing import Any

import numpy as np

from .candidates import Candidates, explicit_candidates, generate_candidates
from .forces import resisting_forces
from .options import check_finger_options, FingerOptions, normalize_candidates
from .orbits import candidate_permutations, orbit_roots, set_images
from .results import FingerGrasp, FingerPlan
from .search import Root, search_sets, SearchResult
from .._arrays import FloatArray, IntArray
from ..anytime import Budget, deadline_of, ProgressCallback
from ..geometry.wrenches import hull_quality, normal_wrenches, part_frame
from ..polygon import Polygon, validate_polygon
from ..ranking import tie_order

__all__ = ['FingerSetup', 'candidate_wrenches', 'finish_fingers', 'place_candidates',
           'plan_fingers', 'setup_fingers']


def place_candidates(polygon: Polygon, o: FingerOptions) -> Candidates:
    """
    Generate or check the candidates of the (checked) options ``o`` on ``polygon``.

    Parameters
    ----------
    polygon : Polygon
        The validated part.
    o : FingerOptions
        Checked options: ``spacing`` (generated) or ``candidates`` (explicit).

    Returns
    -------
    Candidates
        :func:`~.candidates.generate_candidates` or :func:`~.candidates.explicit_candidates`.

    """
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

    Parameters
    ----------
    polygon : Polygon
        The validated part.
    c : Candidates
        Its candidates.

    Returns
    -------
    ndarray, shape (k, 3)
        One unit wrench per candidate (force and scaled torque, no unit).

    """
    frame = part_frame(polygon.local)
    if not len(c):
        return np.zeros((0, 3))
    return normal_wrenches(c.local, c.normals, frame.centroid, frame.radius)


def plan_fingers(vertices: object, options: FingerOptions, *, deadline: float | None = None,
                 progress: ProgressCallback | None = None) -> FingerPlan:
    """
    Plan the optimal m-finger frictionless grasp of a polygon on preselected points.

    Parameters
    ----------
    vertices : (n, 2) array-like or Polygon
        The part, input units and order.
    options : FingerOptions
        m, the candidates, the listing, the work bound and ``time_limit`` [s].
    deadline : float or None
        A ``time.monotonic()`` value: the search stops there (the earlier of it and
        ``time_limit``) and answers its best so far, ``certified = False``, with its gap.
    progress : callable or None
        Called with :class:`~grasp3_core.anytime.Progress` reports while the search runs.

    Returns
    -------
    FingerPlan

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
    check_finger_options(options)
    t0, start = time.perf_counter(), time.monotonic()
    setup = setup_fingers(vertices, options)
    budget = Budget('fingers', options.max_evaluations,
                    deadline_of(options.time_limit, deadline, start), progress)
    res = search_sets(setup.W, options.m, setup.keep, budget=budget, roots=setup.roots)
    return finish_fingers(setup, [res], t0)


@dataclass
class FingerSetup:
    """An m-finger request made ready to search: candidates, wrenches, symmetry, roots."""

    options: FingerOptions
    polygon: Polygon
    cands: Candidates
    W: FloatArray
    perms: IntArray | None
    roots: list[Root] | None
    keep: int
    limit: int


def setup_fingers(vertices: object, o: FingerOptions) -> FingerSetup:
    """
    Validate and place the candidates; find their symmetry (deterministic: pieces agree).

    Parameters
    ----------
    vertices : (n, 2) array-like or Polygon
        The part.
    o : FingerOptions
        Checked options.

    Returns
    -------
    FingerSetup
        ``roots``: one per orbit of candidates when the part's symmetries permute them,
        else None (the whole tree).

    """
    polygon = vertices if isinstance(vertices, Polygon) else validate_polygon(
        vertices, max_vertices=o.max_vertices)
    cands = place_candidates(polygon, o)
    perms = candidate_permutations(polygon, cands)
    limit = min(o.top, o.max_grasps)
    return FingerSetup(options=o, polygon=polygon, cands=cands,
                       W=candidate_wrenches(polygon, cands), perms=perms,
                       roots=None if perms is None else orbit_roots(perms),
                       keep=max(1, limit) + (1 if o.top > o.max_grasps else 0), limit=limit)


def finish_fingers(setup: FingerSetup, results: list[SearchResult], t0: float) -> FingerPlan:
    """
    Merge searches (the pieces of a split one), add the images, list by the tie rule.

    Returns the plan: ``certified`` when every piece finished; ``gap`` from the largest
    bound left over the best set.
    """
    o, polygon, cands, W = setup.options, setup.polygon, setup.cands, setup.W
    sets_found: dict[tuple[int, ...], float] = {}
    for r in results:
        for S, v in r.sets.items():
            sets_found[S] = max(v, sets_found.get(S, -np.inf))
    certified = all(r.certified for r in results)
    bound = max([r.bound for r in results if not r.certified] + [-np.inf])
    found = sets_found if setup.perms is None else {
        img: sets_found[S] for img, S in set_images(list(sets_found), setup.perms).items()}
    sets = list(found)
    order = tie_order([found[S] for S in sets], sets, max(1, setup.limit))
    stats = {'evaluations': sum(r.evaluations for r in results),
             'nodes': sum(r.nodes for r in results),
             'symmetry': 1 if setup.perms is None else len(setup.perms),
             'timed_out': any(r.timed_out for r in results)}
    plan = partial(_plan, polygon, cands, _stored(o), certified, stats, t0)
    if not len(order):
        return plan(None, (), False, 0.0 if certified else max(0.0, bound))
    best = _assemble(polygon, cands, W, sets[order[0]])
    grasps: tuple[FingerGrasp, ...] = ()
    if o.top:
        grasps = (best,) + tuple(_assemble(polygon, cands, W, sets[i])
                                 for i in order[1:setup.limit])
    truncated = bool(o.top > o.max_grasps and len(found) > o.max_grasps)
    gap = 0.0 if certified else max(0.0, bound - found[sets[order[0]]])
    return plan(best, grasps, truncated, gap)


def _stored(o: FingerOptions) -> FingerOptions:
    """Return the options as a value: keep-out polygons and candidates as tuples."""
    keep_out = tuple(tuple((float(x), float(y)) for x, y in np.asarray(k, dtype=float))
                     for k in o.keep_out)
    return replace(o, keep_out=keep_out, candidates=None if o.candidates is None
                   else normalize_candidates(o.candidates))


def _plan(polygon: Polygon, cands: Candidates, o: FingerOptions, certified: bool,
          stats: dict[str, Any], t0: float, best: FingerGrasp | None,
          grasps: tuple[FingerGrasp, ...], truncated: bool, gap: float) -> FingerPlan:
    return FingerPlan(best=best, grasps=grasps, truncated=truncated, certified=certified,
                      gap=gap, n_vertices=polygon.n, candidate_points=cands.points,
                      candidate_edges=cands.edge, options=o,
                      stats={**stats, 'time_s': time.perf_counter() - t0})


def _assemble(polygon: Polygon, c: Candidates, W: FloatArray, chosen: tuple[int, ...]
              ) -> FingerGrasp:
    idx = list(chosen)
    Wm = W[idx]
    forces, disturbance, residual = resisting_forces(Wm)
    return FingerGrasp(candidates=tuple(chosen), edges=tuple(int(e) for e in c.edge[idx]),
                       contacts=c.points[idx], normals=c.normals[idx],
                       epsilon=hull_quality(Wm), wrenches=Wm, forces=forces,
                       disturbance=disturbance, residual=residual)
