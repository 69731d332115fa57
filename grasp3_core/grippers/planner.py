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
from ..tolerances import EPSILON_CERTIFY, EPSILON_MAX, GRIPPER_MAX_EVALUATIONS, ROBUSTNESS_TIE

__all__ = ['GripperSetup', 'finish_gripper', 'plan_gripper', 'search_representatives',
           'setup_gripper']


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
    t0, start = time.perf_counter(), time.monotonic()
    budget = Budget(o.hand, GRIPPER_MAX_EVALUATIONS, deadline_of(o.time_limit, deadline, start),
                    progress)
    setup = setup_gripper(vertices, o, budget=budget)
    res = search_representatives(setup, np.arange(len(setup.first)), budget)
    return finish_gripper(setup, [(np.arange(len(setup.first)), res)], budget, t0)


@dataclass
class GripperSetup:
    """
    A gripper request made ready to search: the part, the hand, every candidate, the orbits.

    ``first`` (R,) are the representatives (one candidate per orbit of the part's symmetry,
    all candidates without one); ``inverse`` (K,) the orbit of each candidate; ``f``, ``t``
    the element mapping its representative onto it.
    """

    options: GripperOptions
    polygon: Polygon
    part: Part
    hand: Hand
    C: Any
    keep: int
    sym: Symmetries | None
    first: IntArray
    inverse: IntArray
    f: IntArray
    t: IntArray
    complete: bool = True


def setup_gripper(vertices: object, o: GripperOptions, symmetric: bool = True,
                  budget: Budget | None = None) -> GripperSetup:
    """
    Validate, list the candidates and their orbits (deterministic: every piece agrees).

    Parameters
    ----------
    vertices : (n, 2) array-like or Polygon
        The part.
    o : GripperOptions
        Checked options.
    symmetric : bool
        Use the part's symmetries (one representative per orbit of candidates).
    budget : Budget or None
        Its deadline may cut the candidate listing (``complete`` False).

    Returns
    -------
    GripperSetup

    """
    polygon = vertices if isinstance(vertices, Polygon) else validate_polygon(
        vertices, max_vertices=o.max_vertices)
    part = part_of(polygon, o)
    hand = HAND_PLANNERS[o.hand]
    C = hand.candidates(part, budget)
    K = len(C.E)
    complete = bool(getattr(C, 'complete', True))
    sym = symmetries_of(polygon) if symmetric else None
    keep = max(1, min(o.top, o.max_grasps))
    if sym is None or sym.order == 1 or K == 0:
        ident, zero = np.arange(K), np.zeros(K, dtype=np.intp)
        return GripperSetup(o, polygon, part, hand, C, keep, None, ident, ident, zero, zero,
                            complete)
    key, fc, tc = edge_orbits(sym, C.E, hand.cyclic)
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    rep = first[inverse]
    # rep -> c is (the element taking c to the orbit's normal form)^-1 after the rep's own
    fi, ti = fc, np.where(fc == 1, tc, -tc) % sym.n
    f, t = sym.compose(fi, ti, fc[rep], tc[rep])
    return GripperSetup(o, polygon, part, hand, C, keep, sym, first, inverse, f, t, complete)


def search_representatives(setup: GripperSetup, which: IntArray, budget: Budget,
                           floor: float = -np.inf) -> SearchResult:
    """
    Search the representatives ``setup.first[which]`` (all, or a piece of a split search).

    ``floor`` is a known epsilon at most the K-th best of all candidates (a piece's start).
    Returns the search's result over those candidates, in the order of ``which``.
    """
    return setup.hand.search(setup.part, setup.C.subset(setup.first[which]), setup.keep,
                             budget, floor)


def finish_gripper(setup: GripperSetup, results: list[tuple[IntArray, SearchResult]],
                   budget: Budget, t0: float) -> GripperPlan:
    """
    Merge the searches of the representatives, spread them to the orbits, list and build.

    ``results`` pairs each searched set of representatives (indices into ``setup.first``)
    with its result.  When a mapped image fails its check (the part is symmetric only to
    rounding there), the plan is made again without the symmetry.
    """
    o, part, hand = setup.options, setup.part, setup.hand
    found = _merge(setup, results)
    chosen = _choose(part, hand, found, o, setup.keep, budget)
    if chosen is None:                     # an image failed its check: no symmetry after all
        plain = setup_gripper(setup.polygon, o, symmetric=False)
        res = search_representatives(plain, np.arange(len(plain.first)), budget)
        return finish_gripper(plain, [(np.arange(len(plain.first)), res)], budget, t0)
    best, grasps = chosen
    res = found.result
    certified, gap = res.certified and setup.complete, res.gap
    if not setup.complete:               # the deadline cut the listing: any grasp may be left
        gap = max(gap, EPSILON_MAX - (0.0 if best is None else max(best.epsilon, 0.0)))
    stats: dict[str, Any] = {'candidates': len(found.value), 'representatives': found.reps,
                             'symmetry': found.order, 'evaluations': res.evaluations,
                             'levels': res.levels, 'convex': part.convex,
                             'timed_out': res.timed_out or not setup.complete,
                             'time_s': time.perf_counter() - t0}
    n_found = int(np.isfinite(found.value).sum())
    return GripperPlan(best=best, grasps=grasps if o.top else (),
                       truncated=bool(o.top > o.max_grasps and n_found > o.max_grasps),
                       certified=certified, gap=gap, n_vertices=setup.polygon.n,
                       options=o, stats=stats)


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


def _merge(setup: GripperSetup, results: list[tuple[IntArray, SearchResult]]) -> _Found:
    """Gather the representatives' values; give every candidate its orbit's (one result)."""
    R = len(setup.first)
    value = np.full(R, -np.inf)
    params = np.zeros((R, setup.hand.dim))
    certified, timed_out = True, False
    evaluations = levels = work = 0
    bound = -np.inf
    for which, res in results:
        value[which], params[which] = res.value, res.params
        certified &= res.certified
        timed_out |= res.timed_out
        evaluations, work = evaluations + res.evaluations, work + res.work
        levels = max(levels, res.levels)
        top = float(res.value.max()) if len(res.value) else -np.inf
        if not res.certified:
            bound = max(bound, res.gap + max(top, 0.0))
    top = float(value.max()) if R else -np.inf
    gap = 0.0 if certified else max(bound - max(top, 0.0), 0.0)
    merged = SearchResult(value=value, params=params, certified=certified, gap=gap,
                          evaluations=evaluations, levels=levels, work=work,
                          timed_out=timed_out)
    order = 1 if setup.sym is None else setup.sym.order
    return _Found(setup.C, value[setup.inverse], params[setup.inverse],
                  setup.first[setup.inverse], setup.f, setup.t, setup.sym, merged, R, order)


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
    built: dict[int, GripperGrasp] = {}
    if budget.expired():        # an anytime answer: robustness unknown, ties go by edges
        rob = np.zeros(len(members))
    else:
        made = hand.assemble(part, found.C.subset(reps), found.params[reps], budget)
        built = dict(zip(reps.tolist(), made))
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
    own = np.array([c for c in which if int(c) not in out and found.rep[c] == c], dtype=np.intp)
    if len(own):
        out.update(zip(own.tolist(), hand.assemble(part, found.C.subset(own),
                                                   found.params[own], budget)))
    todo = np.array([c for c in which if int(c) not in out], dtype=np.intp)
    if len(todo):
        assert found.sym is not None
        params = hand.image(part, found.sym, found.C, found.rep[todo], todo, found.f[todo],
                            found.t[todo], found.params[todo])
        ok, eps = hand.holds(part, found.C.subset(todo), params)
        if not np.all(ok & (np.abs(eps - found.value[todo]) <= EPSILON_CERTIFY)):
            return None
        out.update(zip(todo.tolist(), hand.assemble(part, found.C.subset(todo), params,
                                                    budget)))
    return [out[int(c)] for c in which]
