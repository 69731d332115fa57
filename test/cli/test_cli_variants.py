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
The CLI's variant flags (issue 5): keep-out, finger radius, fixed centre, --all, --top, --mu.

The top-level JSON fields keep their meaning and describe the best grasp;
``--all`` / ``--top K`` add ``grasps`` (same per-grasp fields, best first);
``--mu`` adds ``friction``.
"""

import json

from cli_support import assert_one_error_line, CONTRACT, write
from grasp3_core import DEFAULT_PART, plan, solve
from grasp3_core.plan import PlanOptions
import numpy as np
from polygons import regular
import pytest

PER_GRASP = set(CONTRACT) - {'time_s'}


def _json(cli, *args):
    status, out, err = cli(['plan', '--json', *args])
    assert status == 0 and err == '', err
    return json.loads(out)


def test_top_k_lists_k_grasps_best_first_and_keeps_the_top_level(cli_in):
    base = _json(cli_in)
    d = _json(cli_in, '--top', '4')
    assert {k: d[k] for k in CONTRACT if k != 'time_s'} == {
        k: base[k] for k in CONTRACT if k != 'time_s'}
    assert len(d['grasps']) == 4
    assert all(set(g) == PER_GRASP for g in d['grasps'])
    rhos = [g['rho_con'] for g in d['grasps']]
    assert rhos == sorted(rhos, reverse=True)
    assert d['grasps'][0]['edges'] == d['edges']
    assert len({tuple(g['edges']) for g in d['grasps']}) == 4


def test_all_lists_every_optimal_grasp_of_a_regular_nonagon(cli_in, tmp_path):
    path = write(tmp_path, 'nine.json', {'vertices': regular(9).tolist()})
    d = _json(cli_in, path, '--all')
    assert sorted(tuple(g['edges']) for g in d['grasps']) == [(0, 3, 6), (1, 4, 7), (2, 5, 8)]
    assert all(g['rho_con'] == pytest.approx(0.5) for g in d['grasps'])


def test_all_with_eps_widens_the_band(cli_in):
    tight = _json(cli_in, '--all')
    wide = _json(cli_in, '--all', '--eps', '0.2')
    assert len(wide['grasps']) > len(tight['grasps'])
    assert min(g['rho_con'] for g in wide['grasps']) >= wide['rho_con'] - 0.2 - 1e-12


def test_mu_adds_a_friction_report(cli_in):
    d = _json(cli_in, '--mu', '0.2', '--torque-length', '0.05')
    f = d['friction']
    assert f['mu'] == 0.2 and f['torque_length'] == 0.05
    assert 0 < f['lower_bound'] <= f['quality']
    assert 'grasps' not in d


def test_centre_fixes_the_concurrency_point(cli_in):
    r = solve(DEFAULT_PART)
    x, y = (float(v) for v in r.center)
    d = _json(cli_in, f'--center={x!r},{y!r}')
    assert d['algorithm'] == 'fixed-center'
    assert np.allclose(d['center'], r.center)
    assert d['rho_con'] == pytest.approx(r.rho_con)


def test_keep_out_and_finger_radius_are_honoured(cli_in, tmp_path):
    r = solve(DEFAULT_PART)
    p = r.contacts[0]
    box = (p + 0.004 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1.0]])).tolist()
    ko = write(tmp_path, 'ko.json', {'keep_out': [box]})
    d = _json(cli_in, '--keep-out', ko, '--finger-radius', '0.002')
    expected = plan(DEFAULT_PART, PlanOptions(keep_out=[box], finger_radius=0.002)).best
    assert d['edges'] == list(expected.edges)
    assert d['rho_con'] == pytest.approx(expected.rho_con)
    assert not np.allclose(d['contacts'][0], p)


@pytest.mark.parametrize('args,fragment', [
    (['--top', '0'], 'argument --top: must be at least 1'),
    (['--mu', '-1'], 'argument --mu: must be > 0'),
    (['--mu', 'nan'], 'argument --mu: not a finite number'),
    (['--finger-radius', '-0.1'], 'argument --finger-radius: must be >= 0'),
    (['--center=1'], 'argument --center: expected X,Y'),
    (['--eps', '0.1'], '--eps goes with --all'),
    (['--keep-out', 'missing.json'], 'missing.json: no such file'),
])
def test_bad_variant_arguments_exit_2_with_one_line(cli_in, args, fragment):
    assert_one_error_line(*cli_in(['plan', *args]), fragment)


def test_bad_keep_out_polygon_is_named(cli_in, tmp_path):
    ko = write(tmp_path, 'ko.json', {'keep_out': [[[0, 0], [1, 0], [0, 1]],
                                                  [[0, 0], [1, 1], [1, 0], [0, 1]]]})
    assert_one_error_line(*cli_in(['plan', '--keep-out', ko]),
                          'keep-out polygon 1: edges 0 and 2 cross')
