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
The compiled kernels (C++, grasp3_core._kernels), the shortcut's bail-out and the tie-break.

Claims: on every adversarial family of :data:`polygons.ADVERSARIAL` at small
n, the Python walk, the compiled walk and the default sweep give brute's
``rho_con`` (1e-9), a triple among brute's optimal ones and brute's
``tolerance`` (the most robust optimum, whatever path decides); the compiled
zones are the numpy zones, row for row, and the compiled walk makes the same
operation counts on them; the threshold heap draws the same candidate radii
as the sorted list; the shortcut tests no triple twice; without the extension
the Python walk runs, with one log line.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

from grasp3_core import _kernels as kern
from grasp3_core import plan, PlanOptions, solve, validate_polygon
from grasp3_core.polygon.sites import feasible_sites
from grasp3_core.three_finger import arrangement, shortcut, sweep
from grasp3_core.three_finger.brute import brute_optimal_triples
from grasp3_core.three_finger.sweep import solve_sweep, sweep_optimal_triples
from grasp3_core.three_finger.triples import AngleIndex
import numpy as np
import polygons as pg
import pytest

SIZES = [6, 9, 13, 20, 31, 45]
COUNTS = ('cells', 'events', 'tests_passed', 'tests_failed')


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
    assert results[1].stats['kernel'] == 'compiled'
    for key in COUNTS:
        assert results[0].stats[key] == results[1].stats[key], key


@pytest.mark.parametrize('family', ['lattice', 'koch', 'sawtooth', 'zigzag'])
def test_walk_path_reports_the_most_robust_optimum_at_moderate_n(family):
    """Huge tie sets (few edge directions): the walk's triple is replaced by brute's choice."""
    P = validate_polygon(pg.ADVERSARIAL[family](120, np.random.default_rng(0)))
    ref = solve(P, algorithm='brute')
    walks = [solve_sweep(P, shortcut=False, kernel=kernel) for kernel in ('python', 'compiled')]
    for res in walks:
        assert res.rho_con == pytest.approx(ref.rho_con, abs=1e-9)
        assert res.edges == ref.edges
        assert res.tolerance == pytest.approx(ref.tolerance, rel=1e-9)
    for key in COUNTS:
        assert walks[0].stats[key] == walks[1].stats[key], key


def _mixed_slabs(seed: int, count: int, sizes: tuple[int, int], grow: int, point_every: int):
    """
    Yield slabs of random stars, regular and adversarial parts (cycling), some with point sites.

    Every ``point_every``-th part is planned for a finger radius of 0.3 or 0.5 times its
    shortest edge (shortened slabs and point sites).
    """
    rng = np.random.default_rng(seed)
    families = sorted(pg.ADVERSARIAL)
    for k in range(count):
        n = int(rng.integers(*sizes))
        if k % 3 == 0:
            V = pg.random_star(rng, n)
        elif k % 3 == 1:
            V = pg.regular(n)
        else:
            V = pg.ADVERSARIAL[families[k % len(families)]](n + grow, rng)
        P = validate_polygon(V)
        if k % point_every == 0:
            edge = float(np.min(np.linalg.norm(np.diff(P.local, axis=0), axis=1)))
            yield feasible_sites(P, [], (0.5 if k % (2 * point_every) == 0 else 0.3) * edge)
        else:
            yield P.slabs()


def _zone_cases():
    return _mixed_slabs(7, 40, (5, 40), 6, 3)


def _numpy_rows(S, lines, chunk):
    """List the rows of :meth:`arrangement.Lines.zones` (events, start sites), count its cells."""
    rows, cells = [], 0
    for z in lines.zones(S, chunk=chunk):
        cells += z.cells
        for r in range(len(z.nlive)):
            rows.append((z.seq[r, :z.nlive[r]], z.sidx[z.sptr[r]:z.sptr[r + 1]]))
    return rows, cells


def _compiled_rows(S, lines, chunk):
    """List the same rows from the extension, in the order its walk takes them."""
    arr = sweep._arrangement(kern, S, lines)
    step = arrangement.chunk_rows(len(S.lo), chunk)
    rows, cells = [], 0
    for s in range(0, len(lines), step):
        for walk_on in (False, True):
            for line in range(s, min(len(lines), s + step)):
                if walk_on and not lines.has_on[line]:
                    continue
                seq, start, groups = arr.zone(line, walk_on)
                rows.append((seq, start))
                cells += 1 + (2 * groups if walk_on else groups)
    return rows, cells


def test_compiled_zones_are_the_numpy_zones_row_for_row():
    """Crossings, their grouping within T_EPS, the event order and the start sets, exactly."""
    checked = 0
    for S in _zone_cases():
        if len(S.lo) < 3:
            continue
        lines = arrangement.Lines(S)
        for chunk in (1, 1 << 18):     # one line per chunk, and the default chunks
            want, want_cells = _numpy_rows(S, lines, chunk)
            got, got_cells = _compiled_rows(S, lines, chunk)
            assert got_cells == want_cells
            assert len(got) == len(want)
            for (seq, start), (seq_ref, start_ref) in zip(got, want):
                assert np.array_equal(seq, seq_ref)
                assert np.array_equal(start, start_ref)
                checked += len(seq)
    assert checked > 50_000


def test_compiled_walk_of_numpy_zones_equals_its_own_zones_and_the_python_walk():
    """The walk alone (``Walk.rows`` on numpy's zones) and the whole kernel agree with Python."""
    for S in _zone_cases():
        if len(S.lo) < 3:
            continue
        lines = arrangement.Lines(S)
        keys, A = sweep._direction_keys(S.angles)
        args = (keys, A, np.pi - S.closure_eps, sweep._LOW_ALPHA, sweep._GAP_EPS)
        on_numpy = kern.Walk(*args)
        for z in lines.zones(S):
            on_numpy.rows(z.seq, z.nlive, z.sptr, z.sidx, len(S.lo))
        whole = kern.Walk(*args)
        whole.lines(sweep._arrangement(kern, S, lines), arrangement.chunk_rows(len(S.lo)))
        st: dict = {}
        alpha, triple = sweep._walk_python(S, lines, st)
        assert (on_numpy.passed, on_numpy.failed) == (whole.passed, whole.failed)
        assert (whole.passed, whole.failed) == (st['tests_passed'], st['tests_failed'])
        assert on_numpy.best == whole.best
        if triple is None:
            assert whole.best is None
        else:
            assert whole.best[0] == alpha


@pytest.mark.parametrize('seed', range(12))
def test_compiled_threshold_heap_yields_the_sorted_pair_radii(seed):
    rng = np.random.default_rng(seed)
    K = int(rng.integers(1, 60))
    A = np.sort(rng.choice(np.arange(0, 360, 5), size=K, replace=False) * np.pi / 180
                if seed % 2 else rng.uniform(0, 2 * np.pi, K))
    ref = sweep._pair_thresholds(A, 1e-12)
    got = kern.pair_thresholds(A, np.pi - 1e-12, sweep._LOW_ALPHA)
    assert np.array_equal(got, ref)


def test_the_extension_refuses_arrays_that_do_not_fit():
    """Shapes and indices are checked before any loop runs (ValueError, no crash)."""
    A = np.array([0.0, 2.0, 4.0])
    with pytest.raises(ValueError, match='increasing'):
        kern.Walk(np.array([0, 1, 2]), A[::-1].copy(), 3.0, 2.0, 1e-12)
    with pytest.raises(ValueError, match='out of range'):
        kern.Walk(np.array([0, 1, 5]), A, 3.0, 2.0, 1e-12)
    walk = kern.Walk(np.array([0, 1, 2]), A, 3.0, 2.0, 1e-12)
    with pytest.raises(ValueError, match='out of range'):
        walk.rows(np.array([[0, 9]]), np.array([2]), np.array([0, 0]), np.array([], int), 3)
    S = validate_polygon(pg.regular(6)).slabs()
    lines = arrangement.Lines(S)
    with pytest.raises(ValueError, match='shape'):
        kern.Arrangement(S.u[:3], S.lo, S.hi, lines.edge_class, lines.span_lo, lines.span_hi,
                         lines.w, lines.c, lines.cls, lines.up_ptr, lines.up_idx, lines.on_ptr,
                         lines.on_idx, lines.own_ptr, lines.own_idx, 1e-9)
    with pytest.raises(IndexError):
        sweep._arrangement(kern, S, lines).zone(len(lines), False)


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


def test_the_compiled_count_is_the_numpy_count_on_ties_near_ties_and_random_angles():
    """The C++ count_within is the numpy reference, bit for bit, at every bound tried."""
    rng = np.random.default_rng(11)
    angle_sets = [rng.uniform(0, 2 * np.pi, int(rng.integers(0, 300))) for _ in range(40)]
    angle_sets += [rng.choice(np.arange(0, 360, 20), int(rng.integers(3, 200))) * np.pi / 180
                   for _ in range(20)]          # ties: a few directions, many edges each
    for part in (pg.split_triangle(300), pg.jittered(pg.split_hexagon(300), 1e-7),
                 pg.kinked_regular(300), pg.random_star(rng, 500)):
        angle_sets.append(validate_polygon(part).slabs().angles)
    for angles in angle_sets:
        index = AngleIndex(np.asarray(angles, dtype=float))
        A = index.sorted
        # bounds at the differences themselves (where the count steps), and around them
        diffs = (A[None, :] - A[:, None]).ravel() if index.n else np.zeros(1)
        near = rng.choice(diffs, 8) + rng.choice([0.0, 1e-15, -1e-15, 3e-13], 8)
        for G in [2 * np.pi / 3, 2.0, 2.3, np.pi - 1e-12, np.pi, *near,
                  *(2 * np.pi - near)]:
            assert index.count_within(G) == index.count_within(G, compiled=False), (index.n, G)


def test_walk_algorithm_is_the_python_walk():
    P = validate_polygon(pg.koch_snowflake(48))
    p = plan(P, PlanOptions(algorithm='walk'))
    assert p.best.algorithm == 'walk'
    assert p.best.stats['path'] == 'walk' and p.best.stats['kernel'] == 'python'
    assert p.best.rho_con == pytest.approx(solve(P, algorithm='brute').rho_con, abs=1e-9)


def test_the_default_walks_compiled():
    P = validate_polygon(pg.lattice_strip(40))
    assert solve_sweep(P, shortcut=False).stats['kernel'] == 'compiled'


_CHILD = r"""
import json, logging, sys
sys.modules['grasp3_core._kernels'] = None      # the extension absent: its import fails
logging.basicConfig(level=logging.INFO, format='%(name)s %(levelname)s %(message)s')
sys.path.insert(0, sys.argv[1])
import polygons as pg
from grasp3_core import solve, validate_polygon
from grasp3_core.three_finger.sweep import solve_sweep
P = validate_polygon(pg.lattice_strip(40))
walks = [solve_sweep(P, shortcut=False) for _ in range(2)]
try:
    solve_sweep(P, shortcut=False, kernel='compiled')
    refused = ''
except RuntimeError as exc:
    refused = str(exc)
print(json.dumps({'kernels': [w.stats['kernel'] for w in walks],
                  'rho': [w.rho_con for w in walks], 'brute': solve(P, algorithm='brute').rho_con,
                  'refused': refused}))
"""


def test_without_the_extension_the_python_walk_runs_with_one_log_line():
    test_dir = os.path.join(os.path.dirname(__file__), '..')
    out = subprocess.run([sys.executable, '-c', _CHILD, test_dir], check=True,
                         capture_output=True, text=True, timeout=120)
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got['kernels'] == ['python', 'python']
    assert got['rho'][0] == got['rho'][1] == pytest.approx(got['brute'], abs=1e-9)
    assert 'unavailable' in got['refused']
    logged = [line for line in out.stderr.splitlines() if line.startswith('grasp3_core ')]
    assert len(logged) == 1, out.stderr
    assert 'compiled kernels unavailable' in logged[0]
    assert 'Python walk' in logged[0]


def test_unknown_kernel_is_refused():
    with pytest.raises(ValueError, match='kernel'):
        sweep_optimal_triples(validate_polygon(pg.regular(5)).slabs(), kernel='fast')
