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
Forbidden regions (paper, section VI.A): keep-out polygons and a finger radius.

The reference is the definition itself: every triple of feasible sites
(sub-segments or points of edges) is enumerated with the exhaustive solver;
the sweep over the same sites (O(k^2 log k)) must agree, and the returned
grasp must touch only feasible boundary.
"""

from __future__ import annotations

import math

from grasp3_core import InvalidKeepOutError, plan, solve, validate_polygon
from grasp3_core.plan import PlanOptions
from grasp3_core.polygon.sites import feasible_sites
from grasp3_core.three_finger.brute import brute_optimal_triples
from grasp3_core.three_finger.sweep import sweep_optimal_triples
import numpy as np
import polygons as pg
import pytest
import shapely


def _square(c, s):
    c = np.asarray(c, dtype=float)
    return c + s * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1.0]])


def _random_case(rng):
    n = int(rng.integers(3, 12))
    V = (pg.random_star, pg.random_convex, pg.random_simple)[int(rng.integers(3))](rng, max(n, 4))
    keep = [_square(rng.uniform(-1, 1, 2), rng.uniform(0.05, 0.5))
            for _ in range(int(rng.integers(0, 4)))]
    L = np.hypot(*(np.roll(V, -1, axis=0) - V).T)
    R = float(rng.choice([0.0, rng.uniform(0, 0.3), L[rng.integers(len(L))] / 2]))
    return V, keep, R


def _contact_ok(V, keep, R, res, tol=1e-9):
    """Every contact avoids the keep-outs and stays R from its edge's ends."""
    n = len(V)
    holes = shapely.unary_union([shapely.Polygon(k) for k in keep]) if keep else None
    for e, p in zip(res.edges, res.contacts):
        a, b = V[e], V[(e + 1) % n]
        L = float(np.hypot(*(b - a)))
        t = float((p - a) @ (b - a)) / L
        assert R - tol <= t <= L - R + tol, f'contact on edge {e} is {t} from its start (R={R})'
        if holes is not None:
            assert not holes.covers(shapely.Point(p)), (
                f'contact {p} on edge {e} lies in a keep-out polygon')


@pytest.mark.parametrize('block', range(6))
def test_sweep_over_sites_equals_the_enumeration_of_site_triples(block):
    rng = np.random.default_rng([55, block])
    checked = 0
    for _ in range(100):
        V, keep, R = _random_case(rng)
        P = validate_polygon(V)
        S = feasible_sites(P, keep, R)
        ref, optimal, _ = brute_optimal_triples(S)
        optimal = {tuple(t) for t in optimal.tolist()}
        for shortcut in (False, True):
            rho, T, _ = sweep_optimal_triples(S, shortcut=shortcut)
            assert abs(rho - ref) <= 1e-9, (V.tolist(), keep, R)
            if len(T):
                assert tuple(T[0]) in optimal
        res = solve(P, keep_out=keep, finger_radius=R)
        assert abs(res.rho_con - ref) <= 1e-9
        if res.feasible:
            _contact_ok(P.vertices, keep, R, res)
        checked += 1
    assert checked == 100


@pytest.mark.parametrize('n', [3, 5, 6, 7, 9, 12])
def test_finger_radius_of_half_an_edge_leaves_the_midpoints_of_a_regular_polygon(n):
    """Every site is a point; all their normal lines meet at the centre: tolerance 0."""
    V = pg.regular(n)
    R = math.hypot(*(V[1] - V[0])) / 2
    P = validate_polygon(V)
    S = feasible_sites(P, [], R)
    assert np.all(S.lo == S.hi) and len(S.lo) == n
    for algorithm in ('sweep', 'brute'):
        res = solve(P, finger_radius=R, algorithm=algorithm)
        assert res.rho_con == pytest.approx(pg.regular_rho_star(n), abs=1e-12)
        assert res.tolerance == 0.0
        assert np.allclose(res.center, 0, atol=1e-9)
        mids = 0.5 * (V + np.roll(V, -1, axis=0))
        assert np.allclose(res.contacts, mids[list(res.edges)], atol=1e-9)


def test_finger_radius_larger_than_half_every_edge_leaves_no_grasp():
    V = pg.regular(6)
    assert not solve(V, finger_radius=0.51).feasible
    assert solve(V, finger_radius=0.49).feasible


def test_keep_out_over_an_optimal_contact_moves_the_grasp():
    V = pg.regular(3, r=1.0)
    free = solve(V)
    p = free.contacts[0]
    keep = [_square(p, 0.05)]
    res = solve(V, keep_out=keep)
    assert res.feasible and res.rho_con == pytest.approx(0.5)
    _contact_ok(V, keep, 0.0, res)
    assert not np.allclose(res.contacts, free.contacts)


def test_keep_out_covering_an_edge_removes_it():
    V = pg.regular(6)
    e0 = 0.5 * (V[0] + V[1])
    keep = [_square(e0, 0.6)]
    P = validate_polygon(V)
    S = feasible_sites(P, keep)
    assert 0 not in S.edge.tolist()
    res = solve(P, keep_out=keep)
    assert 0 not in res.edges


def test_bad_keep_out_and_radius_are_specific_errors():
    V = pg.regular(5)
    with pytest.raises(InvalidKeepOutError, match='keep-out polygon 1: edges 0 and 2 cross'):
        solve(V, keep_out=[_square((0, 0), 0.1), [[0, 0], [1, 1], [1, 0], [0, 1]]])
    with pytest.raises(InvalidKeepOutError, match='finger radius must be a finite number >= 0'):
        solve(V, finger_radius=-1)
    with pytest.raises(InvalidKeepOutError, match='finger radius'):
        solve(V, finger_radius=float('nan'))


def test_sites_timing_case_k_200_runs_and_agrees():
    """Sweep equals brute on k = 200 sites (a 100-gon, every edge cut in two by keep-outs)."""
    rng = np.random.default_rng(3)
    V = pg.random_star(rng, 100)
    mids = 0.5 * (V + np.roll(V, -1, axis=0))
    keep = [_square(m, 1e-3) for m in mids]
    P = validate_polygon(V)
    S = feasible_sites(P, keep)
    assert len(S.lo) == 200
    p = plan(P, PlanOptions(keep_out=keep))
    ref, _, _ = brute_optimal_triples(S)
    assert p.best.rho_con == pytest.approx(ref, abs=1e-9)
