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

"""The ``grasp3`` command line: DESIGN.md's contract, run as a process and in-process."""

import json
from pathlib import Path
import subprocess
import sys

from cli_support import as_result, assert_one_error_line, CONTRACT, run_subprocess, write
from grasp3_cli.main import main
from grasp3_core import DEFAULT_PART, solve
import numpy as np
from polygons import regular, verify_grasp
import pytest

SQUARE_WITH_DIAGONAL_CUT = {'vertices': [[0, 0], [4, 0], [4, 3], [1, 4], [0, 4]]}
BOWTIE = {'vertices': [[0, 0], [1, 1], [1, 0], [0, 1]]}
RECTANGLE = {'vertices': [[0, 0], [3, 0], [3, 1], [0, 1]]}


# --- the plan ---------------------------------------------------------------------

def test_default_part_json_has_exactly_the_contract_fields(cli):
    status, out, err = cli(['plan', '--json'])
    assert status == 0 and err == ''
    d = json.loads(out)
    assert set(d) == set(CONTRACT)
    for key, kind in CONTRACT.items():
        assert isinstance(d[key], kind), (key, d[key])
    assert d['feasible'] is True
    assert len(d['edges']) == 3 and all(isinstance(e, int) for e in d['edges'])
    for key in ('contacts', 'normals'):
        assert np.array(d[key]).shape == (3, 2)
    assert len(d['center']) == 2 and len(d['forces']) == 3
    assert d['n_vertices'] == len(DEFAULT_PART)
    assert d['algorithm'] == 'sweep'
    assert d['time_s'] >= 0
    expected = solve(DEFAULT_PART)
    assert d['rho_con'] == pytest.approx(expected.rho_con, abs=1e-12)
    assert d['edges'] == list(expected.edges)
    verify_grasp(DEFAULT_PART, as_result(d))
    assert out.count('\n') == 1  # one JSON object, one line


def test_algorithm_brute_gives_the_same_optimum(cli_in):
    cli = cli_in
    _, out, _ = cli(['plan', '--json', '--algorithm', 'sweep'])
    status, out_b, _ = cli(['plan', '--json', '--algorithm', 'brute'])
    assert status == 0
    a, b = json.loads(out), json.loads(out_b)
    assert b['algorithm'] == 'brute'
    assert b['rho_con'] == pytest.approx(a['rho_con'], abs=1e-12)


def test_human_summary_of_the_default_part(cli):
    status, out, err = cli(['plan'])
    assert status == 0 and err == ''
    r = solve(DEFAULT_PART)
    a, b, c = r.edges
    assert f'edges {a}, {b}, {c}' in out
    assert f'rho_con   {r.rho_con:.6g}' in out
    assert f'rho_max   {r.rho_max:.6g}' in out
    assert f'({np.degrees(r.alpha_max):.4g} deg)' in out
    assert 'tolerance' in out and 'centre' in out
    assert out.count('\n') >= 8  # header, metrics, one row per finger


def test_rectangle_has_no_grasp_and_exits_zero(cli, tmp_path):
    path = write(tmp_path, 'rect.json', RECTANGLE)
    status, out, err = cli(['plan', path, '--json'])
    assert status == 0 and err == ''
    d = json.loads(out)
    assert set(d) == set(CONTRACT)
    assert d['feasible'] is False and d['rho_con'] == 0.0 and d['edges'] == []
    assert d['center'] is None and d['contacts'] == [] and d['forces'] == []
    status, out, err = cli(['plan', path])
    assert status == 0 and 'no force-closure' in out


@pytest.mark.parametrize('name, text', [
    ('part.json', json.dumps(SQUARE_WITH_DIAGONAL_CUT)),
    ('part.txt', json.dumps(SQUARE_WITH_DIAGONAL_CUT['vertices'])),
    ('part.wkt', 'POLYGON ((0 0, 4 0, 4 3, 1 4, 0 4, 0 0))'),
    ('part.geojson', json.dumps({'type': 'Feature', 'properties': {}, 'geometry': {
        'type': 'Polygon', 'coordinates': [[[0, 0], [4, 0], [4, 3], [1, 4], [0, 4], [0, 0]]]}})),
])
def test_input_formats_from_files(cli_in, tmp_path, name, text):
    cli = cli_in
    status, out, err = cli(['plan', write(tmp_path, name, text), '--json'])
    assert status == 0, err
    d = json.loads(out)
    assert d['n_vertices'] == 5
    V = np.array(SQUARE_WITH_DIAGONAL_CUT['vertices'], dtype=float)
    assert d['rho_con'] == pytest.approx(solve(V).rho_con, abs=1e-12)
    verify_grasp(V, as_result(d))


def test_dash_reads_standard_input(cli):
    status, out, err = cli(['plan', '-', '--json'], stdin=json.dumps(regular(3).tolist()))
    assert status == 0, err
    assert json.loads(out)['rho_con'] == pytest.approx(0.5, abs=1e-12)


def test_max_vertices_is_passed_to_validation(cli_in):
    cli = cli_in
    status, out, err = cli(['plan', '--max-vertices', '11'])
    assert_one_error_line(status, out, err, 'default part', '12 vertices',
                          'limit of 11')
    status, out, err = cli(['plan', '--max-vertices', '12', '--json'])
    assert status == 0


# --- errors: exit 2, one line ---------------------------------------------------

BAD_FILES = [
    ('bowtie.json', json.dumps(BOWTIE), ['bowtie.json', 'edges 0 and 2 cross']),
    ('two.json', '[[0, 0], [1, 1]]', ['two.json', 'at least 3 vertices, got 2']),
    ('nan.json', '[[0, 0], [1, 0], [NaN, 1]]', ['nan.json', 'vertex 2', 'non-finite']),
    ('repeat.json', '[[0, 0], [1, 0], [1, 0], [0, 1]]', ['vertices 1 and 2 coincide']),
    ('line.json', '[[0, 0], [1, 1], [2, 2]]', ['zero area']),
    ('syntax.json', '{"vertices": [[0, 0],\n [1, 0]', ['syntax.json', 'invalid JSON at line 2']),
    ('word.json', '[[0, 0], [1, 0], [0, "x"]]', ['vertex 2 is not a pair of numbers']),
    ('holes.wkt', 'POLYGON ((0 0, 4 0, 0 4, 0 0), (1 1, 2 1, 1 2, 1 1))',
     ['holes.wkt', 'polygons with holes are not supported']),
    ('empty.json', '', ['empty.json', 'empty input']),
    ('latin1.json', b'\xff\xfe[[0, 0]]', ['latin1.json', 'not UTF-8']),
]


@pytest.mark.parametrize('name, content, fragments', BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_bad_input_file_exits_2_with_one_line(cli_in, tmp_path, name, content, fragments):
    path = write(tmp_path, name, content)
    status, out, err = cli_in(['plan', path, '--json'])
    assert_one_error_line(status, out, err, *fragments)


@pytest.mark.parametrize('args, fragments', [
    (['plan', 'no-such-file.json'], ['no-such-file.json', 'no such file']),
    (['plan', '.'], ['is a directory']),
    (['plan', '--algorithm', 'quick'], ["invalid choice: 'quick'", 'sweep', 'brute']),
    (['plan', '--max-vertices', 'many'], ['--max-vertices', "not an integer: 'many'"]),
    (['plan', '--max-vertices', '2'], ['must be at least 3']),
    (['plan', '--frobnicate'], ['unrecognized arguments: --frobnicate']),
    (['plan', 'a.json', 'b.json'], ['unrecognized arguments: b.json']),
    (['plot'], ["invalid choice: 'plot'"]),
    ([], ['a command is required']),
    (['plan', '--plot', 'out.pdf'], ["'out.pdf' has .pdf; use .png or .svg"]),
    (['plan', '--plot', 'out'], ['no extension']),
    (['plan', '--plot', 'no/such/dir/out.png'], ["directory 'no/such/dir' does not exist"]),
], ids=lambda v: ' '.join(v) if isinstance(v, list) and v and isinstance(v[0], str) else None)
def test_usage_errors_exit_2_with_one_line(cli_in, args, fragments):
    status, out, err = cli_in(args)
    assert_one_error_line(status, out, err, *fragments)


@pytest.mark.parametrize('args, fragments', [
    (['plan', 'bowtie.json'], ['bowtie.json', 'edges 0 and 2 cross']),
    (['plan', 'missing.json'], ['missing.json', 'no such file']),
    (['plan', '--algorithm', 'quick'], ["invalid choice: 'quick'"]),
    (['plan', '--plot', 'out.pdf'], ['use .png or .svg']),
])
def test_errors_of_the_real_process_are_one_line_without_traceback(tmp_path, args, fragments):
    write(tmp_path, 'bowtie.json', BOWTIE)
    status, out, err = run_subprocess(args, cwd=tmp_path)
    assert_one_error_line(status, out, err, *fragments)


def test_bad_standard_input_exits_2(cli):
    status, out, err = cli(['plan', '-'], stdin='POLYGON ((0 0, 1 0)')
    assert_one_error_line(status, out, err, '<stdin>', 'invalid WKT')


def test_version(cli):
    status, out, err = cli(['--version'])
    assert status == 0
    from grasp3_core._version import __version__
    assert out.strip() == f'grasp3 {__version__}'


def test_help_lists_the_commands(cli_in):
    cli = cli_in
    status, out, _ = cli(['--help'])
    assert status == 0 and 'plan' in out and 'demo' not in out
    status, out, _ = cli(['plan', '--help'])
    assert status == 0
    for option in ('--algorithm', '--json', '--plot', '--max-vertices', 'FILE'):
        assert option in out


# --- plots ----------------------------------------------------------------------------

PNG, SVG = ('png', b'\x89PNG\r\n\x1a\n'), ('svg', b'<svg')


@pytest.mark.parametrize('polygon, ext, magic', [('default', *PNG), ('default', *SVG),
                                                 ('rectangle', *PNG)])
def test_plot_writes_a_png_or_svg(cli_in, tmp_path, polygon, ext, magic):
    cli = cli_in
    args = ['plan', '--json', '--plot', str(tmp_path / f'grasp.{ext}')]
    if polygon == 'rectangle':
        args.insert(1, write(tmp_path, 'rect.json', RECTANGLE))
    status, out, err = cli(args)
    assert status == 0, err
    data = (tmp_path / f'grasp.{ext}').read_bytes()
    assert len(data) > 5000
    assert magic in data[:400]
    json.loads(out)  # --json output stays one clean object


# --- the demo moved to the ROS side (0.2.0) ------------------------------------------

def test_demo_is_refused_with_a_pointer_to_its_new_home(capsys):
    status = main(['demo', '--algorithm', 'brute'])
    out, err = capsys.readouterr()
    assert_one_error_line(status, out, err, 'ros2 run grasp3 grasp3_demo')


def test_the_cli_never_imports_ros():
    code = ('import sys, grasp3_cli; grasp3_cli.main(["plan", "--json"]); '
            'bad = sorted(m for m in sys.modules if m.split(".")[0] in '
            '("rclpy", "grasp3_ros", "grasp3", "geometry_msgs")); print(bad)')
    p = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip().splitlines()[-1] == '[]'


def test_console_script_is_installed(tmp_path):
    script = Path(sys.executable).parent / 'grasp3'
    if not script.exists():
        pytest.skip('grasp3 console script not installed (pip install -e .)')
    p = subprocess.run([str(script), 'plan', '--json'], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0 and json.loads(p.stdout)['feasible'] is True
