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
The two grippers behind one interface: candidates, search, assembly, checks and symmetry.

:class:`ParallelHand` and :class:`ThreeJawHand` let the planner treat both alike: list the
candidate edge tuples, search a subset of them, map a grasp to the image of its candidate
under a symmetry of the part, check a grasp again, and build the gripper poses.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any, Protocol

import numpy as np

from . import parallel_jaw, three_jaw
from ._part import Part, wrenches_many
from ._search import SearchResult
from .results import GripperGrasp
from .._arrays import BoolArray, FloatArray, IntArray
from ..anytime import Budget
from ..geometry.wrenches import hull_quality_each
from ..polygon.symmetry import Symmetries

__all__ = ['HAND_PLANNERS', 'Hand', 'Pairs', 'ParallelHand', 'ThreeJawHand']


@dataclass(frozen=True)
class Pairs:
    """Candidate edge pairs of a parallel jaw: ``E`` (K, 2), jaw 1 on ``E[:, 0] < E[:, 1]``."""

    E: IntArray

    def subset(self, keep: IntArray | BoolArray) -> 'Pairs':
        """Select some pairs."""
        return Pairs(self.E[keep])


class Hand(Protocol):
    """What the planner needs of a gripper (``cyclic``: tuples are tips in angular order)."""

    cyclic: bool
    dim: int

    def candidates(self, part: Part, budget: Budget | None = None) -> Any: ...

    def search(self, part: Part, C: Any, keep: int, budget: Budget,
               floor: float = -np.inf) -> SearchResult: ...

    def assemble(self, part: Part, C: Any, params: FloatArray,
                 budget: Budget | None = None) -> list[GripperGrasp]: ...

    def holds(self, part: Part, C: Any, params: FloatArray) -> tuple[BoolArray, FloatArray]: ...

    def image(self, part: Part, sym: Symmetries, C: Any, src: IntArray, dst: IntArray,
              f: IntArray, t: IntArray, params: FloatArray) -> FloatArray: ...


def _image_positions(part: Part, sym: Symmetries, E: IntArray, S: FloatArray, f: IntArray,
                     t: IntArray) -> tuple[IntArray, FloatArray]:
    """Map contacts at positions ``S`` on edges ``E`` (B, k) by elements ``(f, t)``."""
    img = sym.apply(f[:, None], t[:, None], E)
    S2 = np.where(f[:, None].astype(bool), part.ell[img] - S, S)   # a reflection reverses edges
    return img, S2


class ParallelHand:
    """The parallel jaw (:mod:`.parallel_jaw`): pairs, positions ``(s1, s2)`` on the edges."""

    cyclic = False
    dim = 2

    def candidates(self, part: Part, budget: Budget | None = None) -> Pairs:
        """Return the candidate pairs (:func:`~.parallel_jaw.candidate_pairs`; all at once)."""
        pi, pj = parallel_jaw.candidate_pairs(part)
        return Pairs(np.column_stack((pi, pj)).astype(np.intp).reshape(-1, 2))

    def search(self, part: Part, C: Pairs, keep: int, budget: Budget,
               floor: float = -np.inf) -> SearchResult:
        """Search the pairs ``C`` (:func:`~.parallel_jaw.search_parallel`)."""
        return parallel_jaw.search_parallel(part, C.E[:, 0], C.E[:, 1], keep, budget, floor)

    def holds(self, part: Part, C: Pairs, S: FloatArray) -> tuple[BoolArray, FloatArray]:
        """Check every rule at positions ``S`` again; return ``(feasible, epsilon)``."""
        cv = parallel_jaw.parallel_rules(part, C.E[:, 0], C.E[:, 1], S, np.zeros_like(S))[1]
        return cv.feasible, cv.eps

    def image(self, part: Part, sym: Symmetries, C: Pairs, src: IntArray, dst: IntArray,
              f: IntArray, t: IntArray, S: FloatArray) -> FloatArray:
        """Map the grasps of pairs ``src`` at ``S`` to pairs ``dst`` by elements ``(f, t)``."""
        img, S2 = _image_positions(part, sym, C.E[src], S, f, t)
        swap = img[:, 0] != C.E[dst, 0]                  # jaw 1 on the lower index
        out: FloatArray = np.where(swap[:, None], S2[:, ::-1], S2)
        return out

    def assemble(self, part: Part, C: Pairs, S: FloatArray,
                 budget: Budget | None = None) -> list[GripperGrasp]:
        """Build the gripper grasps of pairs ``C`` at positions ``S`` (intervals included)."""
        E1, E2 = C.E[:, 0], C.E[:, 1]
        poly = part.polygon
        margins, _ = parallel_jaw.parallel_rules(part, E1, E2, S, np.zeros_like(S))
        iv = parallel_jaw.contact_intervals(part, E1, E2, S, budget)
        P, N = parallel_jaw.contacts(part, E1, E2, S)
        eps = hull_quality_each(wrenches_many(part, P, N))
        out = []
        for b in range(len(E1)):
            i, j = int(E1[b]), int(E2[b])
            p = P[b]
            n = part.N[[i, j]]
            d = (p[1] - p[0]) / np.linalg.norm(p[1] - p[0])
            ends = np.array([[part.A[e] + s * part.T[e] for s in iv[b, k]]
                             for k, e in enumerate((i, j))])
            lengths = (iv[b, :, 1] - iv[b, :, 0]) * poly.scale
            out.append(GripperGrasp(
                hand='parallel', edges=(i, j), contacts=poly.to_world(p), normals=n,
                closing=np.array([d, -d]), epsilon=float(eps[b]),
                margins=np.array([margins['cone1'][b], margins['cone2'][b]]),
                intervals=poly.to_world(ends), position=poly.to_world(p.mean(axis=0)),
                yaw=math.atan2(d[1], d[0]),
                opening=float(np.linalg.norm(p[1] - p[0])) * poly.scale,
                robustness=float(lengths.min())))
        return out


class ThreeJawHand:
    """The centric three-jaw gripper (:mod:`.three_jaw`): triples, parameter ``tau``."""

    cyclic = True
    dim = 1

    def candidates(self, part: Part, budget: Budget | None = None) -> three_jaw.Triples:
        """Return the candidate triples (:func:`~.three_jaw.candidate_triples`)."""
        return three_jaw.candidate_triples(part, part.grid, budget=budget)

    def search(self, part: Part, C: three_jaw.Triples, keep: int, budget: Budget,
               floor: float = -np.inf) -> SearchResult:
        """Search the triples ``C`` (:func:`~.three_jaw.search_three_jaw`)."""
        return three_jaw.search_three_jaw(part, C, keep, budget, floor)

    def holds(self, part: Part, C: three_jaw.Triples,
              params: FloatArray) -> tuple[BoolArray, FloatArray]:
        """Check every rule at ``tau = params[:, 0]`` again; return ``(feasible, epsilon)``."""
        tau = params[:, 0]
        cv = three_jaw.three_jaw_rules(part, C, tau, np.zeros_like(tau))[1]
        return cv.feasible, cv.eps

    def image(self, part: Part, sym: Symmetries, C: three_jaw.Triples, src: IntArray,
              dst: IntArray, f: IntArray, t: IntArray, params: FloatArray) -> FloatArray:
        """
        Map the grasps of triples ``src`` to triples ``dst`` by elements ``(f, t)``.

        Each tip is mapped along its edge; the image's ``tau`` is the least-squares fit of
        its tips' affine motion to the mapped tips (exact for an exact symmetry).
        """
        tau = params[:, 0]
        p = C.Q[src] + tau[:, None, None] * C.V[src]                     # (B, 3, 2)
        E = C.E[src]
        S = np.einsum('bkj,bkj->bk', p - part.A[E], part.T[E])
        img, S2 = _image_positions(part, sym, E, S, f, t)
        q = part.A[img] + S2[..., None] * part.T[img]
        # the image triple's tip m is on edge C.E[dst, m]: match the mapped tips to it
        match = np.argmax(img[:, None, :] == C.E[dst][:, :, None], axis=2)  # (B, 3)
        q = np.take_along_axis(q, match[..., None], axis=1)
        Qd, Vd = C.Q[dst], C.V[dst]
        num = np.einsum('bkj,bkj->b', q - Qd, Vd)
        den = np.einsum('bkj,bkj->b', Vd, Vd)
        out: FloatArray = np.where(den > 0, num / np.where(den > 0, den, 1.0), tau)[:, None]
        return out

    def assemble(self, part: Part, C: three_jaw.Triples, params: FloatArray,
                 budget: Budget | None = None) -> list[GripperGrasp]:
        """Build the gripper grasps of triples ``C`` (:func:`~.three_jaw.assemble_three_jaw`)."""
        return three_jaw.assemble_three_jaw(part, C, params, budget)


#: The planner of each hand, by its name in :data:`~grasp3_core.grippers.HANDS`.
HAND_PLANNERS: dict[str, Hand] = {'parallel': ParallelHand(), 'three-jaw': ThreeJawHand()}
