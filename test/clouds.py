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
Realistic clouds, masks and parts generated from known polygons, for the input tests and bench.

A depth camera above a table sees an extruded part as its top face (and little of its sides)
plus the table around it; the clouds here are that: points sampled uniformly on the top face of
the prism over a known polygon at a known height, optionally with the table around it, Gaussian
noise (isotropic, standard deviation ``noise``), outliers (uniform in the cloud's bounding box),
missing patches (discs of the top face with no returns), NaN rows, and a rigid pose.
"""

from __future__ import annotations

import math

import numpy as np
import shapely

__all__ = ['CONCAVE', 'L_SHAPE', 'PARTS', 'hausdorff', 'pose', 'top_face_cloud',
           'sample_polygon']

#: An L-shaped (non-convex) part, 0.1 m across: its silhouette is itself.
L_SHAPE = np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.04], [0.04, 0.04], [0.04, 0.1],
                    [0.0, 0.1]])

#: Parts with a robust force-closure grasp, about 0.1 m across [m].
PARTS = {
    'triangle': np.array([[0.0, 0.0], [0.1, 0.0], [0.04, 0.08]]),
    'pentagon': 0.05 * np.array([[math.cos(2 * math.pi * k / 5 + 0.3),
                                  math.sin(2 * math.pi * k / 5 + 0.3)] for k in range(5)]),
    'l_shape': L_SHAPE,
    'hexagon_notch': np.array([[0.0, 0.0], [0.08, -0.01], [0.11, 0.05], [0.07, 0.1],
                               [0.04, 0.06], [0.0, 0.09], [-0.03, 0.04]]),
}


def _c_shape(outer: float = 0.05, inner: float = 0.03, opening: float = math.pi / 3,
             k: int = 24) -> np.ndarray:
    """Return an annulus sector (a C) opening to +x: ``k`` chords on each arc [m]."""
    t = np.linspace(opening / 2, 2 * math.pi - opening / 2, k + 1)
    arc = np.column_stack([np.cos(t), np.sin(t)])
    return np.concatenate([outer * arc, inner * arc[::-1]])


#: Concave parts about 0.1 m across [m]: a narrow notch, a U, a V notch and a C.
CONCAVE = {
    'notch': np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.06], [0.056, 0.06], [0.056, 0.035],
                       [0.044, 0.035], [0.044, 0.06], [0.0, 0.06]]),
    'u_shape': np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.08], [0.07, 0.08], [0.07, 0.03],
                         [0.03, 0.03], [0.03, 0.08], [0.0, 0.08]]),
    'v_notch': np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.075, 0.1], [0.05, 0.05],
                         [0.025, 0.1], [0.0, 0.1]]),
    'c_shape': _c_shape(),
}


def sample_polygon(rng: np.random.Generator, V: np.ndarray, n: int) -> np.ndarray:
    """Return ``n`` points uniform in the polygon ``V`` (rejection from its bounding box)."""
    poly = shapely.Polygon(V)
    lo, hi = V.min(axis=0), V.max(axis=0)
    out: list[np.ndarray] = []
    have = 0
    while have < n:
        P = rng.uniform(lo, hi, (2 * (n - have) + 16, 2))
        P = P[shapely.contains_xy(poly, P[:, 0], P[:, 1])]
        out.append(P)
        have += len(P)
    return np.concatenate(out)[:n]


def pose(angle: float = 0.0, tilt: float = 0.0,
         shift=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """Return a rotation (about z by ``angle``, then about x by ``tilt``) and a translation."""
    ca, sa, ct, st = math.cos(angle), math.sin(angle), math.cos(tilt), math.sin(tilt)
    Rz = np.array([[ca, -sa, 0.0], [sa, ca, 0.0], [0.0, 0.0, 1.0]])
    Rx = np.array([[1.0, 0.0, 0.0], [0.0, ct, -st], [0.0, st, ct]])
    return Rx @ Rz, np.asarray(shift, dtype=float)


def top_face_cloud(V, *, n: int = 10_000, height: float = 0.03, noise: float = 0.0,
                   table: bool = False, table_margin: float = 0.05, outliers: int = 0,
                   holes: int = 0, hole_radius: float = 0.01, nans: int = 0,
                   rotation: np.ndarray | None = None, shift=(0.0, 0.0, 0.0),
                   seed: int = 0) -> np.ndarray:
    """
    Return an (m, 3) cloud of the top face of the prism over ``V`` (and the table if asked).

    The table is z = 0 of the part's frame, the top face z = ``height``; ``n`` points on the
    top face, as many again on the visible table (the rectangle ``table_margin`` around the
    part, less the part's footprint). Then the missing patches (``holes`` discs of radius
    ``hole_radius`` centred on the top face), the noise, the outliers, the pose
    (``rotation @ p + shift``) and ``nans`` NaN rows, in that order, shuffled. The patches lie
    at least ``hole_radius`` inside the boundary (the part must be wide enough for that).
    """
    rng = np.random.default_rng(seed)
    V = np.asarray(V, dtype=float)
    top = sample_polygon(rng, V, n)
    parts = [np.column_stack([top, np.full(len(top), height)])]
    if table:
        lo, hi = V.min(axis=0) - table_margin, V.max(axis=0) + table_margin
        box = np.array([lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]])
        ring = shapely.Polygon(box).difference(shapely.Polygon(V))
        T = sample_polygon(rng, np.asarray(box), 3 * n)
        T = T[~shapely.contains_xy(shapely.Polygon(V), T[:, 0], T[:, 1])][:n]
        assert ring.area > 0
        parts.append(np.column_stack([T, np.zeros(len(T))]))
    P = np.concatenate(parts)
    inner = shapely.Polygon(V).buffer(-2 * hole_radius)
    inner = max(shapely.get_parts(inner), key=lambda g: g.area) if not inner.is_empty else None
    for _ in range(holes if inner is not None else 0):
        # Missing patches inside the top face: one at the boundary would change the silhouette
        # itself, which no extraction can restore.
        c = sample_polygon(rng, np.asarray(inner.exterior.coords)[:-1], 1)[0]
        far = np.hypot(P[:, 0] - c[0], P[:, 1] - c[1]) > hole_radius
        P = P[far | (P[:, 2] < height / 2)]
    if noise:
        P = P + rng.normal(0.0, noise, P.shape)
    if outliers:
        lo, hi = P.min(axis=0), P.max(axis=0)
        P = np.concatenate([P, rng.uniform(lo, hi, (outliers, 3))])
    R = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
    P = P @ R.T + np.asarray(shift, dtype=float)
    if nans:
        P = np.concatenate([P, np.full((nans, 3), np.nan)])
    return P[rng.permutation(len(P))]


def hausdorff(A, B) -> float:
    """Hausdorff distance between the boundaries of polygons ``A`` and ``B`` (densified)."""
    a, b = shapely.Polygon(A), shapely.Polygon(B)
    return float(shapely.hausdorff_distance(a.exterior, b.exterior, densify=0.01))
