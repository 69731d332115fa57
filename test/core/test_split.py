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
Split plans: pieces run anywhere and merged make the plan the unsplit planner makes.

Every hand, several piece counts, the same best, listing and certificate; one run through the
runner's workers (:func:`grasp3_core.split.plan_in_pieces`); bad piece counts are refused.
"""

from grasp3_core import (FingerOptions, FixtureOptions, GripperOptions, InvalidParameterError,
                         plan_fingers, plan_fixture, plan_gripper, PlanOptions)
from grasp3_core.split import merge_pieces, plan_in_pieces, plan_piece, split_plan
import numpy as np
from polygons import notched_circle, random_star, regular
import pytest

SQUARE = [[0.0, 0.0], [0.06, 0.0], [0.06, 0.05], [0.0, 0.05]]
CASES = [
    (random_star(np.random.default_rng(3), 30),
     GripperOptions(hand='parallel', max_opening=5.0, top=3), plan_gripper),
    (notched_circle(40), GripperOptions(hand='three-jaw', max_radius=5.0, top=4),
     plan_gripper),
    (regular(24), GripperOptions(hand='parallel', max_opening=5.0, top=5), plan_gripper),
    (random_star(np.random.default_rng(3), 20), FingerOptions(m=5, spacing=0.1, top=3),
     plan_fingers),
    (regular(12), FingerOptions(m=6, spacing=0.09, top=3), plan_fingers),
    (SQUARE, FixtureOptions(plate=(9, 9), top=4), plan_fixture),
]


def _signature(p):
    listed = getattr(p, 'grasps', None) or getattr(p, 'fixtures', ())
    return (None if p.best is None else p.best.to_dict(), [g.to_dict() for g in listed],
            p.certified, getattr(p, 'count', None))


@pytest.mark.parametrize('V, o, planner', CASES, ids=['parallel-star', 'three-jaw-notched',
                                                      'parallel-regular', 'fingers-star',
                                                      'fingers-regular', 'fixture'])
@pytest.mark.parametrize('pieces', [1, 3, 8])
def test_merged_pieces_are_the_unsplit_plan(V, o, planner, pieces):
    whole = planner(V, o)
    parts = split_plan(V, o, pieces)
    assert 1 <= len(parts) <= pieces and {p.index for p in parts} == set(range(len(parts)))
    merged = merge_pieces(V, o, [plan_piece(V, o, p) for p in reversed(parts)])
    assert _signature(merged) == _signature(whole)


def test_pieces_on_the_runner_merge_into_the_plan():
    o = FixtureOptions(plate=(9, 9), top=2)
    assert _signature(plan_in_pieces(SQUARE, o, 2)) == _signature(plan_fixture(SQUARE, o))


def test_a_piece_past_its_deadline_makes_the_merge_uncertified():
    V, o, _ = CASES[0]
    parts = split_plan(V, o, 2)
    done = [plan_piece(V, o, parts[0]), plan_piece(V, o, parts[1], deadline=0.0)]
    merged = merge_pieces(V, o, done)
    assert not merged.certified and merged.gap > 0


@pytest.mark.parametrize('pieces', [0, -1, 1.5, True])
def test_bad_piece_counts_are_refused(pieces):
    with pytest.raises(InvalidParameterError, match='pieces'):
        split_plan(SQUARE, FixtureOptions(), pieces)


def test_three_finger_plans_are_not_split():
    with pytest.raises(InvalidParameterError, match='cannot split'):
        split_plan(SQUARE, PlanOptions(), 2)
