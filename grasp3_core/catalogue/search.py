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
The search of :meth:`Catalogue.locate <grasp3_core.catalogue.Catalogue.locate>`.

Index, rotations, coarse and fine refinement, one common noise, scores, the canonical pose.

Every stage has a fixed budget (:mod:`.budget`), so a locate costs O(N d) for the index and a
bounded number of fits whatever the catalogue's size.  docs/catalogue.md, "Method".
"""

from __future__ import annotations

from dataclasses import dataclass
import math
import time
from typing import Any, TYPE_CHECKING

import numpy as np

from .budget import (COARSE_ITERATIONS, COARSE_SAMPLES, FINALIST_RATIO, FINALISTS,
                     FINE_ITERATIONS, FINE_SAMPLES, HYPOTHESES, INLIER_K, MAX_NOISE_RELATIVE,
                     NOISE_QUANTILE, SCORE_SAMPLES, SHORTLIST)
from .fit import fit_score, FitScore, observed_noise, rotation_candidates, Shape
from .pose import Pose
from .refine import refine
from .shape import nearest, resample
from .._arrays import FloatArray
from ..tolerances import EXACT_COST

if TYPE_CHECKING:
    from .catalogue import Catalogue

__all__ = ['Fitted', 'canonical_pose', 'search']

#: Relative (times the model's radius).  Two refined poses of one model closer than this,
#: modulo its symmetry, are the same hypothesis (far below any pose two real minima differ
#: by, far above the noise of converged refinements).
_SAME_POSE = 0.02


@dataclass(frozen=True)
class Fitted:
    """One finalist: the model's index, its pose, its score."""

    model: int
    pose: Pose
    score: FitScore


def search(cat: Catalogue, obs: Shape, *, noise: float | None, min_noise: float,
           max_noise: float | None, stats: dict[str, Any]) -> list[Fitted]:
    """
    Return the finalists of ``obs`` in ``cat``, best (lowest cost) first.

    ``noise`` fixes the observation's noise (else: estimated from the best fine fit, at least
    ``min_noise``, at most ``max_noise``, default MAX_NOISE_RELATIVE of that model's diameter).
    """
    t0 = time.perf_counter()
    hyps = _hypotheses(cat, obs)
    t1 = time.perf_counter()
    coarse = _coarse(cat, obs, hyps[:HYPOTHESES], noise if noise is not None else min_noise)
    t2 = time.perf_counter()
    fine = _fine(cat, obs, coarse)
    t3 = time.perf_counter()
    if not fine:
        return []
    sigma = noise if noise is not None else _common_noise(cat, fine, min_noise, max_noise)
    out = [Fitted(i, pose, fit_score(obs, cat.shape(i), pose, d, sigma, INLIER_K))
           for i, pose, d in fine]
    out.sort(key=lambda f: f.score.cost)
    stats.update(hypotheses=len(hyps), coarse=len(coarse), finalists=len(out),
                 index_s=t1 - t0, coarse_s=t2 - t1, fine_s=t3 - t2,
                 score_s=time.perf_counter() - t3)
    return out


def _hypotheses(cat: Catalogue, obs: Shape) -> list[tuple[float, int, Pose]]:
    """Return the shortlist's candidate rotations, best signature distance first."""
    shortlist = [int(i) for i in cat.index.nearest(obs.descriptor, SHORTLIST)]
    shapes = [cat.shape(i) for i in shortlist]
    orders = [cat.models[i].rotations for i in shortlist]
    hyps: list[tuple[float, int, Pose]] = []
    for flipped in (False, True) if cat.allow_flip else (False,):
        for i, peaks in zip(shortlist, rotation_candidates(obs, shapes, orders,
                                                           flipped=flipped)):
            hyps.extend((dist, i, pose) for dist, pose in peaks)
    hyps.sort(key=lambda h: h[0])
    return hyps


def _coarse(cat: Catalogue, obs: Shape, hyps: list[tuple[float, int, Pose]],
            min_noise: float) -> list[tuple[float, int, Pose]]:
    """
    Refine the hypotheses coarsely; return them ranked by cost.

    Simplified outlines and COARSE_SAMPLES points; the cost is the score's at a provisional
    tolerance, INLIER_K times the noise of the best-fitting hypothesis (so that a small
    feature counts, as in the final score).
    """
    if not hyps:
        return []
    points, _ = resample(obs.vertices, COARSE_SAMPLES)
    shapes = [cat.shape(i) for _, i, _ in hyps]
    refined = refine(points, shapes, [p for _, _, p in hyps], iterations=COARSE_ITERATIONS,
                     coarse=True)
    step = max(1, SCORE_SAMPLES // COARSE_SAMPLES)
    moved = [pose.apply(shape.samples[::step]) for shape, (pose, _) in zip(shapes, refined)]
    d_mod, _, _ = nearest(np.concatenate(moved), obs.coarse)
    d_mod = d_mod.reshape(len(hyps), -1)
    d_obs = np.stack([d for _, d in refined])
    best = int(np.argmin(np.quantile(d_obs, NOISE_QUANTILE, axis=1)))
    tol = INLIER_K * observed_noise(d_obs[best], shapes[best].radius, min_noise, math.inf)
    cost = 0.5 * (np.mean(np.minimum(d_obs, tol) ** 2, axis=1)
                  + np.mean(np.minimum(d_mod, tol) ** 2, axis=1)) / tol ** 2
    out = [(float(c), i, pose) for c, (_, i, _), (pose, _) in zip(cost, hyps, refined)]
    out.sort(key=lambda c: c[0])
    return out


def _fine(cat: Catalogue, obs: Shape,
          coarse: list[tuple[float, int, Pose]]) -> list[tuple[int, Pose, FloatArray]]:
    """
    Refine the best FINALISTS distinct coarse hypotheses finely.

    Those with a coarse cost within FINALIST_RATIO of the best, and the best one of another
    model (the runner-up of the margin and the candidates); FINE_SAMPLES points, full
    outlines.
    """
    picked: list[tuple[int, Pose]] = []
    for cost, i, pose in coarse:
        if len(picked) == FINALISTS or cost > FINALIST_RATIO * coarse[0][0] + EXACT_COST:
            break
        if not any(j == i and _same(cat, i, pose, p) for j, p in picked):
            picked.append((i, pose))
    if not picked:
        return []
    if all(i == picked[0][0] for i, _ in picked):
        other = next(((i, p) for _, i, p in coarse if i != picked[0][0]), None)
        if other is not None:
            picked = picked[:FINALISTS - 1] + [other]
    points, _ = resample(obs.vertices, FINE_SAMPLES)
    refined = refine(points, [cat.shape(i) for i, _ in picked], [p for _, p in picked],
                     iterations=FINE_ITERATIONS)
    out: list[tuple[int, Pose, FloatArray]] = []
    for (i, _), (pose, d) in zip(picked, refined):
        if not any(j == i and _same(cat, i, pose, p) for j, p, _ in out):
            out.append((i, pose, d))
    return out


def _common_noise(cat: Catalogue, fine: list[tuple[int, Pose, FloatArray]], min_noise: float,
                  max_noise: float | None) -> float:
    """Return the noise of the best-fitting fine fit (floored, capped): one for all."""
    i, _, d = min(fine, key=lambda f: float(np.quantile(f[2], NOISE_QUANTILE)))
    radius = cat.shape(i).radius
    cap = max_noise if max_noise is not None else MAX_NOISE_RELATIVE * 2 * radius
    return observed_noise(d, radius, min_noise, cap)


def _same(cat: Catalogue, i: int, a: Pose, b: Pose) -> bool:
    """Tell whether poses ``a`` and ``b`` of model ``i`` coincide modulo its symmetry."""
    shape = cat.shape(i)
    return min(_pose_gap(a, b @ g, shape) for g in cat.models[i].symmetry) \
        <= _SAME_POSE * shape.radius


def _pose_gap(a: Pose, b: Pose, shape: Shape) -> float:
    """How far apart ``a`` and ``b`` place the model's outline (bound at its radius)."""
    if a.flipped != b.flipped:
        return math.inf
    ca, cb = a.apply(shape.center), b.apply(shape.center)
    turn = abs(2 * math.sin(0.5 * math.remainder(a.theta - b.theta, 2 * math.pi)))
    return float(math.hypot(*(ca - cb)) + shape.radius * turn)


def same_pose(cat: Catalogue, i: int, a: Pose, b: Pose) -> bool:
    """Tell whether two poses of model ``i`` are equivalent under its symmetry."""
    return _same(cat, i, a, b)


def canonical_pose(pose: Pose, symmetry: tuple[Pose, ...]) -> tuple[Pose, tuple[Pose, ...]]:
    """
    Return the canonical pose of ``pose`` under ``symmetry`` and the other equivalent ones.

    The poses ``pose o g`` for every ``g`` of the group; canonical: unflipped if any, then the
    smallest ``|theta|`` (rounded to 1e-12 rad), then the larger ``theta``.
    """
    poses = [pose @ g for g in symmetry]
    best = min(range(len(poses)), key=lambda k: (poses[k].flipped,
                                                 round(abs(poses[k].theta), 12),
                                                 -poses[k].theta))
    return poses[best], tuple(p for k, p in enumerate(poses) if k != best)
