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
The C++ clearance query is the numpy one: the same values bit for bit, witnesses, work, crossings.

``grippers._index.near_clearance`` runs the grid query in ``grasp3_core._kernels`` when it is
built; the numpy code is the reference (docs/kernels.md, "Clearance").  Segments are built to
land where a port would slip: on grid lines, along and through the part's edges, from vertex
to vertex, of zero length, far outside the grid, with caps from zero to the whole part.
"""

import math

from grasp3_core import GripperOptions, plan_gripper
from grasp3_core.compiled import kernels
from grasp3_core.geometry.segments import segment_separation
from grasp3_core.grippers import _index, parallel_jaw, three_jaw
from grasp3_core.grippers._index import EdgeGrid, near_clearance
from grasp3_core.grippers._part import part_of
from grasp3_core.polygon import validate_polygon
from grasp3_core.tolerances import DIRECT_EDGES
from hypothesis import given, settings, strategies as st
import numpy as np
import polygons as pg
import pytest

pytestmark = pytest.mark.skipif(kernels() is None, reason='grasp3_core._kernels is not built')


def _parts():
    rng = np.random.default_rng(21)
    return {
        'star': pg.random_star(rng, 300),
        'notched': pg.notched_circle(240),
        'lattice': pg.lattice_strip(200),              # axis-aligned edges on the grid's lines
        'comb': pg.many_parallel('comb', 30),
        'gear': pg.gear(120),
        'sawtooth': pg.sawtooth(150),
        'band': pg.thin_band(200),
        'tilted': pg.tilted_comb(160),
        'big': pg.transform(pg.random_star(rng, 90), scale=1e4, shift=(3e4, -2e4)),
    }


def _segments(P, grid, rng, B):
    """Query segments of every awkward kind, and caps."""
    n = len(P)
    Q = np.roll(P, -1, axis=0)
    kinds = []
    S0 = rng.uniform(P.min(0) - 0.2, P.max(0) + 0.2, (B, 2))
    kinds.append((S0, S0 + rng.normal(scale=0.3, size=(B, 2))))          # anywhere
    i, j = rng.integers(0, n, B), rng.integers(0, n, B)
    kinds.append((P[i], P[j]))                                            # vertex to vertex
    t = rng.uniform(0, 1, (B, 1))
    kinds.append((P[i] + t * (Q[i] - P[i]), P[j] + t * (Q[j] - P[j])))   # contact chords
    kinds.append((P[i], Q[i]))                                            # along an edge
    kinds.append((P[i], P[i]))                                            # points
    k = rng.integers(-2, max(grid.nx, grid.ny) + 2, B).astype(float)
    x = grid.origin[0] + k * grid.cell                                    # on grid lines
    y0 = rng.uniform(P[:, 1].min(), P[:, 1].max(), B)
    kinds.append((np.stack((x, y0), 1), np.stack((x, y0 + rng.uniform(0, 1, B)), 1)))
    y = grid.origin[1] + k * grid.cell
    kinds.append((np.stack((y0, y), 1), np.stack((y0 + 2 * grid.cell, y), 1)))
    far = grid.origin + 1e3 * (grid.cell + 1)
    kinds.append((np.tile(far, (B, 1)), np.tile(far, (B, 1)) + 1.0))     # off the grid
    A0 = np.concatenate([a for a, _ in kinds])
    A1 = np.concatenate([b for _, b in kinds])
    m = len(A0)
    span = float(np.ptp(P, axis=0).max())
    cap = rng.choice([0.0, 1e-12, grid.cell, 0.05 * span, span, 10 * span], m)
    cap = cap * rng.uniform(0.5, 1.5, m)
    return A0, A1, cap, [i.repeat(len(kinds))[:m] % n, (j.repeat(len(kinds))[:m] + 1) % n]


def _same(grid, S0, S1, cap, skip):
    hits_c, hits_p = [], []
    got = near_clearance(grid, S0, S1, cap, skip, hits_c, compiled=True)
    ref = near_clearance(grid, S0, S1, cap, skip, hits_p, compiled=False)
    assert np.array_equal(got[0], ref[0])                  # bit for bit, not approximately
    assert np.array_equal(got[1], ref[1])
    assert got[2] == ref[2]

    def pairs(hits):
        return {(int(q), int(e)) for h in hits for q, e in zip(*h)}
    assert pairs(hits_c) == pairs(hits_p)
    return got, pairs(hits_c)


@pytest.mark.parametrize('name', sorted(_parts()))
def test_the_compiled_query_is_the_numpy_query(name):
    P = validate_polygon(_parts()[name]).local
    assert len(P) > DIRECT_EDGES                            # the grid path, not all edges
    grid = EdgeGrid(P)
    rng = np.random.default_rng(len(P))
    S0, S1, cap, skip = _segments(P, grid, rng, 400)
    for sk in ([], skip[:1], skip):
        (sep, wit, work), crossing = _same(grid, S0, S1, cap, sk)
        assert work > 0 and (wit >= 0).any() and (wit < 0).any()
        assert np.all(sep <= cap)
    assert crossing                                          # the chords do cross edges


def _small_parts():
    rng = np.random.default_rng(22)
    return {
        'triangle': pg.regular(3),
        'comb': pg.many_parallel('comb', 3),
        'star': pg.random_star(rng, 20),
        'sawtooth': pg.sawtooth(16),
        'gear': pg.gear(48),
        'big': pg.transform(pg.random_star(rng, 30), scale=1e4, shift=(3e4, -2e4)),
    }


@pytest.mark.parametrize('name', sorted(_small_parts()))
def test_the_compiled_every_edge_query_is_the_numpy_one(name):
    # parts of at most DIRECT_EDGES edges: every edge, the first attaining the minimum, and
    # the crossings in the same order; NaN segments keep the cap, as numpy's argmin does
    P = validate_polygon(_small_parts()[name]).local
    assert len(P) <= DIRECT_EDGES
    grid = EdgeGrid(P)
    rng = np.random.default_rng(len(P) + 1)
    S0, S1, cap, skip = _segments(P, grid, rng, 300)
    S1[::97] = np.nan
    for sk in ([], skip[:1], skip):
        hits_c, hits_p = [], []
        got = near_clearance(grid, S0, S1, cap, sk, hits_c, compiled=True)
        ref = near_clearance(grid, S0, S1, cap, sk, hits_p, compiled=False)
        assert np.array_equal(got[0], ref[0]) and np.array_equal(got[1], ref[1])
        assert got[2] == ref[2] == len(S0) * len(P)
        assert all(np.array_equal(a, b) for a, b in zip(hits_c[0], hits_p[0]))
        assert (got[1] >= 0).any() and (got[1] < 0).any() and len(hits_c[0][0])


def test_ties_name_the_largest_edge_as_the_witness():
    # the centre of a square whose sides are cut in 20 pieces: two pieces per side touch the
    # foot of the perpendicular, eight edges exactly 1 away
    side = np.linspace(-1, 1, 21)[:-1]
    V = np.concatenate([np.stack((side, -np.ones(20)), 1), np.stack((np.ones(20), side), 1),
                        np.stack((-side, np.ones(20)), 1), np.stack((-np.ones(20), -side), 1)])
    grid = EdgeGrid(V)
    S = np.zeros((1, 2))
    d = segment_separation(S, S, V, np.roll(V, -1, axis=0))
    tied = np.flatnonzero(d == d.min())
    assert len(tied) == 8
    for compiled in (True, False):
        sep, wit, _ = near_clearance(grid, S, S, np.array([10.0]), [], compiled=compiled)
        assert sep[0] == 1.0 and wit[0] == tied.max()


@settings(max_examples=150, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(['star', 'notched', 'lattice', 'comb']),
       st.floats(1e-9, 3.0), st.floats(0.0, 2 * math.pi))
def test_any_segment_any_cap(seed, name, length, angle):
    P = validate_polygon(_parts()[name]).local
    grid = EdgeGrid(P)
    rng = np.random.default_rng(seed)
    S0 = rng.uniform(P.min(0) - 0.1, P.max(0) + 0.1, (64, 2))
    S1 = S0 + length * np.array([math.cos(angle), math.sin(angle)])
    cap = rng.uniform(0, length + 0.5, 64)
    _same(grid, S0, S1, cap, [rng.integers(0, len(P), 64)])


def test_a_gripper_plan_is_the_same_with_and_without_the_kernels(monkeypatch):
    parts = [pg.notched_circle(120), pg.random_star(np.random.default_rng(3), 90),
             pg.sawtooth(16), pg.random_star(np.random.default_rng(4), 20)]
    wide = {'max_radius': 2.0, 'max_opening': 4.0}
    options = [GripperOptions(hand='parallel', mu=0.4, finger_radius=0.01, **wide),
               GripperOptions(hand='parallel', mu=0.3, **wide),
               GripperOptions(hand='three-jaw', mu=0.5, **wide),
               GripperOptions(hand='three-jaw', mu=0.5, finger_radius=0.01, **wide)]
    compiled = [plan_gripper(V, o) for V in parts for o in options]
    assert sum(p.best is not None for p in compiled) >= 10    # (the star has no three-jaw grasp)
    monkeypatch.setattr(_index, 'kernels', lambda: None)
    monkeypatch.setattr(parallel_jaw, 'kernels', lambda: None)
    plain = [plan_gripper(V, o) for V in parts for o in options]
    for a, b in zip(compiled, plain):
        assert a == b                         # every grasp, value and flag (not the timings)
        assert a.stats['evaluations'] == b.stats['evaluations']
        assert a.stats['levels'] == b.stats['levels']


def _clearance_both_ways(monkeypatch, seen):
    # every clearance rating of a plan both ways: the compiled stages and the numpy reference,
    # whose witness and chain tests the other wrappers answer both ways in turn
    plain = parallel_jaw.parallel_clearance

    def both(part, E1, E2, S, H, compiled=None):
        got = plain(part, E1, E2, S, H, compiled=True)
        ref = plain(part, E1, E2, S, H, compiled=False)
        for key in ('chord', 'sweep1', 'sweep2'):
            assert np.array_equal(got[0][key], ref[0][key], equal_nan=True)
        for f in ('feasible', 'excluded', 'clear', 'sure', 'work'):
            assert np.array_equal(getattr(got[1], f), getattr(ref[1], f))
        seen['rated'] = seen.get('rated', 0) + len(E1)
        seen['excluded'] = seen.get('excluded', 0) + int(got[1].excluded.sum())
        return got
    monkeypatch.setattr(parallel_jaw, 'parallel_clearance', both)


def test_the_compiled_clearance_stages_are_the_numpy_ones_on_every_box_a_plan_asks(
        monkeypatch):
    # the chord and both sweeps, by stages with their witness and chain exclusions, point
    # and disk tips, spiky, notched and small parts
    seen: dict[str, int] = {}
    _clearance_both_ways(monkeypatch, seen)
    rng = np.random.default_rng(8)
    for V in (pg.random_star(rng, 300), pg.notched_circle(200), pg.sawtooth(16),
              pg.many_parallel('comb', 3)):
        for radius in (0.0, 0.01):
            plan_gripper(V, GripperOptions(hand='parallel', mu=0.5, max_opening=5.0,
                                           max_radius=5.0, finger_radius=radius))
    assert 1000 < seen['excluded'] < seen['rated']


@pytest.mark.parametrize('radius', [0.0, 0.01])
def test_the_compiled_clearance_stages_are_the_numpy_ones_on_random_boxes(radius):
    # boxes from points to wide, most of them blocked somewhere: margins, verdicts and work
    rng = np.random.default_rng(9)
    parts = [pg.random_star(rng, 300), pg.random_star(rng, 40), pg.sawtooth(16),
             pg.many_parallel('comb', 3), pg.notched_circle(200), pg.glyph_c(30)]
    for V in parts:
        part = part_of(validate_polygon(V), GripperOptions(
            hand='parallel', mu=0.5, max_opening=4.0, max_radius=5.0, finger_radius=radius))
        E1, E2 = parallel_jaw.candidate_pairs(part)
        k = rng.integers(0, len(E1), 3000)
        E1, E2 = E1[k], E2[k]
        S = rng.uniform(0, 1, (3000, 2)) * part.ell[np.stack((E1, E2), axis=1)]
        H = rng.uniform(0, 0.05, (3000, 2)) * rng.choice([0.0, 0.01, 1.0], (3000, 1))
        got = parallel_jaw.parallel_clearance(part, E1, E2, S, H, compiled=True)
        ref = parallel_jaw.parallel_clearance(part, E1, E2, S, H, compiled=False)
        for key in got[0]:
            assert np.array_equal(got[0][key], ref[0][key], equal_nan=True)
        for f in ('feasible', 'excluded', 'clear', 'work'):
            assert np.array_equal(getattr(got[1], f), getattr(ref[1], f))
        assert 0 < got[1].excluded.mean() < 1


def test_the_compiled_chain_test_is_the_numpy_one_on_every_box_a_plan_asks(monkeypatch):
    # point tips (R = 0) on spiky and notched parts: every _chain_blocks call of the search
    # (the numpy reference's: the compiled stages test the same chains), answered both ways
    _clearance_both_ways(monkeypatch, {})
    plain = parallel_jaw._chain_blocks
    seen = {'boxes': 0, 'blocked': 0}

    def both(corners, t, first, E1, E2, compiled=None):
        got = plain(corners, t, first, E1, E2, compiled=True)
        ref = plain(corners, t, first, E1, E2, compiled=False)
        assert np.array_equal(got, ref)
        seen['boxes'] += len(t)
        seen['blocked'] += int(got.sum())
        return got
    monkeypatch.setattr(parallel_jaw, '_chain_blocks', both)
    rng = np.random.default_rng(5)
    for V in (pg.random_star(rng, 300), pg.notched_circle(200), pg.sawtooth(90)):
        plan_gripper(V, GripperOptions(hand='parallel', mu=0.5, max_opening=5.0,
                                       max_radius=5.0))
    assert 100 < seen['blocked'] < seen['boxes']          # both answers are compared


@pytest.mark.parametrize('name', ['star', 'notched', 'lattice', 'comb', 'big'])
def test_the_compiled_region_test_is_the_numpy_one(name):
    # random convex hexagons (zonotopes) and triangles, with R = 0 and R > 0, strict or not
    P = validate_polygon(_parts()[name]).local
    grid = EdgeGrid(P)
    rng = np.random.default_rng(len(P) + 7)
    span = float(np.ptp(P, axis=0).max())
    B = 600
    base = rng.uniform(P.min(0), P.max(0), (B, 2))
    g = [rng.normal(scale=rng.choice([1e-3, 0.05, 0.3]) * span, size=(B, 2)) for _ in range(3)]
    shapes = [_index.zonotope(base, *g), np.stack((base, base + g[0], base + g[1]), axis=1)]
    skip = [rng.integers(0, len(P), B), rng.integers(0, len(P), B)]
    both = 0
    for V in shapes:
        for R in (0.0, 1e-3 * span):
            for strict in (True, False):
                for sk in ([], skip):
                    got = _index.region_clear(grid, V, sk, R, strict, compiled=True)
                    ref = _index.region_clear(grid, V, sk, R, strict, compiled=False)
                    assert np.array_equal(got, ref)
                    both += bool(got.any() and not got.all())
    assert both >= 8                                         # clear and blocked both seen


def test_the_compiled_region_test_is_the_numpy_one_on_every_call_of_a_plan(monkeypatch):
    # the three-jaw's sweep regions, small parts (every edge) and large (the grid)
    plain = _index.region_clear
    seen = {'regions': 0, 'clear': 0}

    def both(grid, V, skip, R, strict, compiled=None):
        got = plain(grid, V, skip, R, strict, compiled=True)
        assert np.array_equal(got, plain(grid, V, skip, R, strict, compiled=False))
        seen['regions'] += len(got)
        seen['clear'] += int(got.sum())
        return got
    monkeypatch.setattr(three_jaw, 'region_clear', both)
    rng = np.random.default_rng(6)
    for V in (pg.notched_circle(48), pg.random_star(rng, 20), pg.notched_circle(200)):
        for radius in (0.0, 0.01):
            o = GripperOptions(hand='three-jaw', mu=0.5, finger_radius=radius, max_radius=2.0,
                               max_opening=4.0)
            assert plan_gripper(V, o).best is not None
    assert 0 < seen['clear'] < seen['regions']


def test_the_compiled_witness_test_is_the_numpy_one_on_every_box_a_plan_asks(monkeypatch):
    # chords and both sweeps (disk tips and point tips), spiky and notched parts (the numpy
    # reference's calls: the compiled stages test the same edges)
    _clearance_both_ways(monkeypatch, {})
    plain = parallel_jaw._Corners.blocked
    seen = {kind: [0, 0] for kind in range(3)}

    def both(corners, t, e, kind, compiled=None):
        got = plain(corners, t, e, kind, compiled=True)
        assert np.array_equal(got, plain(corners, t, e, kind, compiled=False))
        seen[kind][0] += len(t)
        seen[kind][1] += int(got.sum())
        return got
    monkeypatch.setattr(parallel_jaw._Corners, 'blocked', both)
    rng = np.random.default_rng(7)
    for V in (pg.random_star(rng, 300), pg.notched_circle(200), pg.sawtooth(90)):
        for radius in (0.0, 0.01):
            plan_gripper(V, GripperOptions(hand='parallel', mu=0.5, max_opening=5.0,
                                           max_radius=5.0, finger_radius=radius))
    for kind in range(3):                                     # both answers, every kind
        assert 0 < seen[kind][1] < seen[kind][0], seen


def test_without_the_extension_numpy_answers_and_compiled_true_refuses(monkeypatch):
    monkeypatch.setattr(_index, 'kernels', lambda: None)
    P = validate_polygon(pg.notched_circle(100)).local
    grid = EdgeGrid(P)
    S = P[:5]
    ref = near_clearance(grid, S, S[::-1], np.ones(5), [], compiled=False)
    got = near_clearance(grid, S, S[::-1], np.ones(5), [])
    assert np.array_equal(got[0], ref[0])
    with pytest.raises(RuntimeError, match='unavailable'):
        near_clearance(grid, S, S[::-1], np.ones(5), [], compiled=True)


def test_the_extension_refuses_malformed_grids_and_queries():
    P = validate_polygon(pg.notched_circle(100)).local
    grid = EdgeGrid(P)
    native = grid.compiled()
    k = kernels()
    with pytest.raises(ValueError, match='CSR|range'):
        k.ClearanceGrid(grid.P, grid.Q, grid.lo, grid.hi, grid.edges + len(P), grid.start,
                        0.0, 0.0, grid.cell, grid.nx, grid.ny, 1e-9, 1e-300)
    with pytest.raises(ValueError, match='no cells'):
        k.ClearanceGrid(grid.P, grid.Q, grid.lo, grid.hi, grid.edges, grid.start,
                        0.0, 0.0, 0.0, grid.nx, grid.ny, 1e-9, 1e-300)
    with pytest.raises(ValueError, match='shape'):
        native.near_clearance(P[:3], P[:2], np.ones(3), np.zeros((0, 3)), False)
    with pytest.raises(ValueError, match='skip'):
        native.near_clearance(P[:3], P[:3], np.ones(3), np.zeros(3), False)


def test_the_staged_clearance_is_the_one_piece_clearance(monkeypatch):
    # the pieces are a cost heuristic: at points (zero-width boxes) every verdict is the
    # one-piece test's; where neither excludes a box, its margins have the one-piece signs and,
    # where positive (clearances, not depths of a crossing), its values (to rounding: a piece's
    # distance is computed from its own ends); no box the pieces exclude has a feasible centre
    rng = np.random.default_rng(10)
    parts = [pg.sawtooth(400), pg.tilted_comb(400), pg.random_star(rng, 300),
             pg.notched_circle(200)]
    whole = ((((0.0, 0), (1.0, 0)),), (((0.0, 0), (1.0, 0)),))
    rated = excluded = positive = 0
    for V in parts:
        V = V / np.abs(V).max()
        part = part_of(validate_polygon(V), GripperOptions(
            hand='parallel', mu=0.5, max_opening=5.0, max_radius=5.0))
        E1, E2 = parallel_jaw.candidate_pairs(part)
        k = rng.integers(0, len(E1), 3000)
        E1, E2 = E1[k], E2[k]
        S = rng.uniform(0, 1, (3000, 2)) * part.ell[np.stack((E1, E2), axis=1)]
        for H in (np.zeros((3000, 2)), rng.uniform(0, 0.01, (3000, 2))):
            staged = parallel_jaw.parallel_clearance(part, E1, E2, S, H)
            with monkeypatch.context() as m:
                m.setattr(parallel_jaw, 'CLEARANCE_STAGES', whole)
                one = parallel_jaw.parallel_clearance(part, E1, E2, S, H)
                centre = parallel_jaw.parallel_clearance(part, E1, E2, S, np.zeros_like(H))
            both = ~staged[1].excluded & ~one[1].excluded
            for key in ('chord', 'sweep1', 'sweep2'):
                a, b = staged[0][key][both], one[0][key][both]
                assert np.array_equal(a > 0, b > 0)
                assert np.allclose(a[a > 0], b[a > 0], rtol=0, atol=1e-13)
                positive += int((a > 0).sum())
            if not H.any():
                assert np.array_equal(staged[1].feasible, one[1].feasible)
            assert not np.any(staged[1].excluded & centre[1].feasible)
            rated, excluded = rated + len(E1), excluded + int(staged[1].excluded.sum())
    assert 0 < excluded < rated and positive > 300
