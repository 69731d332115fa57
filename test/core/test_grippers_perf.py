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
Grippers at scale: the indexed clearance, the pruned triple listing and the exact intervals.

Every fast path against the plain one it replaces (all edges, all cone-compatible triples,
dense scans) and against the shapely references, on many small random convex and non-convex
parts; ``notched_circle`` is the bench's non-convex family (narrow notches).
"""

import math

from grasp3_core import GripperOptions, plan_gripper
from grasp3_core.geometry.segments import separation_from_edges
from grasp3_core.grippers import parallel_jaw as pj
from grasp3_core.grippers import three_jaw as tj
from grasp3_core.grippers._index import EdgeGrid, near_clearance
from grasp3_core.grippers._intervals import feasible_range
from grasp3_core.grippers._part import part_of
from grasp3_core.grippers.reference import (check_parallel, check_three_jaw, reference_parallel,
                                            reference_three_jaw)
from grasp3_core.polygon import validate_polygon
from grasp3_core.tolerances import DIRECT_EDGES
from hypothesis import example, given, settings, strategies as st
import numpy as np
from polygons import hook, notched_circle, random_convex, random_star, regular
import pytest


def _part(V, **kw):
    o = GripperOptions(**kw)
    return part_of(validate_polygon(V), o), o


def _small_parts(seed, count):
    rng = np.random.default_rng(seed)
    kinds = (lambda: random_star(rng, int(rng.integers(5, 10))),
             lambda: random_convex(rng, int(rng.integers(4, 9))),
             lambda: notched_circle(int(rng.integers(10, 20))))
    return [kinds[k % 3]() for k in range(count)]


# --- the edge grid ------------------------------------------------------------------------

@pytest.mark.parametrize('n', [7, 60, 400])
def test_the_grid_clearance_is_the_all_edges_clearance_below_its_cap(n):
    rng = np.random.default_rng(n)
    for V in (random_star(rng, n), notched_circle(max(n, 9))):
        P = validate_polygon(V).local
        grid = EdgeGrid(P)
        S0 = rng.uniform(-1.2, 1.2, (3000, 2))
        S1 = S0 + rng.normal(scale=rng.choice([0.01, 0.3, 1.5]), size=(3000, 2))
        skip = rng.integers(0, len(P), 3000)
        cap = rng.uniform(0, 0.3, 3000) * rng.choice([0.0, 1.0], 3000) + 1e-9
        got, wit, work = near_clearance(grid, S0, S1, cap, [skip])
        ref = separation_from_edges(S0, S1, P, [skip])
        assert got == pytest.approx(np.minimum(ref, cap), abs=1e-15)
        hit = wit >= 0
        assert np.all(wit[hit] != skip[hit]) and 0 < work <= 3000 * len(P)
        if len(P) > DIRECT_EDGES:                   # the grid looks at fewer pairs than all
            assert work < 3000 * len(P)


# --- the pruned listings against the plain ones ------------------------------------------

def _options(rng, hand):
    return {'hand': hand, 'mu': float(rng.uniform(0.1, 1.5)),
            'max_radius': float(rng.uniform(0.3, 3.0)), 'max_opening': float(rng.uniform(0.5, 4)),
            'finger_radius': float(rng.choice([0.0, 0.02]))}


def test_the_pruned_triple_listing_keeps_every_triple_of_the_plain_one():
    rng = np.random.default_rng(8)
    for V in _small_parts(8, 90):
        part, _ = _part(V, **_options(rng, 'three-jaw'))
        fast, plain = tj.candidate_triples(part), tj.candidate_triples(part, plain=True)
        assert {tuple(e) for e in fast.E.tolist()} == {tuple(e) for e in plain.E.tolist()}
        key = np.lexsort(fast.E.T[::-1])
        key_p = np.lexsort(plain.E.T[::-1])
        assert fast.lo[key] == pytest.approx(plain.lo[key_p], abs=1e-15)
        assert fast.hi[key] == pytest.approx(plain.hi[key_p], abs=1e-15)


def test_a_dropped_pair_has_no_chord_inside_both_cones():
    # dense chords of every dropped pair: none points within atan(mu) of n_i and -n_j
    rng = np.random.default_rng(9)
    t = np.linspace(0, 1, 41)
    dropped = 0
    for V in _small_parts(9, 45):
        part, _ = _part(V, **_options(rng, 'parallel'))
        kept = set(zip(*(e.tolist() for e in pj.candidate_pairs(part))))
        plain = list(zip(*(e.tolist() for e in pj.candidate_pairs(part, plain=True))))
        dropped += len(plain) - len(kept)
        for i, j in plain:
            if (i, j) in kept:
                continue
            lo, hi = part.inset, (part.ell[i] - part.inset, part.ell[j] - part.inset)
            p = part.A[i] + (lo + t * (hi[0] - lo))[:, None] * part.T[i]
            q = part.A[j] + (lo + t * (hi[1] - lo))[:, None] * part.T[j]
            d = (q[None] - p[:, None]).reshape(-1, 2)
            d /= np.linalg.norm(d, axis=1)[:, None]
            inside = (d @ part.N[i] > np.cos(part.a)) & (-d @ part.N[j] > np.cos(part.a))
            assert not inside.any()
    assert dropped > 50


# --- the planners against the references and the plain listings ---------------------------

def _tiny_parts(seed, count):
    rng = np.random.default_rng(seed)
    kinds = (lambda: random_star(rng, int(rng.integers(5, 8))),
             lambda: random_convex(rng, int(rng.integers(4, 7))),
             lambda: notched_circle(int(rng.integers(9, 11))))
    return [kinds[k % 3]() for k in range(count)]


@settings(max_examples=5, deadline=None)
@given(seed=st.integers(0, 2 ** 31), hand=st.sampled_from(['parallel', 'three-jaw']))
@example(seed=1835, hand='parallel')     # a point tip's sweep through a vertex into the part
def test_the_fast_planner_matches_the_plain_search_and_the_reference(seed, hand):
    rng = np.random.default_rng(seed)
    V = _tiny_parts(seed, 3)[seed % 3]
    kw = _options(rng, hand)
    o = GripperOptions(**kw)
    p = plan_gripper(V, o)
    assert p.certified
    part = part_of(validate_polygon(V), o)
    if hand == 'parallel':
        pi, pj_ = pj.candidate_pairs(part, plain=True)
        n_plain = len(pi)
    else:
        n_plain = len(tj.candidate_triples(part, plain=True).E)
    assert p.stats['candidates'] <= n_plain
    ref = (reference_parallel(V, o, samples=6) if hand == 'parallel'
           else reference_three_jaw(V, o, samples=90))
    if ref is not None:
        assert p.best is not None and p.best.epsilon >= ref.epsilon - 1e-12
    if p.best is not None:
        check = check_parallel if hand == 'parallel' else check_three_jaw
        assert check(V, p.best, o) == []


# previous implementation (commit e50fcac, plain listings, all-edges clearance, breadth-first
# search): bench/bench_grippers.py --only-timings --sizes 100,300; the optima must not move
PREVIOUS = [(100, 'star', 'parallel', 0.163963580), (100, 'convex', 'parallel', 0.298076986),
            (100, 'convex', 'three-jaw', 0.446889643), (100, 'notched', 'parallel', 0.297900276),
            (100, 'notched', 'three-jaw', 0.446020818), (300, 'convex', 'three-jaw', 0.447189074),
            (300, 'notched', 'parallel', 0.298110128), (300, 'notched', 'three-jaw', 0.447059256),
            (300, 'star', 'parallel', 0.004531509)]


def _bench_part(n, fam):
    return {'star': lambda: random_star(np.random.default_rng(7 + n), n),
            'convex': lambda: regular(n), 'notched': lambda: notched_circle(n)}[fam]()


@pytest.mark.slow
@pytest.mark.parametrize('n, fam, hand, eps', PREVIOUS)
def test_the_bench_optima_are_those_of_the_previous_implementation(n, fam, hand, eps):
    p = plan_gripper(_bench_part(n, fam), GripperOptions(hand=hand, max_opening=5.0,
                                                         max_radius=5.0))
    assert p.certified and p.best.epsilon == pytest.approx(eps, abs=2e-9)


def test_a_part_of_150_vertices_certifies():
    V = _bench_part(150, 'star')
    p = plan_gripper(V, GripperOptions(hand='parallel', max_opening=5.0))
    assert p.certified and p.best is not None
    assert check_parallel(V, p.best, GripperOptions(hand='parallel', max_opening=5.0)) == []


@pytest.mark.slow
@pytest.mark.parametrize('fam', ['star', 'notched'])
@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_a_part_of_300_vertices_certifies(fam, hand):
    V = _bench_part(300, fam)
    o = GripperOptions(hand=hand, max_opening=5.0, max_radius=5.0)
    p = plan_gripper(V, o)
    assert p.certified
    if p.best is not None:
        check = check_parallel if hand == 'parallel' else check_three_jaw
        assert check(V, p.best, o) == []


# --- exact robustness intervals -----------------------------------------------------------

def _contact_positions(part, g):
    P = (g.contacts - part.polygon.to_world(np.zeros((1, 2)))[0]) / part.polygon.scale
    return np.array([[(P[k] - part.A[e]) @ part.T[e] for k, e in enumerate(g.edges)]])


@pytest.mark.parametrize('tip', [-0.39, pytest.param(-0.395, marks=pytest.mark.slow)])
def test_an_interval_never_jumps_a_gap_narrower_than_the_old_scan_step(tip):
    V = hook(tip)
    part, o = _part(V, hand='parallel', mu=0.5, max_opening=2.8)
    # squeeze x = 2 against the inner face x = 0 at height 0.68 (jaw 2 sweeps in above the finger)
    E1, E2 = np.array([1]), np.array([9])
    S = np.array([[0.68, 1.2 - 0.68]]) / part.polygon.scale

    def ok(ids, x):
        X = S[ids].copy()
        X[:, 1] = x
        return pj.parallel_rules(part, E1[ids], E2[ids], X, np.zeros_like(X))[1].feasible

    assert ok(np.zeros(1, dtype=np.intp), S[:, 1])[0]
    xs = np.linspace(part.inset, part.ell[9] - part.inset, 100001)
    dense = ok(np.zeros(len(xs), dtype=np.intp), xs)
    lo, hi = pj.contact_intervals(part, E1, E2, S)[0, 1]
    assert dense[(xs >= lo) & (xs <= hi)].all()
    # the end is a boundary: just past it a rule fails (bracketed within the tolerance)
    assert not ok(np.zeros(1, dtype=np.intp), np.array([hi + 1e-9]))[0]
    old = feasible_range(ok, S[:, 1], np.array([part.inset]), part.ell[E2] - part.inset, 256, 60)
    assert not dense[(xs >= old[0, 0]) & (xs <= old[0, 1])].all()     # the scan jumped it


def test_intervals_hold_on_every_dense_sample_of_notched_parts():
    rng = np.random.default_rng(12)
    for V in [notched_circle(24), notched_circle(40, depth=0.5, width=0.6)]:
        for hand in ('parallel', 'three-jaw'):
            kw = {'hand': hand, 'max_opening': 2.5,
                  'max_radius': 1.5, 'finger_radius': float(rng.choice([0.0, 0.01])), 'top': 2}
            part, o = _part(V, **kw)
            for g in plan_gripper(V, o).grasps:
                _assert_dense(part, g)


def _assert_dense(part, g):
    if g.hand == 'parallel':
        E1, E2, S = np.array([g.edges[0]]), np.array([g.edges[1]]), _contact_positions(part, g)
        iv = pj.contact_intervals(part, E1, E2, S)[0]
        for k in (0, 1):
            X = np.repeat(S, 1001, axis=0)
            X[:, k] = np.linspace(*iv[k], 1001)
            Z = np.zeros(1001, dtype=np.intp)
            assert pj.parallel_rules(part, E1[Z], E2[Z], X, np.zeros_like(X))[1].feasible.all()
    else:
        T = tj.candidate_triples(part)
        b = next(k for k, e in enumerate(T.E.tolist()) if tuple(e) == g.edges)
        sub = T.subset(np.full(1001, b))
        lo, hi = np.tan(np.array(g.theta_arc) - math.pi - T.theta0[b])
        pad = 1e-9 * (hi - lo)                  # the yaw -> tau round trip rounds the ends
        tau = np.linspace(lo + pad, hi - pad, 1001)
        assert tj.three_jaw_rules(part, sub, tau, np.zeros(1001))[1].feasible.all()
