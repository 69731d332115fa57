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
What a fit needs of an outline, candidate rotations of a model in an observation, the score.

Rotations come from the circular correlation of the angular signatures (one FFT for all the
shortlisted models); the score from both outlines' distances to each other.
docs/catalogue.md, "Method" and "Score".
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Sequence

import numpy as np
import numpy.typing as npt
import shapely

from .budget import (COARSE_SEGMENTS, DESCRIPTOR_HARMONICS, HALF_NORMAL_QUANTILE,
                     NOISE_QUANTILE, PEAKS_PER_MODEL, SCORE_SAMPLES, SIGNATURE_BINS)
from .pose import Pose
from .shape import nearest, resample, Segments, segments_of, signature, signatures
from .._arrays import FloatArray
from .._values import FrozenArrays
from ..tolerances import COARSE_SIMPLIFY_START, FIT_NOISE_FLOOR, TINY

__all__ = ['FitScore', 'Shape', 'descriptors', 'fit_score', 'observed_noise',
           'rotation_candidates', 'shape_of']


@dataclass(frozen=True, eq=False)
class Shape(FrozenArrays):
    """
    What the fit needs of one outline (model or observation), in its own frame.

    Attributes
    ----------
    vertices : (n, 2) the ring.
    segments : its edges, for nearest-point queries; ``coarse`` : the edges of the ring
        simplified to at most COARSE_SEGMENTS (for the coarse stage only).
    center : (2,) area centroid.  ``radius`` : largest vertex distance from it.
    area : absolute area.  ``perimeter`` : boundary length.
    spectra : (4, B // 2 + 1) complex: the rFFT of the area and moment signatures, then of
        the same signatures mirrored (the outline reflected across its frame's x axis).
    norms : (2,) the L2 norms of the two signature channels.
    descriptor : (2 H + 2,) the index descriptor (rotation and mirror invariant).
    samples : (SCORE_SAMPLES, 2) points evenly spaced by arc length.

    """

    vertices: FloatArray
    segments: Segments
    coarse: Segments
    center: FloatArray
    radius: float
    area: float
    perimeter: float
    spectra: npt.NDArray[np.complex128]
    norms: FloatArray
    descriptor: FloatArray
    samples: FloatArray

    _array_fields = ('vertices', 'center', 'spectra', 'norms', 'descriptor', 'samples')


def shape_of(V: npt.ArrayLike, bins: int = SIGNATURE_BINS) -> Shape:
    """
    Return the :class:`Shape` of the ring ``V`` (n, 2), a simple polygon, with ``bins`` wedges.

    The descriptor is ``[log sqrt(area), log(J / area^2), |a_h| / area, |m_h| / J]`` for
    harmonics ``h = 1..H`` of the area signature ``a`` and the moment signature ``m`` (J the
    polar moment about the centroid): invariant under rotation (a shift of the wedges) and
    reflection (their reversal), and under the start and direction of the ring.

    >>> s = shape_of([[0, 0], [2, 0], [2, 1], [0, 1]])
    >>> s.area, s.perimeter, s.center.tolist(), s.descriptor.shape
    (2.0, 6.0, [1.0, 0.5], (18,))
    """
    P = np.asarray(V, dtype=float)
    sig = signature(P, bins)
    chans = np.stack([sig.area, sig.moment])
    spectra = np.concatenate([np.fft.rfft(chans, axis=1), np.fft.rfft(chans[:, ::-1], axis=1)])
    area = sig.total_area
    segs = segments_of(P)
    radius = float(np.hypot(*(P - sig.center).T).max())
    samples, _ = resample(P, SCORE_SAMPLES)
    return Shape(vertices=P, segments=segs, coarse=segments_of(_simplified(P, radius)),
                 center=sig.center, radius=radius, area=area,
                 perimeter=float(segs.lengths.sum()), spectra=spectra,
                 norms=np.linalg.norm(chans, axis=1),
                 descriptor=_descriptors(spectra[None, :2])[0], samples=samples)


def descriptors(rings: Sequence[FloatArray], bins: int = SIGNATURE_BINS,
                chunk: int = 256) -> FloatArray:
    """
    Return the index descriptor of each of N rings, an (N, 2 H + 2) array (as in a Shape).

    One vectorised signature pass per ``chunk`` rings (memory O(chunk x bins)).
    """
    out = [np.zeros((0, 2 * DESCRIPTOR_HARMONICS + 2))]
    for a in range(0, len(rings), chunk):
        _, area, moment = signatures(rings[a:a + chunk], bins)
        out.append(_descriptors(np.fft.rfft(np.stack([area, moment], 1), axis=2)))
    return np.concatenate(out)


def _descriptors(spectra: npt.NDArray[np.complex128]) -> FloatArray:
    """Return ``[log sqrt(area), log(J / area^2), |a_h| / area, |m_h| / J]`` of spectra."""
    H = DESCRIPTOR_HARMONICS
    area, J = spectra[:, 0, 0].real, spectra[:, 1, 0].real
    out: FloatArray = np.column_stack([0.5 * np.log(area), np.log(J / area ** 2),
                                       np.abs(spectra[:, 0, 1:H + 1]) / area[:, None],
                                       np.abs(spectra[:, 1, 1:H + 1]) / J[:, None]])
    return out


def _simplified(P: FloatArray, radius: float) -> FloatArray:
    """Return the ring simplified (Douglas-Peucker) to at most COARSE_SEGMENTS vertices."""
    if len(P) <= COARSE_SEGMENTS:
        return P
    tol = COARSE_SIMPLIFY_START * radius
    ring = shapely.LinearRing(P)
    while True:
        Q: FloatArray = np.asarray(shapely.simplify(ring, tol, preserve_topology=False).coords,
                                   dtype=float)[:-1]
        if 3 <= len(Q) <= COARSE_SEGMENTS:
            return Q
        if len(Q) < 3:
            out: FloatArray = P[np.linspace(0, len(P), COARSE_SEGMENTS,
                                            endpoint=False).astype(int)]
            return out
        tol *= 2


def rotation_candidates(obs: Shape, models: Sequence[Shape], orders: Sequence[int], *,
                        flipped: bool) -> list[list[tuple[float, Pose]]]:
    """
    Return, per model, up to PEAKS_PER_MODEL ``(signature distance, pose)`` in ``obs``.

    The distance of the two signatures with the model turned by ``theta`` is
    ``sum_c |o_c - shift(m_c)|^2 / |o_c|^2`` over both channels, for every wedge shift of
    every model at once (one inverse FFT); its deepest local minima, refined by a parabola,
    are the candidate rotations; ``orders`` (each model's rotational symmetry) keeps one per
    class.  The pose puts the model's centroid on the observation's; ``flipped`` matches the
    mirrored observation (the pose is then a reflection).
    """
    if not models:
        return []
    bins = 2 * (obs.spectra.shape[1] - 1)
    o = obs.spectra[2:] if flipped else obs.spectra[:2]
    M = np.stack([m.spectra[:2] for m in models])
    corr = np.fft.irfft(o[None] * np.conj(M), n=bins, axis=2)
    on = np.maximum(obs.norms, TINY)
    mn = np.stack([m.norms for m in models])
    dist = ((on[None, :, None] ** 2 + mn[:, :, None] ** 2 - 2 * corr)
            / on[None, :, None] ** 2).sum(axis=1)
    return [_peaks(obs, m, d, order, flipped, bins) for m, d, order in zip(models, dist, orders)]


def _peaks(obs: Shape, model: Shape, dist: FloatArray, order: int, flipped: bool,
           bins: int) -> list[tuple[float, Pose]]:
    """Return the deepest minima of a model's signature distance, one per symmetry class."""
    left, right = np.roll(dist, 1), np.roll(dist, -1)
    minima = np.flatnonzero((dist <= left) & (dist < right))
    if not len(minima):
        minima = np.array([int(np.argmin(dist))])
    minima = minima[np.argsort(dist[minima], kind='stable')]
    out: list[tuple[float, Pose]] = []
    seen: list[float] = []
    period = 2 * math.pi / order
    w = 2 * math.pi / bins
    for s in minima:
        curv = left[s] - 2 * dist[s] + right[s]
        frac = 0.5 * (left[s] - right[s]) / curv if curv > TINY else 0.0
        theta = (s + frac) * w
        key = theta % period
        if any(abs(math.remainder(key - k, period)) < 2 * w for k in seen):
            continue
        seen.append(key)
        out.append((float(dist[s]), _centred_pose(obs, model, theta, flipped)))
        if len(out) == PEAKS_PER_MODEL:
            break
    return out


def _centred_pose(obs: Shape, model: Shape, theta: float, flipped: bool) -> Pose:
    """Return the pose turning the model by ``theta`` (flipped: mirrored) onto ``obs``."""
    rot = Pose(0.0, 0.0, -theta if flipped else theta, flipped)
    c = rot.apply(model.center)
    return Pose(obs.center[0] - c[0], obs.center[1] - c[1], rot.theta, flipped)


@dataclass(frozen=True)
class FitScore:
    """
    How well a model fits the observation in a pose.  Lengths in the observation's units.

    Attributes
    ----------
    cost : the ranking value in [0, 1]: the mean over both outlines (each by arc length) of
        ``min(d, tolerance)^2 / tolerance^2``, ``d`` a point's distance to the other outline;
        0 is a perfect fit, 1 nothing within the tolerance.
    rms : root mean square distance of the observed outline's inliers to the model.
    inliers : fraction of the observed outline (by length) within the tolerance of the model.
    coverage : fraction of the model's outline within the tolerance of the observation.
    max_gap : the longest run of the model's outline farther than the tolerance.
    noise : the noise used (given, or estimated from the best fit, floored and capped).
    tolerance : INLIER_K times the noise.
    median : median distance of the observed outline to the model (the scale of the fit).

    """

    cost: float
    rms: float
    inliers: float
    coverage: float
    max_gap: float
    noise: float
    tolerance: float
    median: float

    def to_dict(self) -> dict[str, float]:
        """Return the fields as JSON numbers."""
        return {'cost': self.cost, 'rms': self.rms, 'inliers': self.inliers,
                'coverage': self.coverage, 'max_gap': self.max_gap, 'noise': self.noise,
                'tolerance': self.tolerance, 'median': self.median}


def fit_score(obs: Shape, model: Shape, pose: Pose, d_obs: FloatArray, noise: float,
              k: float) -> FitScore:
    """
    Return the :class:`FitScore` of ``model`` placed by ``pose`` on ``obs`` at ``noise``.

    ``d_obs`` are the distances of observed points evenly spaced by arc length to the model
    (those of the fine refinement); the model's own samples are measured here.
    """
    tol = k * noise
    d_mod, _, _ = nearest(pose.apply(model.samples), obs.segments)
    inside = d_obs <= tol
    cost = 0.5 * (float(np.mean(np.minimum(d_obs, tol) ** 2))
                  + float(np.mean(np.minimum(d_mod, tol) ** 2))) / tol ** 2
    rms = float(np.sqrt(np.mean(d_obs[inside] ** 2))) if inside.any() else 0.0
    return FitScore(cost=cost, rms=rms, inliers=float(inside.mean()),
                    coverage=float(np.mean(d_mod <= tol)),
                    max_gap=_longest_run(d_mod > tol) * model.perimeter / len(d_mod),
                    noise=noise, tolerance=tol, median=float(np.median(d_obs)))


def _longest_run(mask: npt.NDArray[np.bool_]) -> int:
    """Length of the longest circular run of True in ``mask``."""
    if mask.all():
        return len(mask)
    if not mask.any():
        return 0
    start = int(np.argmin(mask))          # a False: unroll the circle there
    m = np.roll(mask, -start).astype(np.int8)
    edges = np.diff(np.concatenate(([0], m, [0])))
    return int((np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1)).max())


def observed_noise(dist: FloatArray, radius: float, floor: float, cap: float) -> float:
    """
    Return the noise estimate of a fit: its distances' NOISE_QUANTILE over the half-normal's.

    For Gaussian noise of deviation s along the normal the distances are half-normal and
    this is s; it ignores the worst quarter (outliers, a missing patch), and unlike the
    median it is not fooled by an outline that is exact but for a cut corner (a simplified
    cloud outline).  At least ``floor`` (and FIT_NOISE_FLOOR of the radius), at most ``cap``.
    """
    s = float(np.quantile(dist, NOISE_QUANTILE)) / HALF_NORMAL_QUANTILE
    return float(min(max(s, floor, FIT_NOISE_FLOOR * radius), cap))
