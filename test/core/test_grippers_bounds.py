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
The grippers' bounds of epsilon over boxes, the part's symmetries and the search by orbits.

Every bound is checked against the exact epsilon at many points of its box (random wrench
sets and real grasps of both hands); the symmetries of regular, gear and notched parts are
found and those of random parts are not; searching one candidate per orbit gives the plain
search's optimum and listing.
"""

from grasp3_core import GripperOptions, plan_gripper
from grasp3_core.anytime import Budget
from grasp3_core.geometry.wrenches import hull_quality, hull_quality_many
from grasp3_core.grippers import parallel_jaw, three_jaw
from grasp3_core.grippers._bounds import epsilon_bound, force_bound
from grasp3_core.grippers._part import part_of
from grasp3_core.grippers.planner import (finish_gripper, search_representatives,
                                          setup_gripper)
from grasp3_core.polygon import validate_polygon
from grasp3_core.polygon.symmetry import edge_orbits, symmetries_of
import numpy as np
from polygons import (gear, koch_snowflake, notched_circle, random_convex, random_star,
                      rectangle, regular, sawtooth, tilted_comb)
import pytest


def _random_boxes(rng, m, d):
    F = rng.normal(size=(m, 2))
    F /= np.linalg.norm(F, axis=1)[:, None]
    W = np.column_stack((F, rng.normal(size=m) * rng.choice([0.1, 1.0])))
    A = rng.normal(size=(m, d)) * rng.choice([0.1, 1.0, 3.0])
    if (m, d) == (4, 2):                     # the parallel jaw: each contact moves alone
        A[:2, 1] = A[2:, 0] = 0.0
    H = rng.uniform(0, 1, d) * rng.choice([1e-3, 1e-2, 0.1, 0.5])
    return W, A, H


@pytest.mark.parametrize('m, d', [(4, 2), (6, 1), (4, 1)])
def test_the_bounds_hold_everywhere_in_random_boxes(m, d):
    rng = np.random.default_rng(m * 10 + d)
    boxes = [_random_boxes(rng, m, d) for _ in range(600)]
    W = np.stack([b[0] for b in boxes])
    A = np.stack([b[1] for b in boxes])
    H = np.stack([b[2] for b in boxes])
    bound = np.minimum(epsilon_bound(W, A, H), force_bound(W[..., :2]))
    for _ in range(30):
        delta = rng.uniform(-1, 1, H.shape) * H
        corner = rng.random(len(H)) < 0.3                          # corners too
        delta[corner] = np.sign(delta[corner]) * H[corner]
        Wx = W.copy()
        Wx[..., 2] += np.einsum('bmd,bd->bm', A, delta)
        e = hull_quality_many(Wx)               # exact where > 0, an upper bound elsewhere
        for b in np.flatnonzero(e > bound + 1e-12):
            assert hull_quality(Wx[b]) <= bound[b] + 1e-12


def test_the_bounds_are_tight_on_small_boxes_around_a_grasp():
    V = random_convex(np.random.default_rng(1), 9)
    o = GripperOptions(hand='parallel', max_opening=5.0)
    p = plan_gripper(V, o)
    part = part_of(validate_polygon(V), o)
    i, j = p.best.edges
    c = part.polygon.to_local(p.best.contacts)
    S = np.array([[(c[0] - part.A[i]) @ part.T[i], (c[1] - part.A[j]) @ part.T[j]]])
    for h in (1e-2, 1e-4, 1e-6):
        b = parallel_jaw.parallel_bound(part, np.array([i]), np.array([j]), S,
                                        np.full((1, 2), h))[0]
        assert p.best.epsilon - 1e-9 <= b <= p.best.epsilon + 50 * h   # second order: h^2


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_the_bounds_hold_for_real_grasps(hand):
    rng = np.random.default_rng(2)
    for V in (random_star(rng, 9), random_convex(rng, 8), notched_circle(16)):
        o = GripperOptions(hand=hand, max_opening=5.0, max_radius=5.0)
        part = part_of(validate_polygon(V), o)
        if hand == 'parallel':
            pi, pj = parallel_jaw.candidate_pairs(part)
            k = rng.integers(0, len(pi), 40)
            S = rng.uniform(0, 1, (40, 2)) * np.column_stack((part.ell[pi[k]], part.ell[pj[k]]))
            H = rng.uniform(0, 0.05, (40, 2))
            b = parallel_jaw.parallel_bound(part, pi[k], pj[k], S, H)
            for _ in range(20):
                X = S + rng.uniform(-1, 1, (40, 2)) * H
                p = np.stack((part.A[pi[k]] + X[:, :1] * part.T[pi[k]],
                              part.A[pj[k]] + X[:, 1:] * part.T[pj[k]]), axis=1)
                n = np.stack((part.N[pi[k]], part.N[pj[k]]), axis=1)
                from grasp3_core.grippers._part import wrenches_many
                assert np.all(hull_quality_many(wrenches_many(part, p, n)) <= b + 1e-12)
        else:
            T = three_jaw.candidate_triples(part, part.grid)
            if not len(T.E):
                continue
            k = rng.integers(0, len(T.E), 40)
            Tk = T.subset(k)
            tau = Tk.lo + rng.uniform(0, 1, 40) * (Tk.hi - Tk.lo)
            h = rng.uniform(0, 0.05, 40)
            b = three_jaw.three_jaw_bound(part, Tk, tau, h)
            for _ in range(20):
                x = tau + rng.uniform(-1, 1, 40) * h
                eps = three_jaw.three_jaw_rules(part, Tk, x, np.zeros(40))[1].eps
                assert np.all(eps <= b + 1e-12)


@pytest.mark.parametrize('V, order', [(regular(12), 24), (gear(24), 12), (rectangle(3, 1), 4),
                                      (notched_circle(80), 2 * 10), (regular(7)[::-1], 14)])
def test_the_symmetries_of_symmetric_parts_are_found(V, order):
    assert symmetries_of(validate_polygon(V)).order == order


def test_random_and_slightly_perturbed_parts_have_no_symmetry():
    rng = np.random.default_rng(4)
    for V in (random_star(rng, 12), random_convex(rng, 10),
              regular(12) + rng.normal(scale=1e-9, size=(12, 2))):
        assert symmetries_of(validate_polygon(V)).order == 1


def test_an_orbit_key_is_shared_by_the_images_only():
    sym = symmetries_of(validate_polygon(regular(8)))
    E = np.array([[0, 4], [1, 5], [0, 3], [2, 7]])
    key, f, t = edge_orbits(sym, E, cyclic=False)
    assert key[0] == key[1] and key[0] != key[2]
    assert np.array_equal(np.sort(sym.apply(f[:, None], t[:, None], E), axis=1)[[0, 1]],
                          np.sort(sym.apply(f[[0]][:, None], t[[0]][:, None], E[[0]]), axis=1)
                          .repeat(2, axis=0))


@pytest.mark.parametrize('hand, V', [('parallel', regular(16)), ('parallel', gear(24)),
                                     ('three-jaw', regular(12)), ('three-jaw', gear(36)),
                                     ('parallel', notched_circle(48))])
def test_one_search_per_orbit_is_the_plain_search(hand, V):
    o = GripperOptions(hand=hand, mu=0.5, max_opening=5.0, max_radius=5.0, top=6)
    fast = plan_gripper(V, o)
    assert fast.stats['symmetry'] > 1 and fast.stats['representatives'] < fast.stats[
        'candidates']
    setup = setup_gripper(V, o, symmetric=False)
    which = np.arange(len(setup.first))
    res = search_representatives(setup, which, Budget(hand, 10 ** 9))
    plain = finish_gripper(setup, [(which, res)], Budget(hand, 10 ** 9), 0.0)
    assert fast.best.epsilon == pytest.approx(plain.best.epsilon, abs=1e-9)
    assert [g.edges for g in fast.grasps] == [g.edges for g in plain.grasps]


@pytest.mark.parametrize('radius', [0.0, 0.01])
@pytest.mark.parametrize('name', ['sawtooth', 'long sawtooth', 'notched', 'koch', 'star'])
def test_a_sweeps_witness_edge_excludes_only_cells_where_every_tip_position_is_blocked(
        name, radius, monkeypatch):
    # cells of every size across the three-jaw's candidates: each cell the rules exclude
    # (by a sweep's witness edge or otherwise) holds no feasible grasp at any of 40 points
    V = {'sawtooth': sawtooth(40), 'long sawtooth': sawtooth(120), 'notched': notched_circle(200),
         'koch': koch_snowflake(192), 'star': random_star(np.random.default_rng(3), 40)}[name]
    V = V / np.abs(V).max()
    part = part_of(validate_polygon(V), GripperOptions(
        hand='three-jaw', mu=0.5, max_opening=5.0, max_radius=5.0, finger_radius=radius))
    T = three_jaw.candidate_triples(part)
    assert len(T.E)
    witness = {'tested': 0, 'blocked': 0}
    plain = three_jaw._witness_blocks

    def counted(*args):
        out = plain(*args)
        witness['tested'] += len(out)
        witness['blocked'] += int(out.sum())
        return out
    monkeypatch.setattr(three_jaw, '_witness_blocks', counted)
    rng = np.random.default_rng(len(V))
    c = rng.integers(0, len(T.E), 3000)
    width = T.hi[c] - T.lo[c]
    h = 0.5 * width * rng.choice([1e-4, 1e-3, 1e-2, 0.1, 1.0], 3000)
    x = T.lo[c] + h + rng.uniform(0, 1, 3000) * np.maximum(width - 2 * h, 0.0)
    _, cv = three_jaw.three_jaw_rules(part, T.subset(c), x, h)
    out = np.flatnonzero(cv.excluded)
    assert witness['blocked'] > 0 and len(out) > 100
    for f in np.linspace(-1.0, 1.0, 40):
        _, pt = three_jaw.three_jaw_rules(part, T.subset(c[out]), x[out] + f * h[out],
                                          np.zeros(len(out)))
        assert not pt.feasible.any()


@pytest.mark.parametrize('radius', [0.0, 0.01])
@pytest.mark.parametrize('name', ['sawtooth', 'star', 'notched', 'tilted comb'])
def test_a_jaws_witness_edge_excludes_only_boxes_where_every_grasp_is_blocked(
        name, radius, monkeypatch):
    # boxes of every size across the parallel jaw's candidates: each box the rules exclude
    # (a sweep's first part against its witness edge among them) holds no feasible grasp
    # at any of 7 x 7 points (the numpy rules; the kernels give the same answers)
    V = {'sawtooth': sawtooth(60), 'star': random_star(np.random.default_rng(5), 80),
         'notched': notched_circle(120), 'tilted comb': tilted_comb(60)}[name]
    V = V / np.abs(V).max()
    part = part_of(validate_polygon(V), GripperOptions(
        hand='parallel', mu=0.5, max_opening=1.5, max_radius=5.0, finger_radius=radius))
    E1, E2 = parallel_jaw.candidate_pairs(part)
    seen = {'blocked': 0}
    plain = parallel_jaw._sweep_start_blocked

    def counted(*args):
        out = plain(*args)
        seen['blocked'] += int(out.sum())
        return out
    monkeypatch.setattr(parallel_jaw, '_sweep_start_blocked', counted)
    rng = np.random.default_rng(len(V))
    k = rng.integers(0, len(E1), 3000)
    E1, E2 = E1[k], E2[k]
    ell = part.ell[np.stack((E1, E2), axis=1)]
    H = 0.5 * ell * rng.choice([1e-4, 1e-3, 1e-2, 0.1, 0.5], (3000, 1))
    S = H + rng.uniform(0, 1, (3000, 2)) * (ell - 2 * H)
    _, cv = parallel_jaw.parallel_rules(part, E1, E2, S, H, compiled=False)
    out = np.flatnonzero(cv.excluded)
    assert len(out) > 100 and (radius == 0 or seen['blocked'] > 0)  # (disk tips: it blocks)
    for f1 in np.linspace(-1.0, 1.0, 7):
        for f2 in np.linspace(-1.0, 1.0, 7):
            X = S[out] + np.array([f1, f2]) * H[out]
            _, pt = parallel_jaw.parallel_rules(part, E1[out], E2[out], X, 0 * X,
                                                compiled=False)
            assert not pt.feasible.any()
