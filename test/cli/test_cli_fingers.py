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
``grasp3 fingers``: the JSON, the text summary, the plot, and one line with exit 2 for bad input.

The planner itself is tested against its reference in test/core/test_fingers.py; here the
command must hand the same plan through, and answer every bad input with one line.
"""

import json

from grasp3_core import FingerOptions, plan_fingers
import pytest


L_SHAPE = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]


@pytest.fixture
def part(tmp_path):
    path = tmp_path / 'L.json'
    path.write_text(json.dumps({'vertices': L_SHAPE}))
    return str(path)


def test_json_is_the_core_plan(cli, part):
    status, out, err = cli(['fingers', part, '--m', '5', '--spacing', '0.25', '--top', '2',
                            '--json'])
    assert status == 0 and err == ''
    d = json.loads(out)
    want = plan_fingers(L_SHAPE, FingerOptions(m=5, spacing=0.25, top=2)).to_dict()
    assert d['m'] == 5 and d['feasible'] and d['certified']
    for key in ('candidates', 'edges', 'contacts', 'normals', 'epsilon', 'forces',
                'disturbance', 'n_candidates', 'grasps', 'truncated'):
        assert d[key] == want[key], key


def test_text_summary_and_plot(cli_in, part, tmp_path):
    out_png = tmp_path / 'f.png'
    status, out, err = cli_in(['fingers', part, '--spacing', '0.25', '--plot', str(out_png)])
    assert status == 0 and err == ''
    assert 'epsilon 0.36468 (form closure)' in out and 'certified' in out
    assert out_png.stat().st_size > 1000


def test_explicit_candidates_file_and_no_form_closure(cli_in, part, tmp_path):
    cands = tmp_path / 'c.json'
    # two edges only: the normals do not positively span the plane
    cands.write_text(json.dumps({'candidates': [
        {'edge': 0, 'point': [x, 0]} for x in (0.3, 0.8, 1.3, 1.8)] + [
        {'edge': 1, 'point': [2, 0.5]}]}))
    status, out, err = cli_in(['fingers', part, '--candidates', str(cands), '--json'])
    assert status == 0 and err == ''
    d = json.loads(out)
    assert d['feasible'] is False and d['n_candidates'] == 5 and d['contacts'] == []
    status, out, _ = cli_in(['fingers', part, '--candidates', str(cands)])
    assert status == 0 and 'no form closure' in out


def test_keep_out_and_finger_radius_reach_the_planner(cli_in, part, tmp_path):
    ko = tmp_path / 'ko.json'
    ko.write_text(json.dumps({'keep_out': [[[-1, -1], [3, -1], [3, 0.5], [-1, 0.5]]]}))
    status, out, _ = cli_in(['fingers', part, '--spacing', '0.25', '--keep-out', str(ko),
                             '--finger-radius', '0.2', '--json'])
    d = json.loads(out)
    assert status == 0 and 0 not in d['edges']
    assert all(p[1] > 0.5 for p in d['contacts'])


@pytest.mark.parametrize('args, message', [
    (['--m', '3', '--spacing', '0.2'], 'invalid choice: 3'),
    (['--spacing', '0'], 'must be a finite number > 0'),
    (['--spacing', 'nan'], 'must be a finite number'),
    ([], 'one of the arguments --spacing --candidates is required'),
    (['--spacing', '0.2', '--candidates', 'c.json'], 'not allowed with'),
    (['--spacing', '1e-9'], 'more than max_candidates'),
    (['--spacing', '0.2', '--finger-radius', '-1'], 'must be a finite number >= 0'),
    (['--candidates', 'missing.json'], 'missing.json'),
    (['--candidates', 'bad.json'], 'not JSON'),
    (['--candidates', 'list.json'], 'expected {"candidates"'),
    (['--candidates', 'off.json'], 'is not on edge 0'),
    (['--spacing', '0.2', '--keep-out', 'bad.json'], 'bad.json'),
    (['--spacing', '0.2', '--plot', 'x.gif'], 'use .png or .svg'),
])
def test_bad_input_is_one_line_and_exit_2(cli_in, part, tmp_path, args, message):
    (tmp_path / 'bad.json').write_text('{')
    (tmp_path / 'list.json').write_text('{"candidates": 3}')
    (tmp_path / 'off.json').write_text('[{"edge": 0, "point": [1, 0.5]}]')
    status, out, err = cli_in(['fingers', part] + args)
    assert status == 2 and out == ''
    assert err.count('\n') == 1 and err.startswith('grasp3: error: ')
    assert message in err


def test_bad_polygon_file_is_one_line(cli_in, tmp_path):
    (tmp_path / 'p.json').write_text('{"vertices": [[0, 0], [1, 0]]}')
    status, _, err = cli_in(['fingers', 'p.json', '--spacing', '0.1'])
    assert status == 2 and 'p.json' in err and err.count('\n') == 1
