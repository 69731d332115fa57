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
The arrangement sweep equals the exact reference (paper, section V, Theorem 2).

Every family below is solved four ways: ``brute`` (the O(n^3) reference),
the sweep's walk alone (the paper's algorithm: ``shortcut=False``) compiled (C++,
grasp3_core._kernels; the Python walk when the extension is not built) and in pure Python
(every tenth polygon; all of them under ``-m slow``), and the default sweep (walk behind the
exact shortcuts).  Each must give the same ``rho_con`` to 1e-9, a triple among the
optimal triples of the reference and the reference's ``tolerance`` (the most
robust optimum); the two walks must also make the same operation counts, and
the default grasp must verify independently.

About 10^4 polygons run in the normal suite; ``-m slow`` runs ten times more.
"""

from __future__ import annotations

import math
import zlib

from grasp3_core import solve, validate_polygon
from grasp3_core.result import best_grasp
from grasp3_core.three_finger.brute import brute_optimal_triples
from grasp3_core.three_finger.sweep import solve_sweep
import numpy as np
import polygons as pg
import pytest

BLOCK = 100        # polygons per test item


def _grid(rng, n):
    """Star polygon snapped to a coarse grid: many parallel, coincident and concurrent lines."""
    while True:
        t = np.sort(rng.choice(np.arange(0, 360, 15), size=min(n, 24), replace=False))
        r = rng.integers(1, 4, size=len(t))
        V = np.round(np.column_stack((r * np.cos(t * math.pi / 180),
                                      r * np.sin(t * math.pi / 180))) * 2) / 2
        if pg.is_simple_polygon(V) and len(np.unique(V, axis=0)) == len(V):
            return V


def _family(name: str, rng: np.random.Generator, k: int):
    """Draw the k-th polygon of a family (vertex array)."""
    n = int(rng.integers(3, 13))
    if name == 'convex':
        return pg.random_convex(rng, n)
    if name == 'star':
        return pg.random_star(rng, n)
    if name == 'simple':
        return pg.random_simple(rng, max(n, 4))
    if name == 'regular':
        m = 3 + k % 58
        return pg.transform(pg.regular(m), angle=float(rng.uniform(0, 2 * math.pi)),
                            scale=float(rng.uniform(0.5, 2)))
    if name == 'parallel':
        kind = ('comb', 'staircase', 'sawtooth')[k % 3]
        P = pg.many_parallel(kind, int(rng.integers(1, 7)), width=float(rng.uniform(0.3, 2)),
                             depth=float(rng.uniform(0.3, 3)))
        return pg.transform(P, angle=float(rng.choice([0.0, rng.uniform(0, math.pi)])))
    if name == 'collinear':
        base = pg.random_star(rng, n) if k % 2 else pg.random_convex(rng, n)
        return pg.with_collinear(base, rng, int(rng.integers(1, n + 1)))[0]
    if name == 'grid':
        return _grid(rng, n)
    if name == 'scaled':
        base = (pg.random_star, pg.random_convex, pg.random_simple)[k % 3](rng, max(n, 4))
        return pg.transform(base, angle=float(rng.uniform(0, 2 * math.pi)),
                            scale=float(10 ** rng.uniform(-4, 5)),
                            shift=10 ** rng.uniform(-3, 6) * rng.normal(size=2))
    raise ValueError(name)


FAMILIES = {          # family: number of blocks of BLOCK polygons
    'convex': 15, 'star': 20, 'simple': 20, 'regular': 3, 'parallel': 5,
    'collinear': 15, 'grid': 15, 'scaled': 10,
}
CASES = [(f, b) for f, blocks in FAMILIES.items() for b in range(blocks)]


#: The Python walk (the slow reference of the compiled one) runs on every PYTHON_EVERY-th
#: polygon of the normal suite, on all of them under ``-m slow``.
PYTHON_EVERY = 10


def _check_block(family: str, block: int, size: int, python_every: int = PYTHON_EVERY) -> int:
    rng = np.random.default_rng([zlib.crc32(family.encode()), block])
    checked = 0
    for k in range(size):
        V = _family(family, rng, block * size + k)
        P = validate_polygon(V)
        slabs = P.slabs()
        rho_ref, optimal, _ = brute_optimal_triples(slabs)
        ref = best_grasp(P, slabs, optimal, 'brute')        # brute's result, not solved twice
        optimal = {tuple(t) for t in optimal.tolist()}
        compiled = solve_sweep(P, shortcut=False, kernel='auto')
        default = solve(P, algorithm='sweep')
        walks = [compiled]
        if k % python_every == 0:
            walk = solve_sweep(P, shortcut=False, kernel='python')
            walks.append(walk)
            for key in ('cells', 'events', 'tests_passed', 'tests_failed'):
                assert walk.stats[key] == compiled.stats[key], (key, V.tolist())
        for res in walks + [default]:
            path = res.stats.get('path')
            where = f'{family} polygon {k} of block {block} ({path}): {V.tolist()}'
            assert res.feasible == (rho_ref > 0), where
            assert abs(res.rho_con - rho_ref) <= 1e-9, where
            if res.feasible:
                assert tuple(res.edges) in optimal, where
                assert res.tolerance == pytest.approx(ref.tolerance, rel=1e-9, abs=1e-12), where
        if default.feasible:
            pg.verify_grasp(V, default)
        checked += 1
    return checked


@pytest.mark.parametrize('family,block', CASES)
def test_sweep_equals_brute(family, block):
    assert _check_block(family, block, BLOCK) == BLOCK


@pytest.mark.slow
@pytest.mark.parametrize('family,block', [(f, b) for f in FAMILIES for b in range(100, 200)])
def test_sweep_equals_brute_long(family, block):
    assert _check_block(family, block, BLOCK, python_every=1) == BLOCK


def test_normal_suite_checks_ten_thousand_polygons():
    assert sum(FAMILIES.values()) * BLOCK >= 10_000


@pytest.mark.parametrize('n', [3, 4, 5, 6, 7, 8, 9, 12, 17, 24, 30, 60])
def test_regular_polygons_many_concurrent_lines(n):
    """All 2n normal lines of a regular n-gon meet at its centre: deletions before additions."""
    P = validate_polygon(pg.regular(n))
    walk = solve_sweep(P, shortcut=False)
    assert walk.rho_con == pytest.approx(pg.regular_rho_star(n), abs=1e-12)


@pytest.mark.parametrize('angle', [0.0, 0.3, math.pi / 4, 1.0])
def test_no_rectangle_has_a_grasp_under_the_sweep(angle):
    for w, h in [(1, 1), (2, 1), (10, 0.1)]:
        P = validate_polygon(pg.rectangle(w, h, angle))
        assert not solve_sweep(P, shortcut=False).feasible
        assert not solve(P).feasible


@pytest.mark.parametrize('n', [10, 20, 40])
def test_walk_operation_counts_follow_the_bound(n):
    """
    Count O(n) lines and O(n) crossings per line.

    At most one failed test per addition, at most one passed test per candidate radius.
    """
    rng = np.random.default_rng(n)
    P = validate_polygon(pg.random_star(rng, n))
    res = solve_sweep(P, shortcut=False)
    st = res.stats
    assert st['path'] == 'walk'
    assert st['lines'] <= 2 * n
    assert st['events'] <= st['lines'] * 2 * (n - 1)
    assert st['cells'] <= st['lines'] * (2 * n - 1)
    additions = st['events'] // 2
    assert st['tests_failed'] <= additions
    assert st['tests_passed'] <= n * (n - 1) // 2


def test_shortcut_certifies_typical_parts_without_walking():
    rng = np.random.default_rng(7)
    P = validate_polygon(pg.random_star(rng, 60))
    res = solve(P)
    assert res.stats['path'] == 'shortcut'
    assert res.rho_con == pytest.approx(solve(P, algorithm='brute').rho_con, abs=1e-12)


@pytest.mark.parametrize('V', [
    [[0.5, 1.0], [-1.0, 3.0], [2.5, -1.5]],
    [[1.0, 0.5], [-1.0, 3.0], [2.5, -1.5]],
    [[0.9985469306241215, 0.5551338162278736], [0.42320619556496886, 0.553494659658017],
     [0.1253069156272384, 0.5446159033300022], [-0.6168880773479932, 0.5166663616400937]],
])
def test_nearly_parallel_edges_meet_far_away_and_the_grasp_still_verifies(V):
    """The slabs of nearly collinear edges overlap far from the part (tens of radii)."""
    V = np.array(V)
    for res in (solve(V), solve(V, algorithm='brute'),
                solve_sweep(validate_polygon(V), shortcut=False)):
        assert res.feasible
        pg.verify_grasp(V, res)
        assert np.hypot(*(res.center - V.mean(axis=0))) > 10 * np.ptp(V, axis=0).max()


def test_band_listing_holds_each_triple_of_the_band_once():
    """The band listing: every triple with alpha_max in the band, none far outside, each once."""
    from itertools import combinations

    from grasp3_core.geometry.metrics import alpha_max_of_angles
    from grasp3_core.three_finger.triples import _band_chunks, AngleIndex
    from grasp3_core.tolerances import ANGLE_EPS
    rng = np.random.default_rng(20261216)
    listed = 0
    for trial in range(120):
        n = int(rng.integers(3, 24))
        kind = trial % 4    # free angles, the 6 lattice directions, 12 directions + noise
        if kind == 0:
            ang = rng.uniform(0, 2 * np.pi, n)
        elif kind == 1:
            ang = (rng.integers(0, 6, n) * np.pi / 3) % (2 * np.pi)
        elif kind == 2:
            ang = (rng.integers(0, 12, n) * np.pi / 6 + rng.normal(0, 1e-13, n)) % (2 * np.pi)
        else:
            ang = np.repeat(rng.uniform(0, 2 * np.pi, (n + 2) // 3), 3)[:n]
        if trial % 2:       # around the exact ties at 120 degrees
            lo, hi = 2 * np.pi / 3 - 1e-9, 2 * np.pi / 3 + float(rng.choice([1e-9, 0.3]))
        else:
            lo = float(rng.uniform(2 * np.pi / 3 - 0.1, np.pi))
            hi = lo + float(rng.choice([0.0, 1e-9, 0.01, 0.5, 2.0]))
        chunks = list(_band_chunks(AngleIndex(ang), lo, hi))
        got = np.concatenate(chunks) if chunks else np.zeros((0, 3), dtype=int)
        assert len({tuple(t) for t in got.tolist()}) == len(got)            # each once
        every = np.array(list(combinations(range(n), 3)), dtype=int).reshape(-1, 3)
        alpha = alpha_max_of_angles(*ang[every].T)
        slack = 8 * ANGLE_EPS
        inside = {tuple(t) for t in every[(alpha >= lo + slack) & (alpha <= hi - slack)]}
        near = {tuple(t) for t in every[(alpha >= lo - slack) & (alpha <= hi + slack)]}
        mine = {tuple(t) for t in got.tolist()}
        assert inside <= mine <= near
        listed += len(got)
    assert listed > 5000
