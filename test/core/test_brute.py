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

"""The O(n^3) reference solver states the paper's facts and the geometry's invariants."""

import itertools
import math

from grasp3_core import DEFAULT_PART, solve, validate_polygon
from grasp3_core.geometry import edge_slabs
from grasp3_core.three_finger.brute import all_triples, BRUTE_CHUNK, brute_optimal_triples
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
from polygons import (many_parallel, map_edges_reversed, map_edges_rolled, random_simple,
                      random_star, regular, regular_rho_star, sampled_best_rho, slab_chebyshev_lp,
                      st_polygons, st_rectangles, transform, verify_grasp, with_collinear)
import pytest


def brute(V):
    return solve(V, algorithm='brute')


def optimal_set(V):
    """(rho*, set of optimal edge triples) by exhaustion."""
    p = validate_polygon(V)
    S = edge_slabs(p.local, p.orientation)
    rho, T, _ = brute_optimal_triples(S)
    return rho, {tuple(int(e) for e in S.edge[t]) for t in T}


def count_balanced_triples(n):
    """3-subsets of n equally spaced directions whose largest gap is ceil(n/3) steps."""
    g = math.ceil(n / 3)
    count = 0
    for a, b, c in itertools.combinations(range(n), 3):
        if max(b - a, c - b, n - (c - a)) <= g:
            count += 1
    return count


# --- the paper's facts --------------------------------------------------------

def test_equilateral_triangle_has_rho_one_half_at_the_centroid():
    V = regular(3, r=2.0, phase=0.4, center=(1.0, -3.0))
    r = brute(V)
    assert r.feasible and r.edges == (0, 1, 2)
    assert r.rho_con == pytest.approx(0.5, abs=1e-12)
    assert r.rho_max == pytest.approx(math.sqrt(3) / 2, abs=1e-12)
    assert r.alpha_max == pytest.approx(2 * math.pi / 3, abs=1e-12)
    np.testing.assert_allclose(r.center, [1.0, -3.0], atol=1e-12)
    mids = 0.5 * (V + np.roll(V, -1, axis=0))
    np.testing.assert_allclose(r.contacts, mids, atol=1e-12)   # feet from the centroid
    np.testing.assert_allclose(r.forces, [1 / 3] * 3, atol=1e-12)
    verify_grasp(V, r)


@pytest.mark.parametrize('n, rho', [(5, math.cos(math.radians(72))), (6, 0.5)],
                         ids=['pentagon cos 72', 'hexagon 1/2'])
@pytest.mark.parametrize('phase', [0.0, 0.3])
def test_regular_pentagon_and_hexagon(n, rho, phase):
    r = brute(regular(n, r=5.0, phase=phase))
    assert r.rho_con == pytest.approx(rho, abs=1e-12)
    verify_grasp(regular(n, r=5.0, phase=phase), r)


@pytest.mark.parametrize('n', range(3, 41))
def test_regular_ngon_optimum_and_all_optimal_triples(n):
    """rho* = cos(pi ceil(n/3) / n): all slabs contain the centre, so only the normals count."""
    V = regular(n, phase=0.1 * n)
    r = brute(V)
    expected = regular_rho_star(n)
    if expected == 0.0:
        assert not r.feasible  # the square is a rectangle
        return
    assert r.rho_con == pytest.approx(expected, abs=1e-12)
    verify_grasp(V, r)
    rho, triples = optimal_set(V)
    assert len(triples) == count_balanced_triples(n)


def test_regular_nonagon_has_exactly_three_optimal_triples():
    rho, triples = optimal_set(regular(9))
    assert rho == pytest.approx(0.5)
    assert triples == {(0, 3, 6), (1, 4, 7), (2, 5, 8)}


def assert_no_grasp(r):
    assert not r.feasible
    assert r.rho_con == 0.0 and r.rho_max == 0.0 and r.tolerance == 0.0
    assert r.edges == () and r.center is None
    d = r.to_dict()
    assert d['feasible'] is False and d['edges'] == [] and d['contacts'] == []


@settings(max_examples=40, deadline=None)
@given(st_rectangles(max_aspect=1e6, max_offset=1e3, exact=True))
def test_no_exact_rectangle_has_a_force_closure_grasp(V):
    assert_no_grasp(brute(V))


@settings(max_examples=40, deadline=None)
@given(st_rectangles(max_aspect=100.0, max_offset=10.0))
def test_no_rotated_rectangle_has_a_force_closure_grasp(V):
    assert_no_grasp(brute(V))


@settings(max_examples=40, deadline=None)
@given(st_rectangles(max_aspect=1e6, max_offset=1e3))
def test_thin_far_rotated_rectangles_get_at_most_rounding_noise(V):
    """
    Check that rounding noise gives at most a noise-sized grasp.

    Rotation rounds the vertices: the edges of a thin rectangle are then parallel only
    to about eps * |coordinates| / (shortest edge).  Whatever grasp the solver finds in
    that noise must have a residual radius of that order, never a real one.
    """
    r = brute(V)
    edge = np.hypot(*(np.roll(V, -1, axis=0) - V).T).min()
    noise = np.finfo(float).eps * np.abs(V).max() / edge
    assert r.rho_con <= 100 * noise


def test_comb_with_only_axis_parallel_edges_has_no_grasp():
    assert not brute(many_parallel('comb', 6)).feasible


@pytest.mark.parametrize('kind', ['staircase', 'sawtooth'])
def test_many_parallel_edges(kind):
    V = many_parallel(kind, 6)
    r = brute(V)
    verify_grasp(V, r)
    assert_no_sampled_point_beats(V, r, np.random.default_rng(7))


# --- invariance ---------------------------------------------------------------

def invariance_cases():
    rng = np.random.default_rng(2024)
    cases = [('default part', DEFAULT_PART), ('regular 9-gon', regular(9))]
    cases += [(f'random simple {k}', random_simple(rng, 9 + k % 4)) for k in range(4)]
    cases += [(f'random star {k}', random_star(rng, 10)) for k in range(2)]
    return cases


CASES = invariance_cases()


def assert_same_optimum(V, W, mapping, scale=1.0):
    """W is V transformed; ``mapping`` takes V's edge triples to W's."""
    r, s = brute(V), brute(W)
    assert r.feasible == s.feasible
    if not r.feasible:
        return
    assert s.rho_con == pytest.approx(r.rho_con, abs=1e-9)
    assert s.tolerance == pytest.approx(scale * r.tolerance, rel=1e-6)
    verify_grasp(W, s)
    _, opt_w = optimal_set(W)
    assert mapping(r.edges) in opt_w
    if len(opt_w) == 1:
        assert s.edges == mapping(r.edges)


@pytest.mark.parametrize('name, V', CASES, ids=[c[0] for c in CASES])
def test_invariant_under_translation_and_rotation(name, V):
    for angle, shift in [(0.0, (1e3, -2e4)), (1.1, (0.0, 0.0)), (-2.5, (-7.0, 3.0))]:
        W = transform(V, angle=angle, shift=shift)
        assert_same_optimum(V, W, lambda e: tuple(e))


@pytest.mark.parametrize('scale', [1e-4, 1e-2, 3.7, 1e3, 1e5])
@pytest.mark.parametrize('name, V', CASES[:4], ids=[c[0] for c in CASES[:4]])
def test_invariant_under_uniform_scaling(name, V, scale):
    assert_same_optimum(V, transform(V, scale=scale), lambda e: tuple(e), scale=scale)


@pytest.mark.parametrize('name, V', CASES, ids=[c[0] for c in CASES])
def test_invariant_under_reversal_of_orientation(name, V):
    n = len(V)
    assert_same_optimum(V, V[::-1].copy(), lambda e: map_edges_reversed(e, n))


@pytest.mark.parametrize('name, V', CASES, ids=[c[0] for c in CASES])
def test_invariant_under_cyclic_relabelling(name, V):
    n = len(V)
    for s in (1, 3, n - 1):
        assert_same_optimum(V, np.roll(V, -s, axis=0), lambda e: map_edges_rolled(e, n, s))


@pytest.mark.parametrize('name, V', CASES[:6], ids=[c[0] for c in CASES[:6]])
def test_splitting_edges_by_collinear_vertices_keeps_the_optimum(name, V):
    """The sub-edges' slabs cover the edge's slab up to a line: the open optimum survives."""
    rng = np.random.default_rng(len(V))
    W, split = with_collinear(V, rng, k=3)
    orig_of_new = [i for i in range(len(V)) for _ in range(2 if i in split else 1)]
    r, s = brute(V), brute(W)
    assert s.feasible == r.feasible
    if not r.feasible:
        return
    assert s.rho_con == pytest.approx(r.rho_con, abs=1e-12)
    verify_grasp(W, s)
    _, opt_v = optimal_set(V)
    assert tuple(sorted(orig_of_new[e] for e in s.edges)) in opt_v


@pytest.mark.parametrize('size, offset', [(1e-9, 0.0), (1e-6, 1e-5), (1e9, 0.0), (1e6, 3e8),
                                          (1.0, 1e7)])
def test_tiny_and_huge_coordinates(size, offset):
    for n, rho in ((5, math.cos(math.radians(72))), (7, regular_rho_star(7))):
        V = regular(n, r=size, phase=0.2, center=(offset, -offset))
        r = brute(V)
        assert r.rho_con == pytest.approx(rho, abs=1e-6)
        verify_grasp(V, r, rel_tol=1e-6)


# --- random polygons: independent verification and sampled optimality ------------

def assert_no_sampled_point_beats(V, result, rng, m=600):
    """No concurrency point c beats the optimum; the reported centre reaches it."""
    V = np.asarray(V, dtype=float)
    lo, hi = V.min(axis=0), V.max(axis=0)
    pad = 0.1 * (hi - lo)
    pts = rng.uniform(lo - pad, hi + pad, (m, 2))
    best = sampled_best_rho(V, pts)
    assert best.max() <= result.rho_con + 1e-9, (
        f'a sampled point reaches rho {best.max()} > reported {result.rho_con}')
    if result.feasible:
        at_centre = sampled_best_rho(V, np.asarray(result.center)[None])[0]
        assert at_centre == pytest.approx(result.rho_con, abs=1e-9)


@settings(max_examples=60, deadline=None)
@given(st_polygons(min_n=3, max_n=11), st.integers(0, 2 ** 16))
def test_random_polygon_grasps_verify_and_no_sampled_point_does_better(V, seed):
    r = brute(V)
    if r.feasible:
        verify_grasp(V, r)
    assert_no_sampled_point_beats(V, r, np.random.default_rng(seed))


@pytest.mark.parametrize('seed', range(5))
def test_returned_grasp_has_the_largest_tolerance_among_optimal_triples(seed):
    V = regular(12) if seed == 0 else random_star(np.random.default_rng(seed), 12)
    r = brute(V)
    if not r.feasible:
        pytest.skip('no grasp for this polygon')
    _, triples = optimal_set(V)
    for t in triples:
        radius, _ = slab_chebyshev_lp(V, t)
        assert r.tolerance >= radius * (1 - 1e-9)


@pytest.mark.parametrize('n', [3, 4, 7, 12, 60, 61, 97])
def test_the_brute_lists_every_triple_once_in_chunks_of_whole_first_indices(n):
    chunks = list(all_triples(n))
    T = np.concatenate(chunks)
    assert T.tolist() == [list(t) for t in itertools.combinations(range(n), 3)]
    assert all(len(c) >= BRUTE_CHUNK for c in chunks[:-1])
    assert all(len(c) <= BRUTE_CHUNK + n * n // 2 for c in chunks)
    firsts = [c[:, 0] for c in chunks]
    assert all(a[-1] < b[0] for a, b in zip(firsts, firsts[1:]))     # a first index is whole
