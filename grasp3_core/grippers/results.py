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
Result types of the gripper planners: one grasp as a gripper pose, and a whole plan.

Values like :class:`~grasp3_core.GraspResult`: read-only arrays, equality by value.  The JSON
of :meth:`GripperPlan.to_dict` is documented in ``docs/grippers.md`` ("JSON").
"""

from __future__ import annotations

from dataclasses import dataclass, field
import math
from typing import Any

import numpy as np

from .options import GripperOptions
from .._arrays import FloatArray
from .._values import FrozenArrays

__all__ = ['GripperGrasp', 'GripperPlan']


@dataclass(frozen=True, eq=False)
class GripperGrasp(FrozenArrays):
    """
    One gripper grasp.  Coordinates and lengths in input units, angles in radians.

    Attributes
    ----------
    hand : 'parallel' or 'three-jaw'.
    edges : contacted edges, one per jaw, jaw order (parallel: jaw 1 on the lower edge
        index; three-jaw: jaw 1 on the lowest edge index, then counter-clockwise around the
        chuck).  Edge i joins input vertex i to vertex (i + 1) % n.
    contacts : (k, 2) contact points, strictly inside their edges.
    normals : (k, 2) unit inner normals of the contacted edges.
    closing : (k, 2) unit closing directions (the way each jaw pushes).
    epsilon : the quality (:func:`~grasp3_core.geometry.wrenches.grasp_epsilon`), > 0.
    margins : (k,) friction-angle margins ``atan(mu) - angle(closing, normal)``, > 0.
    intervals : (k, 2, 2) parallel jaw: for each contact the sub-segment of its edge (end
        points) around it where every rule still holds with the other contact fixed;
        three-jaw: the segment of its edge each tip sweeps while the gripper turns over
        ``theta_arc``.
    position : (2,) grasp centre: the middle of the contacts (parallel) or the chuck centre.
    yaw : angle of the gripper's x axis (jaw 1's closing direction) in the input frame;
        z is the plane normal (REP 103), y = z x x.
    opening : parallel: the distance between the contacts; three-jaw: the tips' radius.
    robustness : the tie-breaker: the shortest interval (parallel) or ``center_shift``.
    theta_arc : (2,) three-jaw only: the feasible range of the gripper's yaw around this
        grasp's with the same edges (else None).
    center_shift : three-jaw only: the largest offset of the part from the chuck centre, in
        any direction, that still lands every tip on its edge within the rules.
    rho_con : three-jaw only: the paper's frictionless residual radius of the three normals
        when they are concurrent at the chuck centre (then 1/2), else None.

    """

    hand: str
    edges: tuple[int, ...]
    contacts: FloatArray
    normals: FloatArray
    closing: FloatArray
    epsilon: float
    margins: FloatArray
    intervals: FloatArray
    position: FloatArray
    yaw: float
    opening: float
    robustness: float
    theta_arc: FloatArray | None = None
    center_shift: float | None = None
    rho_con: float | None = None

    _array_fields = ('contacts', 'normals', 'closing', 'margins', 'intervals', 'position',
                     'theta_arc')

    @property
    def x_axis(self) -> FloatArray:
        """Return the gripper's x axis (unit, jaw 1's closing direction)."""
        return np.array([math.cos(self.yaw), math.sin(self.yaw)])

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON fields (plain Python types; ``docs/grippers.md``)."""
        out: dict[str, Any] = {
            'hand': self.hand,
            'edges': [int(e) for e in self.edges],
            'contacts': self.contacts.tolist(),
            'normals': self.normals.tolist(),
            'closing': self.closing.tolist(),
            'epsilon': float(self.epsilon),
            'gripper_pose': {'position': self.position.tolist(), 'yaw': float(self.yaw),
                             'x_axis': self.x_axis.tolist()},
            'opening': float(self.opening),
            'margins': self.margins.tolist(),
            'intervals': self.intervals.tolist(),
            'robustness': float(self.robustness),
        }
        if self.hand == 'three-jaw':
            out['theta_arc'] = None if self.theta_arc is None else self.theta_arc.tolist()
            out['center_shift'] = self.center_shift
            out['rho_con'] = self.rho_con
        return out


@dataclass(frozen=True, eq=False)
class GripperPlan(FrozenArrays):
    """
    The answer to a gripper request.

    ``best`` is the optimal grasp, or None when the part has no feasible grasp for this
    gripper; ``grasps`` the ``top`` best distinct grasps (distinct edge pairs or triples),
    best first, when ``top`` was asked; ``truncated`` tells that the listing was cut at
    ``max_grasps``.  ``certified`` is True when the branch and bound finished: no feasible
    grasp beats ``best`` (or, for the listing, the listed ones) by more than ``gap``
    (:data:`~grasp3_core.tolerances.EPSILON_CERTIFY`); False when it hit its work bound, and
    then ``gap`` bounds what it may have missed.  ``stats`` counts the work (not compared).
    """

    best: GripperGrasp | None
    grasps: tuple[GripperGrasp, ...] = ()
    truncated: bool = False
    certified: bool = True
    gap: float = 0.0
    n_vertices: int = 0
    options: GripperOptions = field(default_factory=GripperOptions)
    stats: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    @property
    def feasible(self) -> bool:
        """Return True iff a grasp was found."""
        return self.best is not None

    def to_dict(self) -> dict[str, Any]:
        """Return the CLI's JSON: the best grasp's fields at the top, ``grasps`` if listed."""
        out: dict[str, Any] = {'hand': self.options.hand, 'feasible': self.feasible}
        if self.best is not None:
            out.update(self.best.to_dict())
        else:
            out.update({'edges': [], 'contacts': [], 'epsilon': 0.0, 'gripper_pose': None,
                        'opening': 0.0, 'margins': [], 'intervals': []})
        out.update({'mu': float(self.options.mu), 'certified': bool(self.certified),
                    'gap': float(self.gap), 'n_vertices': int(self.n_vertices)})
        if self.options.top:
            out['grasps'] = [g.to_dict() for g in self.grasps]
            out['truncated'] = bool(self.truncated)
        return out
