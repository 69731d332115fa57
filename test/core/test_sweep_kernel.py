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
The compiled walk, the shortcut's bail-out and the tie-break on adversarial parts.

Claims: on every adversarial family of :data:`polygons.ADVERSARIAL` at small
n, the Python walk, the compiled walk and the default sweep give brute's
``rho_con`` (1e-9), a triple among brute's optimal ones and brute's
``tolerance`` (the most robust optimum, whatever path decides); the compiled
walk draws the same candidate radii as the Python walk; the shortcut tests
no triple twice; numba is imported only when a walk needs it and falls back
to the Python walk with a log line; the cache goes elsewhere when the package
folder is read-only.
"""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys

from grasp3_core import plan, PlanOptions, solve, validate_polygon
from grasp3_core.polygon.sites import feasible_sites
from grasp3_core.three_finger import shortcut, sweep
from grasp3_core.three_finger.brute import brute_optimal_triples
from grasp3_core.three_finger.sweep import solve_sweep, sweep_optimal_triples
from grasp3_core.three_finger.triples import AngleIndex
import numpy as np
import polygons as pg
import pytest

kern = pytest.importorskip('grasp3_core.three_finger._walk_kernel')

SIZES = [6, 9, 13, 20, 31, 45]


@pytest.mark.parametrize('family', sorted(pg.ADVERSARIAL))
@pytest.mark.parametrize('n', SIZES)
def test_adversarial_families_equal_brute_on_every_path(family, n):
    V = pg.ADVERSARIAL[family](n, np.random.default_rng(n))
    P = validate_polygon(V)
    rho_ref, optimal, _ = brute_optimal_triples(P.slabs())
    ref = solve(P, algorithm='brute')
    optimal_set = {tuple(t) for t in optimal.tolist()}
    results = [solve_sweep(P, shortcut=False, kernel='python'),
               solve_sweep(P, shortcut=False, kernel='compiled'),
               solve(P), solve(P, algorithm='walk')]
    for res in results:
        where = f'{family} n={len(V)} {res.stats.get("path")}'
        assert abs(res.rho_con - rho_ref) <= 1e-9, where
        assert res.feasible == ref.feasible, where
        if res.feasible:
            assert tuple(res.edges) in optimal_set, where
            assert res.tolerance == pytest.approx(ref.tolerance, rel=1e-9, abs=1e-12), where
            pg.verify_grasp(V, res)
    for key in ('cells', 'events', 'tests_passed', 'tests_failed'):
        assert results[0].stats[key] == results[1].stats[key], key


@pytest.mark.parametrize('family', ['lattice', 'koch', 'sawtooth', 'zigzag'])
def test_walk_path_reports_the_most_robust_optimum_at_moderate_n(family):
    """Huge tie sets (few edge directions): the walk's triple is replaced by brute's choice."""
    P = validate_polygon(pg.ADVERSARIAL[family](120, np.random.default_rng(0)))
    ref = solve(P, algorithm='brute')
    for kernel in ('python', 'compiled'):
        res = solve_sweep(P, shortcut=False, kernel=kernel)
        assert res.rho_con == pytest.approx(ref.rho_con, abs=1e-9)
        assert res.edges == ref.edges
        assert res.tolerance == pytest.approx(ref.tolerance, rel=1e-9)


@pytest.mark.parametrize('seed', range(12))
def test_compiled_threshold_heap_yields_the_sorted_pair_radii(seed):
    rng = np.random.default_rng(seed)
    K = int(rng.integers(1, 60))
    A = np.sort(rng.choice(np.arange(0, 360, 5), size=K, replace=False) * np.pi / 180
                if seed % 2 else rng.uniform(0, 2 * np.pi, K))
    top, low = np.pi - 1e-12, sweep._LOW_ALPHA
    ref = sweep._pair_thresholds(A, 1e-12)
    s = kern.new_state(K, 3, A, top, low)
    got = []
    size = int(s['state_i'][kern.S_HSIZE])
    while size > 0:
        got.append(s['hg'][0])
        size = kern._advance(A, low, s['hg'], s['ha'], s['hb'], s['hd'], size)
    assert np.array_equal(np.array(got), ref)


@pytest.mark.parametrize('family', ['band', 'koch', 'twoopt', 'gear'])
def test_shortcut_never_tests_a_triple_twice(family, monkeypatch):
    """Every triple the shortcut hands to the slab test is new (rounds exclude the last bound)."""
    P = validate_polygon(pg.ADVERSARIAL[family](60, np.random.default_rng(1)))
    seen: list[tuple[int, int, int]] = []
    original = shortcut.BestTriples.add

    def spy(self, slabs, T, *alpha, **kw):
        seen.extend(map(tuple, T.tolist()))
        return original(self, slabs, T, *alpha, **kw)
    monkeypatch.setattr(shortcut.BestTriples, 'add', spy)
    st: dict = {}
    shortcut.listed_optimum(P.slabs(), AngleIndex(P.slabs().angles), st, 10 ** 9)
    assert len(seen) == len(set(seen)) > 0


def test_shortcut_bails_out_within_its_budget():
    """A part the shortcut cannot decide costs at most its budget of triples, then walks."""
    P = validate_polygon(pg.thin_band(300, growth=6.0))
    S = P.slabs()
    st: dict = {}
    budget = 5000
    found = shortcut.listed_optimum(S, AngleIndex(S.angles), st, budget)
    assert st['shortcut_triples'] <= budget
    if found is None:
        rho, T, _ = sweep_optimal_triples(S, shortcut=False)
        assert rho == pytest.approx(brute_optimal_triples(S)[0], abs=1e-9)


def test_count_within_equals_the_listing():
    rng = np.random.default_rng(5)
    for _ in range(50):
        n = int(rng.integers(3, 40))
        index = AngleIndex(rng.choice(np.arange(0, 360, 20), n) * np.pi / 180)
        for G in (2.0, 2 * np.pi / 3, 2.3, np.pi - 1e-12):
            listed = sum(len(T) for T in index.triples_within(G))
            assert index.count_within(G) == listed


def test_walk_algorithm_is_the_python_walk():
    P = validate_polygon(pg.koch_snowflake(48))
    p = plan(P, PlanOptions(algorithm='walk'))
    assert p.best.algorithm == 'walk'
    assert p.best.stats['path'] == 'walk' and p.best.stats['kernel'] == 'python'
    assert p.best.rho_con == pytest.approx(solve(P, algorithm='brute').rho_con, abs=1e-9)


def test_missing_numba_falls_back_to_the_python_walk_with_a_log_line(monkeypatch, caplog):
    monkeypatch.setattr(sweep, '_kernel_module', None)
    monkeypatch.setattr(sweep, '_kernel_failed', False)
    monkeypatch.setitem(sys.modules, 'grasp3_core.three_finger._walk_kernel', None)
    monkeypatch.setattr(sweep, '_COMPILED_MIN_EVENTS', 0)   # 'auto' would compile
    P = validate_polygon(pg.lattice_strip(40))
    with caplog.at_level(logging.INFO, logger='grasp3_core'):
        res = solve_sweep(P, shortcut=False, kernel='auto')
    assert res.stats['kernel'] == 'python'
    assert res.rho_con == pytest.approx(solve(P, algorithm='brute').rho_con, abs=1e-9)
    assert any('Python walk' in r.getMessage() for r in caplog.records)
    with pytest.raises(RuntimeError, match='unavailable'):
        sweep_optimal_triples(P.slabs(), shortcut=False, kernel='compiled')


def test_unknown_kernel_is_refused():
    with pytest.raises(ValueError, match='kernel'):
        sweep_optimal_triples(validate_polygon(pg.regular(5)).slabs(), kernel='fast')


def test_cache_dir_choice(tmp_path):
    """Read-only package folder: the user cache, else the temp folder, else no cache."""
    pkg, xdg = str(tmp_path / 'pkg'), str(tmp_path / 'xdg')
    os.makedirs(pkg)
    os.makedirs(xdg)
    env = {'XDG_CACHE_HOME': xdg}
    assert kern.cache_dir_choice(pkg, {'NUMBA_CACHE_DIR': '/c'}, lambda p: False) is None
    assert kern.cache_dir_choice(pkg, env, lambda p: True) is None
    assert kern.cache_dir_choice(pkg, env, lambda p: p == xdg) == os.path.join(
        xdg, 'grasp3', 'numba')
    tmp = kern.cache_dir_choice(pkg, env, lambda p: p not in (pkg, xdg))
    assert tmp is not None and 'grasp3-numba-' in tmp
    assert kern.cache_dir_choice(pkg, env, lambda p: False) is None


_CHILD = r"""
import json, sys
import numpy as np
sys.path.insert(0, sys.argv[1])
import polygons as pg
from grasp3_core import solve, validate_polygon
from grasp3_core.polygon.default_part import DEFAULT_PART
r = solve(DEFAULT_PART)
before = 'numba' in sys.modules
from grasp3_core.three_finger.sweep import solve_sweep
w = solve_sweep(validate_polygon(pg.lattice_strip(30)), shortcut=False, kernel='compiled')
print(json.dumps({'numba_before': before, 'numba_after': 'numba' in sys.modules,
                  'kernel': w.stats['kernel']}))
"""


def test_numba_is_imported_only_by_a_compiled_walk_and_caches_where_told(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))
    test_dir = os.path.join(os.path.dirname(__file__), '..')
    out = subprocess.run([sys.executable, '-c', _CHILD, test_dir], env=env, check=True,
                         capture_output=True, text=True, timeout=300)
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got == {'numba_before': False, 'numba_after': True, 'kernel': 'compiled'}
    cached = [f for _, _, files in os.walk(tmp_path) for f in files]
    assert any(f.endswith('.nbi') for f in cached), cached


def _band_cases():
    rng = np.random.default_rng(31)
    families = sorted(pg.ADVERSARIAL)
    for k in range(90):
        n = int(rng.integers(6, 36))
        if k % 3 == 0:
            V = pg.random_star(rng, n)
        elif k % 3 == 1:
            V = pg.regular(n)
        else:
            V = pg.ADVERSARIAL[families[k % len(families)]](n + 8, rng)
        P = validate_polygon(V)
        if k % 4 == 0:   # point sites and shortened slabs
            edge = float(np.min(np.linalg.norm(np.diff(P.local, axis=0), axis=1)))
            yield feasible_sites(P, [], 0.5 * edge if k % 8 == 0 else 0.3 * edge)
        else:
            yield P.slabs()


def test_compiled_band_lists_each_triple_of_the_numpy_band_once():
    """The kernel's listing (value filters off) is the numpy listing, without repeats."""
    from grasp3_core.geometry.metrics import alpha_max_of_angles
    from grasp3_core.three_finger.triples import _ANGLE_EPS, _band_chunks
    checked = 0
    for S in _band_cases():
        if len(S.lo) < 3:
            continue
        index = AngleIndex(S.angles)
        A = index.sorted
        A2 = np.concatenate((A, A + 2 * np.pi))
        top = np.pi - S.closure_eps
        for lo, hi in ((2 * np.pi / 3 - 1e-9, 2 * np.pi / 3 + 1e-9), (2.2, 2.5), (2.0, np.pi)):
            chunks = list(_band_chunks(index, lo, hi))
            want = np.unique(np.concatenate(chunks), axis=0) if chunks else np.zeros((0, 3))
            if len(want):
                want = want[alpha_max_of_angles(*S.angles[want].T) < top]
            state = np.array([np.inf, np.inf, np.inf, -np.inf])
            out = np.empty((1 << 16, 3), dtype=np.int64)
            # slab_tol -inf and r_margin inf: every force-closure triple passes
            p, cnt = kern.band_values(A, A2, index.order.astype(np.int64), S.u, S.mid,
                                      S.half_width, lo, hi, _ANGLE_EPS, top, -np.inf, 1e-12,
                                      1e-13, np.inf, 0.0, True, 0, state, out)
            got = out[:cnt]
            assert p == index.n
            assert len(np.unique(got, axis=0)) == len(got)          # each triple once
            assert {tuple(t) for t in got.tolist()} == {tuple(t) for t in want.tolist()}
            checked += len(got)
    assert checked > 10_000
