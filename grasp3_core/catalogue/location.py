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
The answer of :meth:`Catalogue.locate <grasp3_core.catalogue.Catalogue.locate>`.

Which part, where, how well it fits, and its grasps in the observation's frame.

:meth:`Location.to_dict` is the JSON of ``grasp3 locate --json`` (DESIGN.md, "Known parts";
every field in docs/catalogue.md, "JSON").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Mapping

from .fit import FitScore
from .pose import Pose
from .._arrays import FloatArray
from .._values import FrozenArrays

__all__ = ['Candidate', 'Location']


@dataclass(frozen=True)
class Candidate:
    """
    A model that reached the final fit: its id, its best pose and its score.

    ``fits``: the score passes the acceptance thresholds (inliers and coverage).
    """

    part: str
    pose: Pose
    score: FitScore
    fits: bool

    def to_dict(self) -> dict[str, Any]:
        """Return ``{"part", "pose", "score", "fits"}``."""
        return {'part': self.part, 'pose': self.pose.to_dict(), 'score': self.score.to_dict(),
                'fits': self.fits}


@dataclass(frozen=True, eq=False)
class Location(FrozenArrays):
    """
    Where a known part lies in an observation, or the finding that none fits.

    Attributes
    ----------
    part : the located model's id, or None when no model fits well enough.
    pose : the model's frame in the observation's frame (x, y in its units, theta in
        radians, flipped: seen turned over), the canonical one of ``equivalent_poses``
        (unflipped first, then the smallest ``|theta|``); None with ``part``.
    score : the best fit's :class:`FitScore` (also when it did not fit: then ``part`` is
        None), or None for an empty catalogue.
    margin : the next other model's cost minus the best's (how clearly it won), or None.
    pose_margin : the cost of the best pose of the same model that is not a symmetry of
        the best one, minus the best's (a near-symmetric part has a small one), or None.
    equivalent_poses : the other poses under the part's symmetry group.
    grasps : hand -> its plan JSON, moved into the observation's frame and checked on the
        observed outline (see :func:`~grasp3_core.catalogue.hands.check_grasps`); with
        ``planned_on == 'observation'``, planned on the observed outline instead.
    planned_on : 'model', 'observation' or None (no grasps).
    candidates : the other models that reached the final fit, best first (all of them,
        the best one included, when ``part`` is None).
    outline : (n, 2) the located model's outline in the observation's frame, or None.
    n_models : the catalogue's size.
    stats : work counts and times of the search (not compared).

    """

    part: str | None
    pose: Pose | None
    score: FitScore | None
    margin: float | None = None
    pose_margin: float | None = None
    equivalent_poses: tuple[Pose, ...] = ()
    grasps: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    planned_on: str | None = None
    candidates: tuple[Candidate, ...] = ()
    outline: FloatArray | None = field(default=None, repr=False)
    n_models: int = 0
    stats: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    _array_fields = ('outline',)

    def __post_init__(self) -> None:
        """Freeze the arrays and wrap ``grasps`` in a read-only mapping."""
        super().__post_init__()
        object.__setattr__(self, 'grasps', MappingProxyType(dict(self.grasps)))

    @property
    def fits(self) -> bool:
        """Return True iff a model was located."""
        return self.part is not None

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON of ``grasp3 locate --json`` (plain Python types)."""
        score = None if self.score is None else {
            **self.score.to_dict(), 'margin': self.margin, 'pose_margin': self.pose_margin}
        return {
            'part': self.part,
            'score': score,
            'pose': None if self.pose is None else self.pose.to_dict(),
            'equivalent_poses': [p.to_dict() for p in self.equivalent_poses],
            'grasps': {h: dict(g) for h, g in self.grasps.items()},
            'planned_on': self.planned_on,
            'candidates': [c.to_dict() for c in self.candidates],
            'outline': None if self.outline is None else self.outline.tolist(),
            'n_models': self.n_models,
        }
