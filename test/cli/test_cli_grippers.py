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
``grasp3 plan --gripper parallel|three-jaw`` (issue 11): the CLI face of ``plan_gripper``.

The JSON is ``GripperPlan.to_dict()`` of the same input and options (plus ``time_s``, and
``source`` for point, mask and DXF files) from every input path; every option that does not
apply is refused with one line; bad values exit 2 with the core's message; ``--plot`` draws
the jaws.  Parts are small so that the whole file runs in a few seconds.
"""

import argparse
import json
import struct
import xml.etree.ElementTree as ET

from cli_support import assert_one_error_line, write
import clouds as cl
from grasp3_cli.formats import read_part
from grasp3_cli.plot_gripper import jaw_positions
from grasp3_core import DEFAULT_PART, Grasp3Error, plan, plan_gripper
from grasp3_core.grippers import check_gripper_options, GripperOptions
from grasp3_core.plan import PlanOptions
import numpy as np
from polygons import regular
import pytest

PNG_MAGIC = b'\x89PNG\r\n\x1a\n'
SQUARE = [[0.0, 0.0], [0.04, 0.0], [0.04, 0.04], [0.0, 0.04]]      # parallel only
TRIANGLE = [[0.0, 0.0], [0.06, 0.0], [0.03, 0.05]]                 # three-jaw only
HEXAGON = (0.03 * regular(6)).tolist()                              # both hands
LONG_HEXAGON = (np.array([1.5, 1.0]) * HEXAGON).tolist()            # two grasps tie
SVG = '{http://www.w3.org/2000/svg}'


def _json(cli, *args, stdin=None):
    status, out, err = cli(['plan', '--json', *args], stdin=stdin)
    assert status == 0 and err == '', err
    assert out.count('\n') == 1
    return json.loads(out)


def _core(vertices, **options):
    return plan_gripper(vertices, GripperOptions(**options)).to_dict()


def _planned(d):
    """Return the JSON without the fields the CLI adds (time, source)."""
    return {k: v for k, v in d.items() if k not in ('time_s', 'source')}


# --- the JSON is the core's, from every input path ------------------------------------------

@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_default_part_json_is_the_core_plan(cli, hand):
    d = _json(cli, '--gripper', hand)
    assert _planned(d) == _core(DEFAULT_PART, hand=hand)
    assert d['hand'] == hand and d['feasible'] and d['epsilon'] > 0
    assert isinstance(d['time_s'], float) and 'source' not in d


@pytest.mark.parametrize('hand, extra, options', [
    ('parallel', ['--mu', '0.3', '--max-opening', '0.05', '--min-opening', '0.01',
                  '--finger-radius', '0.002'],
     {'mu': 0.3, 'max_opening': 0.05, 'min_opening': 0.01, 'finger_radius': 0.002}),
    ('three-jaw', ['--mu', '0.7', '--max-radius', '0.05', '--min-radius', '0.005',
                   '--finger-radius', '0.001'],
     {'mu': 0.7, 'max_radius': 0.05, 'min_radius': 0.005, 'finger_radius': 0.001}),
])
def test_polygon_file_and_options_give_the_core_plan(cli_in, tmp_path, hand, extra, options):
    path = write(tmp_path, 'hex.json', {'vertices': HEXAGON})
    d = _json(cli_in, path, '--gripper', hand, *extra)
    assert _planned(d) == _core(HEXAGON, hand=hand, **options)
    assert d['mu'] == options['mu']


def test_wkt_on_stdin_gives_the_core_plan(cli_in):
    wkt = 'POLYGON ((' + ', '.join(f'{x!r} {y!r}' for x, y in SQUARE + SQUARE[:1]) + '))'
    d = _json(cli_in, '-', '--gripper', 'parallel', '--top', '2', stdin=wkt)
    assert _planned(d) == _core(SQUARE, hand='parallel', top=2)
    assert d['edges'] == [0, 2] or d['edges'] == [1, 3]


def test_point_file_with_input_options_gives_the_core_plan_and_its_source(cli_in, tmp_path):
    Q = cl.sample_polygon(np.random.default_rng(0), np.array(HEXAGON), 3000)
    path = str(tmp_path / 'flat.csv')
    np.savetxt(path, Q, delimiter=',')
    d = _json(cli_in, path, '--hull', 'convex', '--gripper', 'three-jaw')
    args = argparse.Namespace(hull='convex', plane=None, noise=None)
    part = read_part(path, args)
    assert _planned(d) == _core(part.vertices, hand='three-jaw')
    assert d['feasible'] and d['source']['file'] == path and 'outline' in d['source']


def test_infeasible_part_is_not_an_error(cli_in, tmp_path):
    path = write(tmp_path, 'square.json', SQUARE)
    d = _json(cli_in, path, '--gripper', 'three-jaw')
    assert _planned(d) == _core(SQUARE, hand='three-jaw')
    assert d['feasible'] is False and d['gripper_pose'] is None and d['epsilon'] == 0.0


def test_three_jaw_yaw_lies_in_its_yaw_arc(cli_in, tmp_path):
    for V in (HEXAGON, TRIANGLE, DEFAULT_PART):
        path = write(tmp_path, 'part.json', np.asarray(V).tolist())
        d = _json(cli_in, path, '--gripper', 'three-jaw')
        lo, hi = d['theta_arc']
        assert lo - 1e-12 <= d['gripper_pose']['yaw'] <= hi + 1e-12
        assert -np.pi <= d['gripper_pose']['yaw'] <= np.pi


# --- listings ---------------------------------------------------------------------------------

def test_top_k_lists_k_distinct_grasps_best_first(cli_in, tmp_path):
    path = write(tmp_path, 'long.json', LONG_HEXAGON)
    d = _json(cli_in, path, '--gripper', 'parallel', '--top', '3')
    assert _planned(d) == _core(LONG_HEXAGON, hand='parallel', top=3)
    eps = [g['epsilon'] for g in d['grasps']]
    # best first: epsilon non-increasing (ties within EPSILON_TIE go to the more robust)
    assert len(eps) == 3 and all(a >= b - 1e-9 for a, b in zip(eps, eps[1:]))
    assert eps[0] > eps[2] + 0.01
    assert len({tuple(g['edges']) for g in d['grasps']}) == 3
    assert d['grasps'][0]['epsilon'] == pytest.approx(d['epsilon'], abs=1e-9)
    assert d['truncated'] is False
    status, out, err = cli_in(['plan', path, '--gripper', 'parallel', '--top', '3'])
    assert status == 0 and '3 listed grasp(s), best first:' in out
    rows = out.split('best first:')[1].splitlines()[1:]
    assert [r.split()[0] for r in rows] == ['1', '2', '3']


def test_max_grasps_cuts_the_listing(cli_in, tmp_path):
    path = write(tmp_path, 'hex.json', HEXAGON)
    d = _json(cli_in, path, '--gripper', 'parallel', '--top', '5', '--max-grasps', '2')
    assert _planned(d) == _core(HEXAGON, hand='parallel', top=5, max_grasps=2)
    assert len(d['grasps']) == 2 and d['truncated'] is True


# --- the human-readable summary ---------------------------------------------------------------

@pytest.mark.parametrize('hand, name, jaws', [('parallel', 'parallel-jaw', 2),
                                              ('three-jaw', 'centric three-jaw', 3)])
def test_summary_names_hand_edges_epsilon_opening_pose_and_certificate(cli_in, tmp_path,
                                                                       hand, name, jaws):
    path = write(tmp_path, 'hex.json', HEXAGON)
    status, out, err = cli_in(['plan', path, '--gripper', hand])
    assert status == 0 and err == ''
    p = plan_gripper(HEXAGON, GripperOptions(hand=hand)).best
    lines = out.splitlines()
    assert lines[0].startswith(f'{path}: 6 vertices, {name} gripper, mu 0.5, planned in ')
    assert lines[1] == f'{name} grasp on edges ' + ', '.join(map(str, p.edges))
    assert f'epsilon   {p.epsilon:.6g}' in out and f'opening   {p.opening:.6g}' in out
    assert f'yaw {p.yaw:.6g} rad' in out and 'certified true' in out
    assert len([ln for ln in lines if ln.startswith('  ') and ln.split()[0].isdigit()]) == jaws


def test_summary_of_an_infeasible_part(cli_in, tmp_path):
    path = write(tmp_path, 'tri.json', TRIANGLE)
    status, out, err = cli_in(['plan', path, '--gripper', 'parallel'])
    assert status == 0 and err == ''
    assert 'no parallel-jaw grasp' in out and 'feasible false, epsilon 0' in out


# --- refusals and bad values: exit 2, one line ------------------------------------------------

@pytest.mark.parametrize('args, fragment', [
    (['--gripper', 'parallel', '--center=0.05,0.05'],
     '--center is a three-finger option: it does not apply to --gripper parallel'),
    (['--gripper', 'three-jaw', '--all'], '--all is a three-finger option'),
    (['--gripper', 'parallel', '--eps', '0.1'], '--eps is a three-finger option'),
    (['--gripper', 'parallel', '--keep-out', 'ko.json'], '--keep-out is a three-finger option'),
    (['--gripper', 'parallel', '--algorithm', 'brute'], '--algorithm is a three-finger option'),
    (['--gripper', 'three-jaw', '--torque-length', '2'],
     '--torque-length is a three-finger option'),
    (['--gripper', 'parallel', '--min-radius', '0.01'],
     '--min-radius goes with --gripper three-jaw, not --gripper parallel'),
    (['--gripper', 'parallel', '--max-radius', '0.01'], '--max-radius goes with --gripper three'),
    (['--gripper', 'three-jaw', '--max-opening', '0.1'],
     '--max-opening goes with --gripper parallel, not --gripper three-jaw'),
    (['--gripper', 'three-jaw', '--min-opening', '0'], '--min-opening goes with --gripper par'),
    (['--max-opening', '0.1'], '--max-opening goes with --gripper parallel'),
    (['--min-opening', '0.1'], '--min-opening goes with --gripper parallel'),
    (['--max-radius', '0.1'], '--max-radius goes with --gripper three-jaw'),
    (['--min-radius', '0.1'], '--min-radius goes with --gripper three-jaw'),
    (['--gripper', 'four-jaw'], "argument --gripper: invalid choice: 'four-jaw'"),
    (['--gripper', 'parallel', '--max-opening', 'nan'],
     'argument --max-opening: not a finite number'),
    (['--gripper', 'three-jaw', '--min-radius', 'x'], 'argument --min-radius: not a number'),
    (['--gripper', 'parallel', '--finger-radius', '-1'],
     'argument --finger-radius: must be >= 0'),
    (['--gripper', 'parallel', '--top', '0'], 'argument --top: must be at least 1'),
    (['--gripper', 'parallel', '--plot', 'out.pdf'], 'has .pdf; use .png or .svg'),
    (['--gripper', 'parallel', 'missing.json'], 'missing.json: no such file'),
    (['--mu', '0'], 'argument --mu: must be > 0, got 0'),          # three fingers: as before
    (['--mu', '-1'], 'argument --mu: must be > 0, got -1'),
])
def test_options_that_do_not_apply_are_refused_with_one_line(cli_in, args, fragment):
    assert_one_error_line(*cli_in(['plan', *args]), fragment)


@pytest.mark.parametrize('args, options', [
    (['--gripper', 'parallel', '--mu', '0'], {'hand': 'parallel', 'mu': 0.0}),
    (['--gripper', 'three-jaw', '--mu', '-0.5'], {'hand': 'three-jaw', 'mu': -0.5}),
    (['--gripper', 'parallel', '--min-opening', '0.1', '--max-opening', '0.05'],
     {'min_opening': 0.1, 'max_opening': 0.05}),
    (['--gripper', 'parallel', '--min-opening', '-0.01'], {'min_opening': -0.01}),
    (['--gripper', 'parallel', '--max-opening', '0'], {'max_opening': 0.0}),
    (['--gripper', 'three-jaw', '--min-radius=-1e-3'],
     {'hand': 'three-jaw', 'min_radius': -1e-3}),
    (['--gripper', 'three-jaw', '--max-radius', '-2'], {'hand': 'three-jaw', 'max_radius': -2.0}),
    (['--gripper', 'three-jaw', '--min-radius', '0.2', '--max-radius', '0.1'],
     {'hand': 'three-jaw', 'min_radius': 0.2, 'max_radius': 0.1}),
])
def test_bad_values_exit_2_with_the_core_message(cli_in, args, options):
    with pytest.raises(Grasp3Error) as info:
        check_gripper_options(GripperOptions(**options))
    message = str(info.value)
    status, out, err = cli_in(['plan', *args])
    assert_one_error_line(status, out, err, message)
    assert err == f'grasp3: error: {message}\n' and 'np.' not in err


def test_bad_values_are_refused_before_the_file_is_read(cli_in):
    assert_one_error_line(*cli_in(['plan', 'missing.json', '--gripper', 'parallel', '--mu', '0']),
                          'mu must be finite and > 0')


def test_bad_polygon_is_named_with_a_gripper(cli_in, tmp_path):
    path = write(tmp_path, 'bowtie.json', [[0, 0], [1, 1], [1, 0], [0, 1]])
    assert_one_error_line(*cli_in(['plan', path, '--gripper', 'three-jaw']),
                          'bowtie.json: edges 0 and 2 cross')


# --- the three-finger JSON is unchanged -------------------------------------------------------

@pytest.mark.parametrize('extra, options', [
    ([], {}), (['--mu', '0.2'], {'mu': 0.2}), (['--top', '3'], {'top': 3}),
    (['--finger-radius', '0.002'], {'finger_radius': 0.002}),
])
def test_three_finger_json_is_unchanged(cli_in, extra, options):
    status, out, err = cli_in(['plan', '--json', *extra])
    assert status == 0 and err == ''
    d = json.loads(out)
    expected = plan(DEFAULT_PART, PlanOptions(**options)).to_dict()
    expected['time_s'] = d['time_s']
    assert out == json.dumps(expected) + '\n'          # the same text, key order included
    assert 'hand' not in d and 'epsilon' not in d


# --- plots ------------------------------------------------------------------------------------

def _png_size(data):
    assert data[:8] == PNG_MAGIC and data[12:16] == b'IHDR'
    return struct.unpack('>II', data[16:24])


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_plot_png_is_written(cli_in, tmp_path, hand):
    path = write(tmp_path, 'hex.json', HEXAGON)
    status, out, err = cli_in(['plan', path, '--gripper', hand, '--finger-radius', '0.002',
                               '--plot', 'g.png'])
    assert status == 0 and err == '' and out.endswith('plot written to g.png\n')
    data = (tmp_path / 'g.png').read_bytes()
    width, height = _png_size(data)
    assert width > 500 and height > 500 and len(data) > 20000


@pytest.mark.parametrize('hand, jaws', [('parallel', 2), ('three-jaw', 3)])
def test_plot_svg_holds_every_jaw_open_closed_and_its_approach(cli_in, tmp_path, hand, jaws):
    path = write(tmp_path, 'hex.json', HEXAGON)
    status, out, err = cli_in(['plan', path, '--gripper', hand, '--top', '2', '--json',
                               '--plot', 'g.svg'])
    assert status == 0 and err == ''
    assert _planned(json.loads(out)) == _core(HEXAGON, hand=hand, top=2)   # --json still
    root = ET.parse(tmp_path / 'g.svg').getroot()
    assert root.tag == f'{SVG}svg'
    ids = {e.get('id') for e in root.iter() if e.get('id')}
    for k in range(1, jaws + 1):
        assert {f'jaw{k}-open', f'jaw{k}-closed', f'jaw{k}-approach', f'cone{k}'} <= ids
    assert f'jaw{jaws + 1}-open' not in ids
    assert 'gripper-pose' in ids and 'grasp2' in ids       # --top 2: the runner-up, grey
    approach = next(e for e in root.iter() if e.get('id') == 'jaw1-approach')
    assert approach.find(f'{SVG}path') is not None


def test_plot_of_an_infeasible_part_has_its_title(cli_in, tmp_path):
    path = write(tmp_path, 'sq.json', SQUARE)
    status, out, err = cli_in(['plan', path, '--gripper', 'three-jaw', '--plot', 'n.svg'])
    assert status == 0 and err == ''
    text = (tmp_path / 'n.svg').read_text()
    assert 'no centric three-jaw grasp' in text and 'jaw1-open' not in text


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_jaws_are_drawn_open_at_the_gripper_width(hand):
    o = GripperOptions(hand=hand, max_opening=0.07, max_radius=0.06)
    g = plan_gripper(HEXAGON, o).best
    closed, opened = jaw_positions(g, o)
    assert np.allclose(closed, g.contacts)                  # point tips touch at the contact
    if hand == 'parallel':
        assert np.linalg.norm(opened[1] - opened[0]) == pytest.approx(0.07)
    else:
        assert np.linalg.norm(opened - g.position, axis=1) == pytest.approx([0.06] * 3)
    # each tip approaches along its closing direction
    travel = closed - opened
    unit = travel / np.linalg.norm(travel, axis=1)[:, None]
    assert np.allclose(unit, g.closing)
    o_r = GripperOptions(hand=hand, finger_radius=0.002)
    g_r = plan_gripper(HEXAGON, o_r).best
    closed_r, _ = jaw_positions(g_r, o_r)
    assert np.allclose(closed_r, g_r.contacts - 0.002 * g_r.normals)   # the disk's centre


# --- grasp3 batch --gripper -------------------------------------------------------------------

def test_batch_plans_every_part_for_the_gripper(cli_in, tmp_path):
    parts = {'hex.json': HEXAGON, 'tri.json': TRIANGLE, 'sq.json': SQUARE}
    for name, V in parts.items():
        write(tmp_path, name, V)
    write(tmp_path, 'bad.json', [[0, 0], [1, 1]])
    out = tmp_path / 'out.jsonl'
    status, stdout, err = cli_in(['batch', str(tmp_path), '--gripper', 'three-jaw', '--mu', '0.6',
                                  '--max-radius', '0.05', '--jobs', '1', '--output', str(out),
                                  '--no-progress'])
    assert status == 0, err
    recs = {r['part']: r for r in map(json.loads, out.read_text().splitlines())}
    assert len(recs) == 4
    for name, V in parts.items():
        rec = recs[str(tmp_path / name)]
        assert rec['status'] == 'ok'
        expected = _core(V, hand='three-jaw', mu=0.6, max_radius=0.05)
        assert {k: rec[k] for k in expected} == expected
    assert recs[str(tmp_path / 'bad.json')]['status'] == 'error'
    assert 'epsilon min/median/p90/max' in err and 'rho_con' not in err


@pytest.mark.parametrize('args, fragment', [
    (['--mu', '0.3'], '--mu goes with --gripper in grasp3 batch'),
    (['--finger-radius', '0.01'], '--finger-radius goes with --gripper in grasp3 batch'),
    (['--max-opening', '0.1'], '--max-opening goes with --gripper parallel'),
    (['--gripper', 'parallel', '--algorithm', 'brute'], '--algorithm is a three-finger option'),
    (['--gripper', 'parallel', '--max-radius', '0.1'], '--max-radius goes with --gripper three'),
    (['--gripper', 'parallel', '--mu', '0'], 'mu must be finite and > 0, got 0.0'),
    (['--gripper', 'three-jaw', '--finger-radius', '-0.5'], 'finger_radius must be'),
])
def test_batch_refuses_what_does_not_apply(cli_in, args, fragment):
    assert_one_error_line(*cli_in(['batch', 'parts', '--no-progress', *args]), fragment)
