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
Machined parts, part families and observations of them, for the catalogue tests and bench.

A factory's catalogue: plates with notches, tabs, chamfers and slots (0.04-0.12 m, metres),
near-duplicates that differ by one small notch, mirror pairs, and parts of every symmetry class
(C_k, D_k).  Observations: the part's boundary in a random pose, sampled every ``spacing``,
moved by Gaussian noise along the boundary's normal, with outlier spikes and a missing patch
(a run of the boundary replaced by its chord); or a cloud through ``extract_outline``.
Computed with numpy and shapely only (never grasp3_core), so tests can check the core with them.
"""

from __future__ import annotations

import math

import numpy as np
import shapely

__all__ = ['SYMMETRIC', 'add_notch', 'catalogue_parts', 'family', 'mirror', 'move',
           'noisy_outline', 'plate']


def _ring(poly) -> np.ndarray:
    """Return a shapely polygon's exterior: counter-clockwise, no closing vertex, no holes."""
    poly = shapely.geometry.polygon.orient(shapely.Polygon(poly.exterior), 1.0)
    poly = poly.simplify(1e-9)
    return np.asarray(poly.exterior.coords, dtype=float)[:-1]


def _largest(geom):
    if geom.geom_type == 'Polygon':
        return geom
    return max(geom.geoms, key=lambda g: g.area)


def plate(rng: np.random.Generator, size: float = 0.1, features: int | None = None) -> np.ndarray:
    """Return a random machined plate about ``size`` across: a box with 2-5 cuts and tabs."""
    w, h = rng.uniform(0.55, 1.0) * size, rng.uniform(0.35, 0.8) * size
    poly = shapely.box(0.0, 0.0, w, h)
    for _ in range(rng.integers(2, 6) if features is None else features):
        kind = rng.choice(['notch', 'chamfer', 'tab', 'vee'])
        x0, y0, x1, y1 = poly.bounds
        if kind == 'chamfer':
            c = rng.uniform(0.05, 0.15) * size
            cx, cy = rng.choice([x0, x1]), rng.choice([y0, y1])
            cut = shapely.Polygon([(cx - c, cy), (cx, cy - c), (cx + c, cy), (cx, cy + c)])
            poly = poly.difference(cut)
        else:
            side = rng.integers(4)
            t = rng.uniform(0.2, 0.8)
            width = rng.uniform(0.08, 0.25) * size
            depth = rng.uniform(0.06, 0.2) * size * (1 if kind != 'tab' else 0.6)
            px, py = [(x0 + t * (x1 - x0), y0), (x1, y0 + t * (y1 - y0)),
                      (x0 + t * (x1 - x0), y1), (x0, y0 + t * (y1 - y0))][side]
            nx, ny = [(0, 1), (-1, 0), (0, -1), (1, 0)][side]      # inward
            tx, ty = -ny, nx
            a = (px - tx * width / 2, py - ty * width / 2)
            b = (px + tx * width / 2, py + ty * width / 2)
            if kind == 'vee':
                shape = shapely.Polygon([a, b, (px + nx * depth, py + ny * depth)])
                poly = poly.difference(shape)
            else:
                s = depth if kind == 'notch' else -depth
                shape = shapely.Polygon([a, b, (b[0] + nx * s, b[1] + ny * s),
                                         (a[0] + nx * s, a[1] + ny * s)])
                shape = shape.buffer(0) if kind == 'notch' else shape
                poly = poly.difference(shape) if kind == 'notch' else poly.union(shape)
        poly = _largest(poly.buffer(0))
    return _ring(poly)


def add_notch(V: np.ndarray, rng: np.random.Generator, width: float = 0.004,
              depth: float = 0.004) -> np.ndarray:
    """``V`` with one more small rectangular notch in the middle part of one of its long edges."""
    D = np.roll(V, -1, axis=0) - V
    length = np.hypot(*D.T)
    long = np.flatnonzero(length > 4 * width)
    e = int(rng.choice(long)) if len(long) else int(np.argmax(length))
    t = rng.uniform(0.3, 0.7)
    p = V[e] + t * D[e]
    u = D[e] / length[e]
    n = np.array([-u[1], u[0]])                               # inward for ccw
    cut = shapely.Polygon([p - u * width / 2 - n * depth, p + u * width / 2 - n * depth,
                           p + u * width / 2 + n * depth, p - u * width / 2 + n * depth])
    return _ring(_largest(shapely.Polygon(V).difference(cut).buffer(0)))


def mirror(V: np.ndarray) -> np.ndarray:
    """Return the mirror image across the y axis, counter-clockwise."""
    W = np.asarray(V, dtype=float) * [-1.0, 1.0]
    return W[::-1].copy()


def move(V: np.ndarray, x: float, y: float, theta: float, flipped: bool = False) -> np.ndarray:
    """``R(theta) F^flipped p + (x, y)`` for every vertex (``F = diag(1, -1)``)."""
    P = np.asarray(V, dtype=float) * ([1.0, -1.0] if flipped else [1.0, 1.0])
    c, s = math.cos(theta), math.sin(theta)
    return P @ np.array([[c, -s], [s, c]]).T + [x, y]


def _regular(k: int, r: float, phase: float = 0.0) -> np.ndarray:
    t = phase + 2 * math.pi * np.arange(k) / k
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


def _pinwheel(k: int, r: float) -> np.ndarray:
    """Return a chiral part with k-fold rotational symmetry and no mirror axis (C_k)."""
    pts = []
    for m in range(k):
        a = 2 * math.pi * m / k
        for rr, da in ((r, 0.0), (0.45 * r, 0.35), (0.7 * r, 0.6 * 2 * math.pi / k)):
            pts.append([rr * math.cos(a + da), rr * math.sin(a + da)])
    return _ring(shapely.Polygon(pts).buffer(0))


def _gear(k: int, r: float) -> np.ndarray:
    """Return a gear of k teeth (D_k)."""
    pts = []
    for m in range(k):
        a = 2 * math.pi * m / k
        w = math.pi / k
        for rr, da in ((0.8 * r, -0.5 * w), (r, -0.3 * w), (r, 0.3 * w), (0.8 * r, 0.5 * w)):
            pts.append([rr * math.cos(a + da), rr * math.sin(a + da)])
    return np.array(pts)


#: Parts of every symmetry class: name -> (outline, rotations, reflections), 0.03-0.06 m.
SYMMETRIC = {
    'C1': (np.array([[0.0, 0.0], [0.09, 0.0], [0.07, 0.03], [0.02, 0.05]]), 1, 0),
    'D1': (np.array([[0.0, 0.0], [0.08, 0.0], [0.06, 0.03], [0.04, 0.07], [0.02, 0.03]]), 1, 1),
    'C2': (np.array([[0.0, 0.0], [0.08, 0.0], [0.1, 0.04], [0.02, 0.04]]), 2, 0),
    'D2': (np.array([[0.0, 0.0], [0.09, 0.0], [0.09, 0.04], [0.0, 0.04]]), 2, 2),
    'C3': (_pinwheel(3, 0.05), 3, 0),
    'D3': (_regular(3, 0.05, 0.2), 3, 3),
    'C4': (_pinwheel(4, 0.05), 4, 0),
    'D4': (_regular(4, 0.04, 0.3), 4, 4),
    'C5': (_pinwheel(5, 0.05), 5, 0),
    'D6': (_regular(6, 0.04), 6, 6),
    'D8': (_gear(8, 0.05), 8, 8),
    'D64': (_regular(64, 0.03), 64, 64),
}


def catalogue_parts(rng: np.random.Generator, count: int = 20, *, duplicates: int = 3,
                    mirrors: int = 3, symmetric: int = 4,
                    feature: float = 0.004) -> dict[str, np.ndarray]:
    """
    Return a catalogue of ``count`` parts.

    ``duplicates`` near-duplicate pairs (one small notch ``feature`` wide and deep more),
    ``mirrors`` mirror pairs, ``symmetric`` parts of :data:`SYMMETRIC` (scaled up to about
    0.1 m), the rest random plates.
    """
    out: dict[str, np.ndarray] = {}
    for k in range(duplicates):
        V = plate(rng)
        out[f'dup{k}a'] = V
        out[f'dup{k}b'] = add_notch(V, rng, feature, feature)
    for k in range(mirrors):
        V = plate(rng)
        out[f'mir{k}a'] = V
        out[f'mir{k}b'] = mirror(V)
    for name in list(SYMMETRIC)[1:1 + symmetric]:
        out[f'sym{name}'] = SYMMETRIC[name][0] * 1.5
    k = 0
    while len(out) < count:
        out[f'plate{k}'] = plate(rng)
        k += 1
    return out


def family(rng: np.random.Generator, count: int, size: float = 0.1,
           feature: tuple[float, float] = (0.003, 0.008)) -> list[np.ndarray]:
    """
    Return ``count`` variants of one random plate.

    Each has one or two extra notches of a size in ``feature``: the hard case for an index,
    a family of parts that look alike.
    """
    base = plate(rng, size)
    out = []
    for _ in range(count):
        V = base
        for _ in range(rng.integers(1, 3)):
            w, d = rng.uniform(*feature, 2)
            V = add_notch(V, rng, w, d)
        out.append(V)
    return out


def noisy_outline(V: np.ndarray, rng: np.random.Generator, *, noise: float = 0.0,
                  spacing: float = 0.001, outliers: int = 0, outlier_size: float = 0.006,
                  patch: float = 0.0, hidden: list | None = None) -> np.ndarray:
    """
    Return an observed outline of the polygon ``V`` (in ``V``'s frame; :func:`move` it after).

    The boundary sampled every ``spacing`` (corners kept), each sample moved along the
    boundary's normal by Gaussian noise ``noise``; ``outliers`` samples moved by
    ``outlier_size`` (spikes, either side, each where it keeps the outline simple); a run
    of ``patch`` (length) of the boundary replaced by its chord (a missing patch).
    Repaired to a simple polygon (its largest piece) when the noise folds it.
    Counter-clockwise.  ``hidden``, a list, receives the
    samples of the true boundary the patch removed.
    """
    V = np.asarray(V, dtype=float)
    pts, normals = [], []
    for i in range(len(V)):
        a, b = V[i], V[(i + 1) % len(V)]
        d = b - a
        L = float(np.hypot(*d))
        m = max(1, int(math.ceil(L / spacing)))
        t = np.arange(m) / m
        pts.append(a + t[:, None] * d)
        n = np.array([-d[1], d[0]]) / L
        normals.append(np.repeat(n[None], m, axis=0))
    P, N = np.concatenate(pts), np.concatenate(normals)
    if patch > 0:
        seg = np.hypot(*(np.roll(P, -1, axis=0) - P).T)
        start = int(rng.integers(len(P)))
        run = int(np.searchsorted(np.cumsum(np.roll(seg, -start)), patch))
        keep = np.ones(len(P), dtype=bool)
        keep[(start + 1 + np.arange(max(0, run - 1))) % len(P)] = False
        if hidden is not None:
            hidden.extend(P[~keep])
        P, N = P[keep], N[keep]
    P = P + N * rng.normal(0.0, noise, len(P))[:, None] if noise else P.copy()
    placed = 0
    for i in rng.permutation(len(P)):          # spikes that keep the outline simple
        if placed == outliers:
            break
        Q = P.copy()
        Q[i] += N[i] * outlier_size * rng.choice([-1.0, 1.0])
        if shapely.Polygon(Q).is_valid:
            P, placed = Q, placed + 1
    poly = shapely.Polygon(P)
    if not poly.is_valid:                      # the noise folded it: repair
        poly = _largest(shapely.make_valid(poly))
        poly = _largest(poly.buffer(0))
    return _ring(poly)
