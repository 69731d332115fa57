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
The support plane of a point cloud: robust RANSAC fit, or a given plane ``[a, b, c, d]``.

RANSAC (Fischler and Bolles 1981) on a seeded random subsample: planes through three points,
scored by the number of points within ``threshold``, with the adaptive stopping rule for a
confidence of :data:`RANSAC_CONFIDENCE` and never more than ``iterations`` candidates; the best
plane is then refitted by total least squares (SVD) to its inliers, twice, and its noise is the
robust standard deviation (1.4826 times the median absolute deviation) of the inliers'
distances. Deterministic for a given seed. Derivation and bounds: docs/inputs.md.
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np
import numpy.typing as npt

from .._arrays import BoolArray, FloatArray
from .._values import FrozenArrays, plain
from ..checks import check_count, check_real
from ..errors import OutlineError
from ..tolerances import AXIS_TOL

__all__ = ['DEFAULT_ITERATIONS', 'MAD_TO_SIGMA', 'RANSAC_CONFIDENCE', 'SupportPlane',
           'fit_support_plane', 'support_plane_from_coefficients']

#: Most RANSAC candidates tried (each costs one pass over at most ``max_points`` points).
DEFAULT_ITERATIONS = 500
#: Probability that the adaptive rule asks for: at least one all-inlier sample drawn.
RANSAC_CONFIDENCE = 0.999
#: Median absolute deviation to standard deviation of a Gaussian.
MAD_TO_SIGMA = 1.4826
#: The noise is estimated from the points within this many inlier bands of the plane.
_NOISE_BAND = 3.0
#: Least-squares refits of the RANSAC plane to its inliers.
_REFITS = 2


@dataclass(frozen=True, eq=False)
class SupportPlane(FrozenArrays):
    """
    A plane ``normal · p + offset = 0`` and the points near it.

    Attributes
    ----------
    normal : (3,) float64 array
        Unit normal, in the cloud's frame.
    offset : float
        ``d`` of the plane equation [cloud units].
    inliers : (n,) bool array
        Points within the inlier band of the plane (all False for a given plane).
    noise : float
        Robust standard deviation of the inliers' distances [cloud units] (nan: not fitted).

    """

    normal: FloatArray
    offset: float
    inliers: BoolArray
    noise: float

    _array_fields = ('normal', 'inliers')

    @property
    def coefficients(self) -> FloatArray:
        """Return ``[a, b, c, d]`` with ``(a, b, c)`` the unit normal."""
        out: FloatArray = np.append(self.normal, self.offset)
        return out

    def distance(self, points: npt.ArrayLike) -> FloatArray:
        """
        Return the signed distances of points from the plane.

        Parameters
        ----------
        points : (k, 3) array-like of float
            Points in the cloud's frame.

        Returns
        -------
        (k,) float64 array
            Distances [cloud units], positive on the side ``normal`` points to.

        """
        P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        out: FloatArray = P @ self.normal + self.offset
        return out


def support_plane_from_coefficients(plane: npt.ArrayLike) -> SupportPlane:
    """
    Check ``[a, b, c, d]`` (a plane ``a x + b y + c z + d = 0``) and normalise it.

    Parameters
    ----------
    plane : (4,) array-like of float
        The coefficients, in the cloud's frame and units.

    Returns
    -------
    SupportPlane
        Unit normal ``(a, b, c) / |(a, b, c)|``, offset scaled alike, no inliers, noise nan.

    Raises
    ------
    OutlineError
        Not four finite numbers, or ``(a, b, c)`` is zero.

    Examples
    --------
    >>> support_plane_from_coefficients([0, 0, 2, -1]).coefficients.tolist()
    [0.0, 0.0, 1.0, -0.5]

    """
    try:
        q = np.asarray(plane, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise OutlineError(f'plane must be four numbers [a, b, c, d], got {plain(plane)}') \
            from None
    if q.shape != (4,) or not np.isfinite(q).all():
        raise OutlineError(f'plane must be four finite numbers [a, b, c, d], got '
                           f'{plain(q.tolist())}')
    norm = float(np.linalg.norm(q[:3]))
    if not norm > AXIS_TOL * max(1.0, abs(float(q[3]))):
        raise OutlineError(f'plane [a, b, c, d] has no normal: (a, b, c) is zero, got '
                           f'{plain(q.tolist())}')
    return SupportPlane(normal=q[:3] / norm, offset=float(q[3]) / norm,
                        inliers=np.zeros(0, dtype=bool), noise=math.nan)


def _plane_through(p: FloatArray) -> tuple[FloatArray, float] | None:
    n = np.cross(p[1] - p[0], p[2] - p[0])
    norm = float(np.linalg.norm(n))
    if norm == 0.0:
        return None
    n = n / norm
    return n, -float(n @ p[0])


def _refit(P: FloatArray) -> tuple[FloatArray, float]:
    """Total least squares plane of ``P`` (k >= 3): unit normal and offset."""
    c = P.mean(axis=0)
    _, _, vt = np.linalg.svd(P - c, full_matrices=False)
    n = vt[2]
    return n, -float(n @ c)


def _ransac(sample: FloatArray, threshold: float, iterations: int,
            rng: np.random.Generator) -> tuple[FloatArray, float]:
    """Return the plane through three sample points with the most inliers (adaptive stop)."""
    m = len(sample)
    best: tuple[FloatArray, float] | None = None
    best_count = 0
    needed = iterations
    k = 0
    while k < min(iterations, needed):
        k += 1
        plane = _plane_through(sample[rng.choice(m, 3, replace=False)])
        if plane is None:
            continue
        count = int(np.count_nonzero(np.abs(sample @ plane[0] + plane[1]) <= threshold))
        if count > best_count:
            best, best_count = plane, count
            # Adaptive rule: enough draws for one all-inlier triple with the confidence asked.
            miss = 1.0 - (count / m) ** 3
            needed = 0 if miss <= 0.0 else math.ceil(
                math.log(1.0 - RANSAC_CONFIDENCE) / math.log(miss))
    if best is None or best_count < 3:
        raise OutlineError('no support plane: the points lie on one line')
    return best


def fit_support_plane(points: FloatArray, *, threshold: float,
                      iterations: int = DEFAULT_ITERATIONS, max_points: int = 20_000,
                      seed: int = 0) -> SupportPlane:
    """
    Fit the dominant plane of ``points`` by RANSAC, then refit it to its inliers.

    Parameters
    ----------
    points : (n, 3) float64 array
        Finite points, cloud frame.
    threshold : float
        Inlier band half-width [cloud units] (> 0): a point is on the plane when its distance
        is at most this.
    iterations : int
        Most candidate planes (>= 1); fewer when the adaptive rule is satisfied earlier.
    max_points : int
        Candidates are drawn from and scored on a seeded subsample of at most this many points;
        the final inliers are classified among all points.
    seed : int
        Seed of the random generator (the fit is deterministic for a seed).

    Returns
    -------
    SupportPlane
        The plane with the most inliers, refitted; ``noise`` the robust deviation of their
        distances; the normal's sign is the caller's to choose.

    Raises
    ------
    OutlineError
        Fewer than three points, or all of them on one line.

    """
    threshold = check_real(threshold, 'plane threshold', minimum=0.0, exclusive=True,
                           error=OutlineError)
    iterations = check_count(iterations, 'iterations', minimum=1, error=OutlineError)
    n = len(points)
    if n < 3:
        raise OutlineError(f'a support plane needs at least 3 points, got {n}')
    rng = np.random.default_rng(seed)
    sample = points if n <= max_points else points[rng.choice(n, max_points, replace=False)]
    normal, offset = _ransac(sample, threshold, iterations, rng)
    inliers = np.abs(points @ normal + offset) <= threshold
    for _ in range(_REFITS):
        if np.count_nonzero(inliers) < 3:
            break
        normal, offset = _refit(points[inliers])
        inliers = np.abs(points @ normal + offset) <= threshold
    # The noise from a band three times as wide: the inlier band alone would cut the tails of a
    # noise comparable to it; the median absolute deviation ignores what else the band holds.
    dist = points @ normal + offset
    dist = dist[np.abs(dist) <= _NOISE_BAND * threshold]
    noise = MAD_TO_SIGMA * float(np.median(np.abs(dist - np.median(dist)))) if len(dist) else 0.0
    return SupportPlane(normal=normal, offset=offset, inliers=inliers, noise=noise)
