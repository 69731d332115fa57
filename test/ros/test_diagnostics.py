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
The node's ``/diagnostics`` content, without a node: levels, values, the sliding minute.

What each status says and when it is OK, WARN or ERROR (docs/ros.md, "Diagnostics"); the
counts cover the last 60 s exactly (a fake clock).
"""

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticStatus
from grasp3_core.runner import RunnerState
from grasp3_ros.diagnostics import diagnostics_of, PlanStats, RESULTS, STATS_WINDOW
import pytest

OK, WARN, ERROR = DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR


class Clock:

    def __init__(self):
        self.now = 1000.0

    def __call__(self):
        return self.now


def statuses(state, stats, queue_limit=8):
    array = diagnostics_of('/cell/grasp3', state, stats, queue_limit=queue_limit, stamp=Time())
    return {s.name.split(': ')[1]: s for s in array.status}


def values(status):
    return {kv.key: kv.value for kv in status.values}


@pytest.mark.parametrize('alive, level', [(3, OK), (2, WARN), (0, ERROR)])
def test_workers_alive_set_the_level(alive, level):
    got = statuses(RunnerState(workers=2, quick_workers=1, alive=alive), PlanStats())
    assert [s.name for s in diagnostics_of('/cell/grasp3', RunnerState(2, 1, alive),
                                           PlanStats(), queue_limit=8, stamp=Time()).status] \
        == ['/cell/grasp3: workers', '/cell/grasp3: queues', '/cell/grasp3: plans']
    assert got['workers'].level == level
    assert got['workers'].message == f'{alive} of 3 workers alive'
    assert values(got['workers']) == {'alive': str(alive), 'workers': '2', 'quick_workers': '1'}


def test_a_full_queue_warns_and_names_its_kind():
    state = RunnerState(2, 1, 3, queued={'plan_fixture': 8, 'plan_grasp': 1},
                        running={'plan_fixture': 2})
    got = statuses(state, PlanStats())['queues']
    assert got.level == WARN
    assert got.message == '9 queued, 2 running; full (the next is answered busy): plan_fixture'
    assert values(got) == {'queue_limit': '8', 'plan_fixture queued': '8',
                           'plan_fixture running': '2', 'plan_grasp queued': '1',
                           'plan_grasp running': '0'}
    assert statuses(state, PlanStats(), queue_limit=9)['queues'].level == OK


@pytest.mark.parametrize('result, level', [('done', OK), ('refused', OK), ('cancelled', OK),
                                           ('timed out', WARN), ('out of memory', WARN),
                                           ('busy', WARN), ('failed', ERROR)])
def test_the_last_minutes_results_set_the_plans_level(result, level):
    stats = PlanStats()
    stats.record('plan_grasp', 'done', 0.003)
    stats.record('plan_grasp', result)
    got = statuses(RunnerState(2, 1, 3), stats)['plans']
    assert got.level == level
    assert values(got)[f'plan_grasp {result}'] == ('2' if result == 'done' else '1')


def test_the_counts_slide_over_one_minute_and_the_last_plan_time_stays():
    clock = Clock()
    stats = PlanStats(clock)
    stats.record('plan_fixture', 'timed out', 10.0)
    clock.now += 30
    stats.record('plan_fixture', 'done', 1.25)
    assert stats.counts() == {'plan_fixture': {'timed out': 1, 'done': 1}}
    clock.now += STATS_WINDOW - 29.999      # the time-out is 60.001 s old
    assert stats.counts() == {'plan_fixture': {'done': 1}}
    got = statuses(RunnerState(2, 1, 3), stats)['plans']
    assert got.level == OK
    assert got.message == '1 done, 0 timed out, 0 out of memory, 0 failed in the last minute'
    v = values(got)
    assert v['plan_fixture last plan [s]'] == '1.250'
    assert float(v['plan_fixture last plan ago [s]']) == pytest.approx(30.0, abs=0.1)
    clock.now += STATS_WINDOW
    assert stats.counts() == {} and 'plan_fixture' in stats.last()


def test_only_known_results_are_counted():
    assert RESULTS[:4] == ('done', 'timed out', 'out of memory', 'failed')
    with pytest.raises(ValueError, match="unknown plan result 'exploded'"):
        PlanStats().record('plan_grasp', 'exploded')
