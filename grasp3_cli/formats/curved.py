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
A grasp planned on a drawing's flattened curves, placed and checked on the true curves.

Each contact on a chord of a curve moves to the curve point whose normal passes through the
grasp's centre; the centre is then searched (bounded) for the best residual radius of the
true normals; a grasp that does not hold gives way to the next best triples of the outline.
What is exact and the bound: docs/inputs.md, "Curves held to the curve".
"""

from __future__ import annotations

from dataclasses import dataclass, replace
import math
from typing import Any, TYPE_CHECKING

from grasp3_core.geometry.metrics import (alpha_max_of_angles, equilibrium_forces,
                                          rho_con_of_alpha, rho_max_of_alpha)
from grasp3_core.plan import plan as plan_polygon, PlanOptions
from grasp3_core.result import GraspResult
from grasp3_core.tolerances import FORCE_CLOSURE_EPS
import numpy as np

from .dxf.curves import Arc, Curve, FloatArray

if TYPE_CHECKING:
    from grasp3_core.plan import Plan

    from .dxf import DxfOutline

__all__ = ['MAX_EVALUATIONS', 'TOP_TRIES', 'Placement', 'hold_on_curves', 'place']

#: Triples of the outline tried, best first, when the best does not hold on the curves.
TOP_TRIES = 10
#: Most evaluations of the centre search per triple (each: three feet of normals).
MAX_EVALUATIONS = 400
#: Relative (times the part's size).  The centre search stops below this step; a centre this
#: close to an arc's centre is that centre (every point of the arc is then a foot).
_SEARCH_TOL = 1e-12
#: The eight directions of the pattern search.
_DIRECTIONS = np.array([[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [1, -1], [-1, 1],
                        [-1, -1]]) / np.array([1, 1, 1, 1, *[math.sqrt(2)] * 4])[:, None]


@dataclass(frozen=True)
class Placement:
    """
    A grasp on the true curves: centre, contacts, inner normals and quality.

    ``residual`` is the largest distance of the centre from a contact's normal line [m] (0 up
    to rounding: the contacts are feet of normals from the centre); ``moved`` the largest
    distance of a placed contact from the planned one [m].
    """

    center: FloatArray
    contacts: FloatArray
    normals: FloatArray
    alpha_max: float
    residual: float
    moved: float

    @property
    def holds(self) -> bool:
        """Tell whether the normals positively span the plane (force closure)."""
        return self.alpha_max < math.pi - FORCE_CLOSURE_EPS


class _Contact:
    """One planned contact: its edge, chord, inner normal, and the curve under it (or None)."""

    def __init__(self, vertices: FloatArray, edge: int, point: FloatArray, normal: FloatArray,
                 curve: Curve | None, chord: float) -> None:
        self.a, self.b = vertices[edge], vertices[(edge + 1) % len(vertices)]
        self.point, self.normal, self.curve = point, normal, curve
        if curve is not None:
            self.grid = curve.params(chord)
            self.near = int(np.argmin(np.hypot(*(curve.points(self.grid) - point).T)))

    def foot(self, x: FloatArray, scale: float) -> tuple[FloatArray, FloatArray] | None:
        """Return the foot of the normal from ``x`` and its inner normal (None: no foot)."""
        if self.curve is None:
            d = self.b - self.a
            s = float((x - self.a) @ d / (d @ d))
            return (self.a + s * d, self.normal) if 0.0 < s < 1.0 else None
        c = self.curve
        t: float | None
        if isinstance(c, Arc) and math.hypot(*(x - np.asarray(c.centre))) <= _SEARCH_TOL * scale:
            o = np.asarray(c.centre)    # every point of the arc: the one under the plan
            a = c.t0 + (math.atan2(*(self.point - o)[::-1]) - c.t0) % (2 * math.pi)
            t = a if c.t0 < a < c.t1 else None
        else:
            t = c.foot(x, self.grid, self.near)
        if t is None:
            return None
        T = np.array([t])
        tangent = c.tangents(T)[0]
        n = np.array([-tangent[1], tangent[0]]) / math.hypot(*tangent)
        return c.points(T)[0], (n if n @ self.normal > 0 else -n)


def _evaluate(contacts: list[_Contact], x: FloatArray,
              scale: float) -> tuple[float, list[tuple[FloatArray, FloatArray]]] | None:
    """Return ``(alpha_max, feet)`` of centre ``x``, None when a contact has no foot."""
    feet = []
    for c in contacts:
        f = c.foot(x, scale)
        if f is None:
            return None
        feet.append(f)
    P = np.array([f[0] for f in feet])
    if min(math.hypot(*(P[i] - P[j])) for i, j in ((0, 1), (1, 2), (0, 2))) <= 0.0:
        return None
    angles = [math.atan2(n[1], n[0]) for _, n in feet]
    return float(alpha_max_of_angles(*angles)), feet


def _search(contacts: list[_Contact], starts: list[FloatArray], step: float,
            scale: float) -> tuple[FloatArray, float, list] | None:
    """Pattern search of the centre minimising alpha_max, from the best of ``starts``."""
    best = None
    for x in starts:
        r = _evaluate(contacts, x, scale)
        if r is not None and (best is None or r[0] < best[1]):
            best = (x, r[0], r[1])
    if best is None:
        return None
    x, alpha, feet = best
    evaluations = len(starts)
    while step > _SEARCH_TOL * scale and evaluations < MAX_EVALUATIONS:
        moved = False
        for d in _DIRECTIONS:
            evaluations += 1
            r = _evaluate(contacts, x + step * d, scale)
            if r is not None and r[0] < alpha:
                x, alpha, feet, moved = x + step * d, r[0], r[1], True
                break
        if not moved:
            step *= 0.5
    return x, alpha, feet


def _forced_centre(contacts: list[_Contact], scale: float) -> FloatArray | None:
    """Return the centre of a circle holding two or more contacts (the only one that works)."""
    seen: dict[tuple[int, ...], int] = {}
    for c in contacts:
        if isinstance(c.curve, Arc):
            key = tuple(round(v / (1e-9 * scale)) for v in (*c.curve.centre, c.curve.radius))
            seen[key] = seen.get(key, 0) + 1
            if seen[key] >= 2:
                return np.asarray(c.curve.centre, dtype=np.float64)
    return None


def place(grasp: GraspResult, drawing: DxfOutline) -> Placement | None:
    """
    Place a grasp of the flattened outline on the true curves.

    Parameters
    ----------
    grasp : GraspResult
        A feasible grasp of ``drawing.vertices``.
    drawing : DxfOutline
        The outline, its curves, and which edge is a chord of which.

    Returns
    -------
    Placement or None
        The best centre found near the planned one (an arc holding two contacts fixes it at
        the arc's centre) with the contacts at the feet of its normals; None when some
        contact has no foot on its curve (or on its edge, for a straight one).

    """
    V = np.asarray(grasp.vertices, dtype=np.float64)
    scale = float(np.max(np.ptp(V, axis=0)))
    contacts = [_Contact(V, e, np.asarray(p), np.asarray(n),
                         drawing.curves[drawing.edge_curves[e]]
                         if drawing.edge_curves[e] >= 0 else None, drawing.chord)
                for e, p, n in zip(grasp.edges, grasp.contacts, grasp.normals)]
    x0 = np.asarray(grasp.center, dtype=np.float64)
    forced = _forced_centre(contacts, scale)
    if forced is not None:
        found = _search(contacts, [forced], 0.0, scale)
    else:
        starts = [x0] + [np.asarray(c.curve.centre) for c in contacts if isinstance(c.curve, Arc)]
        step = max(float(grasp.tolerance), drawing.chord, _SEARCH_TOL * scale)
        found = _search(contacts, starts, step, scale)
    if found is None:
        return None
    x, alpha, feet = found
    P = np.array([f[0] for f in feet])
    N = np.array([f[1] for f in feet])
    residual = max(abs(float(n[0] * (x - p)[1] - n[1] * (x - p)[0])) for p, n in zip(P, N))
    moved = float(np.max(np.hypot(*(P - np.asarray(grasp.contacts)).T)))
    return Placement(center=x, contacts=P, normals=N, alpha_max=alpha, residual=residual,
                     moved=moved)


def _placed_result(grasp: GraspResult, p: Placement, curved: bool) -> GraspResult:
    return replace(grasp, contacts=p.contacts, normals=p.normals, center=p.center,
                   forces=equilibrium_forces(p.normals), alpha_max=p.alpha_max,
                   rho_con=float(rho_con_of_alpha(p.alpha_max)),
                   rho_max=float(rho_max_of_alpha(p.alpha_max)),
                   tolerance=0.0 if curved else grasp.tolerance)


def _touches_curves(grasp: GraspResult, drawing: DxfOutline) -> bool:
    return grasp.feasible and any(drawing.edge_curves[e] >= 0 for e in grasp.edges)


def hold_on_curves(result: Plan, drawing: DxfOutline) -> tuple[Plan, dict[str, Any], list[str]]:
    """
    Return the plan with its grasp on the true curves, the JSON report, and notes.

    Parameters
    ----------
    result : Plan
        The plan of ``drawing.vertices`` (a plain three-finger plan: variants are reported,
        not placed).
    drawing : DxfOutline
        The outline and its curves.

    Returns
    -------
    plan : Plan
        ``best`` replaced by the grasp placed on the curves (contacts on the curves, their
        true normals, the centre they meet at; ``tolerance`` 0 when a contact is on a curve),
        or by the best of the next :data:`TOP_TRIES` triples that holds, or no grasp.
    report : dict
        ``placed``, ``holds``, ``rank`` (which triple, 0: the best), ``residual``, ``moved``,
        and the outline's own grasp (``outline_rho_con``, ``outline_center``).
    notes : list of str
        What changed.

    """
    best = result.best
    o = result.options
    variant = (o.keep_out or o.finger_radius or o.center is not None or o.all_optimal
               or o.top or o.mu is not None)
    report: dict[str, Any]
    if not _touches_curves(best, drawing) or variant:
        report = {'placed': False, 'holds': bool(best.feasible)}
        notes = ['variants are checked on the flattened curves only'] \
            if variant and _touches_curves(best, drawing) else []
        return result, report, notes
    report = {'placed': True, 'outline_rho_con': float(best.rho_con),
              'outline_center': np.asarray(best.center).tolist()}
    first = place(best, drawing)
    placed: list[tuple[int, GraspResult, Placement | None]]
    if first is not None and first.holds:
        placed = [(0, best, first)]
    else:
        listing = plan_polygon(best.vertices, PlanOptions(algorithm=o.algorithm,
                                                          max_vertices=o.max_vertices,
                                                          top=TOP_TRIES))
        placed = [(rank, g, place(g, drawing) if _touches_curves(g, drawing) else _as_is(g))
                  for rank, g in enumerate(listing.grasps) if g.feasible]
    return _best_placed(result, placed, drawing, report)


def _best_placed(result: Plan, placed: list, drawing: DxfOutline,
                 report: dict[str, Any]) -> tuple[Plan, dict[str, Any], list[str]]:
    """Keep the placement that holds with the largest residual radius (or no grasp)."""
    holding = [(rank, g, p) for rank, g, p in placed if p is not None and p.holds]
    if not holding:
        report.update(holds=False, rank=None)
        none = replace(result.best, feasible=False, edges=(), contacts=np.zeros((0, 2)),
                       normals=np.zeros((0, 2)), center=None, forces=np.zeros(0),
                       alpha_max=math.pi, rho_con=0.0, rho_max=0.0, tolerance=0.0)
        return replace(result, best=none), report, [
            f'no grasp of the flattened outline holds on its true curves (tried '
            f'{len(placed)} triples): feasible false']
    rank, g, p = min(holding, key=lambda item: item[2].alpha_max)
    report.update(holds=True, rank=rank, residual=p.residual, moved=p.moved)
    notes = [] if rank == 0 else [
        f'the best grasp of the flattened outline does not hold on its true curves: took '
        f'triple {rank + 1} of the {len(placed)} next best']
    return replace(result, best=_placed_result(g, p, _touches_curves(g, drawing))), report, notes


def _as_is(g: GraspResult) -> Placement:
    """Return a grasp on straight edges only as it is: it is on the true part already."""
    return Placement(center=np.asarray(g.center), contacts=np.asarray(g.contacts),
                     normals=np.asarray(g.normals), alpha_max=float(g.alpha_max),
                     residual=0.0, moved=0.0)
