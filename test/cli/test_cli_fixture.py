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

"""``grasp3 fixture``: JSON, text, "no fixture", the plot, and one line for bad input."""

import json

from cli_support import write
import pytest

RECT = {'vertices': [[0, 0], [0.1, 0], [0.1, 0.05], [0, 0.05]]}
TINY = {'vertices': [[0, 0], [0.006, 0], [0.002, 0.005]]}


def test_fixture_json(cli, tmp_path):
    path = write(tmp_path, 'rect.json', RECT)
    status, out, err = cli(['fixture', path, '--plate', '6,3', '--top', '2', '--json'])
    assert status == 0, err
    d = json.loads(out)
    assert d['feasible'] and d['complete'] and d['count'] > 2 and len(d['fixtures']) == 2
    f = d['fixtures'][0]
    assert f['epsilon'] >= d['fixtures'][1]['epsilon'] - 1e-9 and d['fixtures'][1]['epsilon'] > 0
    assert len(f['locators']) == 3 and f['clamp']['direction'] in ('+x', '+y', '-x', '-y')
    assert 0 <= f['clamp']['travel'] <= d['options']['clamp_travel']


def test_fixture_text_plot_and_no_fixture(cli_in, tmp_path):
    path = write(tmp_path, 'rect.json', RECT)
    status, out, err = cli_in(['fixture', path, '--plate', '6,3', '--plot', 'f.png'])
    assert status == 0, err
    assert 'distinct fixtures' in out and 'plot written to f.png' in out
    assert (tmp_path / 'f.png').stat().st_size > 1000
    status, out, err = cli_in(['fixture', write(tmp_path, 'tiny.json', TINY), '--plate', '5,5'])
    assert status == 0 and out.splitlines()[1].startswith('no fixture') and 'complete' in out


@pytest.mark.parametrize('args, text', [
    (['--plate', '8'], 'W,H'),
    (['--plate', '8,x'], 'not an integer'),
    (['--pitch', 'nan'], 'finite'),
    (['--pin-radius', '0.02'], 'half the pitch'),
    (['--clamp-travel', '-1'], 'clamp_travel'),
    (['--plate', '1,5'], 'plate W'),
    (['--top', '-2'], 'top'),
    (['--plot', 'x.gif'], 'gif'),
])
def test_fixture_bad_input_is_one_line(cli_in, tmp_path, args, text):
    path = write(tmp_path, 'rect.json', RECT)
    status, out, err = cli_in(['fixture', path, *args])
    assert status == 2 and out == ''
    assert len(err.splitlines()) == 1 and err.startswith('grasp3: error:') and text in err


def test_fixture_missing_file_is_one_line(cli_in):
    status, _, err = cli_in(['fixture', 'no-such-file.json'])
    assert status == 2 and len(err.splitlines()) == 1 and 'no-such-file.json' in err
