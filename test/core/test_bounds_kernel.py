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
The C++ epsilon bounds and hull qualities are the numpy ones, bit for bit.

``grippers._bounds.epsilon_bound``, ``force_bound`` and ``geometry.wrenches.hull_quality_many``
run in ``grasp3_core._kernels`` when it is built; the numpy code is the reference, its short
sums written in index order (``geometry.sums``) so that it gives the same bits on every CPU
(docs/kernels.md, "Bounds").  Point sets are built where a port would slip: flat and
collinear sets, repeated points, tiny and huge scales, zero and wide boxes, boxes over which
a tetrahedron turns over; then every call of whole plans is answered both ways.
"""

import functools
import operator

from grasp3_core import (FingerOptions, FixtureOptions, GripperOptions, plan_fingers,
                         plan_fixture, plan_gripper)
from grasp3_core.compiled import kernels
from grasp3_core.fingers import search as finger_search
from grasp3_core.fixtures import _part as fixture_part, search as fixture_search
from grasp3_core.geometry import wrenches
from grasp3_core.geometry.sums import dot, ordered_sum
from grasp3_core.grippers import _bounds, _intervals, parallel_jaw, three_jaw
from grasp3_core.grippers._part import chord_directions_meet, part_of
from grasp3_core.polygon import validate_polygon
from grasp3_core.tolerances import HULL_TOL, TINY
from hypothesis import given, settings, strategies as st
import numpy as np
import polygons as pg
import pytest

pytestmark = pytest.mark.skipif(kernels() is None, reason='grasp3_core._kernels is not built')

#: A plate for parts about 4 units across (unit pitch).
FIXTURE = FixtureOptions(plate=(7, 7), pitch=1.0, pin_radius=0.2, clamp_travel=1.5,
                         clamp_radius=0.4)


def same(a, b):
    return np.array_equal(a, b, equal_nan=True)


def _sets(rng, B, m, d):
    """Wrench sets, slopes and half-widths, a share of each kind a port could get wrong."""
    W = rng.normal(size=(B, m, 3)) * rng.choice([1e-7, 1.0, 1e4], size=(B, 1, 1))
    k = B // 8
    W[:k, :, 2] *= 1e-13                                  # nearly flat (torques vanish)
    W[k:2 * k, -1] = W[k:2 * k, 0]                        # a repeated point
    W[2 * k:3 * k] = W[2 * k:3 * k, :1] + np.linspace(0, 1, m)[None, :, None] * (
        W[2 * k:3 * k, 1:2] - W[2 * k:3 * k, :1])         # collinear
    W[3 * k:4 * k] = np.round(W[3 * k:4 * k])             # integer points: exact ties
    A = rng.normal(size=(B, m, d)) * rng.choice([0.0, 1e-6, 1.0, 30.0], size=(B, 1, 1))
    H = np.abs(rng.normal(size=(B, d))) * rng.choice([0.0, 1e-9, 1e-3, 0.3], size=(B, 1))
    return W, A, H


@pytest.mark.parametrize('m, d', [(4, 2), (4, 1), (6, 1), (3, 1), (5, 2), (7, 1), (7, 2)])
def test_the_compiled_bounds_are_the_numpy_bounds(m, d):
    rng = np.random.default_rng(100 * m + d)
    W, A, H = _sets(rng, 4000, m, d)
    got = _bounds.epsilon_bound(W, A, H, compiled=True)
    ref = _bounds.epsilon_bound(W, A, H, compiled=False)
    assert same(got, ref)
    assert np.isfinite(ref).mean() > 0.5 and (ref == np.inf).any()   # both kinds compared
    assert same(wrenches.hull_quality_many(W, compiled=True),
                wrenches.hull_quality_many(W, compiled=False))
    F = W[:, :, :2]
    assert same(_bounds.force_bound(F, compiled=True), _bounds.force_bound(F, compiled=False))


@pytest.mark.parametrize('m', [3, 4, 6, 7])
def test_the_compiled_facets_are_the_numpy_facets(m):
    W = _sets(np.random.default_rng(m), 3000, m, 1)[0]
    got = kernels().hull_facets(W, HULL_TOL, TINY)
    ref = wrenches.hull_facets_many(W)
    assert all(same(a, b) for a, b in zip(got, ref))
    assert 0 < ref[2].mean() < 1                          # facets and non-facets


def test_tetrahedra_that_turn_over_in_their_box_have_no_tetrahedron_bound():
    # the four points nearly coplanar, torque slopes that flip the volume's sign in the box
    rng = np.random.default_rng(8)
    W, A, H = _sets(rng, 2000, 4, 2)
    W[:, :, 2] = 1e-6 * rng.normal(size=(2000, 4))
    H[:] = 0.5
    got = _bounds.tetrahedron_bound(W, A, H)
    assert (got == np.inf).mean() > 0.2
    assert same(_bounds.epsilon_bound(W, A, H, compiled=True),
                _bounds.epsilon_bound(W, A, H, compiled=False))


_coord = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


@settings(max_examples=150, deadline=None)
@given(st.integers(3, 7), st.integers(1, 2), st.integers(0, 2 ** 32 - 1),
       st.lists(_coord, min_size=3, max_size=3), st.sampled_from([0.0, 1e-12, 1e-4, 1.0]))
def test_any_sets_any_boxes(m, d, seed, shift, width):
    rng = np.random.default_rng(seed)
    W, A, H = _sets(rng, 64, m, d)
    W = W + np.array(shift)                               # the origin far outside, or not
    H = H * 0 + width
    assert same(_bounds.epsilon_bound(W, A, H, compiled=True),
                _bounds.epsilon_bound(W, A, H, compiled=False))
    assert same(wrenches.hull_quality_many(W, compiled=True),
                wrenches.hull_quality_many(W, compiled=False))


def _both(fn, seen, key):
    def call(*args, compiled=None):
        got = fn(*args, compiled=True)
        assert same(got, fn(*args, compiled=False))
        seen[key] += len(got)
        return got
    return call


@pytest.mark.parametrize('name', ['star', 'jittered', 'gear', 'square'])
def test_the_parallel_jaw_ratings_are_the_numpy_ones_on_random_boxes(name):
    # contacts anywhere on or past their edges, at vertices, on one edge (opening 0), point
    # boxes and wide ones: margins, epsilon, verdicts and the tight bound, bit for bit
    rng = np.random.default_rng(12)
    V = {'star': pg.random_star(rng, 200), 'gear': pg.gear(48), 'square': pg.regular(4),
         'jittered': pg.regular(1000) + rng.normal(scale=1e-9, size=(1000, 2))}[name]
    part = part_of(validate_polygon(V), GripperOptions(hand='parallel', mu=0.5,
                                                       max_opening=5.0, max_radius=5.0))
    B = 20000
    E1, E2 = rng.integers(0, part.n, B), rng.integers(0, part.n, B)
    E2[:200] = E1[:200]
    S = rng.uniform(-0.1, 1.2, (B, 2)) * part.ell[np.stack((E1, E2), axis=1)]
    S[200:400] = 0.0
    H = rng.uniform(0, 0.01, (B, 2)) * rng.choice([0.0, 1e-9, 1.0, 30.0], (B, 1))
    for epsilon in (True, False):
        got = parallel_jaw.parallel_cheap(part, E1, E2, S, H, epsilon, compiled=True)
        assert _same_rating(got, parallel_jaw.parallel_cheap(part, E1, E2, S, H, epsilon,
                                                             compiled=False))
    assert 0 < got[1].feasible.mean() < 1 and got[1].excluded.any() and got[1].sure.any()
    bound = parallel_jaw.parallel_bound(part, E1, E2, S, H, compiled=True)
    assert same(bound, parallel_jaw.parallel_bound(part, E1, E2, S, H, compiled=False))
    assert np.isfinite(bound).mean() > 0.5


@pytest.mark.parametrize('radius', [0.0, 0.02, 0.3])
def test_the_chord_direction_test_is_the_numpy_one_on_random_pairs(radius):
    # pairs of edges anywhere (an edge with itself, allowed parts shrunk to points or gone
    # when the radius is large), windows of every centre and width; scalar windows broadcast
    rng = np.random.default_rng(13)
    both = 0
    for V in (pg.random_star(rng, 300), pg.regular(64), pg.sawtooth(60), pg.rectangle(3, 1)):
        part = part_of(validate_polygon(V), GripperOptions(
            hand='parallel', mu=0.5, max_opening=5.0, max_radius=5.0, finger_radius=radius))
        ea, eb = rng.integers(0, part.n, 20000), rng.integers(0, part.n, 20000)
        eb[:300] = ea[:300]
        centre, half = rng.uniform(-7, 7, 20000), rng.uniform(0, 1.6, 20000)
        got = chord_directions_meet(part, ea, eb, centre, half, compiled=True)
        assert np.array_equal(got, chord_directions_meet(part, ea, eb, centre, half,
                                                         compiled=False))
        both += bool(0.05 < got.mean() < 0.95)
        one = chord_directions_meet(part, ea, eb, 0.3, 0.2, compiled=True)
        assert np.array_equal(one, chord_directions_meet(part, ea, eb, 0.3, 0.2,
                                                         compiled=False))
    assert both >= 3                                   # meeting and missing both seen
    assert len(chord_directions_meet(part, ea[:0], eb[:0], centre[:0], half[:0])) == 0


def _both_parallel(fn, seen, key):
    # a parallel-jaw rating both ways: the compiled kernel and the numpy reference (whose
    # bounds and qualities the wrappers of _both compare in turn)
    def call(*args, compiled=None, **kw):
        got = fn(*args, compiled=True, **kw)
        ref = fn(*args, compiled=False, **kw)
        assert _same_rating(got, ref)
        seen[key] += len(args[1])
        return got
    return call


def _same_rating(a, b):
    if isinstance(a, np.ndarray):
        return same(a, b)
    (ma, ca), (mb, cb) = a, b
    return (ma.keys() == mb.keys() and all(same(ma[k], mb[k]) for k in ma)
            and all(same(np.asarray(getattr(ca, f)), np.asarray(getattr(cb, f)))
                    for f in ('eps', 'lip', 'feasible', 'excluded', 'clear', 'sure')))


def test_every_bound_and_quality_of_whole_plans_is_the_same_both_ways(monkeypatch):
    seen = {'bound': 0, 'force': 0, 'quality': 0, 'parallel cheap': 0, 'parallel bound': 0}
    monkeypatch.setattr(parallel_jaw, 'parallel_cheap',
                        _both_parallel(parallel_jaw.parallel_cheap, seen, 'parallel cheap'))
    monkeypatch.setattr(parallel_jaw, 'parallel_bound',
                        _both_parallel(parallel_jaw.parallel_bound, seen, 'parallel bound'))
    seen['chords'] = 0
    for module in (parallel_jaw, three_jaw):
        monkeypatch.setattr(module, 'chord_directions_meet',
                            _both_parallel(chord_directions_meet, seen, 'chords'))
    for module in (parallel_jaw, three_jaw):
        monkeypatch.setattr(module, 'epsilon_bound', _both(_bounds.epsilon_bound, seen, 'bound'))
        monkeypatch.setattr(module, 'force_bound', _both(_bounds.force_bound, seen, 'force'))
    for module in (parallel_jaw, three_jaw, fixture_search, fixture_part, finger_search):
        monkeypatch.setattr(module, 'hull_quality_many',
                            _both(wrenches.hull_quality_many, seen, 'quality'))
    rng = np.random.default_rng(9)
    wide = {'max_radius': 2.0, 'max_opening': 4.0}
    for V in (pg.notched_circle(120), pg.random_star(rng, 60), pg.regular(30)):
        for hand in ('parallel', 'three-jaw'):
            plan_gripper(V, GripperOptions(hand=hand, mu=0.4, **wide))
    plan_fixture(3 * pg.random_star(rng, 10), FIXTURE)
    plan_fingers(pg.random_star(rng, 16), FingerOptions(m=4, spacing=0.3))
    assert min(seen.values()) > 100, seen


def test_plans_are_the_same_with_and_without_the_kernels(monkeypatch):
    rng = np.random.default_rng(10)
    parts = [pg.notched_circle(100), pg.random_star(rng, 40), pg.gear(24)]
    wide = {'max_radius': 2.0, 'max_opening': 4.0}
    options = [GripperOptions(hand='parallel', mu=0.4, finger_radius=0.01, **wide),
               GripperOptions(hand='parallel', mu=0.2, **wide),
               GripperOptions(hand='three-jaw', mu=0.5, **wide)]
    fixture = 3 * pg.random_star(rng, 10)

    def plans():
        return ([plan_gripper(V, o) for V in parts for o in options],
                plan_fixture(fixture, FIXTURE).fixtures,
                plan_fingers(parts[1], FingerOptions(m=4, spacing=0.3)).best)
    compiled = plans()
    assert sum(p.best is not None for p in compiled[0]) >= 6 and compiled[1]
    monkeypatch.setattr(_bounds, 'kernels', lambda: None)
    monkeypatch.setattr(wrenches, 'kernels', lambda: None)
    monkeypatch.setattr(parallel_jaw, 'kernels', lambda: None)
    plain = plans()
    for a, b in zip(compiled[0], plain[0]):
        assert a == b                         # every grasp, value and flag (not the timings)
        assert a.stats['evaluations'] == b.stats['evaluations']
    assert compiled[1:] == plain[1:]


def test_without_the_extension_numpy_answers_and_compiled_true_refuses(monkeypatch):
    W, A, H = _sets(np.random.default_rng(11), 50, 4, 2)
    ref = _bounds.epsilon_bound(W, A, H, compiled=False)
    monkeypatch.setattr(_bounds, 'kernels', lambda: None)
    monkeypatch.setattr(wrenches, 'kernels', lambda: None)
    assert same(_bounds.epsilon_bound(W, A, H), ref)
    for call in (lambda: _bounds.epsilon_bound(W, A, H, compiled=True),
                 lambda: _bounds.force_bound(W[:, :, :2], compiled=True),
                 lambda: wrenches.hull_quality_many(W, compiled=True)):
        with pytest.raises(RuntimeError, match='unavailable'):
            call()


def test_the_extension_refuses_malformed_sets():
    k = kernels()
    W = np.zeros((5, 4, 3))
    for bad in (np.zeros((5, 8, 3)), np.zeros((5, 2, 3)), np.zeros((5, 4, 2)), np.zeros((5, 4))):
        with pytest.raises(ValueError, match='W has the wrong shape'):
            k.hull_quality(bad, HULL_TOL, TINY)
    with pytest.raises(ValueError, match='A has the wrong shape'):
        k.epsilon_bound(W, np.zeros((5, 4, 3)), np.zeros((5, 3)), HULL_TOL, TINY)
    with pytest.raises(ValueError, match='H has the wrong shape'):
        k.epsilon_bound(W, np.zeros((5, 4, 2)), np.zeros((4, 2)), HULL_TOL, TINY)
    with pytest.raises(ValueError, match='F has the wrong shape'):
        k.force_bound(np.zeros((5, 1, 2)), HULL_TOL)


def test_a_large_set_runs_the_numpy_reference():
    # more than KERNEL_POINTS points (numpy sums their mean pairwise): not sent to C++
    W = _sets(np.random.default_rng(12), 30, wrenches.KERNEL_POINTS + 1, 1)[0]
    assert same(wrenches.hull_quality_many(W), wrenches.hull_quality_many(W, compiled=False))


def test_ordered_sums_add_in_index_order():
    # ((x0 + x1) + x2) + ...: cancellations land where Python's left-to-right sum puts them
    rng = np.random.default_rng(13)
    x = rng.normal(size=(200, 5)) * rng.choice([1.0, 1e16], size=(200, 5))
    y = rng.normal(size=(200, 5))
    left = [functools.reduce(operator.add, map(float, row)) for row in x]
    assert ordered_sum(x).tolist() == left
    assert ordered_sum(x.T, axis=0).tolist() == left
    assert dot(x, y).tolist() == [functools.reduce(operator.add, map(float, r * q))
                                  for r, q in zip(x, y)]
    assert ordered_sum(np.array([1e16, 1.0, -1e16])) == 0.0     # not (x0 + x2) + x1 = 1


def _chain_lengths_loop(d, width, ratio, failed, tol, budget):
    """Cut each grasp's chain in a loop: the code the vectorised _chain_lengths replaced."""
    out, caps = [], []
    for b in range(len(d)):
        cells, capped = [], []
        rest, w = float(d[b]), float(width[b])
        while len(cells) < budget[b] - 1 and rest > tol:
            cap = float(ratio[b]) * rest
            step = min(w, cap)
            cells.append(step)
            capped.append(cap < w)
            rest -= step
            w = 2 * step
        if not failed[b] and rest > 0:
            cells.append(rest)
            capped.append(False)
        out.append(np.array(cells if cells else [min(float(width[b]), float(d[b]))]))
        caps.append(np.array(capped if capped else [False]))
    return out, caps


@pytest.mark.parametrize('seed', range(4))
def test_the_interval_chains_are_the_per_grasp_chains(seed):
    rng = np.random.default_rng(seed)
    B = 500
    d = rng.choice([0.0, 1e-12, 1e-6, 0.1, 1.0, 7.0], B) * rng.random(B)
    width = rng.choice([1e-9, 1e-3, 0.5, 10.0], B) * rng.random(B) + 1e-15
    ratio = rng.choice([0.5, 0.125, 1.0], B)
    failed = rng.random(B) < 0.5
    budget = rng.choice([1, 2, 3, 50, 1000], B)
    lengths, caps = _chain_lengths_loop(d, width, ratio, failed, 1e-9, budget)
    for compiled in (False, True):                  # the array rounds, and C++ grasp by grasp
        count, ell, capped, ends = _intervals._chain_lengths(d, width, ratio, failed, 1e-9,
                                                             budget, compiled=compiled)
        assert count.tolist() == [len(x) for x in lengths]
        assert same(ell, np.concatenate(lengths))
        assert np.array_equal(capped, np.concatenate(caps))
        assert same(ends, np.concatenate([np.cumsum(x) for x in lengths]))
        assert count.max() > 20 and (count == 1).any()
