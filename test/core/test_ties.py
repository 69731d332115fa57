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
The tie-break by direction classes (docs/sweep.md, "Tie-break").

Claims: the most robust optimal triple found by class products is the reference's choice
(same ``rho_con``, the same radius, a triple of the reference's optimal set) on every family
built against it and on random class geometries, whether each product is listed or searched;
its cost does not grow with the number of tied triples; the walk behind it equals brute.
"""

from __future__ import annotations

import math

from grasp3_core import solve, validate_polygon
from grasp3_core.geometry.metrics import alpha_max_of_angles
from grasp3_core.geometry.slabs import normal_angles, Slabs
from grasp3_core.three_finger import ties
from grasp3_core.three_finger.brute import brute_optimal_triples
from grasp3_core.three_finger.sweep import solve_sweep
from grasp3_core.three_finger.ties import DirectionClasses, most_robust_in_band
from grasp3_core.three_finger.triples import AngleIndex
from grasp3_core.tolerances import RHO_TIE, TIE_BAND
from hypothesis import given, settings, strategies as st
import numpy as np
import polygons as pg
import pytest


def _band_of(slabs: Slabs, triple) -> tuple[float, float]:
    alpha = float(alpha_max_of_angles(*slabs.angles[list(triple)]))
    return alpha - TIE_BAND, alpha + 2.5 * RHO_TIE + TIE_BAND


def _agrees(slabs: Slabs, stats: dict | None = None) -> None:
    """most_robust_in_band around the reference's optimum makes the reference's choice."""
    rho_ref, optimal, radii = brute_optimal_triples(slabs)
    if not len(optimal):
        return
    rho, T, R = most_robust_in_band(slabs, *_band_of(slabs, optimal[0]), stats=stats)
    assert len(T), 'no feasible triple found in the band of the optimum'
    assert rho == rho_ref
    assert tuple(T[0]) in {tuple(t) for t in optimal.tolist()}
    assert R[0] == pytest.approx(radii[0], rel=1e-12, abs=1e-15)


FAMILIES = sorted(pg.TIES) + ['lattice', 'koch', 'sawtooth', 'regular', 'star']


def _slabs(family: str, n: int) -> Slabs:
    rng = np.random.default_rng(n)
    if family == 'regular':
        V = pg.regular(n)
    elif family == 'star':
        V = pg.random_star(rng, n)
    else:
        V = {**pg.TIES, **pg.ADVERSARIAL}[family](n, rng)
    return validate_polygon(V).slabs()


@pytest.mark.parametrize('family', FAMILIES)
@pytest.mark.parametrize('n', [24, 60, 96])
def test_the_class_tie_break_is_the_references_choice(family, n):
    _agrees(_slabs(family, n))


@pytest.mark.parametrize('family', FAMILIES)
def test_searching_every_product_makes_the_same_choice(family, monkeypatch):
    """With LIST_FACTOR = 0 every class product is searched by bisection, none listed."""
    monkeypatch.setattr(ties, 'LIST_FACTOR', 0)
    monkeypatch.setattr(ties, 'LIST_MAX', 0)
    for n in (30, 72):
        stats: dict = {}
        _agrees(_slabs(family, n), stats)
        assert stats['tie_searches'] >= 1


def test_a_search_that_ends_on_many_equal_radii_hands_back_a_most_robust_triple(monkeypatch):
    """Few witness pairs: the split triangle's radius is reached by many pairs at once."""
    monkeypatch.setattr(ties, 'LIST_FACTOR', 0)
    monkeypatch.setattr(ties, 'LIST_MAX', 0)
    monkeypatch.setattr(ties, 'WITNESS_PAIRS', 1)
    _agrees(_slabs('triangle', 90))


def _class_slabs(draw_angles, members, rng, point_share=0.0, noise=0.0) -> Slabs:
    """Sites with the given class angles (radians) and member counts; random mids and widths."""
    theta = np.repeat(np.asarray(draw_angles, dtype=float), members)
    n = len(theta)
    normals = np.column_stack((np.cos(theta), np.sin(theta)))
    u = np.column_stack((normals[:, 1], -normals[:, 0]))
    if noise:
        u = u + rng.normal(scale=noise, size=u.shape)
        u /= np.hypot(u[:, 0], u[:, 1])[:, None]
        normals = np.column_stack((-u[:, 1], u[:, 0]))
    mid = rng.uniform(-1.0, 1.0, n)
    half = rng.uniform(0.01, 0.4, n) * (rng.random(n) >= point_share)
    return Slabs(u=u, lo=mid - half, hi=mid + half, normals=normals,
                 angles=normal_angles(normals), edge=np.arange(n), closure_eps=1e-12)


@settings(max_examples=120, deadline=None)
@given(seed=st.integers(0, 2 ** 32 - 1), k=st.integers(3, 6), exact=st.booleans(),
       points=st.sampled_from([0.0, 0.0, 0.3]), noise=st.sampled_from([0.0, 1e-16, 1e-15]),
       search=st.booleans())
def test_random_class_geometries_agree_with_brute(seed, k, exact, points, noise, search):
    """Directions at exact thirds of the circle (ties at 120 degrees) or anywhere."""
    rng = np.random.default_rng(seed)
    if exact:
        base = rng.uniform(0, 2 * math.pi)
        angles = [(base + i * 2 * math.pi / 3) % (2 * math.pi) for i in range(3)]
        angles += list(rng.uniform(0, 2 * math.pi, k - 3))
    else:
        angles = list(rng.uniform(0, 2 * math.pi, k))
    members = rng.integers(1, 9, size=k)
    slabs = _class_slabs(angles, members, rng, points, noise)
    if search:
        old = ties.LIST_FACTOR, ties.LIST_MAX
        ties.LIST_FACTOR, ties.LIST_MAX = 0, 0
        try:
            _agrees(slabs)
        finally:
            ties.LIST_FACTOR, ties.LIST_MAX = old
    else:
        _agrees(slabs)


def test_classes_group_equal_grid_angles_in_increasing_order():
    S = _slabs('triangle', 30)
    C = DirectionClasses(S.angles)
    assert len(C.angles) == 3 and np.all(np.diff(C.angles) > 0)
    for c in range(3):
        assert np.all(S.angles[C.sites(c)] == C.angles[c])
    assert sorted(C.members.tolist()) == list(range(30))


@pytest.mark.parametrize('family', ['triangle', 'hexagon', 'koch_equal'])
def test_the_cost_does_not_grow_with_the_number_of_ties(family):
    """
    Site triples slab-tested stay bounded by the class triples while the ties grow as n^3.

    A class product is either listed (at most LIST_FACTOR times the pairs and thirds one
    radius test visits) or searched (at most about 60 radius tests, then at most LIST_MAX
    triples or the thirds of a few witness pairs slab-tested).  The split triangle of n = 600 ties
    8 * 10^6 triples at 120 degrees, all of which brute tests.
    """
    for n in (150, 300, 600, 1200):
        S = _slabs(family, n)
        stats: dict = {}
        top = math.pi - S.closure_eps
        alpha = 2 * math.pi / 3
        rho, T, R = most_robust_in_band(S, alpha - TIE_BAND, alpha + 2.5 * RHO_TIE + TIE_BAND,
                                        stats)
        assert len(T) and rho == pytest.approx(0.5, abs=1e-12)
        ties_by_normals = AngleIndex(S.angles).count_within(alpha + TIE_BAND)
        assert ties_by_normals >= len(S.angles) ** 3 // 216 and top > alpha
        assert stats['tie_classes'] <= 16
        assert stats['tie_tested'] <= stats['tie_classes'] * (ties.LIST_MAX + 64 * n)
        if n >= 600:
            assert stats['tie_tested'] < ties_by_normals / 20
        assert stats['tie_tests'] <= 60 * stats['tie_searches']


@pytest.mark.parametrize('family', sorted(pg.TIES))
def test_the_sweep_on_the_tie_families_equals_brute(family):
    """The default path, the Python walk and the compiled walk (when built), each as brute."""
    for n in (60, 150):
        V = pg.TIES[family](n, np.random.default_rng(n))
        P = validate_polygon(V)
        rho_ref, optimal, _ = brute_optimal_triples(P.slabs())
        ref = solve(P, algorithm='brute')
        walks = [solve_sweep(P, shortcut=False, kernel=k) for k in ('python', 'auto')]
        for res in [solve(P)] + walks:
            assert res.feasible == (rho_ref > 0)
            assert abs(res.rho_con - rho_ref) <= 1e-12
            if res.feasible:
                assert tuple(res.edges) in {tuple(t) for t in optimal.tolist()}
                assert res.tolerance == pytest.approx(ref.tolerance, rel=1e-9, abs=1e-15)
                pg.verify_grasp(V, res)


@settings(max_examples=150, deadline=None)
@given(seed=st.integers(0, 2 ** 32 - 1), points=st.sampled_from([0.0, 0.0, 0.3]),
       floor=st.sampled_from([None, 0.0, 0.05]), list_max=st.sampled_from([0, 8, 1 << 14]))
def test_the_compiled_search_equals_the_python_search(seed, points, floor, list_max):
    """Same radius, same pairs alive (in the same order), same number of radius tests."""
    kern = pytest.importorskip('grasp3_core._kernels')
    rng = np.random.default_rng(seed)
    base = rng.uniform(0, 2 * math.pi)
    angles = [(base + i * 2 * math.pi / 3 + rng.choice([0.0, 0.1])) % (2 * math.pi)
              for i in range(3)]
    slabs = _class_slabs(angles, rng.integers(1, 40, size=3), rng, points)
    product = ties._Product(slabs, DirectionClasses(slabs.angles), (0, 1, 2))
    floor = float(ties.SLAB_TOL if floor is None else floor)
    old, ties.LIST_MAX = ties.LIST_MAX, list_max
    try:
        lo, pi, pj = product._search(floor)
    finally:
        ties.LIST_MAX = old
    (vp, wp, kp, cp), (vq, wq, kq, cq), (vw, ww, kw, cw) = product.roles
    lo2, pi2, pj2, tests = kern.search_product(vp, wp, kp, cp, vq, wq, kq, cq, vw, ww, kw, cw,
                                               floor, product.r_max, list_max,
                                               ties.RADIUS_RTOL)
    assert lo2 == lo and pi2.tolist() == pi.tolist() and pj2.tolist() == pj.tolist()
    assert tests == product.tests


def test_the_search_runs_without_the_extension(monkeypatch):
    """The Python search is the fallback: with no kernels the choice is the same."""
    monkeypatch.setattr(ties, 'kernels', lambda: None)
    monkeypatch.setattr(ties, 'LIST_FACTOR', 0)
    _agrees(_slabs('hexagon', 72))


@pytest.mark.parametrize('family', FAMILIES)
def test_the_compiled_class_listing_equals_numpys(family):
    """_kernels.band_classes: the same site triples kept, class triples and alpha_max."""
    pytest.importorskip('grasp3_core._kernels')
    S = _slabs(family, 90)
    classes = DirectionClasses(S.angles)
    top = math.pi - S.closure_eps
    rho_ref, optimal, _ = brute_optimal_triples(S)
    alpha = (float(alpha_max_of_angles(*S.angles[list(optimal[0])])) if len(optimal)
             else 2 * math.pi / 3)
    for lo, hi in [(alpha - TIE_BAND, alpha + 1e-11), (2.0, 2.6), (2.5, top)]:
        for band in ties._sub_bands(classes, lo, min(hi, top), top):
            got = []
            for listing in (ties._compiled_band, ties._numpy_band):
                st = {'tie_classes': 0, 'tie_tested': 0}
                parts = list(listing(S, classes, band, st))
                T = np.concatenate([p[0] for p in parts]) if parts else np.zeros((0, 3))
                a = np.concatenate([p[1] for p in parts]) if parts else np.zeros(0)
                C = np.concatenate([p[2] for p in parts]) if parts else np.zeros((0, 3))
                b = np.concatenate([p[3] for p in parts]) if parts else np.zeros(0)
                o = np.lexsort(T.T[::-1]) if len(T) else np.zeros(0, dtype=int)
                q = np.lexsort(C.T[::-1]) if len(C) else np.zeros(0, dtype=int)
                got.append((T[o], a[o], C[q], b[q], st))
            (T1, a1, C1, b1, s1), (T2, a2, C2, b2, s2) = got
            assert np.array_equal(T1, T2) and np.array_equal(a1, a2)
            assert np.array_equal(C1, C2) and np.array_equal(b1, b2) and s1 == s2
