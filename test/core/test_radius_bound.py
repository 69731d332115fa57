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
The tie-break as a branch and bound on the radius (docs/sweep.md, "Radius bound").

Claims: a triple's inscribed radius never exceeds its smallest half-width;
pruning by that bound chooses what exhaustive testing chooses whenever it
says it is exact, and says so unless a skipped tie could have moved the
choice (a case where skipping without the check is wrong is shown); the
shortcut listed in levels of sites (widest first) equals brute on the
adversarial families and on parts with few edge directions, and on the
lattice strip and the Koch snowflake it slab-tests a small part of the
120-degree ties; the vectorised crossing count equals the lines' count.
"""

from __future__ import annotations

from dataclasses import replace
import math

from grasp3_core import validate_polygon
from grasp3_core.geometry.metrics import alpha_max_of_angles
from grasp3_core.geometry.slabs import slab_triple_fit
from grasp3_core.three_finger import arrangement, shortcut, sweep, triples
from grasp3_core.three_finger.brute import all_triples, brute_optimal_triples
from grasp3_core.three_finger.triples import (AngleIndex, BestTriples, radius_caps,
                                              select_optimal)
import numpy as np
import polygons as pg
import pytest

TIE = 1e-12     # RHO_TIE


def _grid(rng: np.random.Generator, n: int, step: int) -> np.ndarray:
    """Make a star polygon with vertices on rays every ``step`` degrees, radii 1..3 in halves."""
    while True:
        t = np.sort(rng.choice(np.arange(0, 360, step), size=min(n, 360 // step), replace=False))
        r = rng.integers(1, 4, size=len(t))
        V = np.round(np.column_stack((r * np.cos(t * math.pi / 180),
                                      r * np.sin(t * math.pi / 180))) * 2) / 2
        if pg.is_simple_polygon(V) and len(np.unique(V, axis=0)) == len(V):
            return V


@pytest.mark.parametrize('family', ['lattice', 'koch', 'sawtooth', 'twoopt', 'comb'])
def test_the_radius_never_exceeds_the_smallest_half_width(family):
    S = validate_polygon(pg.ADVERSARIAL[family](40, np.random.default_rng(2))).slabs()
    T = np.concatenate(list(all_triples(len(S.lo))))
    T = T[alpha_max_of_angles(*S.angles[T.T]) < math.pi - S.closure_eps]  # pairwise not parallel
    fit = slab_triple_fit(S, T[:, 0], T[:, 1], T[:, 2])
    cap = radius_caps(S, T)
    assert np.all(fit.radius <= cap)
    assert np.any(fit.radius[fit.feasible] == cap[fit.feasible])    # the bound is attained


class _Table:
    """A synthetic tie-break: per triple an alpha_max, a radius (0: infeasible) and a bound."""

    def __init__(self, rng: np.random.Generator, n: int):
        self.T = np.concatenate(list(all_triples(n)))
        m = len(self.T)
        level = rng.choice([2 * math.pi / 3, 2.2, 2.5], size=m, p=[0.6, 0.3, 0.1])
        self.alpha = level + rng.integers(-3, 4, size=m) * 1e-12       # ties within RHO_TIE
        self.R = np.where(rng.random(m) < 0.3, rng.choice([0.1, 0.2, 0.5, 1.0], size=m), 0.0)
        self.cap = np.where(rng.random(m) < 0.5, self.R,
                            self.R + rng.choice([0.05, 0.3, 2.0], size=m))
        self.key = {tuple(t): i for i, t in enumerate(self.T.tolist())}

    def rows(self, T: np.ndarray) -> np.ndarray:
        return np.array([self.key[tuple(t)] for t in T.tolist()], dtype=np.int64)

    def patch(self, monkeypatch, S):
        """Make BestTriples read this table: edge i's 'angle' is i."""
        monkeypatch.setattr(triples, 'alpha_max_of_angles',
                            lambda a, b, c: self.alpha[self.rows(np.column_stack(
                                (a, b, c)).astype(np.int64))])
        monkeypatch.setattr(triples, 'slab_chebyshev_radius',
                            lambda s, i, j, k: self.R[self.rows(np.column_stack((i, j, k)))])
        monkeypatch.setattr(triples, 'radius_caps', lambda s, T: self.cap[self.rows(T)])
        return replace(S, angles=np.arange(len(S.lo), dtype=float))

    def truth(self):
        rho = np.cos(self.alpha / 2)
        ok = (self.R > 1e-9) & (self.alpha < math.pi - 1e-12)
        T, rho, R = self.T[ok], rho[ok], self.R[ok]
        return tuple(T[select_optimal(T, rho, R)[0]]), float(rho.max())


def _feed(best: BestTriples, S, chunks) -> BestTriples:
    for T in chunks:
        best.add(S, T)
    return best


def test_pruning_chooses_what_testing_all_chooses_when_it_says_exact(monkeypatch):
    monkeypatch.setattr(triples, '_PROBE', 2)
    S0 = validate_polygon(pg.regular(11)).slabs()
    inexact = 0
    for seed in range(300):
        rng = np.random.default_rng(seed)
        table = _Table(rng, 11)
        S = table.patch(monkeypatch, S0)
        order = rng.permutation(len(table.T))
        cuts = np.sort(rng.choice(np.arange(1, len(order)), size=6, replace=False))
        chunks = [table.T[c] for c in np.split(order, cuts)]
        want, rho_star = table.truth()
        full = _feed(BestTriples(prune=False), S, chunks)
        assert full.exact and tuple(full.result()[1][0]) == want
        pruned = _feed(BestTriples(), S, chunks)
        assert pruned.tested < full.tested
        if pruned.exact:
            rho, T, _ = pruned.result()
            assert tuple(T[0]) == want, seed
            assert rho_star - TIE <= rho <= rho_star        # a skipped tie may sit above it
        else:
            inexact += 1
    # ties spread over 6e-12 here, wider than RHO_TIE: the check sends the caller back often,
    # but not for most tables
    assert inexact < 150


def test_a_skipped_tie_that_moves_the_choice_is_caught(monkeypatch):
    """
    Triple s (rho 0.5, radius 1) is kept first; t (rho 0.5 + 0.9e-12, bound 0.5) skipped for it.

    u (rho 0.5 + 1.8e-12, radius 0.1) then drops s out of the ties; t, feasible with radius 0.4,
    would have been the choice.  Pruned, u is chosen, and ``exact`` is False.
    """
    S0 = validate_polygon(pg.regular(5)).slabs()
    table = _Table(np.random.default_rng(0), 5)
    s, t, u = (0, 1, 2), (0, 1, 3), (0, 1, 4)
    table.alpha[:] = 2.5
    table.R[:] = 0.0
    table.cap[:] = 0.0
    for tri, rho, R, cap in ((s, 0.5, 1.0, 1.0), (t, 0.5 + 0.9e-12, 0.4, 0.5),
                             (u, 0.5 + 1.8e-12, 0.1, 2.0)):
        i = table.key[tri]
        table.alpha[i] = 2 * math.acos(rho)
        table.R[i], table.cap[i] = R, cap
    rhos = np.cos(table.alpha / 2)
    assert rhos[table.key[t]] > rhos[table.key[s]] >= rhos[table.key[t]] - TIE
    assert rhos[table.key[u]] - TIE > rhos[table.key[s]]
    S = table.patch(monkeypatch, S0)
    chunks = [np.array([s]), np.array([t]), np.array([u])]
    assert table.truth()[0] == t
    pruned = _feed(BestTriples(), S, chunks)
    assert tuple(pruned.result()[1][0]) == u and not pruned.exact
    assert tuple(_feed(BestTriples(prune=False), S, chunks).result()[1][0]) == t


FEW_DIRECTIONS = {
    'grid30': lambda n, rng: _grid(rng, n, 30),
    'grid15': lambda n, rng: _grid(rng, n, 15),
    'regular': lambda n, rng: pg.regular(n),
}


@pytest.mark.parametrize('family', sorted(pg.ADVERSARIAL) + sorted(FEW_DIRECTIONS))
def test_the_shortcut_in_levels_equals_brute(family, monkeypatch):
    """
    Every round listed in levels (widest sites first), probes of 4: brute's choice.

    The reported optimum may sit below brute's by less than RHO_TIE, when a skipped tie
    lies above it; the triple and its radius are brute's.
    """
    monkeypatch.setattr(shortcut, 'LEVEL_MIN', 1)
    monkeypatch.setattr(triples, '_PROBE', 4)
    make = {**pg.ADVERSARIAL, **FEW_DIRECTIONS}[family]
    for n, seed in ((12, 0), (30, 1), (61, 2), (90, 3)):
        P = validate_polygon(make(n, np.random.default_rng(seed)))
        S = P.slabs()
        rho_b, T_b, R_b = brute_optimal_triples(S)
        st: dict = {}
        found = shortcut.listed_optimum(S, AngleIndex(S.angles), st, 10 ** 9)
        assert found is not None
        rho, T, R = found
        assert rho_b - TIE <= rho <= rho_b, (family, n)
        if len(T_b):
            assert (tuple(T[0]), R[0]) == (tuple(T_b[0]), R_b[0]), (family, n)


def test_an_inexact_prune_lists_again_without_it(monkeypatch):
    """When BestTriples cannot prove its choice, the shortcut repeats the rounds unpruned."""
    calls = []
    monkeypatch.setattr(BestTriples, 'exact',
                        property(lambda self: calls.append(self.prune) or not self.prune))
    S = validate_polygon(pg.lattice_strip(60)).slabs()
    found = shortcut.listed_optimum(S, AngleIndex(S.angles), {}, 10 ** 9)
    assert calls == [True, False]
    rho_b, T_b, _ = brute_optimal_triples(S)
    assert found[0] == rho_b and tuple(found[1][0]) == tuple(T_b[0])    # nothing skipped


@pytest.mark.parametrize('family', ['lattice', 'koch'])
def test_most_120_degree_ties_are_never_slab_tested(family):
    """
    Hundreds of thousands of triples tie at 120 degrees; the bound settles most of them.

    The sweep decides these parts at the equilateral level by direction classes; the
    shortcut's listing alone (its radius bound) slab-tests a small part of the ties too.
    """
    S = validate_polygon(pg.ADVERSARIAL[family](300, None), max_vertices=5000).slabs()
    index = AngleIndex(S.angles)
    ties = index.count_within(2 * math.pi / 3 + 1e-9)
    assert ties > 200_000
    st: dict = {}
    rho, T, _ = sweep.sweep_optimal_triples(S, stats=st)
    assert st['path'] == 'equilateral' and st['tie_tested'] < ties / 20
    assert rho == pytest.approx(0.5, abs=1e-12)
    st = {}
    found = shortcut.listed_optimum(S, index, st, 10 ** 9)
    assert found is not None and found[0] == pytest.approx(rho, abs=1e-12)
    assert st['shortcut_tested'] < ties / 20
    assert found[2][0] == pytest.approx(brute_optimal_triples(S)[2][0], rel=1e-12)


@pytest.mark.parametrize('family', sorted(pg.ADVERSARIAL))
def test_the_vectorised_crossing_count_equals_the_lines(family):
    for n in (8, 40, 150):
        S = validate_polygon(pg.ADVERSARIAL[family](n, np.random.default_rng(n))).slabs()
        assert arrangement.count_crossings(S) == arrangement.Lines(S).crossings()
    sites = replace(S, hi=S.lo.copy())          # point sites only: one line each
    assert arrangement.count_crossings(sites) == arrangement.Lines(sites).crossings()


def test_a_round_lists_exactly_the_triples_within_its_bound_not_within_the_last():
    """triples_within(G, exclude=E) is the listing within G minus the listing within E."""
    rng = np.random.default_rng(11)
    for it in range(300):
        n = int(rng.integers(3, 50))
        step = int(rng.choice([1, 15, 20, 60]))
        A = (rng.choice(np.arange(0, 360, step), n) * math.pi / 180 if it % 2
             else rng.uniform(0, 2 * math.pi, n))
        index = AngleIndex(A)
        E, G = sorted(rng.uniform(2 * math.pi / 3 - 0.05, math.pi, 2))
        if it % 5 == 0:
            E = 2 * math.pi / 3
        listed = {t for T in index.triples_within(G) for t in map(tuple, T.tolist())}
        before = {t for T in index.triples_within(E) for t in map(tuple, T.tolist())}
        fresh = [t for T in index.triples_within(G, exclude=E) for t in map(tuple, T.tolist())]
        assert len(fresh) == len(set(fresh)) and set(fresh) == listed - before
        assert len(fresh) == index.count_within(G) - index.count_within(E)


def test_the_listing_gives_each_triple_the_reference_alpha_max_bit_for_bit():
    rng = np.random.default_rng(12)
    for it in range(200):
        n = int(rng.integers(3, 40))
        A = (rng.choice(np.arange(0, 360, 20), n) * math.pi / 180 if it % 2
             else rng.uniform(0, 2 * math.pi, n))
        index = AngleIndex(A)
        if it % 7 == 0:
            index._in_range = False         # the path for angles outside [0, 2 pi)
        G = float(rng.uniform(2 * math.pi / 3, math.pi))
        for T, alpha in index.triples_and_alpha_within(G):
            want = alpha_max_of_angles(A[T[:, 0]], A[T[:, 1]], A[T[:, 2]])
            assert np.array_equal(alpha, want)


@pytest.mark.parametrize('budget', [2_000, 20_000, 200_000])
def test_the_levels_never_list_past_the_shortcut_budget(budget):
    """The 120-degree ties as a first round, in levels: at most ``budget`` triples, then walk."""
    S = validate_polygon(pg.lattice_strip(300), max_vertices=5000).slabs()
    st: dict = {}
    found = shortcut.listed_optimum(S, AngleIndex(S.angles), st, budget)
    assert st.get('shortcut_triples', 0) <= budget
    rho_b, T_b, _ = brute_optimal_triples(S)
    if found is None:
        rho, T, _ = sweep.sweep_optimal_triples(S, shortcut=False)
        assert abs(rho - rho_b) <= 1e-9
    else:
        assert tuple(found[1][0]) == tuple(T_b[0])
    assert (found is None) == (budget < 3_877)      # the levels list 3,877 of 208,088 ties


def test_the_probe_takes_the_widest_candidates():
    """Every probed bound is at least every other; about k of them, exactly k on few values."""
    rng = np.random.default_rng(8)
    for t in range(60):
        m = int(rng.integers(1, 40000))
        k = int(rng.integers(1, 3000))
        if t % 3 == 0:
            cap = rng.random(m)
        elif t % 3 == 1:    # few distinct bounds (parts with few edge lengths)
            cap = rng.choice(rng.random(int(rng.integers(1, 12))), m)
        else:
            cap = np.where(rng.random(m) < 0.1, np.inf, rng.choice([0.1, 0.2], m))
        first = triples._widest(cap, k)
        if first.all() or not first.any():
            assert first.sum() == min(m, k) or t % 3 == 0
            continue
        assert cap[first].min() >= cap[~first].max()
        assert first.sum() <= 4 * k
        if t % 3 and m > k:
            assert first.sum() == k


@pytest.mark.parametrize('family', ['sawtooth', 'zigzag', 'band', 'lattice', 'koch', 'gear'])
def test_no_round_of_the_shortcut_is_empty(family, monkeypatch):
    """A level of ties larger than the aim is a round of its own, not rounds of nothing."""
    S = validate_polygon(pg.ADVERSARIAL[family](300, np.random.default_rng(1300))).slabs()
    rounds = []
    original = shortcut._add_round

    def spy(slabs, index, best, G, G_prev, c_prev, c_G, *rest):
        rounds.append(c_G - c_prev)
        return original(slabs, index, best, G, G_prev, c_prev, c_G, *rest)
    monkeypatch.setattr(shortcut, '_add_round', spy)
    found = shortcut.listed_optimum(S, AngleIndex(S.angles), {}, 10 ** 9)
    assert found is not None and rounds and min(rounds) > 0
    assert tuple(found[1][0]) == tuple(brute_optimal_triples(S)[1][0])


def test_a_round_of_one_tie_level_is_listed_widest_sites_first():
    """Sawtooth n = 300: 22,052 triples tie in one round; the widest sites decide it."""
    S = validate_polygon(pg.ADVERSARIAL['sawtooth'](300, np.random.default_rng(1300))).slabs()
    st: dict = {}
    found = shortcut.listed_optimum(S, AngleIndex(S.angles), st, 10 ** 9)
    rho_b, T_b, R_b = brute_optimal_triples(S)
    assert found is not None and tuple(found[1][0]) == tuple(T_b[0]) and found[2][0] == R_b[0]
    assert st['shortcut_triples'] * 10 < AngleIndex(S.angles).count_within(math.acos(rho_b) * 2
                                                                           + 1e-9)
