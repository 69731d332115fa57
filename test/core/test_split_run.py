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
Split plans on a runner seen as one task (:class:`grasp3_core.split.SplitRun`, the node's).

The merged plan is the unsplit one; a piece whose worker dies is merged from its bounds (an
anytime answer, never a failure); a cancel or a shutdown leaves no worker of the pieces; a
task arriving while the pieces run waits for no piece in line; the size rule.
"""

from grasp3_core import FingerOptions, FixtureOptions, GripperOptions, plan_fingers, PlanOptions
from grasp3_core.runner import Runner
from grasp3_core.split import split_size, SplitRun, worth_splitting
import numpy as np
from polygons import random_star
from processes import HANG, wait_for, wait_gone
import pytest

STAR = random_star(np.random.default_rng(3), 20)
SMALL = FingerOptions(m=5, spacing=0.1, top=3)            # 78 candidates: about 0.5 s
LARGE = FingerOptions(m=4, spacing=0.03, top=3)           # 321 candidates: seconds


def _signature(p):
    return (None if p.best is None else p.best.to_dict(), [g.to_dict() for g in p.grasps],
            p.certified)


@pytest.fixture
def runner():
    with Runner(2, preload=('grasp3_core.split',)) as r:
        yield r


def _pieces_running(run):
    tasks = run.tasks()[1:]
    return len(tasks) == 2 and all(t.phase == 'running' for t in tasks)


def test_a_split_run_is_the_unsplit_plan(runner):
    run = SplitRun(runner, STAR, SMALL, 2, timeout=HANG, memory_mb=2048, kind='fingers')
    outcome = run.result(HANG)
    assert outcome.ok and run.pieces == 2 and run.phase == 'done'
    assert _signature(outcome.value) == _signature(plan_fingers(STAR, SMALL))
    assert outcome.report.best == pytest.approx(outcome.value.best.epsilon, abs=1e-9)


def test_a_piece_whose_worker_dies_is_merged_from_its_bounds(runner):
    run = SplitRun(runner, STAR, LARGE, 2, timeout=HANG, memory_mb=2048, kind='fingers')
    assert wait_for(lambda: _pieces_running(run))
    for pid in runner.pids()[:2]:
        import os
        import signal
        os.kill(pid, signal.SIGKILL)
    outcome = run.result(HANG)
    assert outcome.ok, outcome.message
    assert not outcome.value.certified and outcome.value.gap > 0
    assert any('failed' in w for w in outcome.warnings)


def test_a_cancel_kills_every_piece(runner):
    run = SplitRun(runner, STAR, LARGE, 2, timeout=HANG, memory_mb=2048, kind='fingers')
    assert wait_for(lambda: _pieces_running(run))
    pids = runner.pids()[:2]
    assert run.cancel()
    assert run.result(HANG).status == 'cancelled'
    assert all(wait_gone(pid) for pid in pids)


def test_a_shutdown_ends_every_piece():
    runner = Runner(2, preload=('grasp3_core.split',))
    run = SplitRun(runner, STAR, LARGE, 2, timeout=HANG, memory_mb=2048, kind='fingers')
    assert wait_for(lambda: _pieces_running(run))
    pids = runner.pids()
    runner.shutdown()
    assert run.result(HANG).status == 'shutdown'
    assert all(wait_gone(pid) for pid in pids)


def test_a_task_arriving_while_pieces_run_is_next_in_line(runner):
    run = SplitRun(runner, STAR, LARGE, 2, timeout=HANG, memory_mb=2048, kind='fingers')
    assert wait_for(lambda: _pieces_running(run))
    assert runner.idle() == 0 and runner.waiting('fingers') == 0
    other = runner.submit(pow, 2, 10, kind='fixture', timeout=HANG)
    assert other.position() == 0
    run.cancel()
    assert other.result(HANG).value == 1024


def test_a_time_limit_during_pieces_is_an_anytime_answer(runner):
    options = FingerOptions(m=4, spacing=0.03, top=3, time_limit=1e-6)
    outcome = SplitRun(runner, STAR, options, 2, timeout=HANG, kind='fingers').result(HANG)
    assert outcome.ok and not outcome.value.certified and outcome.value.gap > 0
    assert outcome.value.stats.get('timed_out')


def test_the_size_rule():
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    assert split_size(square, FingerOptions(spacing=0.1)) == 40
    assert split_size(square, GripperOptions()) == 4
    assert split_size(square, FixtureOptions(plate=(10, 10))) == 6
    assert worth_splitting(square, FingerOptions(spacing=0.01), {'fingers': 100})
    assert not worth_splitting(square, FingerOptions(spacing=0.1), {'fingers': 100})
    assert not worth_splitting(square, FingerOptions(spacing=0.01), {'fingers': 0})
    assert not worth_splitting(square, PlanOptions())
