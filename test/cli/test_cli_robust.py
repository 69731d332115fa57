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
The ``grasp3`` command on hostile input, as a process: exit 2 and one line, never 1 or a traceback.

Huge numbers (beyond the float range and Python's int-string limit), deep nesting, binary
garbage, a directory or an unreadable file as FILE, JSON's NaN/Infinity, a million vertices
against ``--max-vertices``, and a bug of ours (the last-resort handler).
"""

import importlib
import json
import os
from pathlib import Path
import random

from cli_support import assert_one_error_line, run_subprocess, write
import pytest

TRIANGLE = [[0, 0], [1, 0], [0, 1]]
HUGE = '9' * 5001           # past Python's int-string limit (4300 digits)
cli_module = importlib.import_module('grasp3_cli.main')   # the module, not main()
RANGE = 'beyond the exact range (|coordinate| <= 1e+150)'


def plan_file(tmp_path, name, content, *extra):
    """Run ``grasp3 plan FILE *extra`` as a process on ``content``."""
    return run_subprocess(['plan', write(tmp_path, name, content), *extra], cwd=tmp_path)


@pytest.mark.parametrize('name, text, fragments', [
    ('int.json', f'[[0, 0], [{HUGE}, 0], [0, 1]]', ['vertex 1', '(5001 characters)', RANGE]),
    ('neg.json', f'{{"vertices": [[0, 0], [1, 0], [0, -{HUGE}]]}}', ['vertex 2', RANGE]),
    ('400.json', '[[0, 0], [1, 0], [0, 1' + '0' * 400 + ']]', ['vertex 2', RANGE]),
    ('float.json', '[[0, 0], [1e400, 0], [0, 1]]', ['vertex 1', '1e400', RANGE]),
    ('geo.json', json.dumps({'type': 'Polygon', 'coordinates': [[[0, 0], [1, 0], [0, 1]]]})
     .replace('[0, 1]', f'[0, {HUGE}]'), ['the GeoJSON exterior ring', RANGE]),
    ('huge.wkt', f'POLYGON ((0 0, {HUGE} 0, 0 1, 0 0))', ['vertex 1 of ring 0', RANGE]),
    ('e.wkt', 'POLYGON ((0 0, 1 0, 0 -1e999, 0 0))', ['vertex 2 of ring 0', RANGE]),
])
def test_numbers_beyond_the_float_range_are_one_line(tmp_path, name, text, fragments):
    status, out, err = plan_file(tmp_path, name, text)
    assert_one_error_line(status, out, err, name, *fragments)


def test_huge_number_in_a_keep_out_file_is_one_line(tmp_path):
    keep_out = write(tmp_path, 'k.json', f'{{"keep_out": [[[0, 0], [1, {HUGE}], [0, 1]]]}}')
    status, out, err = run_subprocess(['plan', '--keep-out', keep_out], cwd=tmp_path)
    assert_one_error_line(status, out, err, 'k.json', 'keep-out polygon 0', RANGE)


@pytest.mark.parametrize('literal', ['NaN', 'Infinity', '-Infinity'])
def test_json_nan_and_infinity_literals_are_non_finite_coordinates(tmp_path, literal):
    status, out, err = plan_file(tmp_path, 'n.json', f'[[0, 0], [1, {literal}], [0, 1]]')
    assert_one_error_line(status, out, err, 'n.json', 'vertex 1', 'non-finite coordinate')


def test_deeply_nested_json_is_one_line(tmp_path):
    status, out, err = plan_file(tmp_path, 'deep.json', '[' * 200_000 + ']' * 200_000)
    assert_one_error_line(status, out, err, 'deep.json', 'nested too deeply')


def test_binary_garbage_is_one_line(tmp_path):
    rng = random.Random(9)
    for k in range(3):
        data = bytes(rng.randrange(256) for _ in range(4096))
        status, out, err = plan_file(tmp_path, f'g{k}.bin', data)
        assert_one_error_line(status, out, err, f'g{k}.bin')
    # valid UTF-8 but not a polygon: NUL bytes and control characters
    status, out, err = plan_file(tmp_path, 'nul.txt', b'\x00\x01\x02[[0,0]]\x7f')
    assert_one_error_line(status, out, err, 'nul.txt', 'unrecognised input')


def test_a_directory_as_file_is_one_line(tmp_path):
    (tmp_path / 'adir').mkdir()
    status, out, err = run_subprocess(['plan', str(tmp_path / 'adir')], cwd=tmp_path)
    assert_one_error_line(status, out, err, 'adir', 'is a directory')


def test_unreadable_files_are_one_line(tmp_path):
    path = write(tmp_path, 'p.json', TRIANGLE)
    # a path through a regular file (ENOTDIR): every user, root included, fails to open it
    status, out, err = run_subprocess(['plan', path + '/x'], cwd=tmp_path)
    assert_one_error_line(status, out, err, 'p.json/x', 'cannot read')
    if Path('/proc/self/mem').exists():     # opens, but read() fails (EIO)
        status, out, err = run_subprocess(['plan', '/proc/self/mem'], cwd=tmp_path)
        assert_one_error_line(status, out, err, '/proc/self/mem')
    if os.geteuid() != 0:                   # root reads a mode-000 file
        os.chmod(path, 0)
        status, out, err = run_subprocess(['plan', path], cwd=tmp_path)
        assert_one_error_line(status, out, err, 'p.json', 'permission denied')


def test_a_million_vertices_against_max_vertices_is_one_line(tmp_path):
    text = '[' + ','.join(f'[{k}, {k % 7}]' for k in range(10**6)) + ']'
    status, out, err = plan_file(tmp_path, 'big.json', text, '--max-vertices', '1000')
    assert_one_error_line(status, out, err, 'big.json', '1000000 vertices',
                          'more than the limit of 1000')


def test_a_bug_is_one_line_internal_error_exit_2(monkeypatch, capsys):
    def broken(*args, **kwargs):
        raise RuntimeError('boom\nsecond line ' + 'x' * 1000)
    monkeypatch.setattr(cli_module, 'plan', broken)
    status = cli_module.main(['plan'])
    out, err = capsys.readouterr()
    assert_one_error_line(status, out, err, 'internal error: RuntimeError: boom second line')
    assert len(err) < 400 and err.rstrip().endswith('...')


def test_exit_status_is_never_1_on_hostile_arguments(cli_in, tmp_path):
    path = write(tmp_path, 'p.json', TRIANGLE)
    for args in (['plan', path, '--max-vertices', HUGE], ['plan', path, '--top', HUGE],
                 ['plan', path, '--mu', '1e400'], ['plan', path, '--center=1e999,0'],
                 ['plan', path, '--torque-length', HUGE], ['plan', path, '--eps', 'nan'],
                 ['nope'], []):
        assert_one_error_line(*cli_in(args))
