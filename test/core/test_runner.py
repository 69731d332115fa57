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
grasp3_core.runner: plans in worker processes, bounded by deadline, memory, cancel, shutdown.

Tasks here are standard-library or grasp3_core functions: a worker is a fresh interpreter that
imports nothing else (the test module is not importable there, by design).
"""

import os
import pickle
import signal
import subprocess
import sys
import textwrap
import time
import warnings

from grasp3_core import DEFAULT_PART, plan, PlanOptions, SelfIntersectionError
from grasp3_core.runner import Runner, worker_info
from grasp3_core.runner._queues import Lanes
from hypothesis import given, strategies as st
import numpy as np
from processes import HANG, state, wait_for, wait_gone
import pytest


@pytest.fixture
def runner():
    r = Runner(2)
    yield r
    r.shutdown()


def test_plan_in_a_worker_equals_the_plan_here(runner):
    options = PlanOptions(top=5, mu=0.4)
    here = plan(DEFAULT_PART, options)
    outcome = runner.run(plan, DEFAULT_PART, options, timeout=HANG, memory_mb=1024)
    assert outcome.status == 'ok' and outcome.ok, outcome.message
    there = outcome.value
    assert there.best.edges == here.best.edges
    assert there.best.rho_con == here.best.rho_con
    np.testing.assert_array_equal(there.best.contacts, here.best.contacts)
    assert [g.edges for g in there.grasps] == [g.edges for g in here.grasps]
    assert there.friction[0].quality == here.friction[0].quality
    assert there.truncated == here.truncated is False


def test_plan_results_pickle_round_trip():
    p = plan(DEFAULT_PART, PlanOptions(top=3, max_grasps=2, mu=0.2))
    q = pickle.loads(pickle.dumps(p))
    assert q.truncated and len(q.grasps) == 2
    assert q.best.edges == p.best.edges and q.options == p.options


def test_a_grasp3_error_comes_back_as_itself(runner):
    outcome = runner.run(plan, [[0, 0], [1, 1], [1, 0], [0, 1]], timeout=HANG)
    assert outcome.status == 'error'
    assert isinstance(outcome.error, SelfIntersectionError)
    assert outcome.message == 'edges 0 and 2 cross'
    assert 'SelfIntersectionError' in outcome.traceback


def test_another_error_keeps_its_type_and_traceback(runner):
    outcome = runner.run(int, 'x', timeout=HANG)
    assert outcome.status == 'error' and isinstance(outcome.error, ValueError)
    assert "invalid literal for int() with base 10: 'x'" in outcome.message
    assert 'Traceback' in outcome.traceback


def test_a_task_that_does_not_pickle_is_an_error_not_a_hang(runner):
    outcome = runner.run(lambda: 1, timeout=HANG)
    assert outcome.status == 'error' and 'cannot send the task to a worker' in outcome.message


def test_timeout_kills_the_worker_and_a_fresh_one_serves_the_next():
    with Runner(1) as r:
        before = r.run(worker_info, timeout=HANG).value.pid
        outcome = r.run(time.sleep, 60, timeout=0.3)
        assert outcome.status == 'timeout'
        assert outcome.message == 'timed out after 0.3 s (the plan was stopped)'
        assert outcome.elapsed >= 0.3
        assert wait_gone(before)
        after = r.run(worker_info, timeout=HANG).value.pid
        assert after != before
        assert r.run(pow, 3, 3, timeout=HANG).value == 27


def test_the_timeout_counts_running_time_not_the_queue():
    with Runner(1) as r:
        first = r.submit(time.sleep, 0.5, timeout=HANG)
        second = r.submit(pow, 2, 5, timeout=0.4)       # waits ~0.5 s, then runs at once
        assert second.result(HANG).status == 'ok' and second.result().value == 32
        assert first.result(HANG).status == 'ok'
        assert second.result().waited > 0.2


def test_the_memory_limit_answers_ran_out_of_memory_and_the_pool_goes_on(runner):
    outcome = runner.run(bytearray, 2 * 2**30, timeout=HANG, memory_mb=256)
    assert outcome.status == 'memory'
    assert outcome.message == 'ran out of memory (worker limit 256 MB)'
    assert runner.run(bytearray, 10, timeout=HANG, memory_mb=256).value == bytearray(10)


def test_the_limit_is_the_tasks_and_applies_in_the_worker(runner):
    info = runner.run(worker_info, timeout=HANG, memory_mb=300).value
    assert info.data_limit_mb == 300
    assert runner.run(worker_info, timeout=HANG).value.data_limit_mb is None


def test_a_worker_killed_from_outside_answers_ran_out_of_memory(runner):
    # What the kernel's OOM killer does: SIGKILL (here the worker sends it to itself).
    outcome = runner.run(signal.raise_signal, signal.SIGKILL, timeout=HANG, memory_mb=512)
    assert outcome.status == 'memory'
    assert outcome.message.startswith('ran out of memory') and '512 MB' in outcome.message
    assert runner.run(pow, 2, 3, timeout=HANG).value == 8


def test_a_crashed_worker_is_answered_and_replaced(runner):
    outcome = runner.run(os.abort, timeout=HANG)
    assert outcome.status == 'crashed'
    assert outcome.message == 'the worker process died (signal SIGABRT)'
    assert runner.run(pow, 2, 4, timeout=HANG).value == 16


def test_cancel_of_a_running_task_kills_its_worker_at_once(runner):
    task = runner.submit(time.sleep, HANG)
    assert wait_for(lambda: task.phase == 'running')
    pids = set(runner.pids())
    assert task.cancel()
    outcome = task.result(HANG)     # at once: the sleep is not waited for
    assert outcome.status == 'cancelled' and outcome.message == 'cancelled'
    assert outcome.elapsed < HANG
    killed = pids - set(runner.pids())
    assert killed and all(wait_gone(p) for p in killed)
    assert not task.cancel()        # done: the outcome stands
    assert runner.run(pow, 2, 2, timeout=HANG).value == 4


def test_cancel_of_a_queued_task_leaves_the_queue():
    with Runner(1) as r:
        running = r.submit(time.sleep, HANG)        # holds the one worker until cancelled
        assert wait_for(lambda: running.phase == 'running')
        queued = r.submit(pow, 2, 6)
        assert queued.phase == 'queued' and r.queued() == 1 and queued.position() == 0
        assert queued.cancel()
        assert queued.result(0).status == 'cancelled' and queued.result().elapsed == 0
        assert r.queued() == 0 and queued.position() is None
        assert running.cancel() and running.result(HANG).status == 'cancelled'


def test_workers_run_at_once_and_the_rest_wait_their_turn():
    with Runner(2) as r:
        a, b, c = (r.submit(time.sleep, HANG) for _ in range(3))
        assert wait_for(lambda: a.phase == b.phase == 'running')
        assert c.phase == 'queued' and c.position() == 0     # two workers: the third waits
        assert r.state().running == {'': 2} and r.state().queued == {'': 1}
        a.cancel()
        assert wait_for(lambda: c.phase == 'running')        # a's worker is c's now
        assert b.phase == 'running' and not b.done()
        for task in (b, c):
            task.cancel()
            assert task.result(HANG).status == 'cancelled'
        assert c.outcome.waited > 0


def test_done_callbacks_run_once_with_the_task(runner):
    seen = []
    task = runner.submit(pow, 2, 7)
    task.add_done_callback(lambda t: seen.append(t.outcome.value))
    task.wait(HANG)
    task.add_done_callback(lambda t: seen.append(-t.outcome.value))   # done: at once
    assert wait_for(lambda: len(seen) == 2)
    assert sorted(seen) == [-128, 128]


def test_warnings_of_a_task_are_returned_not_printed(capfd):
    with Runner(1) as runner:       # started under capfd: the worker's stderr is captured
        outcome = runner.run(warnings.warn, 'overflow in multiply', RuntimeWarning,
                             timeout=HANG)
    assert outcome.status == 'ok'
    assert outcome.warnings == ('RuntimeWarning: overflow in multiply',)
    assert 'overflow' not in capfd.readouterr().err


def test_a_numpy_runtime_warning_comes_back_and_stderr_has_none(capfd):
    with Runner(1) as runner:       # started under capfd: the worker's stderr is captured
        outcome = runner.run(np.log, np.zeros(3), timeout=HANG)
    assert outcome.status == 'ok' and np.isneginf(outcome.value).all()
    assert outcome.warnings == ('RuntimeWarning: divide by zero encountered in log',)
    err = capfd.readouterr().err
    assert 'RuntimeWarning' not in err and 'divide by zero' not in err


class _WarnsWhenUnpickled:
    """Unpickles (in the worker, before its task runs) as ``warnings.warn(...)``: None."""

    def __reduce__(self):
        return warnings.warn, ('warned while unpickling', RuntimeWarning)


def test_a_warning_outside_a_task_is_dropped_not_printed(capfd):
    with Runner(1) as runner:       # started under capfd: the worker's stderr is captured
        outcome = runner.run(len, [_WarnsWhenUnpickled(), None], timeout=HANG)
    assert outcome.status == 'ok' and outcome.value == 2
    assert outcome.warnings == ()
    err = capfd.readouterr().err
    assert 'RuntimeWarning' not in err and 'unpickling' not in err


def test_workers_import_grasp3_core_only_and_ignore_sigint(runner):
    info = runner.run(worker_info, timeout=HANG).value
    assert 'grasp3_core' in info.modules and 'numpy' in info.modules
    for name in ('rclpy', 'grasp3_ros', 'grasp3_cli', 'matplotlib', 'pytest'):
        assert name not in info.modules
    assert info.sigint_ignored
    assert info.pid != os.getpid()


def test_sigint_to_a_worker_does_not_stop_its_task(runner):
    task = runner.submit(time.sleep, 0.6, timeout=HANG)
    assert wait_for(lambda: task.phase == 'running')
    for pid in runner.pids():
        os.kill(pid, signal.SIGINT)
    assert task.result(HANG).status == 'ok'


def test_shutdown_answers_every_task_and_kills_every_worker():
    r = Runner(2)
    running = [r.submit(time.sleep, 60) for _ in range(2)]
    queued = r.submit(pow, 2, 2)
    assert wait_for(lambda: all(t.phase == 'running' for t in running))
    pids = r.pids()
    assert len(pids) == 2
    r.shutdown()
    for task in (*running, queued):
        outcome = task.result(0)        # answered by the time shutdown returns
        assert outcome.status == 'shutdown'
    assert all(wait_gone(p) for p in pids)
    assert r.pids() == []
    late = r.submit(pow, 2, 2)
    assert late.result(0).status == 'shutdown'
    r.shutdown()                        # idempotent


def test_workers_die_with_their_parent(tmp_path):
    script = textwrap.dedent("""
        import os, time
        from grasp3_core.runner import Runner
        r = Runner(2)
        r.submit(time.sleep, 60)
        while len(r.pids()) < 2:
            time.sleep(0.01)
        print(*r.pids(), flush=True)
        os._exit(0)      # no shutdown: the kernel must end the workers
    """)
    out = subprocess.run([sys.executable, '-c', script], capture_output=True, text=True,
                         timeout=HANG, check=True).stdout
    pids = [int(p) for p in out.split()]
    assert len(pids) == 2
    assert all(wait_gone(p) for p in pids)


@pytest.mark.parametrize('bad', [0, -1, 1.5, True, '2'])
def test_workers_must_be_a_positive_whole_number(bad):
    with pytest.raises(ValueError, match='workers must be a whole number >= 1'):
        Runner(bad)


def test_a_quick_task_runs_in_its_own_slot_while_long_ones_hold_the_others():
    with Runner(1, quick_workers=1) as r:
        long = r.submit(time.sleep, HANG, kind='long')
        assert wait_for(lambda: long.phase == 'running')
        queued_long = r.submit(time.sleep, HANG, kind='long')
        quick = r.submit(pow, 3, 4, kind='small', quick=HANG)
        assert quick.result(HANG).value == 81     # while both long ones still hold the lane
        assert long.phase == 'running' and queued_long.phase == 'queued'
        assert quick.lane == 'quick' and not quick.moved
        for task in (long, queued_long):
            task.cancel()


def test_the_fair_slots_take_quick_tasks_when_their_lane_is_empty():
    with Runner(2) as r:            # no quick slot at all
        assert r.run(pow, 2, 9, quick=HANG, timeout=HANG).value == 512


def _moved(r, fn, *args, **kwargs):
    """Run a quick task in the quick slot while a blocker holds the fair one; wait its move."""
    blocker = r.submit(time.sleep, HANG, kind='block')
    assert wait_for(lambda: blocker.phase == 'running' and len(r.pids()) == 2)
    pids = set(r.pids())
    task = r.submit(fn, *args, **kwargs)
    assert wait_for(lambda: task.moved)
    assert task.lane == 'fair' and task.phase == 'queued' and task.position() == 0
    blocker.cancel()                # now the fair slot runs it again
    return task, pids


def test_a_quick_task_past_its_quick_time_moves_to_the_fair_lane_and_finishes_there():
    with Runner(1, quick_workers=1) as r:
        task, pids = _moved(r, time.sleep, 0.3, quick=0.05, timeout=HANG)
        outcome = task.result(HANG)
        assert outcome.status == 'ok'
        assert outcome.elapsed >= 0.3 + 0.05       # both runs count
        stopped = pids - set(r.pids())
        assert len(stopped) == 2 and all(wait_gone(p) for p in stopped)  # the quick slot's
        assert wait_for(lambda: len(r.pids()) == 2)                     # and the blocker's
        assert r.run(pow, 2, 3, quick=HANG, timeout=HANG).value == 8


def test_a_moved_task_keeps_one_timeout_over_both_runs():
    with Runner(1, quick_workers=1) as r:
        task, _ = _moved(r, time.sleep, HANG, quick=0.1, timeout=0.4)
        outcome = task.result(HANG)
        assert outcome.status == 'timeout'
        assert outcome.message == 'timed out after 0.4 s (the plan was stopped)'
        assert 0.4 <= outcome.elapsed < HANG


def test_the_fair_lane_takes_the_kinds_in_turn():
    with Runner(1) as r:
        blocker = r.submit(time.sleep, HANG, kind='block')
        assert wait_for(lambda: blocker.phase == 'running')
        order: list[str] = []
        tasks = {}
        for name in ('a0', 'a1', 'a2', 'b0', 'c0', 'b1'):
            tasks[name] = r.submit(pow, 2, 2, kind=name[0])
            tasks[name].add_done_callback(lambda t, name=name: order.append(name))
        # b's first plan waits for one of a's, not for all three
        positions = {name: t.position() for name, t in tasks.items()}
        assert positions == {'a0': 0, 'b0': 1, 'c0': 2, 'a1': 3, 'b1': 4, 'a2': 5}
        blocker.cancel()
        assert wait_for(lambda: len(order) == 6)
        assert order == sorted(positions, key=positions.get)


def test_a_report_of_the_running_task_comes_back_with_its_outcome():
    with Runner(1) as r:
        # sorted(iterable, key=report) calls report(7) in the worker, then returns [7].
        outcome = r.run(sorted, [7], report='key', timeout=HANG)
        assert outcome.status == 'ok' and outcome.value == [7] and outcome.report == 7


def test_a_worker_killed_while_idle_is_reaped_and_replaced():
    with Runner(1) as r:
        assert wait_for(lambda: r.pids())
        pid = r.pids()[0]
        os.kill(pid, signal.SIGKILL)
        # no <defunct> entry stays behind, and a fresh worker is ready before any task asks
        assert wait_for(lambda: state(pid) == 'gone')
        assert wait_for(lambda: r.pids() and r.pids()[0] != pid)
        assert r.state().alive == 1


@pytest.mark.parametrize('bad, name', [(-1, 'quick_workers'), (1.0, 'quick_workers')])
def test_quick_workers_must_be_a_whole_number(bad, name):
    with pytest.raises(ValueError, match=f'{name} must be a whole number >= 0'):
        Runner(1, quick_workers=bad)


class _Waiting:

    def __init__(self, kind, lane):
        self.kind, self.lane = kind, lane


@given(st.lists(st.tuples(st.sampled_from(['push', 'push', 'front', 'take', 'take quick']),
                          st.sampled_from('abc'), st.booleans()), max_size=60))
def test_a_waiting_tasks_position_is_the_number_of_its_lane_taken_before_it(ops):
    lanes, waiting = Lanes(), []
    for op, kind, quick in ops:
        if op.startswith('take'):
            taken = lanes.take(quick_slot=op == 'take quick')
            if taken is not None:
                waiting.remove(taken)
        else:
            task = _Waiting(kind, 'quick' if quick else 'fair')
            lanes.push(task, front=op == 'front')
            waiting.append(task)
    assert len(lanes) == len(waiting)
    counts = {k: sum(1 for t in waiting if t.kind == k) for k in 'abc'}
    assert lanes.counts() == {k: n for k, n in counts.items() if n}
    positions = {id(t): lanes.position(t) for t in waiting}
    for lane, quick_slot in (('fair', False), ('quick', True)):
        n = sum(1 for t in waiting if t.lane == lane)
        order = [lanes.take(quick_slot=quick_slot) for _ in range(n)]
        assert [positions[id(t)] for t in order] == list(range(n))
        assert all(t.lane == lane for t in order)
    assert len(lanes) == 0 and lanes.take(quick_slot=False) is None


def test_tasks_queued_while_a_fair_slot_is_idle_are_not_counted_as_waiting():
    with Runner(2) as r:
        first = r.submit(time.sleep, HANG, kind='a')
        assert wait_for(lambda: first.phase == 'running')
        assert r.waiting('a') == 0
        second, third = (r.submit(time.sleep, HANG, kind='a') for _ in range(2))
        # one slot is idle or has just taken one of them: one at most waits for a worker
        assert r.waiting('a') <= 1
        assert wait_for(lambda: (second.phase, third.phase).count('running') == 1)
        assert r.waiting('a') == 1 and r.waiting('b') == 0
        for task in (first, second, third):
            task.cancel()


def test_workers_import_the_preload_before_they_take_a_task():
    with Runner(1, preload=('grasp3_core.plan', 'grasp3_core.runner.tasks')) as r:
        info = r.run(worker_info, timeout=HANG).value
        assert info.preloaded == ('grasp3_core.plan', 'grasp3_core.runner.tasks')
    with Runner(1) as r:
        assert r.run(worker_info, timeout=HANG).value.preloaded == ()


def test_a_worker_that_cannot_start_answers_its_task_crashed(caplog):
    with Runner(1, preload=('grasp3_no_such_module',)) as r:
        outcome = r.run(pow, 2, 2, timeout=HANG)
    assert outcome.status == 'crashed'
    assert outcome.message == ('cannot start a worker process: a worker did not start: cannot '
                               'import grasp3_no_such_module: ModuleNotFoundError: No module '
                               "named 'grasp3_no_such_module'")
    assert 'cannot start a worker (next try in 1 s)' in caplog.text
