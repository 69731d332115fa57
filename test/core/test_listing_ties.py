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
The tie rule inside every listing: tie classes of epsilon first, then the hand's tie-breaker.

Parts with more than K symmetric ties (a regular polygon, a gear, a square's fixtures): the
listing is the first K of the whole order, its first grasp the reported best, and it equals
what the plain computation gives (no symmetry, every candidate) under the same rule.
"""

from grasp3_core import (FingerOptions, FixtureOptions, GripperOptions, plan_fingers,
                         plan_fixture, plan_gripper)
from grasp3_core.anytime import Budget
from grasp3_core.fingers import candidate_wrenches, place_candidates
from grasp3_core.fingers.reference import reference_sets
from grasp3_core.grippers.planner import (finish_gripper, search_representatives,
                                          setup_gripper)
from grasp3_core.polygon import validate_polygon
from grasp3_core.ranking import tie_classes, tie_order
from grasp3_core.tolerances import EPSILON_TIE, ROBUSTNESS_TIE
import numpy as np
from polygons import gear, regular
import pytest


def _plain_gripper(V, o):
    """Plan without the symmetry: every candidate searched and built."""
    setup = setup_gripper(V, o, symmetric=False)
    which = np.arange(len(setup.first))
    res = search_representatives(setup, which, Budget(o.hand, 10 ** 9))
    return finish_gripper(setup, [(which, res)], Budget(o.hand, 10 ** 9), 0.0)


def test_tie_classes_chain_from_the_top():
    v = [0.5, 0.5 + 0.6e-9, 0.5 - 0.6e-9, 0.4, 0.4]
    classes = [c.tolist() for c in tie_classes(v)]
    assert classes == [[1, 0], [2], [3, 4]]          # 0.5 - 0.6e-9 is 1.2e-9 below the top
    assert tie_order(v, [(0,), (1,), (2,), (4,), (3,)]).tolist() == [0, 1, 2, 4, 3]
    assert tie_order(v, [0] * 5, count=2).tolist() == [1, 0]


def _is_tie_ordered(grasps, scale):
    eps = [g.epsilon for g in grasps]
    assert all(b <= a + EPSILON_TIE for a, b in zip(eps, eps[1:]))
    for a, b in zip(grasps, grasps[1:]):
        if abs(a.epsilon - b.epsilon) <= EPSILON_TIE:
            assert a.robustness >= b.robustness - ROBUSTNESS_TIE * scale
            if abs(a.robustness - b.robustness) <= ROBUSTNESS_TIE * scale:
                assert a.edges < b.edges


@pytest.mark.parametrize('hand, V', [('parallel', regular(12)), ('parallel', regular(10)),
                                     ('three-jaw', gear(48)), ('three-jaw', regular(12))])
def test_a_gripper_listing_with_more_ties_than_k_follows_the_rule(hand, V):
    o = GripperOptions(hand=hand, mu=0.5, max_opening=5.0, max_radius=5.0, top=3)
    p = plan_gripper(V, o)
    everything = plan_gripper(V, GripperOptions(hand=hand, mu=0.5, max_opening=5.0,
                                                max_radius=5.0, top=200))
    tied = [g for g in everything.grasps if g.epsilon >= everything.best.epsilon - EPSILON_TIE]
    assert len(tied) > 3                                   # more ties than K
    assert p.best == p.grasps[0] and len(p.grasps) == 3
    assert [g.edges for g in p.grasps] == [g.edges for g in everything.grasps[:3]]
    assert p.best.robustness >= max(g.robustness for g in tied) - 1e-9
    scale = validate_polygon(V).scale
    _is_tie_ordered(everything.grasps, scale)
    plain = _plain_gripper(V, o)
    assert [g.edges for g in plain.grasps] == [g.edges for g in p.grasps]
    assert plain.best.epsilon == pytest.approx(p.best.epsilon, abs=1e-9)


def test_the_gear_three_jaw_top_three_lists_the_most_robust_first():
    # the defect of issue 21: the most robust of the tied grasps was missing from the listing
    o = GripperOptions(hand='three-jaw', top=3, max_radius=5.0)
    p = plan_gripper(gear(48), o)                          # 4 tied triples of teeth
    every = plan_gripper(gear(48), GripperOptions(hand='three-jaw', top=50, max_radius=5.0))
    tied = [g for g in every.grasps if g.epsilon >= every.best.epsilon - EPSILON_TIE]
    assert len(tied) == 4 and p.grasps[0] == p.best
    assert p.best.robustness >= max(g.robustness for g in tied) - 1e-12


def test_a_finger_listing_with_more_ties_than_k_is_the_plain_rule():
    V = regular(4)
    o = FingerOptions(m=5, spacing=0.3, top=4)                  # 24 sets tied at the top
    p = plan_fingers(V, o)
    poly = validate_polygon(V)
    W = candidate_wrenches(poly, place_candidates(poly, o))
    ref = reference_sets(W, 5)
    sets = list(ref)
    order = tie_order([ref[s] for s in sets], sets, 4)
    top = [s for s in sets if ref[s] >= max(ref.values()) - EPSILON_TIE]
    assert len(top) > 4
    assert [g.candidates for g in p.grasps] == [sets[i] for i in order[:4]]
    assert p.best == p.grasps[0] and p.best.candidates == min(top)


def test_a_fixture_listing_with_more_ties_than_k_is_the_start_of_the_whole_order():
    square = [[0.0, 0.0], [0.05, 0.0], [0.05, 0.05], [0.0, 0.05]]
    few = plan_fixture(square, FixtureOptions(plate=(8, 8), top=3))
    every = plan_fixture(square, FixtureOptions(plate=(8, 8), top=10 ** 4))
    best = every.fixtures[0].epsilon
    assert sum(f.epsilon >= best - EPSILON_TIE for f in every.fixtures) > 3
    assert [f.to_dict() for f in few.fixtures] == [f.to_dict() for f in every.fixtures[:3]]
    assert few.best.to_dict() == few.fixtures[0].to_dict()
    eps = [f.epsilon for f in every.fixtures]
    assert all(b <= a + EPSILON_TIE for a, b in zip(eps, eps[1:]))
