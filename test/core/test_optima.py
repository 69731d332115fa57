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
All optimal grasps, the epsilon band and the k best (paper, section VI.C).

Reference: every feasible force-closure triple, enumerated exhaustively.
"""

from __future__ import annotations

from grasp3_core import validate_polygon
from grasp3_core.geometry import slab_chebyshev_radius, SLAB_TOL
from grasp3_core.geometry.metrics import alpha_max_of_angles
from grasp3_core.polygon.sites import feasible_sites
from grasp3_core.three_finger.brute import all_triples, brute_optimal_triples
from grasp3_core.three_finger.optima import optimal_band, top_triples
from grasp3_core.three_finger.triples import AngleIndex, feasible_in_band
from grasp3_core.tolerances import BAND_RHO_SLACK, BAND_SLACK
import numpy as np
import polygons as pg
import pytest


def _all_feasible(S):
    """(triples, rho) of every feasible force-closure triple, by exhaustion."""
    T = np.concatenate(list(all_triples(len(S.lo))))
    a = alpha_max_of_angles(*S.angles[T].T)
    ok = a < np.pi - S.closure_eps
    T, a = T[ok], a[ok]
    R = slab_chebyshev_radius(S, *T.T)
    ok = R > SLAB_TOL
    return T[ok], np.cos(a[ok] / 2)


def _cases(seed, count):
    rng = np.random.default_rng(seed)
    for k in range(count):
        kind = k % 4
        if kind == 0:
            V = pg.random_convex(rng, int(rng.integers(4, 14)))
        elif kind == 1:
            V = pg.random_star(rng, int(rng.integers(4, 14)))
        elif kind == 2:
            V = pg.random_simple(rng, int(rng.integers(4, 12)))
        else:
            V = pg.regular(int(rng.integers(3, 25)))
        yield V


@pytest.mark.parametrize('seed', range(4))
def test_band_lists_exactly_the_feasible_triples_within_eps_of_the_optimum(seed):
    checked = 0
    for V in _cases(seed, 60):
        S = validate_polygon(V).slabs()
        rho, _, _ = brute_optimal_triples(S)
        if rho == 0:
            continue
        T, r = _all_feasible(S)
        for eps in (0.0, 1e-3, 0.05, 0.2):
            got, got_rho, _ = optimal_band(S, rho, eps)
            want = {tuple(t) for t, x in zip(T.tolist(), r) if x >= rho - eps - 1e-12}
            assert {tuple(t) for t in got.tolist()} == want
            assert len(got) == len(want)                      # each triple once
            assert np.all(np.diff(got_rho) <= 1e-12)           # best first
        checked += 1
    assert checked > 30


@pytest.mark.parametrize('seed', range(3))
def test_top_k_are_the_k_best_feasible_triples(seed):
    rng = np.random.default_rng(100 + seed)
    for V in _cases(100 + seed, 50):
        S = validate_polygon(V).slabs()
        rho, _, _ = brute_optimal_triples(S)
        if rho == 0:
            continue
        _, r = _all_feasible(S)
        k = int(rng.integers(1, 12))
        got, got_rho, _ = top_triples(S, rho, k)
        best = np.sort(r)[::-1][:k]
        assert len(got) == min(k, len(r))
        assert np.allclose(got_rho, best, atol=1e-12)
        assert len({tuple(t) for t in got.tolist()}) == len(got)


@pytest.mark.parametrize('m', [3, 4, 5, 8])
def test_regular_3m_gon_has_m_optimal_triples(m):
    """Rotations of (i, i+m, i+2m): m of them, each with rho_con = 1/2."""
    S = validate_polygon(pg.regular(3 * m)).slabs()
    got, rho, _ = optimal_band(S, 0.5)
    assert sorted(map(tuple, got.tolist())) == [(i, i + m, i + 2 * m) for i in range(m)]
    assert np.allclose(rho, 0.5)


def test_no_grasp_lists_nothing():
    S = validate_polygon(pg.rectangle(2, 1)).slabs()
    assert len(optimal_band(S, 0.0)[0]) == 0
    assert len(top_triples(S, 0.0, 5)[0]) == 0


def test_band_over_forbidden_sites_matches_exhaustion():
    rng = np.random.default_rng(9)
    for _ in range(30):
        V = pg.random_star(rng, int(rng.integers(5, 12)))
        P = validate_polygon(V)
        c = rng.uniform(-0.5, 0.5, 2)
        S = feasible_sites(P, [c + 0.3 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1.0]])], 0.02)
        if len(S.lo) < 3:
            continue
        rho, _, _ = brute_optimal_triples(S)
        if rho == 0:
            continue
        T, r = _all_feasible(S)
        got, _, _ = optimal_band(S, rho, 0.1)
        assert {tuple(t) for t in got.tolist()} == {
            tuple(t) for t, x in zip(T.tolist(), r) if x >= rho - 0.1 - 1e-12}


# --- streaming best first: the cap stops the work (issue 9) ------------------------------

def _stream_cases(seed, count):
    rng = np.random.default_rng(seed)
    families = list(pg.ADVERSARIAL)
    for k in range(count):
        if k % 5 == 4:
            yield pg.ADVERSARIAL[families[k % len(families)]](int(rng.integers(20, 50)), rng)
        elif k % 5 == 3:
            yield pg.regular(int(rng.integers(3, 40)))
        else:
            yield next(_cases(seed * 1000 + k, 3 - k % 3))


@pytest.mark.parametrize('seed', range(3))
def test_a_capped_listing_is_exactly_the_prefix_of_the_full_one(seed):
    """Same triples, same order (ties by radius, then lexicographically) as the full band."""
    checked = 0
    for V in _stream_cases(200 + seed, 40):
        S = validate_polygon(V, max_vertices=1000).slabs()
        rho, _, _ = brute_optimal_triples(S)
        if rho == 0:
            continue
        index = AngleIndex(S.angles)
        a = 2 * np.arccos(rho)
        for eps in (0.0, 0.02, 1.0):
            a_hi = (min(np.pi - S.closure_eps, 2 * np.arccos(max(0.0, rho - eps)) + BAND_SLACK)
                    if eps > 0 else a + BAND_SLACK)
            T, r, R = feasible_in_band(S, index, a - BAND_SLACK, a_hi)
            keep = r >= rho - eps - BAND_RHO_SLACK
            T, r, R = T[keep], r[keep], R[keep]
            for limit in (None, 1, 4, 25):
                got, got_rho, got_R = optimal_band(S, rho, eps, limit=limit)
                m = len(T) if limit is None else min(limit, len(T))
                assert np.array_equal(got, T[:m])
                assert np.array_equal(got_rho, r[:m]) and np.array_equal(got_R, R[:m])
        full, _, _ = feasible_in_band(S, index, a - BAND_SLACK, np.pi - S.closure_eps)
        for k in (1, 7, 40):
            assert np.array_equal(top_triples(S, rho, k)[0], full[:k])
        checked += 1
    assert checked > 25


def test_a_huge_band_capped_at_ten_costs_about_listing_ten():
    """Regular 300-gon, eps = 1: about 1.1 million feasible triples; list 10 of them."""
    S = validate_polygon(pg.regular(300)).slabs()
    total = AngleIndex(S.angles).count_within(np.pi - S.closure_eps)
    assert total > 10 ** 6
    optimal: dict[str, int] = {}
    assert len(optimal_band(S, 0.5, 0.0, stats=optimal)[0]) == 100   # rotations of (i, +100, +200)
    capped: dict[str, int] = {}
    got, rho, _ = optimal_band(S, 0.5, 1.0, limit=11, stats=capped)
    assert len(got) == 11 and np.allclose(rho[:10], 0.5)   # the 100 optima come first
    assert capped['candidates'] <= 4 * optimal['candidates']
    assert capped['candidates'] * 500 < total
    top: dict[str, int] = {}
    assert len(top_triples(S, 0.5, 11, stats=top)[0]) == 11
    assert top['candidates'] <= 4 * optimal['candidates']


def _near_tie(n, rng):
    """Make a regular 9-gon, a vertex pushed out by 2e-12: feasible triples 1.1..1.9e-12 below."""
    V = pg.regular(9)
    V[0] *= 1 + 2e-12
    return V


@pytest.mark.parametrize('family', ['lattice', 'koch', 'gear', 'near_tie'])
def test_the_band_is_the_same_from_an_optimum_low_by_less_than_the_tie(family):
    """The sweep may report rho_star up to RHO_TIE low (skipped ties): the band is unchanged."""
    make = _near_tie if family == 'near_tie' else pg.ADVERSARIAL[family]
    S = validate_polygon(make(40, None)).slabs()
    rho, _, _ = brute_optimal_triples(S)
    T, r = _all_feasible(S)
    for eps in (0.0, 1e-3):
        want = optimal_band(S, rho, eps)[0]
        assert {tuple(t) for t in want.tolist()} == {
            tuple(t) for t, x in zip(T.tolist(), r) if x >= rho - eps - 1e-12}
        for low in (1e-13, 6e-13, 9.9e-13):
            assert np.array_equal(optimal_band(S, rho - low, eps)[0], want)
            assert np.array_equal(optimal_band(S, rho - low, eps, limit=3)[0], want[:3])
