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

"""The rotating best-triple algorithm equals exhaustive search over all triples of directions."""

import functools
import itertools
import math

from grasp3_core.three_finger.circular import best_triple_on_circle
from hypothesis import given, settings, strategies as st
import numpy as np
from polygons import best_rho_of_angles
import pytest

TWO_PI = 2 * math.pi
CLOSURE = math.pi - 1e-12          # alpha_max must be below this (metrics.FORCE_CLOSURE_EPS)


def largest_gap(angles, triple):
    """Largest counter-clockwise gap of three directions, computed here."""
    t = sorted(float(angles[i]) % TWO_PI for i in triple)
    return max(t[1] - t[0], t[2] - t[1], TWO_PI - (t[2] - t[0]))


@functools.lru_cache(maxsize=None)
def all_triples(m):
    """Columns i < j < k of every triple of range(m)."""
    flat = np.fromiter(itertools.chain.from_iterable(itertools.combinations(range(m), 3)),
                       dtype=np.int64)
    T = flat.reshape(-1, 3)
    return T[:, 0].copy(), T[:, 1].copy(), T[:, 2].copy()


def exhaustive(angles):
    """Smallest largest gap over all triples of distinct indices, or None without closure."""
    a = np.sort(np.asarray(angles, dtype=float) % TWO_PI)
    if len(a) < 3:
        return None
    i, j, k = all_triples(len(a))       # i < j < k on sorted angles
    ai, aj, ak = a[i], a[j], a[k]
    alpha = np.maximum(np.maximum(aj - ai, ak - aj), TWO_PI - (ak - ai))
    alpha = alpha[alpha < CLOSURE]
    return float(alpha.min()) if alpha.size else None


def check_against_exhaustive(angles, *, independent=False):
    ref = exhaustive(angles)
    got = best_triple_on_circle(angles)
    if ref is None:
        assert got is None, f'found {got} where no triple closes'
        return
    assert got is not None, f'missed the optimum {ref}'
    rho, triple = got
    assert len(set(triple)) == 3 and list(triple) == sorted(triple)
    assert all(0 <= i < len(angles) for i in triple)
    alpha = largest_gap(angles, triple)
    assert rho == pytest.approx(math.cos(alpha / 2), abs=1e-15)
    # within the tie tolerance: rho_con differs by at most metrics.RHO_TIE = 1e-12
    assert ref - 1e-15 <= alpha <= ref + 1.5e-12
    if independent:   # the shared test helper, once more (slow: a Python list of triples)
        assert rho == pytest.approx(best_rho_of_angles(angles), abs=1e-12)


# --- random point sets against exhaustive search ------------------------------

def uniform(rng, m):
    return rng.uniform(0, TWO_PI, m)


def clustered(rng, m):
    centres = rng.uniform(0, TWO_PI, rng.integers(1, 5))
    return rng.choice(centres, m) + rng.normal(0, rng.choice([1e-3, 0.05, 0.3]), m)


def with_duplicates(rng, m):
    base = rng.uniform(0, TWO_PI, max(1, m // 3))
    return rng.choice(base, m)


def regular_dirs(rng, m):
    k = int(rng.integers(3, 13))
    return (np.arange(m) % k) * TWO_PI / k + rng.uniform(0, TWO_PI)


def near_antipodal(rng, m):
    base = rng.uniform(0, TWO_PI, (m + 1) // 2)
    off = rng.choice([0.0, 1e-13, -1e-13, 1e-10, -1e-7], len(base))
    return np.concatenate((base, base + math.pi + off))[:m]


KINDS = [uniform, clustered, with_duplicates, regular_dirs, near_antipodal]


@pytest.mark.parametrize('kind', KINDS, ids=[k.__name__ for k in KINDS])
def test_rotation_equals_exhaustive_search_on_600_random_sets(kind):
    rng = np.random.default_rng(sum(map(ord, kind.__name__)))
    for t in range(600):
        m = int(rng.integers(3, 61))
        check_against_exhaustive(kind(rng, m), independent=t < 20)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.floats(-20, 20, allow_nan=False), min_size=0, max_size=25))
def test_rotation_equals_exhaustive_search_on_hypothesis_angles(angles):
    check_against_exhaustive(np.array(angles, dtype=float), independent=True)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(0, 23), min_size=3, max_size=30), st.floats(0, TWO_PI))
def test_rotation_equals_exhaustive_search_on_a_grid_of_24_directions(steps, phase):
    # exact ties everywhere: many triples share the optimum
    check_against_exhaustive(np.array(steps) * (TWO_PI / 24) + phase)


# --- stated facts ----------------------------------------------------------------

@pytest.mark.parametrize('m', range(3, 40))
def test_best_gap_of_m_equally_spaced_directions_is_ceil_m_over_3_steps(m):
    angles = 0.7 + TWO_PI * np.arange(m) / m
    got = best_triple_on_circle(angles)
    expected = TWO_PI * math.ceil(m / 3) / m
    if m == 4:                       # a square's normals: the best gap is pi, no closure
        assert got is None
        return
    assert got is not None and got[0] == pytest.approx(math.cos(expected / 2), abs=1e-12)


def test_equilateral_directions_give_rho_one_half():
    rho, triple = best_triple_on_circle(np.radians([10.0, 130.0, 250.0]))
    assert triple == (0, 1, 2)
    assert rho == pytest.approx(0.5, abs=1e-12)


def test_a_rectangles_normals_have_no_closing_triple():
    assert best_triple_on_circle(np.radians([0.0, 90.0, 180.0, 270.0])) is None


@pytest.mark.parametrize('angles', [[], [1.0], [1.0, 2.0], [0.5, 0.5, 0.5, 0.5],
                                    [0.0, 0.0, math.pi, math.pi]],
                         ids=['empty', 'one', 'two', 'one direction', 'two antipodal'])
def test_fewer_than_three_distinct_directions_have_no_triple(angles):
    assert best_triple_on_circle(np.array(angles)) is None


def test_duplicates_are_represented_by_their_smallest_index():
    angles = np.radians([240.0, 0.0, 120.0, 0.0, 240.0, 120.0])
    rho, triple = best_triple_on_circle(angles)
    assert triple == (0, 1, 2)
    assert rho == pytest.approx(0.5, abs=1e-12)


def test_exactly_antipodal_pair_plus_one_point_is_not_force_closure():
    # gaps pi/2, pi/2, pi: alpha_max = pi is not < pi
    assert best_triple_on_circle(np.array([0.0, math.pi / 2, math.pi])) is None


def test_indices_follow_a_permutation_of_the_input():
    rng = np.random.default_rng(3)
    a = rng.uniform(0, TWO_PI, 30)
    rho, triple = best_triple_on_circle(a)
    perm = rng.permutation(30)
    rho2, triple2 = best_triple_on_circle(a[perm])
    assert rho2 == pytest.approx(rho, abs=1e-15)
    assert sorted(int(perm[i]) for i in triple2) == list(triple)


@pytest.mark.parametrize('shift', [0.0, 1.3, -7.0, 100 * TWO_PI])
def test_the_optimum_is_invariant_under_rotation_and_full_turns(shift):
    rng = np.random.default_rng(11)
    a = rng.uniform(0, TWO_PI, 25)
    rho, _ = best_triple_on_circle(a)
    rho2, _ = best_triple_on_circle(a + shift)
    assert rho2 == pytest.approx(rho, abs=1e-10)


@pytest.mark.parametrize('eps, closes', [(1e-12, True), (1e-6, False)])
def test_a_larger_closure_margin_rejects_a_nearly_antipodal_triple(eps, closes):
    # gaps pi/2, pi/2 + 1e-9, pi - 1e-9: alpha_max = pi - 1e-9
    a = np.array([0.0, math.pi / 2, math.pi + 1e-9])
    got = best_triple_on_circle(a, closure_eps=eps)
    assert (got is not None) == closes


def test_a_non_finite_angle_is_a_value_error():
    with pytest.raises(ValueError, match='angles must be finite'):
        best_triple_on_circle(np.array([0.0, 1.0, np.nan]))


def test_ten_thousand_directions_take_well_under_a_second():
    import time
    a = np.random.default_rng(0).uniform(0, TWO_PI, 10_000)
    t = time.perf_counter()
    rho, _ = best_triple_on_circle(a)
    assert time.perf_counter() - t < 1.0
    assert rho == pytest.approx(0.5, abs=1e-3)
