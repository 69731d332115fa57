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

"""Fixed-centre grasps and circular polygons (paper, VI.B) against brute-force definitions."""

import itertools
import math

from grasp3_core import Grasp3Error, InvalidCenterError, solve, validate_polygon
from grasp3_core.geometry import SLAB_TOL
from grasp3_core.three_finger.brute import brute_optimal_triples
from grasp3_core.three_finger.centered import (active_edges_at, common_slab_point,
                                               is_circular_convex, solve_circular,
                                               solve_fixed_center)
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
from polygons import (inner_normals_shapely, is_simple_polygon, many_parallel, random_convex,
                      random_simple, random_star, rectangle, regular, regular_rho_star,
                      st_polygons, st_seeds, transform, verify_grasp, with_collinear)
import pytest
import shapely

TWO_PI = 2 * math.pi


# --- independent definitions ------------------------------------------------------

def local_scale(V):
    """Return the local frame's unit: the largest vertex distance from the vertex mean."""
    V = np.asarray(V, dtype=float)
    return float(np.max(np.hypot(*(V - V.mean(axis=0)).T)))


def foot_params(V, c):
    """Per edge (t, L): the foot of c on the edge line is t from the edge's start; L: length."""
    V = np.asarray(V, dtype=float)
    A, B = V, np.roll(V, -1, axis=0)
    L = np.hypot(*(B - A).T)
    U = (B - A) / L[:, None]
    t = np.einsum('ij,ij->i', U, np.asarray(c, dtype=float)[None, :] - A)
    return t, L


def largest_gap(angles):
    t = np.sort(np.asarray(angles) % TWO_PI)
    return float(max(np.max(np.diff(t)), TWO_PI - (t[-1] - t[0])))


def brute_over(V, edges):
    """Best rho_con over all triples of the given edges (0.0 without force closure)."""
    N = inner_normals_shapely(V)
    ang = np.arctan2(N[:, 1], N[:, 0])
    best = 0.0
    for tri in itertools.combinations(sorted(int(e) for e in edges), 3):
        alpha = largest_gap(ang[list(tri)])
        if alpha < math.pi - 1e-12:
            best = max(best, math.cos(alpha / 2))
    return best


def disk_rows(V, *, with_polygon):
    """Half-planes a·x <= b (a unit) of every closed slab, and of the polygon if asked."""
    V = np.asarray(V, dtype=float)
    A, B = V, np.roll(V, -1, axis=0)
    U = (B - A) / np.hypot(*(B - A).T)[:, None]
    a = [-U, U]
    b = [-np.einsum('ij,ij->i', U, A), np.einsum('ij,ij->i', U, B)]
    if with_polygon:
        N = inner_normals_shapely(V)
        a.append(-N)
        b.append(-np.einsum('ij,ij->i', N, A))
    return np.vstack(a), np.concatenate(b)


def largest_disk_lp(V, *, with_polygon=False):
    """
    Radius (local units) of the largest disk in all slabs (and P): every LP vertex tried.

    max r s.t. a·x + r <= b; the optimum is a vertex (three tight rows) because
    the rows' normals (a, 1) span R^3.  Negative: the closed region is empty.
    """
    V = np.asarray(V, dtype=float)
    scale = local_scale(V)
    a, b = disk_rows(V, with_polygon=with_polygon)
    M = np.column_stack((a, np.ones(len(b))))
    T = np.array(list(itertools.combinations(range(len(b)), 3)))
    S = M[T]
    ok = np.abs(np.linalg.det(S)) > 1e-12
    X = np.linalg.solve(S[ok], b[T[ok]][..., None])[..., 0]
    feasible = np.all(X @ M.T <= b + 1e-12 * scale, axis=1)
    return float(X[feasible, 2].max()) / scale


def is_convex(V):
    D = np.roll(V, -1, axis=0) - V
    Dn = np.roll(D, -1, axis=0)
    c = D[:, 0] * Dn[:, 1] - D[:, 1] * Dn[:, 0]
    return bool(np.all(c > 0) or np.all(c < 0))


def cyclic(rng, n, *, contain=True, radius=1.0, spread=5.0):
    """
    Place n vertices on a circle about the origin, counter-clockwise.

    Consecutive angular gaps are random within a factor ``spread`` of each
    other.  ``contain``: the polygon contains the circle's centre (every gap
    below pi); otherwise the vertices lie on a random arc (the closing gap
    may exceed pi).
    """
    while True:
        g = rng.uniform(1.0, spread, n)
        if contain:
            g *= TWO_PI / g.sum()
            if g.max() >= 0.97 * math.pi:
                continue
        else:
            g *= rng.uniform(0.3, 1.9) * math.pi / g[:-1].sum()
            g[-1] = TWO_PI - g[:-1].sum()
        t = rng.uniform(0, TWO_PI) + np.concatenate(([0.0], np.cumsum(g[:-1])))
        return radius * np.column_stack((np.cos(t), np.sin(t)))


def random_similarity(rng, V):
    return transform(V, angle=rng.uniform(0, TWO_PI), scale=10 ** rng.uniform(-3, 3),
                     shift=rng.uniform(-1e3, 1e3, 2))


def check_fixed_grasp(V, c, r):
    """Check a feasible fixed-centre grasp from the definitions (world units)."""
    V = np.asarray(V, dtype=float)
    n = len(V)
    size = local_scale(V)
    assert r.feasible and r.algorithm == 'fixed-center'
    edges = list(r.edges)
    assert len(set(edges)) == 3 and edges == sorted(edges) and all(0 <= e < n for e in edges)
    np.testing.assert_array_equal(r.center, np.asarray(c, dtype=float))
    t, L = foot_params(V, c)
    N = inner_normals_shapely(V)
    for k, e in enumerate(edges):
        A, B = V[e], V[(e + 1) % n]
        u = (B - A) / L[e]
        p = np.asarray(r.contacts[k])
        assert abs(u[0] * (p - A)[1] - u[1] * (p - A)[0]) <= 1e-9 * size, 'contact off the edge'
        assert 0 < (p - A) @ u < L[e], 'contact outside the open edge'
        assert abs((p - np.asarray(c)) @ u) <= 1e-9 * size, 'contact is not the foot from c'
        np.testing.assert_allclose(r.normals[k], N[e], atol=1e-9)
    f = np.asarray(r.forces)
    assert np.all(f >= 0) and abs(f.sum() - 1) <= 1e-12
    assert np.hypot(*(f @ N[edges])) <= 1e-9
    alpha = largest_gap(np.arctan2(N[edges, 1], N[edges, 0]))
    assert r.alpha_max == pytest.approx(alpha, abs=1e-9)
    assert r.rho_con == pytest.approx(math.cos(alpha / 2), abs=1e-12)
    assert r.rho_max == pytest.approx(math.sin(alpha), abs=1e-12)
    margin = np.minimum(t, L - t)[edges].min()
    assert r.tolerance == pytest.approx(margin, rel=1e-7, abs=1e-12 * size)
    assert r.tolerance > 0


def check_fixed_equals_brute(V, c):
    """solve_fixed_center = best over all triples of the edges active at c."""
    p = validate_polygon(V)
    S = p.slabs()
    active = active_edges_at(S, p.to_local(np.asarray(c, dtype=float)))
    r = solve_fixed_center(p, c)
    rho = brute_over(V, active)
    if rho == 0.0:
        assert not r.feasible and r.center is None and r.edges == ()
        assert r.algorithm == 'fixed-center' and r.rho_con == 0.0
        return r
    assert r.rho_con == pytest.approx(rho, abs=1e-12)
    assert set(r.edges) <= set(active.tolist())
    check_fixed_grasp(p.vertices, c, r)
    return r


def slab_boundary_points(V, rng):
    """Points on the normal lines at both ends of each edge (slab boundaries), inside P or not."""
    V = np.asarray(V, dtype=float)
    N = inner_normals_shapely(V)
    size = local_scale(V)
    pts = []
    for e in range(len(V)):
        for end in (V[e], V[(e + 1) % len(V)]):
            pts.append((e, end + rng.uniform(-1, 1) * size * N[e]))
    return pts


# --- the active set ----------------------------------------------------------------

KINDS = {'star': random_star, 'convex': random_convex, 'simple': random_simple}


@pytest.mark.parametrize('kind', sorted(KINDS))
def test_active_edges_are_those_whose_normal_foot_from_c_is_inside_the_edge(kind):
    rng = np.random.default_rng(len(kind))
    for _ in range(40):
        V = KINDS[kind](rng, int(rng.integers(3, 15)))
        p = validate_polygon(V)
        S = p.slabs()
        for c in rng.uniform(-1.3, 1.3, (20, 2)):
            t, L = foot_params(V, c)
            if np.min(np.abs(np.concatenate((t, L - t)))) < 1e-6:
                continue               # too close to a boundary for the strict test
            expected = np.flatnonzero((t > 0) & (t < L))
            np.testing.assert_array_equal(active_edges_at(S, p.to_local(c)), expected)


def test_a_centre_on_a_slab_boundary_does_not_activate_that_edge():
    rng = np.random.default_rng(7)
    for V in [random_star(rng, 9), random_convex(rng, 7), regular(6, r=3.0),
              transform(random_simple(rng, 8), scale=1e4, shift=(5e5, -2e5))]:
        p = validate_polygon(V)
        S = p.slabs()
        for e, c in slab_boundary_points(V, rng):
            assert e not in active_edges_at(S, p.to_local(c)).tolist()


def test_the_activity_margin_is_slab_tol_in_local_units():
    V = transform(regular(5), scale=250.0, shift=(40.0, -7.0))
    p = validate_polygon(V)
    S = p.slabs()
    u, mid = S.u[0], S.mid[0]
    x0 = p.to_local(0.5 * (V[0] + V[1]))      # edge 0's midpoint: foot at the middle
    n = S.normals[0]
    base = x0 + 0.1 * n
    start = base + (S.lo[0] - u @ base) * u    # on the normal line at vertex 0
    assert u @ base == pytest.approx(mid)
    assert 0 not in active_edges_at(S, start + 0.5 * SLAB_TOL * u).tolist()
    assert 0 in active_edges_at(S, start + 2.0 * SLAB_TOL * u).tolist()


# --- the fixed-centre grasp ---------------------------------------------------------

def centres_for(V, rng):
    V = np.asarray(V, dtype=float)
    lo, hi = V.min(axis=0), V.max(axis=0)
    pad = 0.2 * (hi - lo)
    pts = list(rng.uniform(lo - pad, hi + pad, (12, 2)))
    pts += [V.mean(axis=0), V[int(rng.integers(len(V)))],
            0.5 * (V[0] + V[1]), shapely.Polygon(V).centroid.coords[0]]
    pts += [c for _, c in slab_boundary_points(V, rng)[:6]]
    return pts


@pytest.mark.parametrize('kind', sorted(KINDS))
def test_fixed_centre_equals_brute_force_over_active_edges_on_random_polygons(kind):
    rng = np.random.default_rng(100 + len(kind))
    feasible = 0
    for _ in range(25):
        V = KINDS[kind](rng, int(rng.integers(3, 16)))
        for c in centres_for(V, rng):
            feasible += check_fixed_equals_brute(V, c).feasible
    assert feasible > 20          # the comparison is not vacuous


@pytest.mark.parametrize('V', [
    many_parallel('comb', 4), many_parallel('staircase', 5), many_parallel('sawtooth', 4),
    rectangle(3.0, 1.0, angle=0.3), regular(4), regular(6), regular(12, phase=0.1),
    with_collinear(regular(7), np.random.default_rng(1), 3)[0],
    with_collinear(random_star(np.random.default_rng(2), 9), np.random.default_rng(3), 2)[0],
], ids=['comb', 'staircase', 'sawtooth', 'rectangle', 'square', 'hexagon', '12-gon',
        'collinear 7-gon', 'collinear star'])
def test_fixed_centre_equals_brute_force_over_active_edges_on_degenerate_polygons(V):
    rng = np.random.default_rng(5)
    for c in centres_for(V, rng):
        check_fixed_equals_brute(V, c)


@settings(max_examples=150, deadline=None)
@given(st_polygons(max_n=12), st.floats(-1.2, 1.2), st.floats(-1.2, 1.2))
def test_fixed_centre_equals_brute_force_over_active_edges_hypothesis(V, x, y):
    check_fixed_equals_brute(V, np.array([x, y]))


@pytest.mark.parametrize('n', range(3, 41))
def test_a_regular_polygon_grasped_through_its_centre_reaches_its_rho_star(n):
    rng = np.random.default_rng(n)
    centre = rng.uniform(-100, 100, 2)
    V = regular(n, r=10 ** rng.uniform(-2, 2), phase=rng.uniform(0, TWO_PI), center=centre)
    r = solve_fixed_center(V, centre)
    rho = regular_rho_star(n)
    if rho == 0.0:
        assert not r.feasible
        return
    assert r.rho_con == pytest.approx(rho, abs=1e-12)
    check_fixed_grasp(V, centre, r)
    # every edge is active at the centre, its foot the edge midpoint
    mids = 0.5 * (V + np.roll(V, -1, axis=0))
    np.testing.assert_allclose(r.contacts, mids[list(r.edges)], atol=1e-9 * np.ptp(V))


@pytest.mark.parametrize('kind', sorted(KINDS))
def test_a_fixed_centre_never_beats_the_global_optimum_and_meets_it_at_its_centre(kind):
    rng = np.random.default_rng(200 + len(kind))
    for _ in range(15):
        V = KINDS[kind](rng, int(rng.integers(3, 13)))
        best = solve(V, algorithm='brute')
        for c in rng.uniform(-1.2, 1.2, (15, 2)):
            assert solve_fixed_center(V, c).rho_con <= best.rho_con + 1e-12
        if best.feasible:
            at = solve_fixed_center(V, best.center)
            assert at.feasible and at.rho_con == pytest.approx(best.rho_con, abs=1e-12)
            check_fixed_grasp(V, best.center, at)


def test_fixed_centre_accepts_vertices_or_a_polygon_and_reports_the_centre_as_given():
    V = regular(5, r=2.0, center=(3.0, 4.0))
    c = np.array([3.0 + 1e-3, 4.0 - 2e-3])
    a, b = solve_fixed_center(V, c), solve_fixed_center(validate_polygon(V), c.tolist())
    assert a.edges == b.edges and a.rho_con == b.rho_con and a.tolerance == b.tolerance
    np.testing.assert_array_equal(a.center, c)
    assert a.stats['active_edges'] == 5


@pytest.mark.parametrize('center, match', [
    ([1.0], 'must be a point'), ([1.0, 2.0, 3.0], 'must be a point'),
    ([[1.0, 2.0]], 'must be a point'), ([True, 0.0], 'must be a point'),
    ([1e200, 0.0], 'beyond the exact range'),
    ([np.nan, 0.0], 'non-finite'), ([0.0, np.inf], 'non-finite'), (['a', 'b'], 'point'),
    (None, 'point'),
])
def test_a_bad_centre_is_an_invalid_center_error(center, match):
    with pytest.raises(InvalidCenterError, match=match) as info:
        solve_fixed_center(regular(5), center)
    assert isinstance(info.value, Grasp3Error) and isinstance(info.value, ValueError)


def test_a_centre_far_outside_has_no_active_edges_and_no_grasp():
    r = solve_fixed_center(regular(8), [50.0, 50.0])
    assert not r.feasible and r.stats['active_edges'] == 0


# --- circular polygons ---------------------------------------------------------------

@pytest.mark.parametrize('n', range(3, 61))
def test_a_cyclic_polygon_containing_its_centre_is_circular_convex(n):
    rng = np.random.default_rng(300 + n)
    V = random_similarity(rng, cyclic(rng, n))
    if rng.uniform() < 0.5:
        V = V[::-1].copy()                        # either orientation
    assert is_circular_convex(V)
    p = validate_polygon(V)
    c = common_slab_point(p.slabs())
    t, L = foot_params(V, p.to_world(c))
    assert np.min(np.minimum(t, L - t)) > SLAB_TOL * p.scale     # every foot inside its edge


def test_the_common_slab_point_is_the_centre_of_the_largest_disk_in_all_slabs():
    rng = np.random.default_rng(17)
    checked = 0
    for t in range(150):
        kind = ['star', 'convex', 'simple'][t % 3]
        V = KINDS[kind](rng, int(rng.integers(3, 9)))
        if t % 5 == 0:
            V = cyclic(rng, int(rng.integers(3, 9)), contain=bool(t % 2))
        p = validate_polygon(V)
        S = p.slabs()
        r_star = largest_disk_lp(V)
        c = common_slab_point(S)
        if r_star < -1e-9:
            assert c is None
        elif r_star > 1e-8:
            assert c is not None
            t_, L = foot_params(V, p.to_world(c))
            assert np.min(np.minimum(t_, L - t_)) / p.scale == pytest.approx(r_star, abs=1e-9)
            checked += 1
    assert checked > 20


def test_circular_convex_detection_agrees_with_the_largest_disk_lp_on_random_convex_polygons():
    rng = np.random.default_rng(19)
    both = [0, 0]
    for _ in range(150):
        V = random_convex(rng, int(rng.integers(3, 9)))
        r_star = largest_disk_lp(V, with_polygon=True)
        if abs(r_star) > 1e-7:
            assert is_circular_convex(V) == (r_star > 0)
            both[r_star > 0] += 1
    assert min(both) > 10


def near_threshold_cases(rng, count, max_tries=300):
    """
    Cyclic polygons with one edge shortened until the common region just vanishes.

    Edge e is shortened by sliding its end vertex towards its start (the
    polygon stays convex); past some threshold its slab misses the region
    shared by the others and P.  Yields ``(near_miss, near_hit)``: the
    polygon a little past / short of that threshold, so that the largest disk
    in all slabs and P has radius in [-1e-4, -2e-6] / [2e-6, 1e-4] (local
    units, by :func:`largest_disk_lp`).
    """
    found = 0
    for _ in range(max_tries):
        V = cyclic(rng, int(rng.integers(4, 8)), spread=3.0)
        n = len(V)
        e = int(rng.integers(n))
        a, b = V[e], V[(e + 1) % n]

        def shortened(s):
            W = V.copy()
            W[(e + 1) % n] = b + s * (a - b)
            return W

        def radius(s):
            return largest_disk_lp(shortened(s), with_polygon=True)

        grid = np.linspace(0.05, 0.95, 10)
        rs = [radius(x) for x in grid]
        cross = [i for i in range(9) if rs[i] > 0 > rs[i + 1]]
        if not cross:
            continue
        lo, hi = grid[cross[0]], grid[cross[0] + 1]
        for _ in range(30):                          # bisection to the threshold
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if radius(mid) > 0 else (lo, mid)
        slope = (rs[cross[0] + 1] - rs[cross[0]]) / (grid[1] - grid[0])
        pair = []
        for target, s0 in ((-1e-5, hi), (1e-5, lo)):
            ds = target / slope
            for _ in range(6):
                r = radius(s0 + ds)
                if 2e-6 <= abs(r) <= 1e-4 and (r > 0) == (target > 0):
                    pair.append(shortened(s0 + ds))
                    break
                ds *= 0.5 if abs(r) > 1e-4 else 2.0
        if len(pair) == 2:
            yield pair[0], pair[1]
            found += 1
            if found == count:
                return
    raise AssertionError(f'only {found} near-threshold cases in {max_tries} tries')


def test_near_misses_are_rejected_and_near_hits_accepted():
    rng = np.random.default_rng(23)
    for miss, hit in near_threshold_cases(rng, 10):
        assert largest_disk_lp(miss, with_polygon=True) <= -2e-6
        assert largest_disk_lp(hit, with_polygon=True) >= 2e-6
        assert is_convex(miss) and not is_circular_convex(miss)
        assert is_convex(hit) and is_circular_convex(hit)


@pytest.mark.parametrize('s, circular', [(1 - 1e-5, True), (1 - 2e-6, True),
                                         (1 + 2e-6, False), (1 + 1e-5, False), (2.0, False)])
def test_a_sheared_parallelogram_is_circular_iff_its_top_and_bottom_slabs_overlap(s, circular):
    V = transform(np.array([[0.0, 0.0], [1.0, 0.0], [1.0 + s, 1.0], [s, 1.0]]),
                  angle=0.7, scale=30.0, shift=(-4.0, 9.0))
    assert is_circular_convex(V) == circular
    p = validate_polygon(V)
    assert (common_slab_point(p.slabs()) is not None) == circular


@pytest.mark.parametrize('seed', range(20))
def test_every_triangle_is_circular_convex_at_its_incentre(seed):
    rng = np.random.default_rng(seed)
    V = rng.uniform(-1, 1, (3, 2))
    d1, d2 = V[1] - V[0], V[2] - V[0]
    if abs(d1[0] * d2[1] - d1[1] * d2[0]) < 1e-2:
        V[2] += 0.5
    assert is_circular_convex(V)


def test_a_collinear_split_makes_a_cyclic_polygon_not_circular():
    rng = np.random.default_rng(29)
    V, _ = with_collinear(cyclic(rng, 9), rng, 1)
    p = validate_polygon(V)
    assert common_slab_point(p.slabs()) is None
    assert not is_circular_convex(V)
    assert solve_circular(V) is None


def test_a_non_convex_pentagon_with_a_common_slab_point_is_not_circular_convex():
    # found by search among random star polygons; all slabs share a disk of radius ~1.3e-3
    V = np.array([[0.4452, 0.433], [0.1004, 0.9504], [-0.8798, 0.1889], [-0.6012, -0.698],
                  [0.924, -0.199]])
    assert not is_convex(V) and is_simple_polygon(V)
    assert largest_disk_lp(V) == pytest.approx(1.293e-3, abs=1e-6)
    assert not is_circular_convex(V)
    p = validate_polygon(V)
    assert common_slab_point(p.slabs()) is not None
    r, b = solve_circular(V), solve(V, algorithm='brute')
    assert r.rho_con == pytest.approx(b.rho_con, abs=1e-12)


@pytest.mark.parametrize('V', [regular(4), rectangle(5.0, 0.2, angle=1.0)],
                         ids=['square', 'thin rectangle'])
def test_a_rectangle_is_circular_without_any_grasp(V):
    assert is_circular_convex(V)
    r = solve_circular(V)
    assert r is not None and not r.feasible and r.algorithm == 'circular'


# --- the circular solver -------------------------------------------------------------

def check_circular_equals_brute(V):
    p = validate_polygon(V)
    r = solve_circular(p)
    assert r is not None
    rho, T, _ = brute_optimal_triples(p.slabs())
    assert r.rho_con == pytest.approx(rho, abs=1e-12)
    if rho > 0:
        assert r.feasible and r.algorithm == 'circular'
        assert r.edges in {tuple(int(e) for e in t) for t in T}
        verify_grasp(V, r)
    else:
        assert not r.feasible


@pytest.mark.parametrize('n', range(3, 61))
def test_solve_circular_equals_brute_on_cyclic_polygons(n):
    rng = np.random.default_rng(400 + n)
    check_circular_equals_brute(random_similarity(rng, cyclic(rng, n)))


@pytest.mark.parametrize('n', [3, 5, 6, 7, 9, 12, 24, 30])
def test_solve_circular_equals_brute_on_regular_polygons(n):
    check_circular_equals_brute(regular(n, r=2.0, phase=0.3, center=(1.0, 1.0)))


@settings(max_examples=60, deadline=None)
@given(st_seeds, st.integers(3, 30), st.booleans())
def test_solve_circular_equals_brute_on_random_cyclic_sets(seed, n, contain):
    # off-centre cyclic polygons too: the circle's centre is still in every slab
    rng = np.random.default_rng(seed)
    check_circular_equals_brute(cyclic(rng, n, contain=contain))


def test_solve_circular_declines_polygons_without_a_common_slab_point():
    assert solve_circular([[0, 0], [1, 0], [3, 1], [2, 1]]) is None
    assert solve_circular(many_parallel('comb', 3)) is None


def test_circular_and_fixed_centre_are_fast_at_5000_vertices():
    import time
    V = cyclic(np.random.default_rng(31), 5000)
    p = validate_polygon(V)
    t0 = time.perf_counter()
    r = solve_circular(p)
    t1 = time.perf_counter()
    f = solve_fixed_center(p, [0.0, 0.0])
    t2 = time.perf_counter()
    assert r.feasible and f.feasible and f.rho_con == pytest.approx(r.rho_con, abs=1e-12)
    assert t1 - t0 < 3.0 and t2 - t1 < 3.0


def test_the_quick_rejection_before_the_lp_never_contradicts_it():
    """Three spread slabs with no disk of radius SLAB_TOL / 2: the LP finds none in all of them."""
    import polygons as pg
    from grasp3_core.geometry import lp
    rejected = 0
    for seed in range(150):
        rng = np.random.default_rng(seed)
        kind = seed % 4
        n = int(rng.integers(5, 120))
        if kind == 0:
            V = random_convex(rng, n)
        elif kind == 1:
            V = pg.random_star(rng, n)
        elif kind == 2:
            V = pg.regular(n)
        else:
            V = pg.ADVERSARIAL[sorted(pg.ADVERSARIAL)[seed % len(pg.ADVERSARIAL)]](n, rng)
        S = validate_polygon(V).slabs()
        if lp._spread_triple_disjoint(S):
            rejected += 1
            disk = lp.largest_disk(S)
            assert disk is None or not disk[1] > SLAB_TOL
    assert 30 < rejected < 150      # it decides many parts, not all (convex ones have a point)
