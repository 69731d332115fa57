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
Polygon generators, hypothesis strategies and an independent grasp checker.

Shared by the core, CLI and sweep tests.  Everything here is computed without
grasp3_core (its own normals, slabs or metrics), so that a test comparing
against these functions checks the core instead of repeating it:

* generators: :func:`regular`, :func:`rectangle`, :func:`random_star`,
  :func:`random_convex`, :func:`random_simple` (non-convex, 2-opt untangled),
  :func:`with_collinear`, :func:`many_parallel` (comb, staircase, sawtooth);
* hypothesis strategies: :func:`st_polygons` and friends;
* independent geometry: :func:`inner_normals_shapely`,
  :func:`slab_chebyshev_lp` (vertex enumeration of the 3-variable LP),
  :func:`best_rho_of_angles`, :func:`sampled_best_rho`;
* :func:`verify_grasp`: checks a returned grasp against the paper's
  definitions and raises AssertionError saying which property fails.

All generators return (n, 2) float64 arrays in counter-clockwise order unless
stated; none repeats the first vertex at the end.
"""

from __future__ import annotations

import itertools
import math

from hypothesis import strategies as st
import numpy as np
import shapely

__all__ = [
    'regular', 'rectangle', 'random_star', 'random_convex', 'random_simple',
    'with_collinear', 'many_parallel', 'is_simple_polygon',
    'st_seeds', 'st_polygons', 'st_rectangles',
    'inner_normals_shapely', 'slab_chebyshev_lp', 'best_rho_of_angles',
    'regular_rho_star', 'sampled_best_rho', 'verify_grasp',
    'transform', 'map_edges_reversed', 'map_edges_rolled',
]

TWO_PI = 2.0 * math.pi


# --- generators -------------------------------------------------------------

def regular(n: int, r: float = 1.0, phase: float = 0.0, center=(0.0, 0.0)) -> np.ndarray:
    """Regular n-gon of circumradius r, counter-clockwise, first vertex at angle ``phase``."""
    t = phase + TWO_PI * np.arange(n) / n
    return np.column_stack((center[0] + r * np.cos(t), center[1] + r * np.sin(t)))


def rectangle(w: float, h: float, angle: float = 0.0, center=(0.0, 0.0)) -> np.ndarray:
    """Make a w x h rectangle rotated by ``angle`` about its centre, counter-clockwise."""
    P = np.array([[-w, -h], [w, -h], [w, h], [-w, h]], dtype=float) / 2
    return transform(P, angle=angle, shift=center)


def is_simple_polygon(V) -> bool:
    """Tell a simple closed boundary with positive area (shapely's opinion, not grasp3's)."""
    V = np.asarray(V, dtype=float)
    if len(V) < 3:
        return False
    ring = shapely.LinearRing(V)
    return bool(ring.is_valid and ring.is_simple and shapely.Polygon(V).area > 0)


def random_star(rng: np.random.Generator, n: int, rmin: float = 0.25) -> np.ndarray:
    """
    Star-shaped polygon around the origin: jittered increasing angles, random radii.

    Angles strictly increase and consecutive ones are less than pi apart (for
    n >= 4), so the boundary is simple; it is usually non-convex.
    """
    t = (np.arange(n) + rng.uniform(0.15, 0.85, n)) * TWO_PI / n
    r = rng.uniform(rmin, 1.0, n)
    return np.column_stack((r * np.cos(t), r * np.sin(t)))


def random_convex(rng: np.random.Generator, n: int) -> np.ndarray:
    """Convex polygon: jittered points on a random ellipse (strictly convex)."""
    t = (np.arange(n) + rng.uniform(0.1, 0.9, n)) * TWO_PI / n
    a, b = rng.uniform(0.4, 1.0, 2)
    return transform(np.column_stack((a * np.cos(t), b * np.sin(t))),
                     angle=rng.uniform(0, TWO_PI))


def _crossing_pair(P: np.ndarray):
    """First pair (i, j) of non-adjacent edges of the closed polyline P that intersect."""
    n = len(P)
    A, B = P, np.roll(P, -1, axis=0)
    i, j = np.triu_indices(n, 2)
    keep = ~((i == 0) & (j == n - 1))
    i, j = i[keep], j[keep]

    def orient(p, q, r):
        return ((q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1])
                - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0]))
    o1, o2 = orient(A[i], B[i], A[j]), orient(A[i], B[i], B[j])
    o3, o4 = orient(A[j], B[j], A[i]), orient(A[j], B[j], B[i])
    hit = np.flatnonzero((o1 * o2 <= 0) & (o3 * o4 <= 0))
    return None if hit.size == 0 else (int(i[hit[0]]), int(j[hit[0]]))


def random_simple(rng: np.random.Generator, n: int, *, max_tries: int = 50) -> np.ndarray:
    """
    Draw a random simple polygon, typically non-convex and not star-shaped.

    Random points in a square, joined by a greedy nearest-neighbour tour, then
    untangled by 2-opt moves (reversing the chain between two crossing edges shortens
    the tour, so the process ends with a simple polygon).  Re-drawn in the
    rare case the result is not strictly simple.  Returned counter-clockwise.
    """
    for _ in range(max_tries):
        P = _nearest_neighbour_tour(rng.uniform(-1.0, 1.0, (n, 2)))
        for _step in range(50 * n * n):
            pair = _crossing_pair(P)
            if pair is None:
                break
            i, j = pair
            P[i + 1:j + 1] = P[i + 1:j + 1][::-1].copy()
        if is_simple_polygon(P) and _min_angle_ok(P):
            return _ccw(P)
    raise RuntimeError(f'could not draw a simple {n}-gon')


def _nearest_neighbour_tour(X: np.ndarray) -> np.ndarray:
    """X reordered by a greedy nearest-neighbour tour (few crossings left for 2-opt)."""
    left = list(range(1, len(X)))
    order = [0]
    while left:
        d = np.hypot(*(X[left] - X[order[-1]]).T)
        order.append(left.pop(int(np.argmin(d))))
    return X[order]


def _min_angle_ok(P: np.ndarray, eps: float = 1e-9) -> bool:
    """No vertex is (almost) on the line of its neighbours, no edge (almost) zero."""
    A, B, C = np.roll(P, 1, axis=0), P, np.roll(P, -1, axis=0)
    cross = (B[:, 0] - A[:, 0]) * (C[:, 1] - B[:, 1]) - (B[:, 1] - A[:, 1]) * (C[:, 0] - B[:, 0])
    la, lb = np.hypot(*(B - A).T), np.hypot(*(C - B).T)
    return bool(np.all(np.abs(cross) > eps * la * lb) and np.all(lb > eps))


def _ccw(P: np.ndarray) -> np.ndarray:
    return P if shapely.LinearRing(P).is_ccw else P[::-1].copy()


def with_collinear(poly, rng: np.random.Generator, k: int = 1) -> tuple[np.ndarray, list]:
    """
    Insert k extra vertices strictly inside k distinct random edges.

    Returns ``(vertices, split)``: ``split`` lists the original edge indices
    that were split, ascending.  The new vertices are collinear with their
    neighbours up to rounding (exactly, for dyadic coordinates and t = 1/2).
    """
    P = np.asarray(poly, dtype=float)
    n = len(P)
    split = sorted(int(e) for e in rng.choice(n, size=min(k, n), replace=False))
    out = []
    for i in range(n):
        out.append(P[i])
        if i in split:
            out.append(0.5 * (P[i] + P[(i + 1) % n]))
    return np.array(out), split


def many_parallel(kind: str = 'comb', k: int = 5, *, width: float = 1.0,
                  depth: float = 2.0) -> np.ndarray:
    """
    Polygons with many parallel (and coincident-line) edges, counter-clockwise.

    ``'comb'``: a base bar with k rectangular teeth (all edges axis-parallel:
    no force-closure grasp).  ``'staircase'``: k steps up then a slanted back
    (two slab families of parallel lines).  ``'sawtooth'``: a base with k
    triangular teeth, all left flanks parallel and all right flanks parallel.
    """
    top = 1.0 + depth
    if kind == 'comb':
        pts = [(0.0, 0.0), ((2 * k - 1) * width, 0.0)]
        for t in range(k - 1, -1, -1):
            x0, x1 = 2 * t * width, (2 * t + 1) * width
            pts += [(x1, top), (x0, top)]
            if t > 0:
                pts += [(x0, 1.0), (x0 - width, 1.0)]
        return np.array(pts)
    if kind == 'staircase':
        pts = [(0.0, 0.0)]
        for t in range(k):
            pts += [((t + 1) * width, t * width), ((t + 1) * width, (t + 1) * width)]
        pts.append((-0.5 * k * width, k * width))   # a slanted back
        return np.array(pts)
    if kind == 'sawtooth':
        pts = [(0.0, 0.0), (2 * k * width, 0.0)]
        for t in range(k, 0, -1):
            pts += [((2 * t - 1) * width, top), ((2 * t - 2) * width, 1.0)]
        return np.array(pts)
    raise ValueError(f'unknown kind {kind!r}')


def transform(P, *, angle: float = 0.0, scale: float = 1.0, shift=(0.0, 0.0)) -> np.ndarray:
    """Rotate by ``angle`` about the origin, scale, then translate."""
    c, s = math.cos(angle), math.sin(angle)
    R = np.array([[c, -s], [s, c]])
    return scale * (np.asarray(P, dtype=float) @ R.T) + np.asarray(shift, dtype=float)


def map_edges_reversed(edges, n: int) -> tuple:
    """Edge indices after reversing the vertex order: edge i becomes n - 2 - i (mod n)."""
    return tuple(sorted((n - 2 - e) % n for e in edges))


def map_edges_rolled(edges, n: int, s: int) -> tuple:
    """Edge indices after ``np.roll(V, -s, axis=0)`` (vertex s first): i becomes i - s."""
    return tuple(sorted((e - s) % n for e in edges))


# --- hypothesis strategies --------------------------------------------------

st_seeds = st.integers(min_value=0, max_value=2 ** 32 - 1)

_KINDS = {'star': random_star, 'convex': random_convex, 'simple': random_simple}


@st.composite
def st_polygons(draw, kinds=('star', 'convex', 'simple'), min_n: int = 3, max_n: int = 10):
    """Draw a random polygon (vertices, ccw) of a kind in ``kinds``, min_n..max_n vertices."""
    kind = draw(st.sampled_from(kinds))
    n = draw(st.integers(min_value=min_n, max_value=max_n))
    rng = np.random.default_rng(draw(st_seeds))
    return _KINDS[kind](rng, n)


@st.composite
def st_rectangles(draw, max_aspect: float = 100.0, max_offset: float = 10.0,
                  exact: bool = False):
    """
    Draw a rectangle of any rotation.

    Size 1e-3..1e3, aspect ratio up to ``max_aspect``, centre up to ``max_offset`` times its
    size from the origin.

    ``exact=True``: rotated by a multiple of 90 degrees only, so that the
    floating-point vertices form an exact rectangle (no rounding in the edges'
    directions).
    """
    w = draw(st.floats(1e-3, 1e3))
    h = w * draw(st.floats(1.0, max_aspect)) ** draw(st.sampled_from([-1, 1]))
    size = max(w, h)
    c = draw(st.tuples(*[st.floats(-max_offset, max_offset)] * 2))
    centre = (c[0] * size, c[1] * size)
    if exact:
        k = draw(st.integers(0, 3))
        P = np.array([[-w, -h], [w, -h], [w, h], [-w, h]], dtype=float) / 2
        for _ in range(k):  # exact quarter turns: (x, y) -> (-y, x)
            P = np.column_stack((-P[:, 1], P[:, 0]))
        return P + np.asarray(centre)
    return rectangle(w, h, angle=draw(st.floats(0, TWO_PI)), center=centre)


# --- independent geometry ---------------------------------------------------

def inner_normals_shapely(V) -> np.ndarray:
    """Compute unit inner normals of the edges of V, orientation taken from shapely."""
    V = np.asarray(V, dtype=float)
    D = np.roll(V, -1, axis=0) - V
    sign = 1.0 if shapely.LinearRing(V).is_ccw else -1.0
    N = sign * np.column_stack((-D[:, 1], D[:, 0]))
    return N / np.hypot(*N.T)[:, None]


def _slab_rows(V, edges):
    """Half-planes ``a·x <= b`` (a unit) of the open slabs of ``edges``."""
    V = np.asarray(V, dtype=float)
    n = len(V)
    rows = []
    for e in edges:
        A, B = V[e], V[(e + 1) % n]
        u = (B - A) / np.hypot(*(B - A))
        rows.append((-u, -u @ A))   # u·x > u·A
        rows.append((u, u @ B))     # u·x < u·B
    return rows


def slab_chebyshev_lp(V, edges) -> tuple[float, np.ndarray]:
    """
    Largest disk in the intersection of the closed slabs of ``edges``: (radius, centre).

    Solves max r s.t. a·x + r <= b for every slab side, r <= big, by
    enumerating the vertices of this 3-variable LP (every choice of three
    tight constraints).  A negative radius means the slabs do not intersect.
    Independent of grasp3_core's closed form.
    """
    rows = _slab_rows(V, edges)
    M = np.array([[a[0], a[1], 1.0] for a, _ in rows])
    b = np.array([bb for _, bb in rows])
    tight = np.array(list(itertools.combinations(range(len(rows)), 3)))
    sub = M[tight]                                   # every choice at once: (C, 3, 3)
    ok = np.abs(np.linalg.det(sub)) >= 1e-12
    best, centre = -np.inf, np.full(2, np.nan)
    if ok.any():
        X = np.linalg.solve(sub[ok], b[tight[ok]][..., None])[..., 0]
        fits = np.all(X @ M.T <= b + 1e-9 * (1 + np.abs(b)), axis=1)
        if fits.any():
            k = int(np.argmax(np.where(fits, X[:, 2], -np.inf)))
            best, centre = float(X[k, 2]), X[k, :2]
    if not np.isfinite(best):
        # the three strips are pairwise parallel in a way no vertex exists; not for
        # force-closure triples (their directions span the plane)
        raise ValueError('degenerate slab LP')
    return float(best), centre


def best_rho_of_angles(angles) -> float:
    """Largest ``cos(alpha_max/2)`` over triples of the given directions (0 if none closes)."""
    a = np.sort(np.asarray(angles, dtype=float) % TWO_PI)
    if len(a) < 3:
        return 0.0
    T = np.array(list(itertools.combinations(range(len(a)), 3)))
    t = a[T]
    gaps = np.stack((t[:, 1] - t[:, 0], t[:, 2] - t[:, 1], TWO_PI - (t[:, 2] - t[:, 0])), axis=1)
    alpha = gaps.max(axis=1)
    ok = alpha < math.pi - 1e-12
    return float(np.cos(alpha[ok] / 2).max()) if ok.any() else 0.0


def regular_rho_star(n: int) -> float:
    """
    rho* of a regular n-gon, from the paper's metric alone.

    All n slabs contain the centre (each edge's foot from it is the edge's
    midpoint), so rho* is the best triple of n equally spaced directions:
    the largest gap is at least ceil(n/3) steps of 2*pi/n, and that is
    reached, giving ``cos(pi * ceil(n/3) / n)`` (0 for the square).
    """
    rho = math.cos(math.pi * math.ceil(n / 3) / n)
    return rho if rho > 1e-12 else 0.0


def sampled_best_rho(V, points) -> np.ndarray:
    """
    For each point c: the best rho_con over triples of edges whose open slab contains c.

    The edges active at c are exactly those a finger can touch with its
    normal line through c (paper, section IV), so no grasp concurrent at c
    beats this value.
    """
    V = np.asarray(V, dtype=float)
    A, B = V, np.roll(V, -1, axis=0)
    D = B - A
    L = np.hypot(*D.T)
    U = D / L[:, None]
    ang = np.arctan2(*inner_normals_shapely(V)[:, ::-1].T) % TWO_PI
    pts = np.asarray(points, dtype=float)
    s = pts @ U.T - np.einsum('ij,ij->i', U, A)[None, :]   # (m, n): position along edge
    active = (s > 0) & (s < L[None, :])
    return np.array([best_rho_of_angles(ang[row]) for row in active])


# --- the grasp checker ------------------------------------------------------

def _cross(a, b) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def verify_grasp(V, result, *, rel_tol: float = 1e-7) -> None:
    """
    Check a feasible grasp independently; AssertionError says which property fails.

    Checks, with lengths relative to the part's size: edges are three
    distinct valid indices; each contact lies on its edge, strictly inside
    and at least ``tolerance`` from both ends; each normal is the unit inner
    normal (shapely orientation) and points into the part; the three normal
    lines pass through the centre; forces are >= 0, sum to 1 and balance;
    alpha_max, rho_con and rho_max follow from the normals; the tolerance is
    the radius of the largest disk at the centre inside the three slabs
    (vertex-enumeration LP) and every centre within 0.99 * tolerance of it
    lies in all three open slabs.
    """
    V = np.asarray(V, dtype=float)
    if np.array_equal(V[0], V[-1]):
        V = V[:-1]
    n = len(V)
    size = float(np.ptp(V, axis=0).max())
    # lengths relative to the part, plus what float64 can resolve at its distance from 0
    tol = rel_tol * size + 64 * np.finfo(float).eps * float(np.abs(V).max())
    assert result.feasible, 'result is not feasible'
    edges = tuple(int(e) for e in result.edges)
    assert len(set(edges)) == 3 and all(0 <= e < n for e in edges), f'bad edges {edges}'
    assert result.n_vertices == n, f'n_vertices {result.n_vertices} != {n}'
    N = inner_normals_shapely(V)
    poly = shapely.Polygon(V)
    c = np.asarray(result.center, dtype=float)
    contacts = np.asarray(result.contacts, dtype=float)
    normals = np.asarray(result.normals, dtype=float)
    assert contacts.shape == (3, 2) and normals.shape == (3, 2)
    r = float(result.tolerance)
    assert r > 0, f'tolerance {r} is not positive'
    for k, e in enumerate(edges):
        A, B = V[e], V[(e + 1) % n]
        L = float(np.hypot(*(B - A)))
        u = (B - A) / L
        p = contacts[k]
        t = float((p - A) @ u)
        off = abs(_cross(u, p - A))
        assert off <= tol, f'contact {k} is {off:g} off the line of edge {e}'
        assert 0 < t < L, f'contact {k} is not inside edge {e} (t={t:g}, length {L:g})'
        assert min(t, L - t) >= r * (1 - 1e-6) - tol, (
            f'contact {k} is {min(t, L - t):g} from an end of edge {e}, less than the '
            f'tolerance {r:g}')
        assert np.allclose(normals[k], N[e], atol=1e-9), (
            f'normal {k} {normals[k]} is not the inner normal {N[e]} of edge {e}')
        eps = 1e-6 * size
        if min(t, L - t) > 10 * eps:
            inside = shapely.Point(p + eps * N[e])
            outside = shapely.Point(p - eps * N[e])
            assert poly.contains(inside) and not poly.contains(outside), (
                f'normal {k} does not point into the part at edge {e}')
        dist = abs(_cross(N[e], c - p))
        assert dist <= tol, f'normal line {k} misses the centre by {dist:g}'
    f = np.asarray(result.forces, dtype=float)
    assert f.shape == (3,) and np.all(f >= 0), f'forces {f} not non-negative'
    assert abs(f.sum() - 1) <= 1e-12, f'forces sum to {f.sum()!r}'
    balance = float(np.hypot(*(f @ N[list(edges)])))
    assert balance <= 1e-9, f'forces do not balance: |sum f n| = {balance:g}'
    ang = np.sort(np.arctan2(N[list(edges), 1], N[list(edges), 0]) % TWO_PI)
    gaps = np.diff(np.append(ang, ang[0] + TWO_PI))
    alpha = float(gaps.max())
    assert alpha < math.pi, f'normals do not positively span (alpha_max {alpha})'
    assert abs(result.alpha_max - alpha) <= 1e-9, f'alpha_max {result.alpha_max} != {alpha}'
    assert abs(result.rho_con - math.cos(alpha / 2)) <= 1e-9, 'rho_con != cos(alpha_max/2)'
    assert abs(result.rho_max - math.sin(alpha)) <= 1e-9, 'rho_max != sin(alpha_max)'
    # the tolerance disk: its radius is the largest possible, and it fits at the centre
    # (in coordinates centred on the part: far from the origin the LP loses digits)
    o = V.mean(axis=0)
    r_lp, _ = slab_chebyshev_lp(V - o, edges)
    assert abs(r - r_lp) <= 1e-6 * r_lp + tol, f'tolerance {r:g} != largest disk {r_lp:g}'
    rows = _slab_rows(V - o, edges)
    for phi in np.linspace(0, TWO_PI, 12, endpoint=False):
        q = c - o + 0.99 * r * np.array([math.cos(phi), math.sin(phi)])
        for a, b in rows:
            assert a @ q < b, f'centre moved by 0.99 * tolerance leaves a slab of {edges}'


# --- adversarial families for the sweep (issue 10): parts the shortcut cannot decide ---------

def thin_band(n: int, sweep: float = math.radians(340), width: float = 0.02,
              growth: float = 3.0) -> np.ndarray:
    """
    Make a thin band along a logarithmic spiral turning ``sweep`` radians (radius x ``growth``).

    Outer and inner curve (the outer scaled by ``1 - width``), ``n // 2``
    vertices each, joined by two straight end caps.  The normals take almost
    every direction, but the spiral's normal lines are tangent to its evolute
    (another spiral), so the thin slabs of three arc edges almost never share
    a point: only triples with the end caps grasp.
    """
    m = max(2, n // 2)
    t = np.linspace(0.0, sweep, m)
    r = growth ** (t / sweep)
    outer = np.column_stack((r * np.cos(t), r * np.sin(t)))
    inner = (1.0 - width) * outer[::-1]
    return _ccw(np.vstack((outer, inner)))


def lattice_strip(n: int, thickness: float = 0.15) -> np.ndarray:
    """
    Make a strip whose edges take only the 3 lattice directions 0, 60 and 120 degrees.

    The top is a trapezoid wave (flat, up at 60 degrees, flat, down at -60);
    the bottom is its offset by ``thickness`` (every edge line moved along its
    normal, mitred), so it keeps the directions; both end caps lie along 60
    degrees.  Huge sets of triples tie at 120 degrees.
    """
    k = max(1, (n - 4) // 8)
    h = math.sqrt(3) / 2
    top = [(0.0, 0.0)]
    x = 0.0
    for _ in range(k):
        top += [(x + 1.0, 0.0), (x + 1.5, h), (x + 2.5, h), (x + 3.0, 0.0)]
        x += 3.0
    top_a = np.array(top)

    def meet(p1, d1, p2, d2):
        M = np.column_stack((d1, -np.asarray(d2)))
        s_ = np.linalg.solve(M, np.asarray(p2) - np.asarray(p1))
        return np.asarray(p1) + s_[0] * np.asarray(d1)

    D = np.diff(top_a, axis=0)
    D = D / np.hypot(D[:, 0], D[:, 1])[:, None]
    right = np.column_stack((D[:, 1], -D[:, 0]))           # below the chain
    base = top_a[:-1] + thickness * right
    bottom = [meet(top_a[0], (0.5, h), base[0], D[0])]
    for i in range(1, len(D)):
        bottom.append(meet(base[i - 1], D[i - 1], base[i], D[i]))
    bottom.append(meet(top_a[-1], (0.5, h), base[-1], D[-1]))
    return _ccw(np.vstack((top_a, np.array(bottom)[::-1])))


def koch_snowflake(n: int) -> np.ndarray:
    """Make a Koch snowflake, refined edge by edge (breadth-first) to at least n vertices."""
    P = [np.array(p) for p in regular(3, phase=math.pi / 2).tolist()]
    c, s = math.cos(-math.pi / 3), math.sin(-math.pi / 3)   # outward bump of a ccw edge
    while len(P) < n:
        out = []
        m = len(P)
        budget = (n - m + 2) // 3
        for i in range(m):
            a, b = P[i], P[(i + 1) % m]
            out.append(a)
            if budget > 0:
                d = (b - a) / 3
                p1, p3 = a + d, a + 2 * d
                p2 = p1 + np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])
                out += [p1, p2, p3]
                budget -= 1
        P = out
    return _ccw(np.array(P))


def tilted_comb(n: int, shear: float = 0.35, angle: float = 0.4) -> np.ndarray:
    """
    Make a comb with slanted, fanning teeth, rotated off the axes: about 4 vertices per tooth.

    :func:`many_parallel`'s comb under ``x -> x + shear y + 0.03 x y``: every
    tooth leans a little more than the one before.
    """
    k = max(2, (n + 2) // 4)
    P = many_parallel('comb', k, width=1.0, depth=3.0)
    P = np.column_stack((P[:, 0] + shear * P[:, 1] + 0.03 * P[:, 0] * P[:, 1], P[:, 1]))
    return _ccw(transform(P, angle=angle))


def sawtooth(n: int) -> np.ndarray:
    """:func:`many_parallel` sawtooth with about n vertices (2 per tooth)."""
    return _ccw(many_parallel('sawtooth', max(1, (n - 2) // 2), width=0.5, depth=1.5))


def zigzag_band(n: int, thickness: float = 0.3) -> np.ndarray:
    """Make a zigzag strip: a zigzag top chain and the same chain shifted down, vertical ends."""
    k = max(2, n // 2)
    top = np.column_stack((np.arange(k, dtype=float), (np.arange(k) % 2) * 1.0))
    bottom = (top - np.array([0.0, thickness]))[::-1]
    return _ccw(np.vstack((top, bottom)))


def gear(n: int, root: float = 0.8, tip: float = 1.0) -> np.ndarray:
    """Make a gear with n // 4 trapezoid teeth (4 vertices each)."""
    k = max(3, n // 4)
    t = TWO_PI * np.arange(4 * k) / (4 * k)
    r = np.tile([root, tip, tip, root], k)
    t = t + np.tile([0.0, 0.25, -0.25, 0.0], k) * (TWO_PI / (4 * k))
    return _ccw(np.column_stack((r * np.cos(t), r * np.sin(t))))


def fine_ellipse(n: int, a: float = 1.0, b: float = 0.3) -> np.ndarray:
    """Make a finely discretised ellipse (convex; the slabs share no point for b < a)."""
    t = TWO_PI * np.arange(n) / n
    return _ccw(np.column_stack((a * np.cos(t), b * np.sin(t))))


def glyph_c(n: int, thickness: float = 0.3, sweep: float = math.radians(300)) -> np.ndarray:
    """Make a glyph-like 'C': a thick arc with round caps, about n vertices."""
    m = max(4, n // 3)
    cap = max(2, (n - 2 * m) // 2)
    t = np.linspace(0.0, sweep, m)
    r_mid = 1.0 - thickness / 2
    outer = np.column_stack((np.cos(t), np.sin(t)))
    inner = (1.0 - thickness) * outer[::-1]
    u = np.linspace(0.0, math.pi, cap + 2)[1:-1]

    def round_cap(theta: float, sign: float) -> np.ndarray:
        c = r_mid * np.array([math.cos(theta), math.sin(theta)])
        radial = np.array([math.cos(theta), math.sin(theta)])
        tangent = sign * np.array([-math.sin(theta), math.cos(theta)])
        h = thickness / 2
        return c + h * (np.cos(u)[:, None] * radial * sign + np.sin(u)[:, None] * tangent)

    end_cap = round_cap(sweep, 1.0)     # from outer end to inner end
    start_cap = round_cap(0.0, -1.0)    # from inner start to outer start
    return _ccw(np.vstack((outer, end_cap, inner, start_cap)))


#: Adversarial families: name -> (n, rng) -> vertices (about n of them).
ADVERSARIAL = {
    'band': lambda n, rng: thin_band(n),
    'lattice': lambda n, rng: lattice_strip(n),
    'koch': lambda n, rng: koch_snowflake(n),
    'comb': lambda n, rng: tilted_comb(n),
    'sawtooth': lambda n, rng: sawtooth(n),
    'zigzag': lambda n, rng: zigzag_band(n),
    'gear': lambda n, rng: gear(n),
    'ellipse': lambda n, rng: fine_ellipse(n),
    'glyph': lambda n, rng: glyph_c(n),
    'twoopt': lambda n, rng: random_simple(rng, n),
}


def _koch_equal(n: int) -> np.ndarray:
    """Koch snowflake of exactly 3 * 4^k vertices (every edge equal) nearest to n."""
    return koch_snowflake(3 * 4 ** max(1, round(math.log(max(n, 12) / 3, 4))))


def split_polygon(P, pieces: int) -> np.ndarray:
    """Cut every edge of P into ``pieces`` equal collinear parts (collinear vertices are valid)."""
    V = np.asarray(P, dtype=float)
    t = np.arange(pieces)[:, None] / pieces
    out = [V[i] + (V[(i + 1) % len(V)] - V[i]) * t for i in range(len(V))]
    return np.vstack(out)


def split_triangle(n: int) -> np.ndarray:
    """
    Make an equilateral triangle whose sides are cut into m equal pieces (m even, about n / 3).

    Three edge directions, every edge of one length, and (m even) no three mid-normals meet:
    m^3 triples tie at exactly 120 degrees and about m^2 of them are feasible, the most
    robust by a margin that no radius bound can see (all half-widths are equal).
    """
    m = max(2, n // 3)
    m += m % 2
    return split_polygon(regular(3), m)


def split_hexagon(n: int) -> np.ndarray:
    """Make a regular hexagon whose sides are cut into m equal pieces (m even, about n / 6)."""
    m = max(2, n // 6)
    m += m % 2
    return split_polygon(regular(6), m)


def jittered(P, rel: float, seed: int = 0) -> np.ndarray:
    """Move every vertex by a normal deviate of ``rel`` times the shortest edge (near-ties)."""
    V = np.asarray(P, dtype=float)
    L = float(np.hypot(*(np.roll(V, -1, axis=0) - V).T).min())
    return V + np.random.default_rng(seed).normal(size=V.shape) * rel * L


def kinked_regular(n: int, depth: float = 1e-3) -> np.ndarray:
    """Make a regular 3k-gon (about n / 2 sides) whose sides are bent inwards at their middle."""
    k = max(3, n // 2)
    k -= k % 3
    R = regular(k)
    mid = 0.5 * (R + np.roll(R, -1, axis=0)) * (1.0 - depth)
    return np.column_stack((R, mid)).reshape(-1, 2)


def split_regular(n: int, pieces: int = 4) -> np.ndarray:
    """Make a regular 3k-gon (about n / pieces sides) with every side cut into equal pieces."""
    k = max(3, n // (3 * pieces)) * 3
    return split_polygon(regular(k), pieces)


#: Families built against the tie-break (issue 19): few directions with equal widths, their
#: near-ties, fractals whose edges are all equal, regular 3k-gons with kinks or split sides.
TIES = {
    'triangle': lambda n, rng: split_triangle(n),
    'hexagon': lambda n, rng: split_hexagon(n),
    'triangle_1e-7': lambda n, rng: jittered(split_triangle(n), 1e-7),
    'triangle_1e-4': lambda n, rng: jittered(split_triangle(n), 1e-4),
    'hexagon_1e-7': lambda n, rng: jittered(split_hexagon(n), 1e-7),
    'lattice_1e-7': lambda n, rng: jittered(lattice_strip(n), 1e-7),
    'koch_equal': lambda n, rng: _koch_equal(n),
    'kinked': lambda n, rng: kinked_regular(n),
    'split_regular': lambda n, rng: split_regular(n),
}

__all__ += ['thin_band', 'lattice_strip', 'koch_snowflake', 'tilted_comb', 'sawtooth',
            'zigzag_band', 'gear', 'fine_ellipse', 'glyph_c', 'ADVERSARIAL',
            'split_polygon', 'split_triangle', 'split_hexagon', 'jittered', 'kinked_regular',
            'split_regular', 'TIES']


def notched_circle(n: int, depth: float = 0.3, width: float = 1 / 3) -> np.ndarray:
    """
    Make a non-convex part with about n vertices: a circle with narrow radial notches.

    ``n // 8`` of its ``n - 4 (n // 8)`` circle edges (every few, evenly spread) carry a
    rectangular-ish notch of ``width`` of the edge, ``depth`` deep (radius 1, counter-clockwise).
    """
    k = max(1, n // 8)
    m = n - 4 * k
    t = TWO_PI * np.arange(m) / m
    C = np.column_stack((np.cos(t), np.sin(t)))
    where = set(np.linspace(0, m, k, endpoint=False).astype(int).tolist())
    out = []
    for e in range(m):
        A, B = C[e], C[(e + 1) % m]
        out.append(A)
        if e in where:
            x1 = A + (0.5 - 0.5 * width) * (B - A)
            x2 = A + (0.5 + 0.5 * width) * (B - A)
            out += [x1, x1 * (1 - depth), x2 * (1 - depth), x2]
    return np.array(out)


def hook(tip: float = -0.39, width: float = 1e-4) -> np.ndarray:
    """
    Make a C-shaped part with a thin finger (``width`` thick, ending at x = ``tip``).

    A parallel jaw squeezing the inner face x = 0 against x = 2 (``max_opening = 2.8``) sweeps
    in from x = -0.4: the finger blocks it only over a band of positions narrower than a
    256th of the face.
    """
    return np.array([(0, 0), (2, 0), (2, 1.3), (-1, 1.3), (-1, 0.5), (tip, 0.5),
                     (tip, 0.5 + width), (-0.9, 0.5 + width), (-0.9, 1.2), (0, 1.2)])
