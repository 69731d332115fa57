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
One gripper request: validate, search the candidates (one per symmetry orbit), list, assemble.

:func:`plan_gripper` is the gripper counterpart of :func:`grasp3_core.plan`.  The search
certifies the best ``max(1, top)`` candidates' epsilon to ``EPSILON_CERTIFY``; the listing
follows the tie rule (:mod:`grasp3_core.ranking`: epsilon within ``EPSILON_TIE``, then the
larger robustness, then the smaller edges).  ``docs/grippers.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
import time
from typing import Any

import numpy as np

from ._hands import Hand, HAND_PLANNERS
from ._part import Part, part_of
from ._search import SearchResult
from .options import check_gripper_options, GripperOptions
from .results import GripperGrasp, GripperPlan
from .._arrays import FloatArray, IntArray
from ..anytime import Budget, deadline_of, ProgressCallback
from ..polygon import Polygon, validate_polygon
from ..polygon.symmetry import edge_orbits, Symmetries, symmetries_of
from ..ranking import tie_classes
from ..tolerances import EPSILON_CERTIFY, GRIPPER_MAX_EVALUATIONS, ROBUSTNESS_TIE

__all__ = ['plan_gripper']


def plan_gripper(vertices: object, options: GripperOptions | None = None, *,
                 deadline: float | None = None,
                 progress: ProgressCallback | None = None) -> GripperPlan:
    """
    Plan the optimal grasp(s) of a simple polygon for a parallel-jaw or three-jaw gripper.

    Parameters
    ----------
    vertices : (n, 2) array-like or Polygon
        The part, input units and order (edge i joins vertex i to i + 1).
    options : GripperOptions or None
        The hand, its friction and lengths, the listing and ``time_limit`` [s].
    deadline : float or None
        A ``time.monotonic()`` value: the search stops there (the earlier of it and
        ``time_limit``) and answers its best so far, ``certified = False``, with its gap.
    progress : callable or None
        Called with :class:`~grasp3_core.anytime.Progress` reports while the search runs.

    Returns
    -------
    GripperPlan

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
    hand = HAND_PLANNERS[o.hand]
    budget = Budget(o.hand, GRIPPER_MAX_EVALUATIONS, deadline_of(o.time_limit, deadline),
                    progress)
    keep = max(1, min(o.top, o.max_grasps))
    C = hand.candidates(part)
    sym = symmetries_of(polygon)
    found = _search(part, hand, C, keep, budget, sym)
    chosen = _choose(part, hand, found, o, keep, budget)
    if chosen is None:                     # an image failed its check: no symmetry after all
        found = _search(part, hand, C, keep, budget, None)
        chosen = _choose(part, hand, found, o, keep, budget)
    assert chosen is not None
    best, grasps = chosen
    res = found.result
    stats: dict[str, Any] = {'candidates': len(found.value), 'representatives': found.reps,
                             'symmetry': found.order, 'evaluations': res.evaluations,
                             'levels': res.levels, 'convex': part.convex,
                             'timed_out': res.timed_out, 'time_s': time.perf_counter() - t0}
    n_found = int(np.isfinite(found.value).sum())
    return GripperPlan(best=best, grasps=grasps if o.top else (),
                       truncated=bool(o.top > o.max_grasps and n_found > o.max_grasps),
                       certified=res.certified, gap=res.gap, n_vertices=polygon.n, options=o,
                       stats=stats)


@dataclass
class _Found:
    """Every candidate's value and parameters, from the search of one per orbit."""

    C: Any
    value: FloatArray
    params: FloatArray
    rep: IntArray
    f: IntArray
    t: IntArray
    sym: Symmetries | None
    result: SearchResult
    reps: int
    order: int


def _search(part: Part, hand: Hand, C: Any, keep: int, budget: Budget,
            sym: Symmetries | None) -> _Found:
    """
    Search one candidate per orbit of the part's symmetries; give every candidate its value.

    The images of a candidate under a symmetry have its epsilon and robustness (the part
    maps onto itself), so only the orbit's first candidate is searched; ``rep``, ``f``,
    ``t`` say which and by which element it maps onto each candidate.
    """
    K = len(C.E)
    ident = np.arange(K)
    zero = np.zeros(K, dtype=np.intp)
    if sym is None or sym.order == 1 or K == 0:
        res = hand.search(part, C, keep, budget)
        return _Found(C, res.value, res.params, ident, zero, zero, None, res, K, 1)
    key, fc, tc = edge_orbits(sym, C.E, hand.cyclic)
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    res = hand.search(part, C.subset(first), keep, budget)
    rep = first[inverse]
    # rep -> c is (the element taking c to the orbit's normal form)^-1 after the rep's own
    fi, ti = fc, np.where(fc == 1, tc, -tc) % sym.n
    f, t = sym.compose(fi, ti, fc[rep], tc[rep])
    return _Found(C, res.value[inverse], res.params[inverse], rep, f, t, sym, res,
                  len(first), sym.order)


def _choose(part: Part, hand: Hand, found: _Found, o: GripperOptions, keep: int,
            budget: Budget) -> tuple[GripperGrasp | None, tuple[GripperGrasp, ...]] | None:
    """
    Apply the tie rule and build the best grasp and the listing (None: an image failed).

    Tie classes of epsilon (:func:`~grasp3_core.ranking.tie_classes`) covering the listing,
    each ordered by robustness classes (``ROBUSTNESS_TIE``) and then by edges; robustness
    is computed once per orbit (the representatives' grasps).
    """
    classes = tie_classes(found.value, keep)
    if not classes:
        return None, ()
    members = np.concatenate(classes)
    reps = np.unique(found.rep[members])
    built = dict(zip(reps.tolist(), hand.assemble(part, found.C.subset(reps),
                                                   found.params[reps], budget)))
    rob = np.array([built[int(found.rep[c])].robustness for c in members])
    robust = dict(zip(members.tolist(), rob.tolist()))
    order: list[int] = []
    scale = part.polygon.scale
    for cls in classes:
        for sub in tie_classes([robust[int(c)] for c in cls], tol=ROBUSTNESS_TIE * scale):
            order += sorted((int(c) for c in cls[sub]),
                            key=lambda c: tuple(found.C.E[c].tolist()))
    wanted = sorted(set(order[:keep] + order[:1]))
    grasps = _build(part, hand, found, np.array(wanted, dtype=np.intp), built, budget)
    if grasps is None:
        return None
    by = dict(zip(wanted, grasps))
    return by[order[0]], tuple(by[c] for c in order[:keep])


def _build(part: Part, hand: Hand, found: _Found, which: IntArray,
           built: dict[int, GripperGrasp], budget: Budget) -> list[GripperGrasp] | None:
    """Build the grasps of candidates ``which``: images mapped and checked again."""
    out: dict[int, GripperGrasp] = {int(c): built[int(c)] for c in which if int(c) in built}
    todo = np.array([c for c in which if int(c) not in out], dtype=np.intp)
    if len(todo):
        assert found.sym is not None
        params = hand.image(part, found.sym, found.C, found.rep[todo], todo, found.f[todo],
                            found.t[todo], found.params[todo])
        ok, eps = hand.holds(part, found.C.subset(todo), params)
        if not np.all(ok & (np.abs(eps - found.value[todo]) <= EPSILON_CERTIFY)):
            return None
        for c, g in zip(todo.tolist(), hand.assemble(part, found.C.subset(todo), params,
                                                     budget)):
            out[c] = g
    return [out[int(c)] for c in which]
