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
Planar rigid motions, with or without a reflection: where a model lies in an observation.

A :class:`Pose` maps model points to observation points, ``p -> R(theta) F^flipped p + (x, y)``
with ``F = diag(1, -1)`` (the mirror image across the model's x axis: the part turned over).
Symmetries of a model are poses too (model frame to itself).  docs/catalogue.md, "Poses".
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any

import numpy as np
import numpy.typing as npt

from .._arrays import FloatArray
from ..tolerances import POSE_IDENTITY_TOL

__all__ = ['IDENTITY', 'Pose', 'wrap_angle']


def wrap_angle(theta: float) -> float:
    """
    Return ``theta`` wrapped into ``(-pi, pi]`` (radians).

    >>> wrap_angle(3 * math.pi / 2) == -math.pi / 2, wrap_angle(-math.pi) == math.pi
    (True, True)
    """
    t = math.remainder(float(theta), 2 * math.pi)
    return math.pi if t == -math.pi else t + 0.0


@dataclass(frozen=True)
class Pose:
    """
    A planar rigid motion ``p -> R(theta) F^flipped p + (x, y)``, ``F = diag(1, -1)``.

    A value (frozen, ``==`` by fields).  Lengths in the frames' units, ``theta`` in radians,
    wrapped into ``(-pi, pi]``.  As the pose of a model in an observation: the model frame's
    origin lies at ``(x, y)``; its x axis points along ``theta``; its y axis along
    ``theta + pi / 2``, or ``theta - pi / 2`` when ``flipped`` (the part seen turned over).

    Examples
    --------
    >>> p = Pose(1.0, 2.0, math.pi / 2)
    >>> p.apply([[1.0, 0.0]]).round(12).tolist()
    [[1.0, 3.0]]
    >>> (p @ p.inverse()).is_identity()
    True

    """

    x: float = 0.0
    y: float = 0.0
    theta: float = 0.0
    flipped: bool = False

    def __post_init__(self) -> None:
        """Normalise the fields to plain floats, ``theta`` wrapped."""
        object.__setattr__(self, 'x', float(self.x) + 0.0)
        object.__setattr__(self, 'y', float(self.y) + 0.0)
        object.__setattr__(self, 'theta', wrap_angle(self.theta))
        object.__setattr__(self, 'flipped', bool(self.flipped))

    @classmethod
    def from_matrix(cls, R: npt.ArrayLike, t: npt.ArrayLike) -> Pose:
        """Return the pose of an orthogonal 2x2 ``R`` (det +1 or -1) and translation ``t``."""
        M = np.asarray(R, dtype=float)
        v = np.asarray(t, dtype=float)
        flipped = bool(M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0] < 0)
        return cls(float(v[0]), float(v[1]), math.atan2(M[1, 0], M[0, 0]), flipped)

    @property
    def matrix(self) -> FloatArray:
        """Return the 2x2 linear part ``R(theta) F^flipped``."""
        c, s = math.cos(self.theta), math.sin(self.theta)
        f = -1.0 if self.flipped else 1.0
        return np.array([[c, -s * f], [s, c * f]])

    @property
    def translation(self) -> FloatArray:
        """Return ``(x, y)`` as a (2,) array."""
        return np.array([self.x, self.y])

    def apply(self, points: npt.ArrayLike) -> FloatArray:
        """Map (k, 2) points (or one (2,) point)."""
        P = np.asarray(points, dtype=float)
        out: FloatArray = P @ self.matrix.T + self.translation
        return out

    def apply_vectors(self, vectors: npt.ArrayLike) -> FloatArray:
        """Map (k, 2) direction vectors (or one): the linear part only."""
        out: FloatArray = np.asarray(vectors, dtype=float) @ self.matrix.T
        return out

    def apply_angle(self, angle: float) -> float:
        """Map a heading [rad]: ``theta + angle``, or ``theta - angle`` when flipped."""
        return wrap_angle(self.theta - angle if self.flipped else self.theta + angle)

    def inverse(self) -> Pose:
        """Return the inverse motion."""
        Rt = self.matrix.T
        return Pose.from_matrix(Rt, -Rt @ self.translation)

    def __matmul__(self, other: Pose) -> Pose:
        """Return the composition ``self o other`` (first ``other``, then ``self``)."""
        R = self.matrix @ other.matrix
        return Pose.from_matrix(R, self.matrix @ other.translation + self.translation)

    def is_identity(self, tol: float = POSE_IDENTITY_TOL) -> bool:
        """Tell whether this is the identity within ``tol`` (lengths and radians)."""
        return (not self.flipped and abs(self.theta) <= tol and abs(self.x) <= tol
                and abs(self.y) <= tol)

    def distance(self, other: Pose, radius: float) -> float:
        """
        Return how far apart two poses move a part of ``radius`` about the origin (its units).

        ``inf`` when one is flipped and the other not; else the largest displacement of a point
        within ``radius`` of the model origin: ``|dt| + radius * |2 sin(dtheta / 2)|``, bounded.
        """
        if self.flipped != other.flipped:
            return math.inf
        dtheta = wrap_angle(self.theta - other.theta)
        return (math.hypot(self.x - other.x, self.y - other.y)
                + radius * abs(2 * math.sin(dtheta / 2)))

    def to_dict(self) -> dict[str, Any]:
        """Return ``{"x", "y", "theta", "flipped"}`` (plain Python types)."""
        return {'x': self.x, 'y': self.y, 'theta': self.theta, 'flipped': self.flipped}


#: The identity motion.
IDENTITY = Pose()
