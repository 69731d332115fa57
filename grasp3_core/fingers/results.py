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
Result types of the m-finger planner: one set of contacts, and a whole plan.

Values like :class:`~grasp3_core.GripperPlan`: read-only arrays, equality by value.  The JSON
of :meth:`FingerPlan.to_dict` is documented in docs/fingers.md ("JSON").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .options import FingerOptions
from .._arrays import FloatArray, IntArray
from .._values import FrozenArrays

__all__ = ['FingerGrasp', 'FingerPlan']


@dataclass(frozen=True, eq=False)
class FingerGrasp(FrozenArrays):
    """
    m frictionless fingers on m of the candidates.  Input coordinates and units.

    Attributes
    ----------
    candidates : the chosen candidates' indices, ascending (candidate order: see
        :mod:`grasp3_core.fingers.candidates`); contacts and the arrays below follow it.
    edges : the edge of each contact (edge i joins input vertex i to vertex (i + 1) % n).
    contacts : (m, 2) contact points, on the open interiors of their edges.
    normals : (m, 2) unit inner normals: the push directions.
    epsilon : the frictionless quality of the m unit normal wrenches ``[n, ((p - g) x n) / L]``
        (:func:`~grasp3_core.geometry.wrenches.hull_quality`), > 0: form closure.
    wrenches : (m, 3) those wrenches (dimensionless).
    forces : (m,) contact forces >= 0 resisting the worst unit disturbance, least total
        (``sum = 1 / epsilon``; :func:`~grasp3_core.fingers.forces.resisting_forces`).
    disturbance : (3,) that disturbance, a unit wrench ``[F_x, F_y, tau / L]``.
    residual : norm of ``sum forces_j wrenches_j + disturbance`` (rounding only).

    """

    candidates: tuple[int, ...]
    edges: tuple[int, ...]
    contacts: FloatArray
    normals: FloatArray
    epsilon: float
    wrenches: FloatArray
    forces: FloatArray
    disturbance: FloatArray
    residual: float

    _array_fields = ('contacts', 'normals', 'wrenches', 'forces', 'disturbance')

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON fields (plain Python types; docs/fingers.md)."""
        return {
            'candidates': [int(c) for c in self.candidates],
            'edges': [int(e) for e in self.edges],
            'contacts': self.contacts.tolist(),
            'normals': self.normals.tolist(),
            'epsilon': float(self.epsilon),
            'forces': self.forces.tolist(),
            'disturbance': self.disturbance.tolist(),
        }


@dataclass(frozen=True, eq=False)
class FingerPlan(FrozenArrays):
    """
    The answer to an m-finger request.

    ``best`` is the optimal set, or None when no m candidates hold the part in form closure
    (every m-set has ``epsilon <= 0``); among sets within
    :data:`~grasp3_core.tolerances.EPSILON_TIE` of the optimum it is the one whose sorted
    candidate indices come first.  ``grasps`` lists the ``top`` best distinct sets, best
    first (then by epsilon, then by indices), when ``top`` was asked; ``truncated`` tells that
    the listing was cut at ``max_grasps``.  ``certified``: the search finished, so no set
    beats ``best`` (or the listed ones) by more than
    :data:`~grasp3_core.tolerances.EPSILON_CERTIFY`; False when the work bound stopped it,
    and then no set beats them by more than ``gap``.  ``candidate_points`` and
    ``candidate_edges`` are all k candidates (input coordinates).  ``stats`` counts the work
    (not compared).
    """

    best: FingerGrasp | None
    grasps: tuple[FingerGrasp, ...] = ()
    truncated: bool = False
    certified: bool = True
    gap: float = 0.0
    n_vertices: int = 0
    candidate_points: FloatArray | None = None
    candidate_edges: IntArray | None = None
    options: FingerOptions = field(default_factory=FingerOptions)
    stats: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    _array_fields = ('candidate_points', 'candidate_edges')

    @property
    def feasible(self) -> bool:
        """Return True iff some m candidates hold the part in form closure."""
        return self.best is not None

    @property
    def n_candidates(self) -> int:
        """Return the number k of candidates."""
        return 0 if self.candidate_edges is None else len(self.candidate_edges)

    def to_dict(self) -> dict[str, Any]:
        """Return the CLI's JSON: the best set's fields at the top, ``grasps`` if listed."""
        out: dict[str, Any] = {'m': int(self.options.m), 'feasible': self.feasible}
        if self.best is not None:
            out.update(self.best.to_dict())
        else:
            out.update({'candidates': [], 'edges': [], 'contacts': [], 'normals': [],
                        'epsilon': 0.0, 'forces': [], 'disturbance': []})
        out.update({'certified': bool(self.certified), 'gap': float(self.gap),
                    'n_vertices': int(self.n_vertices), 'n_candidates': self.n_candidates,
                    'evaluations': int(self.stats.get('evaluations', 0))})
        if self.options.top:
            out['grasps'] = [g.to_dict() for g in self.grasps]
            out['truncated'] = bool(self.truncated)
        return out
