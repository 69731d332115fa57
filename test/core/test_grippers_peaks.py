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
The parallel jaw's peaks: where the first-order model of epsilon tops each box.

Claims: the peak is inside its box and the model there is its maximum over the box (at least
its value at the centre, the corners and random points); rating the peaks of boxes near their
pair's best changes no certified optimum (each pair's value within the certificate, the best
grasp's epsilon too, every returned grasp feasible) on random, notched, toothed and banded
parts; on a flat ridge (a zigzag band: epsilon constant to 1e-9 along a long segment) the best
value reaches the ridge's top and the search rates several times fewer boxes.
"""

from grasp3_core import GripperOptions, plan_gripper
from grasp3_core.anytime import Budget
from grasp3_core.grippers import parallel_jaw
from grasp3_core.grippers._bounds import _tetra_faces
from grasp3_core.grippers._bounds import tetrahedron_peak
from grasp3_core.grippers._part import part_of
from grasp3_core.polygon import validate_polygon
from grasp3_core.tolerances import EPSILON_CERTIFY
import numpy as np
from polygons import notched_circle, random_star, sawtooth, tilted_comb, zigzag_band
import pytest


def _model(W, A, H, delta):
    """Evaluate the faces' first-order model ``min_F f_F + g_F . delta`` at offsets (B, P, 2)."""
    f, g, _, _ = _tetra_faces(W, A, H)
    return (f[:, None, :] + np.einsum('bfk,bpk->bpf', g, delta)).min(axis=2)


def _boxes(rng, B):
    F = rng.normal(size=(B, 4, 2))
    F /= np.linalg.norm(F, axis=2)[..., None]
    W = np.concatenate((F, rng.normal(size=(B, 4, 1)) * 0.5), axis=2)
    A = rng.normal(size=(B, 4, 2)) * rng.choice([0.1, 1.0, 3.0], size=(B, 1, 1))
    A[:, :2, 1] = A[:, 2:, 0] = 0.0                    # each contact moves alone
    H = rng.uniform(0, 1, (B, 2)) * rng.choice([1e-4, 1e-2, 0.3], size=(B, 1))
    H[rng.random(B) < 0.1, 0] = 0.0                    # degenerate: a zero width
    return W, A, H


def test_the_peak_is_the_models_maximum_over_its_box():
    rng = np.random.default_rng(7)
    W, A, H = _boxes(rng, 3000)
    delta, top = tetrahedron_peak(W, A, H)
    ok = np.isfinite(top)
    assert ok.sum() > 1000                               # most boxes keep their orientation
    assert np.all(np.abs(delta) <= H)
    corners = np.array([[a, b] for a in (-1, 1) for b in (-1, 1)] + [[0, 0]], dtype=float)
    tries = np.concatenate((corners[None] * H[:, None, :],
                            rng.uniform(-1, 1, (len(H), 400, 2)) * H[:, None, :]), axis=1)
    most = _model(W, A, H, tries).max(axis=1)
    at = _model(W, A, H, delta[:, None, :])[:, 0]
    scale = 1e-12 * (1 + np.abs(most))
    assert np.all(at[ok] >= top[ok] - scale[ok])            # the model there is the value
    assert np.all(top[ok] >= most[ok] - scale[ok])           # and no tried point beats it


def _search(V, peaks, keep=3):
    o = GripperOptions(hand='parallel', max_opening=5.0, max_radius=5.0, top=keep)
    part = part_of(validate_polygon(V), o)
    pi, pj = parallel_jaw.candidate_pairs(part)
    res = parallel_jaw.search_parallel(part, pi, pj, keep, Budget('gripper', 10**8),
                                       peaks=peaks)
    return part, pi, pj, res


PARTS = {'star 30': random_star(np.random.default_rng(3), 30),
         'star 60': random_star(np.random.default_rng(4), 60),
         'notched 40': notched_circle(40),
         'sawtooth 60': sawtooth(60),
         'tilted comb 80': tilted_comb(80),
         'zigzag band 120': zigzag_band(120)}


@pytest.mark.parametrize('name', list(PARTS))
def test_peaks_change_no_certified_optimum(name):
    V = PARTS[name] / np.abs(PARTS[name]).max()
    part, pi, pj, plain = _search(V, False)
    _, _, _, peaked = _search(V, True)
    assert plain.certified and peaked.certified
    top = plain.value.max()
    assert abs(peaked.value.max() - top) <= EPSILON_CERTIFY
    # every pair that matters (within the listing's reach) keeps its value to the certificate
    near = plain.value >= np.sort(plain.value)[-3] - 3 * EPSILON_CERTIFY
    assert np.all(np.abs(peaked.value[near] - plain.value[near]) <= EPSILON_CERTIFY)
    # every value found is a feasible grasp's epsilon
    found = np.flatnonzero(np.isfinite(peaked.value))
    cv = parallel_jaw.parallel_rules(part, pi[found], pj[found], peaked.params[found],
                                     np.zeros((len(found), 2)))[1]
    assert np.all(cv.feasible)
    assert np.allclose(cv.eps, peaked.value[found], rtol=0, atol=1e-12)


@pytest.fixture(scope='module')
def ridge():
    """Return a zigzag band of 400 vertices (unit half-width) and its plain search."""
    V = zigzag_band(400)
    V = V / np.abs(V).max()
    return V, _search(V, False, keep=1)[3]


def test_a_flat_ridge_costs_few_boxes(ridge):
    V, plain = ridge
    _, _, _, peaked = _search(V, True, keep=1)
    assert plain.certified and peaked.certified
    assert peaked.value.max() >= plain.value.max() - EPSILON_CERTIFY
    assert 3 * peaked.evaluations < plain.evaluations


def test_the_plan_reaches_the_ridge_and_returns_a_feasible_grasp(ridge):
    V, plain = ridge
    p = plan_gripper(V, GripperOptions(hand='parallel', max_opening=5.0, max_radius=5.0))
    assert p.certified and p.best.epsilon >= plain.value.max() - EPSILON_CERTIFY
    o = GripperOptions(hand='parallel', max_opening=5.0, max_radius=5.0)
    part = part_of(validate_polygon(V), o)
    i, j = p.best.edges
    c = part.polygon.to_local(p.best.contacts)
    S = np.array([[(c[0] - part.A[i]) @ part.T[i], (c[1] - part.A[j]) @ part.T[j]]])
    cv = parallel_jaw.parallel_rules(part, np.array([i]), np.array([j]), S, np.zeros((1, 2)))[1]
    assert cv.feasible[0] and abs(cv.eps[0] - p.best.epsilon) <= 1e-9


def test_peaks_count_as_work_and_a_work_bound_stops_the_search(ridge):
    # bounded: the peaks rated are work, so the search stops at its work bound (uncertified,
    # with a gap), having spent at most the bound and one step more
    V, plain = ridge
    o = GripperOptions(hand='parallel', max_opening=5.0, max_radius=5.0)
    part = part_of(validate_polygon(V), o)
    pi, pj = parallel_jaw.candidate_pairs(part)
    bound = plain.work // 20
    res = parallel_jaw.search_parallel(part, pi, pj, 1, Budget('gripper', bound))
    assert not res.certified and res.gap > 0
    assert bound <= res.work < plain.work
