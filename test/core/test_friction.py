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
Friction (paper, section III): cone wrenches, the exact hull quality, the paper's bound, ours.

The direct computation is :func:`hull_quality` (facet enumeration), itself
checked against a refined dense sampling of the support function.  Random
force-closure triples are generated directly (normals, signed distances
``t_i = (p_i - c)·n_i``) and taken from real grasps of random polygons.
"""

import math

from grasp3_core import Grasp3Error, plan, PlanOptions, solve, validate_polygon
from grasp3_core.geometry.metrics import alpha_max_of_angles, equilibrium_forces, rho_con_of_alpha
from grasp3_core.geometry.wrenches import grasp_epsilon
from grasp3_core.three_finger.friction import (closure_lower_bound, cone_wrenches,
                                               friction_quality, FrictionQuality, hull_quality,
                                               InvalidParameterError, paper_bound,
                                               printed_paper_bound, support_function)
from hypothesis import assume, given, settings
from hypothesis import strategies as st
import numpy as np
from polygons import random_convex, random_star, regular, transform
import pytest

REL = 1e-9


def sin_atan(mu):
    return mu / math.sqrt(1 + mu * mu)


def equilateral(r=1.0, phase=0.0):
    """Contacts at distance r from the origin, inner normals pointing at it, 120° apart."""
    t = phase + np.radians([90, 210, 330])
    n = -np.column_stack((np.cos(t), np.sin(t)))
    return -r * n, n, np.zeros(2)


def random_triple(rng, mixed=False, min_gap=1e-2):
    """
    Draw a force-closure triple: normals with alpha_max < pi - min_gap, lines through c.

    ``t_i = (p_i - c)·n_i`` is negative (c on the inner side of every contact)
    unless ``mixed``, where each sign is random.
    """
    while True:
        th = rng.uniform(0, 2 * math.pi, 3)
        if alpha_max_of_angles(*th) < math.pi - min_gap:
            break
    n = np.column_stack((np.cos(th), np.sin(th)))
    t = -rng.uniform(0.05, 2.0, 3)
    if mixed:
        t *= rng.choice([-1, 1], 3)
    c = rng.uniform(-3, 3, 2)
    return c + t[:, None] * n, n, c


def rho_of(n):
    return float(rho_con_of_alpha(alpha_max_of_angles(*np.arctan2(n[:, 1], n[:, 0]))))


def arms(P, n, c):
    return np.einsum('ij,ij->i', P - c, n)


def quality(P, n, c, mu, L=1.0):
    return hull_quality(cone_wrenches(P, n, c, mu, L))


def fibonacci_sphere(m):
    i = np.arange(m) + 0.5
    phi, th = np.arccos(1 - 2 * i / m), math.pi * (1 + 5 ** 0.5) * i
    return np.column_stack((np.cos(th) * np.sin(phi), np.sin(th) * np.sin(phi), np.cos(phi)))


def sampled_min_support(W, rng, rounds=10):
    """
    Minimise h(z) over unit z by dense sampling, refined around the best directions.

    Never below the true minimum (every sample is a real direction).
    """
    Z = fibonacci_sphere(20000)
    best = Z[np.argsort(support_function(W, Z))[:6]]
    r = 0.05
    for _ in range(rounds):
        C = np.concatenate([b + r * rng.normal(size=(1500, 3)) for b in best] + [best])
        C /= np.linalg.norm(C, axis=1)[:, None]
        best = C[np.argsort(support_function(W, C))[:6]]
        r /= 3
    return float(support_function(W, best).min())


@pytest.fixture(scope='module')
def triples():
    rng = np.random.default_rng(20240605)
    return [random_triple(rng, mixed=(i % 2 == 1)) for i in range(2000)]


@pytest.fixture(scope='module')
def real_grasps():
    rng = np.random.default_rng(7)
    out = []
    for i in range(300):
        V = random_star(rng, 9) if i % 2 else random_convex(rng, 9)
        r = solve(V)
        if r.feasible:
            out.append(r)
    assert len(out) > 50
    return out


# --- the cone wrenches and the corrected formula -----------------------------

@pytest.mark.parametrize('mu', [1e-3, 0.1, 0.5, 1.0, 3.0, 10.0])
@pytest.mark.parametrize('d', [0.3, 1.0, 2.5])
def test_cone_edge_torque_is_sin_atan_mu_times_distance(mu, d):
    P, n, c = equilateral(d)
    W = cone_wrenches(P, n, c, mu)
    assert W.shape == (6, 3)
    np.testing.assert_allclose(np.linalg.norm(W[:, :2], axis=1), 1.0, rtol=1e-12)
    np.testing.assert_allclose(np.abs(W[:, 2]), d * sin_atan(mu), rtol=1e-12)
    # the forces make the angle atan(mu) with the normal
    cosines = np.einsum('ij,ij->i', W[:, :2], np.repeat(n, 2, axis=0))
    np.testing.assert_allclose(cosines, math.cos(math.atan(mu)), rtol=1e-12)


@pytest.mark.parametrize('mu', [1e-3, 0.2, 1.0, 7.0])
def test_corrected_paper_bound_is_min_distance_times_sin_atan_mu_over_L(mu):
    P = np.array([[1.0, 0.0], [0.0, 2.0], [-3.0, 0.0]])
    c = np.zeros(2)
    assert paper_bound(P, c, mu) == pytest.approx(math.sin(math.atan(mu)), rel=1e-14)
    assert paper_bound(P, c, mu, torque_length=4.0) == pytest.approx(
        math.sin(math.atan(mu)) / 4, rel=1e-14)
    assert printed_paper_bound(P, c, mu) == pytest.approx(mu / math.sqrt(1 + mu), rel=1e-14)


@pytest.mark.parametrize('mu, r', [(0.01, 0.5), (0.01, 1.0), (0.1, 1.0), (0.3, 0.5),
                                   (0.5, 1.0), (2.0, 0.5), (5.0, 0.5)])
def test_equal_distances_exact_quality_is_the_corrected_bound_not_the_printed_one(mu, r):
    # all |p_i - c| = r: the top facet is horizontal at height r sin(atan mu), and is the
    # nearest facet for these (mu, r)
    P, n, c = equilateral(r, phase=0.3)
    q = quality(P, n, c, mu)
    assert q == pytest.approx(paper_bound(P, c, mu), rel=1e-12)
    printed = printed_paper_bound(P, c, mu)
    # mu/sqrt(1+mu) vs mu/sqrt(1+mu^2): the exact quality is off the printed formula
    assert printed / q == pytest.approx(math.sqrt((1 + mu * mu) / (1 + mu)), rel=1e-12)
    assert abs(printed / q - 1) > 2e-3
    if mu > 1:
        assert printed > 1.1 * q   # as printed it is not even a lower bound


# --- hull_quality: the direct computation ------------------------------------

def test_hull_quality_matches_refined_dense_sampling_of_the_support_function():
    rng = np.random.default_rng(3)
    for i in range(60):
        if i % 3 == 0:
            P, n, c = random_triple(rng, mixed=bool(i % 2))
            W = cone_wrenches(P, n, c, float(np.exp(rng.uniform(-4, 2.3))))
        else:
            W = rng.normal(size=(int(rng.integers(4, 9)), 3)) + rng.normal(scale=0.5, size=3)
        q = hull_quality(W)
        s = sampled_min_support(W, rng)
        # sampling only overestimates the minimum; refinement brings it within 1e-4
        assert q <= s + 1e-12
        assert s - q < 1e-4 * max(1.0, abs(q)), (i, q, s)


def test_hull_quality_octahedron_and_cube_inradii():
    octa = np.vstack((np.eye(3), -np.eye(3)))
    assert hull_quality(octa) == pytest.approx(1 / math.sqrt(3), rel=1e-14)
    cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    assert hull_quality(cube * 2) == pytest.approx(2.0, rel=1e-14)
    assert hull_quality(cube + [0.5, 0, 0]) == pytest.approx(0.5, rel=1e-14)


def test_hull_quality_is_minus_the_distance_when_the_origin_is_outside():
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    assert hull_quality(cube + [2, 0, 0]) == pytest.approx(-2.0, rel=1e-14)       # facet
    assert hull_quality(cube + [2, 3, 0]) == pytest.approx(-math.hypot(2, 3))      # edge
    assert hull_quality(cube + [1, 1, 1]) == pytest.approx(-math.sqrt(3))          # vertex


def test_origin_on_the_boundary_has_quality_zero():
    cube = np.array([[x, y, z] for x in (0, 1) for y in (-1, 1) for z in (-1, 1)], float)
    assert abs(hull_quality(cube)) < 1e-15


@pytest.mark.parametrize('W, expected', [
    ([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], 0.0),     # flat, origin inside: 0
    ([[1, 0, 1], [-1, 0, 1], [0, 1, 1], [0, -1, 1]], -1.0),    # flat, 1 above it
    ([[1, 1, 0], [3, 3, 0]], -math.sqrt(2)),                    # a segment
    ([[-1, 1, 0], [1, 1, 0]], -1.0),                            # foot inside the segment
    ([[0, 0, 2]], -2.0),                                        # one point
    ([[0, 0, 2]] * 4 + [[0, 0, 3]], -2.0),                      # repeated points
    ([[0, 0, 0], [1, 2, 3]], 0.0),                              # origin is a point
])
def test_hull_quality_of_sets_without_interior(W, expected):
    assert hull_quality(W) == pytest.approx(expected, abs=1e-14)


def test_hull_quality_with_coplanar_points_on_facets():
    # a cube with extra points on its faces and edges: same inradius
    cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    extra = np.array([[0, 0, 1], [1, 0, 0], [0.5, 1, 1], [-1, -1, 0.2]], float)
    assert hull_quality(np.vstack((cube, extra))) == pytest.approx(1.0, rel=1e-13)


# --- the paper's claim, and where it holds -----------------------------------

def test_paper_bound_holds_for_small_mu_when_mu_min_distance_is_below_rho_con(triples):
    """
    Check the corrected paper bound where it is claimed to hold.

    The corrected bound <= Q whenever mu min|p_i - c| / L <= rho_con with the centre on the
    inner side of every contacted edge line, 0.1 rho_con otherwise (smallest failures seen in
    8000 triples: 1.79 rho_con and 0.20 rho_con).
    """
    checked = 0
    for k, (P, n, c) in enumerate(triples):
        rho, dmin = rho_of(n), float(np.min(np.abs(arms(P, n, c))))
        same = k % 2 == 0
        limit = rho if same else 0.1 * rho
        for mu in (1e-3, 3e-3, 1e-2, 3e-2, 1e-1):
            if mu * dmin <= limit:
                assert paper_bound(P, c, mu) <= quality(P, n, c, mu) * (1 + REL), (k, mu)
                checked += 1
    assert checked > 6000


def test_paper_bound_holds_on_real_grasps_for_small_mu(real_grasps):
    for r in real_grasps:
        L = float(np.max(np.linalg.norm(r.vertices - r.center, axis=1)))   # part radius
        dmin = float(np.min(np.linalg.norm(r.contacts - r.center, axis=1)))
        for mu in (1e-3, 1e-2, 1e-1):
            fq = friction_quality(r, mu, torque_length=L)
            assert fq.lower_bound <= fq.quality * (1 + REL)
            if mu * dmin / L <= 0.1 * r.rho_con:
                assert fq.paper_bound <= fq.quality * (1 + REL)


def test_paper_bound_is_guaranteed_below_the_threshold_from_B1(triples):
    # same-sign t_i: B1 >= paper bound iff mu <= rho sqrt(T^2 - t_min^2) / (t_min T)
    for P, n, c in triples[::2]:
        t = np.abs(arms(P, n, c))
        T, tmin, rho = float(equilibrium_forces(n) @ t), float(t.min()), rho_of(n)
        mu = rho * math.sqrt(max(T * T - tmin * tmin, 0.0)) / (tmin * T)
        if mu > 0:
            assert paper_bound(P, c, mu) <= closure_lower_bound(P, n, c, mu) * (1 + 1e-9)
            assert paper_bound(P, c, mu) <= quality(P, n, c, mu) * (1 + REL)


def test_paper_bound_fails_for_large_mu_equilateral_at_mu_one():
    P, n, c = equilateral(1.0)
    q = quality(P, n, c, 1.0)
    assert q == pytest.approx(0.6612248329466448, rel=1e-9)   # side facets, not the top one
    assert paper_bound(P, c, 1.0) == pytest.approx(1 / math.sqrt(2))
    assert paper_bound(P, c, 1.0) > q * 1.06


def test_paper_bound_fails_even_for_mu_001_when_rho_con_is_small():
    # normals at 118°, -22.5°, 158.2° (alpha_max = 179.3°, rho_con = 0.0061), centre inside:
    # "mu sufficiently small" means mu |p_i - c| / L small against rho_con
    th = np.radians([118.0, -22.5, 158.2])
    n = np.column_stack((np.cos(th), np.sin(th)))
    P, c = np.array([-2.0, -1.6, -1.8])[:, None] * n, np.zeros(2)
    assert paper_bound(P, c, 1e-3) <= quality(P, n, c, 1e-3)
    mu = 0.01
    q = quality(P, n, c, mu)
    assert paper_bound(P, c, mu) > 1.15 * q
    assert 0 < closure_lower_bound(P, n, c, mu) <= q


# --- our bound ---------------------------------------------------------------

def test_rigorous_bound_never_exceeds_q_for_mu_up_to_10(triples):
    rng = np.random.default_rng(11)
    ratios = []
    for P, n, c in triples:
        for mu in np.exp(rng.uniform(math.log(1e-4), math.log(10.0), 3)):
            q, b = quality(P, n, c, mu), closure_lower_bound(P, n, c, mu)
            assert 0 <= b <= q * (1 + REL), (P, n, c, mu)
            ratios.append(b / q)
    assert len(ratios) == 6000
    assert np.median(ratios) > 0.4


@pytest.mark.parametrize('mu, median_at_least', [(1e-3, 0.99), (1e-2, 0.95), (0.1, 0.7),
                                                 (1.0, 0.25), (10.0, 0.7)])
def test_rigorous_bound_is_tight_for_small_mu_and_useful_for_large(triples, mu, median_at_least):
    r = [closure_lower_bound(P, n, c, mu) / quality(P, n, c, mu) for P, n, c in triples[:400]]
    assert np.median(r) >= median_at_least


def test_rigorous_bound_is_asymptotically_the_top_facet_height():
    # Q = sin(atan mu) sum f_i |t_i| / L + O(mu^2), and the bound has the same limit
    rng = np.random.default_rng(5)
    for i in range(100):
        P, n, c = random_triple(rng, mixed=bool(i % 2))
        mu = 1e-6
        top = sin_atan(mu) * float(equilibrium_forces(n) @ np.abs(arms(P, n, c)))
        assert quality(P, n, c, mu) == pytest.approx(top, rel=1e-3)
        assert closure_lower_bound(P, n, c, mu) == pytest.approx(top, rel=1e-3)


# --- how Q depends on mu -----------------------------------------------------

def test_q_tends_to_zero_with_mu_below_sin_atan_mu_max_distance(triples):
    for P, n, c in triples[:200]:
        dmax = float(np.max(np.abs(arms(P, n, c))))
        for mu in (1e-1, 1e-3, 1e-6, 1e-9):
            q = quality(P, n, c, mu)
            assert 0 < q <= sin_atan(mu) * dmax * (1 + REL)   # h of the pure torque direction


def test_q_increases_with_mu_while_mu_max_distance_is_below_half_rho_con(triples):
    """Observed first decrease at mu max|t_i| / L = 0.89 rho_con; tested up to 0.5 rho_con."""
    mus = np.geomspace(1e-4, 10.0, 40)
    for P, n, c in triples[:300]:
        limit = 0.5 * rho_of(n) / float(np.max(np.abs(arms(P, n, c))))
        q = [quality(P, n, c, mu) for mu in mus if mu <= limit]
        assert np.all(np.diff(q) >= -1e-13 * max(q)), (P, n, c)


def test_q_is_not_monotone_in_mu_equilateral_dips_at_sixty_degree_cones():
    # at mu = tan 60° neighbouring cone edges coincide in force: the force section is a
    # triangle of inradius 1/2, so Q <= 1/2 < Q(mu = 0.9)
    P, n, c = equilateral(1.0)
    q09, q60 = quality(P, n, c, 0.9), quality(P, n, c, math.tan(math.radians(60)))
    assert q60 <= 0.5 + 1e-12
    assert q09 > 0.66


# --- invariances -------------------------------------------------------------

def test_quality_and_bounds_are_invariant_under_rigid_motions(triples):
    rng = np.random.default_rng(9)
    for P, n, c in triples[:300]:
        mu = float(np.exp(rng.uniform(-5, 2)))
        ang, shift = rng.uniform(0, 2 * math.pi), rng.uniform(-10, 10, 2)
        R = np.array([[math.cos(ang), -math.sin(ang)], [math.sin(ang), math.cos(ang)]])
        P2, n2, c2 = P @ R.T + shift, n @ R.T, c @ R.T + shift
        for f in (quality, closure_lower_bound):
            assert f(P2, n2, c2, mu) == pytest.approx(f(P, n, c, mu), rel=1e-9, abs=1e-13)
        assert paper_bound(P2, c2, mu) == pytest.approx(paper_bound(P, c, mu), rel=1e-12)


def test_quality_and_bounds_are_invariant_under_scaling_with_torque_length(triples):
    rng = np.random.default_rng(10)
    for P, n, c in triples[:300]:
        mu, k, L = float(np.exp(rng.uniform(-5, 2))), float(rng.uniform(0.01, 100)), 0.7
        for f in (quality, closure_lower_bound):
            assert f(k * P, n, k * c, mu, k * L) == pytest.approx(f(P, n, c, mu, L), rel=1e-9)
        assert paper_bound(k * P, k * c, mu, k * L) == pytest.approx(paper_bound(P, c, mu, L))


def test_friction_quality_of_a_transformed_polygon_is_unchanged():
    V = regular(7, phase=0.2)
    r1 = solve(V)
    r2 = solve(transform(V, angle=1.1, shift=(4.0, -2.0)) * 3.0)
    f1, f2 = friction_quality(r1, 0.4, 1.0), friction_quality(r2, 0.4, 3.0)
    for name in ('quality', 'paper_bound', 'lower_bound'):
        assert getattr(f2, name) == pytest.approx(getattr(f1, name), rel=1e-9)


# --- the grasp-level API and its errors --------------------------------------

def test_friction_quality_reports_all_fields_of_a_real_grasp(real_grasps):
    r = real_grasps[0]
    fq = friction_quality(r, 0.2, torque_length=2.0)
    assert isinstance(fq, FrictionQuality)
    assert (fq.mu, fq.torque_length) == (0.2, 2.0)
    W = cone_wrenches(r.contacts, r.normals, r.center, 0.2, 2.0)
    assert fq.quality == hull_quality(W)
    assert fq.paper_bound == paper_bound(r.contacts, r.center, 0.2, 2.0)
    assert 0 < fq.lower_bound <= fq.quality
    assert set(fq.to_dict()) == {'mu', 'quality', 'paper_bound', 'lower_bound', 'torque_length',
                                 'epsilon'}
    assert fq.epsilon == grasp_epsilon(r.vertices, r.contacts, r.normals, 0.2)
    with pytest.raises(AttributeError):
        fq.mu = 1.0   # frozen


def test_friction_quality_of_an_infeasible_result_is_none():
    r = solve([[0, 0], [2, 0], [2, 1], [0, 1]])
    assert not r.feasible
    assert friction_quality(r, 0.5) is None


@pytest.mark.parametrize('mu', [0.0, -0.1, float('nan'), float('inf'), -float('inf')])
def test_mu_must_be_finite_and_positive(mu):
    r = solve(regular(5))
    with pytest.raises(InvalidParameterError, match=r'mu must be finite and > 0'):
        friction_quality(r, mu)
    with pytest.raises(InvalidParameterError, match=r'mu must be finite and > 0'):
        cone_wrenches(*equilateral(), mu)
    with pytest.raises(InvalidParameterError, match=r'mu must be finite and > 0'):
        paper_bound(equilateral()[0], [0, 0], mu)


def test_invalid_parameters_are_grasp3_errors_and_value_errors():
    assert issubclass(InvalidParameterError, Grasp3Error)
    assert issubclass(InvalidParameterError, ValueError)
    with pytest.raises(InvalidParameterError, match='mu must be a number'):
        friction_quality(solve(regular(5)), 'abc')
    with pytest.raises(InvalidParameterError, match='torque_length must be finite and > 0'):
        friction_quality(solve([[0, 0], [2, 0], [2, 1], [0, 1]]), 0.5, torque_length=0.0)


def test_bad_shapes_and_non_concurrent_contacts_are_rejected():
    P, n, c = equilateral()
    with pytest.raises(InvalidParameterError, match=r'normals must have shape \(3, 2\)'):
        cone_wrenches(P, n[:2], c, 0.5)
    with pytest.raises(InvalidParameterError, match=r'wrenches must have shape \(k, 3\)'):
        hull_quality(np.zeros((4, 2)))
    with pytest.raises(InvalidParameterError, match='not concurrent'):
        closure_lower_bound(P + [[0.1, 0], [0, 0], [0, 0]], n, c, 0.5)
    th = np.radians([0, 90, 180])
    flat = np.column_stack((np.cos(th), np.sin(th)))
    with pytest.raises(InvalidParameterError, match='not force closure'):
        closure_lower_bound(-flat, flat, c, 0.5)


# --- robust for every valid torque length ----------------------------------------------

@settings(max_examples=400, deadline=None)
@given(st.integers(0, 2 ** 32 - 1), st.floats(-6, 6), st.floats(-2, 0.5), st.floats(-3, 3))
def test_the_guaranteed_bound_never_exceeds_the_quality_over_the_valid_torque_lengths(
        seed, log_ratio, log_mu, log_scale):
    rng = np.random.default_rng(seed)
    P = (random_convex(rng, int(rng.integers(5, 12))) if seed % 2
         else random_star(rng, int(rng.integers(6, 14))))
    P = P * 10 ** log_scale + rng.uniform(-1, 1, 2) * 10 ** rng.uniform(-2, 3)
    r = solve(P)
    assume(r.feasible)
    L = validate_polygon(P).scale * 10 ** log_ratio
    fq = friction_quality(r, 10 ** log_mu, L)
    assert math.isfinite(fq.quality) and math.isfinite(fq.lower_bound)
    assert 0 <= fq.lower_bound <= fq.quality + 1e-12


@pytest.mark.parametrize('ratio', [1e-300, 1e-7, 2e6, 1e300])
def test_a_torque_length_outside_the_valid_range_is_refused(ratio):
    P = regular(5, r=0.05)
    with pytest.raises(InvalidParameterError,
                       match=r'torque_length .* is outside 1e-06\.\.1e\+06'):
        plan(P, PlanOptions(mu=0.3, torque_length=0.05 * ratio))
    with pytest.raises(InvalidParameterError, match='outside'):
        friction_quality(solve(P), 0.3, 0.05 * ratio)
