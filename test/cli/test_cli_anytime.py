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
``--time-limit`` and ``--jobs``: an anytime answer marked uncertified, the same plan in pieces.

For ``grasp3 plan --gripper``, ``grasp3 fingers`` and ``grasp3 fixture``: a limit already spent
answers the best so far with ``certified: false`` and its ``gap`` (exit 0, the text says so);
``--jobs 2`` gives the JSON of ``--jobs 1``; the options are refused where they do not apply.
"""

import json

from cli_support import assert_one_error_line, write
import numpy as np
from polygons import random_star
import pytest

STAR = {'vertices': (0.05 * random_star(np.random.default_rng(3), 60)).tolist()}
SQUARE = {'vertices': [[0, 0], [0.06, 0], [0.06, 0.05], [0, 0.05]]}
COMMANDS = {
    'parallel': (['plan', '--gripper', 'parallel', '--max-opening', '0.2'], STAR),
    'three-jaw': (['plan', '--gripper', 'three-jaw', '--max-radius', '0.1'], STAR),
    'fingers': (['fingers', '--m', '4', '--spacing', '0.005'], STAR),
    'fixture': (['fixture', '--plate', '9,9'], SQUARE),
}


def _run(cli, tmp_path, kind, *extra):
    args, part = COMMANDS[kind]
    path = write(tmp_path, 'part.json', part)
    return cli([args[0], path, *args[1:], *extra])


@pytest.mark.parametrize('kind', list(COMMANDS))
def test_a_spent_time_limit_answers_uncertified_with_a_gap(cli_in, tmp_path, kind):
    status, out, err = _run(cli_in, tmp_path, kind, '--time-limit', '1e-9', '--json')
    assert status == 0 and err == '', err
    d = json.loads(out)
    assert d['certified'] is False and d['gap'] > 0
    full = json.loads(_run(cli_in, tmp_path, kind, '--json')[1])
    assert full['certified'] is True and full['gap'] == 0
    best = d['epsilon'] if 'epsilon' in d else (d['fixtures'][0]['epsilon']
                                                if d['fixtures'] else 0.0)
    top = full['epsilon'] if 'epsilon' in full else full['fixtures'][0]['epsilon']
    assert top <= best + d['gap'] + 1e-9                  # the gap bounds what was missed


@pytest.mark.parametrize('kind, words', [('parallel', 'time limit hit'),
                                         ('fingers', 'time limit hit'),
                                         ('fixture', 'INCOMPLETE (time limit')])
def test_the_text_says_the_time_limit_stopped_it(cli_in, tmp_path, kind, words):
    status, out, err = _run(cli_in, tmp_path, kind, '--time-limit', '1e-9')
    assert status == 0 and words in out


@pytest.mark.parametrize('kind', ['parallel', 'fingers', 'fixture'])
def test_jobs_give_the_same_plan(cli_in, tmp_path, kind):
    one = json.loads(_run(cli_in, tmp_path, kind, '--json', '--top', '2')[1])
    two = json.loads(_run(cli_in, tmp_path, kind, '--json', '--top', '2', '--jobs', '2')[1])
    for d in (one, two):
        d.pop('time_s', None)
        d.pop('work', None)
        d.pop('evaluations', None)
    assert one == two


@pytest.mark.parametrize('args, fragments', [
    (['plan', '--time-limit', '1'], ('--time-limit goes with --gripper',)),
    (['plan', '--jobs', '2'], ('--jobs goes with --gripper',)),
    (['plan', '--gripper', 'parallel', '--time-limit', '0'], ('--time-limit', '> 0')),
    (['plan', '--gripper', 'parallel', '--time-limit', 'nan'], ('--time-limit', 'finite')),
    (['plan', '--gripper', 'parallel', '--jobs', '0'], ('--jobs',)),
])
def test_time_limit_and_jobs_are_refused_where_they_do_not_apply(cli_in, args, fragments):
    assert_one_error_line(*cli_in(args), *fragments)
