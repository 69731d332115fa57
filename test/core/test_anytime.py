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
Anytime answers: every hand stops at its deadline with the best so far, uncertified, its gap.

A deadline already past stops a search at its first check (deterministic: no test times the
machine); a far deadline changes nothing; the answer given is a valid grasp or fixture; the
progress reports carry the best so far and a bound; :class:`~grasp3_core.anytime.Budget`.
"""

import time

from grasp3_core import (FingerOptions, FixtureOptions, GripperOptions, InvalidParameterError,
                         plan_fingers, plan_fixture, plan_gripper)
from grasp3_core.anytime import Budget, check_time_limit, deadline_of, Progress
from grasp3_core.geometry.wrenches import grasp_epsilon
from grasp3_core.grippers.reference import check_parallel, check_three_jaw
from grasp3_core.tolerances import EPSILON_MAX
import numpy as np
from polygons import notched_circle, random_star, regular
import pytest

STAR = random_star(np.random.default_rng(3), 60)
GRIPPERS = {'parallel': (notched_circle(80), check_parallel),
            'three-jaw': (STAR, check_three_jaw)}


def _gripper_options(hand, **kw):
    return GripperOptions(hand=hand, mu=0.5, max_opening=5.0, max_radius=5.0, **kw)


def test_a_budget_stops_at_its_work_bound_or_its_deadline():
    b = Budget('parallel', 10)
    assert not b.spent(10) and b.spent(11) and not b.timed_out
    past = Budget('parallel', 10, deadline=time.monotonic() - 1)
    assert past.spent(0) and past.timed_out
    assert deadline_of(None, None) is None and deadline_of(2.0, 1.0, start=0.0) == 1.0


@pytest.mark.parametrize('bad', [0, -1.0, float('nan'), float('inf'), 'soon', True])
def test_a_bad_time_limit_is_a_parameter_error(bad):
    with pytest.raises(InvalidParameterError, match='time_limit'):
        check_time_limit(bad)
    with pytest.raises(InvalidParameterError, match='time_limit'):
        plan_gripper(regular(6), GripperOptions(time_limit=bad))


def test_progress_gap_is_the_bound_above_the_best():
    assert Progress('fingers', 0.3, 0.5, 1, 0.0).gap == pytest.approx(0.2)
    assert Progress('fingers', None, 0.5, 1, 0.0).gap == 0.5
    assert Progress('fingers', 0.3, float('-inf'), 1, 0.0).gap == 0.0


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_a_gripper_past_its_deadline_answers_uncertified_with_a_valid_grasp(hand):
    V, check = GRIPPERS[hand]
    o = _gripper_options(hand)
    full = plan_gripper(V, o)
    assert full.certified and full.gap == 0
    cut = plan_gripper(V, o, deadline=time.monotonic())
    assert not cut.certified and cut.gap > 0 and cut.stats['timed_out']
    if cut.best is not None:
        assert check(V, cut.best, o) == []
        assert cut.best.epsilon <= full.best.epsilon + 1e-9
        assert full.best.epsilon <= cut.best.epsilon + cut.gap + 1e-9     # the gap is true


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_a_far_deadline_or_time_limit_changes_nothing(hand):
    V, _ = GRIPPERS[hand]
    o = _gripper_options(hand, top=3)
    plain = plan_gripper(V, o)
    late = plan_gripper(V, _gripper_options(hand, top=3, time_limit=3600.0))
    assert late == plain or (late.best.edges == plain.best.edges and late.certified)
    assert plan_gripper(V, o, deadline=time.monotonic() + 3600).certified


def test_gripper_progress_reports_the_best_so_far_and_a_bound():
    reports = []
    p = plan_gripper(STAR, _gripper_options('parallel'), progress=reports.append)
    assert reports and all(r.hand == 'parallel' for r in reports)
    assert [r.work for r in reports] == sorted(r.work for r in reports)
    final = reports[-1]
    assert final.best == pytest.approx(p.best.epsilon) and final.gap == 0.0


def test_fingers_past_their_deadline_answer_uncertified():
    V = random_star(np.random.default_rng(7), 12)
    o = FingerOptions(m=4, spacing=0.05)
    full = plan_fingers(V, o)
    cut = plan_fingers(V, o, deadline=time.monotonic())
    assert full.certified and not cut.certified and cut.gap >= 0
    assert cut.stats['timed_out']
    if cut.best is not None:
        assert cut.best.epsilon <= full.best.epsilon + 1e-9
        assert full.best.epsilon <= cut.best.epsilon + cut.gap + 1e-9
        assert cut.best.epsilon == pytest.approx(
            grasp_epsilon(V, cut.best.contacts, cut.best.normals, None), abs=1e-12)


def test_finger_progress_streams_the_best_so_far():
    reports = []
    p = plan_fingers(random_star(np.random.default_rng(7), 12),
                     FingerOptions(m=5, spacing=0.08), progress=reports.append)
    assert reports and reports[-1].best == pytest.approx(p.best.epsilon)
    bests = [r.best for r in reports if r.best is not None]
    assert bests == sorted(bests)


SQUARE = [[0.0, 0.0], [0.06, 0.0], [0.06, 0.05], [0.0, 0.05]]


def test_fixtures_past_their_deadline_answer_incomplete_with_a_gap():
    o = FixtureOptions(plate=(10, 10))
    full = plan_fixture(SQUARE, o)
    cut = plan_fixture(SQUARE, o, deadline=time.monotonic())
    assert full.complete and full.certified and full.gap == 0
    assert not cut.complete and not cut.certified and cut.stats['timed_out']
    assert full.best.epsilon <= (cut.best.epsilon if cut.best else 0.0) + cut.gap + 1e-9
    d = cut.to_dict()
    assert d['certified'] is False and d['gap'] == cut.gap


def test_a_fixture_time_limit_far_away_changes_nothing():
    o = FixtureOptions(plate=(10, 10), top=5)
    a, b = plan_fixture(SQUARE, o), plan_fixture(SQUARE, FixtureOptions(plate=(10, 10), top=5,
                                                                        time_limit=3600.0))
    assert a.count == b.count and [f.epsilon for f in a.fixtures] == \
        [f.epsilon for f in b.fixtures]


@pytest.fixture
def every_report(monkeypatch):
    """Make every budget report at every chance (no least interval)."""
    init = Budget.__init__

    def eager(self, *args, **kw):
        init(self, *args, **kw)
        self.interval = 0.0
    monkeypatch.setattr(Budget, '__init__', eager)


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw', 'fingers', 'fixture'])
def test_every_report_bounds_the_final_answer(hand, every_report):
    reports = []
    if hand == 'fingers':
        p = plan_fingers(random_star(np.random.default_rng(7), 12),
                         FingerOptions(m=4, spacing=0.05), progress=reports.append)
    elif hand == 'fixture':
        p = plan_fixture(SQUARE, FixtureOptions(plate=(10, 10)), progress=reports.append)
    else:
        p = plan_gripper(GRIPPERS[hand][0], _gripper_options(hand), progress=reports.append)
    best = p.best.epsilon
    assert len(reports) > 2 and all(r.hand == hand for r in reports)
    for r in reports[:-1]:
        assert r.best is None or r.best <= best + 1e-9
        assert max(r.bound, r.best or -np.inf) >= best - 1e-9, r    # nothing better hidden
    assert reports[-1].gap == 0.0 and reports[-1].best == pytest.approx(best)


def test_fingers_past_their_deadline_in_a_batch_drop_it_with_a_true_bound(monkeypatch):
    """A deadline met inside a batch of queued sets stops it; the dropped sets stay bounded."""
    from grasp3_core.fingers import search
    L = np.array([[0, 0], [0.2, 0], [0.2, 0.1], [0.1, 0.1], [0.1, 0.2], [0, 0.2]])
    o = FingerOptions(m=6, spacing=0.01)
    full = plan_fingers(L, o)
    dropped = []
    drop = search._Search._drop
    monkeypatch.setattr(search, '_LEAF_BATCH_TIMED', 64)
    monkeypatch.setattr(search._Search, '_drop',
                        lambda self, sets: (dropped.append(len(sets)), drop(self, sets)))
    calls = iter(range(10 ** 9))
    monkeypatch.setattr(Budget, 'expired', lambda self: next(calls) >= 3 and self.deadline
                        is not None and setattr(self, 'timed_out', True) is None)
    cut = plan_fingers(L, o, deadline=time.monotonic() + 3600)
    assert dropped and not cut.certified and cut.stats['timed_out']
    best = cut.best.epsilon if cut.best is not None else 0.0
    assert best <= full.best.epsilon + 1e-9 <= best + cut.gap + 2e-9


def test_a_fixture_gap_bound_past_its_grace_is_the_unit_force_bound():
    """The bound of the pairs left is cut at its time (then EPSILON_MAX, looser but true)."""
    from grasp3_core.fixtures import search
    from grasp3_core.fixtures._part import part_of
    from grasp3_core.polygon import validate_polygon
    from grasp3_core.tolerances import EPSILON_MAX
    part = part_of(validate_polygon(SQUARE), FixtureOptions(plate=(10, 10)))
    pairs = search.edge_pairs(part)
    tight = search._bound_left(part, pairs)
    assert tight <= EPSILON_MAX and search._bound_left(part, pairs, time.monotonic() + 60) == tight
    assert search._bound_left(part, pairs, time.monotonic() - 1) == EPSILON_MAX
    assert (search._bounds_left(part, pairs, time.monotonic() - 1) == EPSILON_MAX).all()


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw', 'fingers', 'fixture'])
def test_the_first_report_comes_before_any_work_with_the_unit_bound(hand):
    """A client sees the stream start at once: nothing found, gap EPSILON_MAX (epsilon <= 1)."""
    reports = []
    if hand == 'fingers':
        plan_fingers(random_star(np.random.default_rng(7), 12), FingerOptions(m=4, spacing=0.05),
                     progress=reports.append)
    elif hand == 'fixture':
        plan_fixture(SQUARE, FixtureOptions(plate=(10, 10)), progress=reports.append)
    else:
        plan_gripper(GRIPPERS[hand][0], _gripper_options(hand), progress=reports.append)
    first = reports[0]
    assert first.hand == hand and first.best is None and first.work == 0
    assert first.bound == EPSILON_MAX and first.gap == EPSILON_MAX
    assert len(reports) >= 2 and reports[-1].best is not None


def test_a_budget_with_a_callback_reports_once_when_made():
    reports = []
    Budget('fixture', 10, progress=reports.append)
    assert [(r.best, r.bound, r.work) for r in reports] == [(None, EPSILON_MAX, 0)]
