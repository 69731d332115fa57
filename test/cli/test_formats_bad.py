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
Every reader's bad files (test/bad_files.py): exit 2, one line naming the file, no warning.

The line is at most 200 characters besides the file's name; in a process of its own nothing
else reaches standard error (no warning, no library log line, no traceback).
"""

from __future__ import annotations

import warnings

from bad_files import CASES
from cli_support import assert_one_error_line, run_subprocess
import pytest

pytest.importorskip('ezdxf')
pytest.importorskip('skimage')
pytest.importorskip('plyfile')
pytest.importorskip('pypcd4')

#: Characters.  The longest error line allowed besides the file's name.
LIMIT = 200


@pytest.mark.parametrize('name, write, options, fragment', CASES,
                         ids=[c[0] for c in CASES])
def test_a_bad_file_is_one_short_error_line(tmp_path, cli_in, name, write, options,
                                            fragment):
    path = str(tmp_path / name)
    write(path)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter('always')
        status, out, err = cli_in(['plan', path, *options])
    assert_one_error_line(status, out, err, path, fragment)
    assert len(err.strip()) - len(path) <= LIMIT, err
    assert not caught, [str(w.message) for w in caught]


@pytest.mark.parametrize('name', ['huge.npy', 'short.ply', 'type.pcd', 'junk.png', 'white.png',
                                  'binary.dxf', 'circle.dxf'])
def test_nothing_else_reaches_standard_error(tmp_path, name):
    _, write, options, fragment = next(c for c in CASES if c[0] == name)
    write(str(tmp_path / name))
    assert_one_error_line(*run_subprocess(['plan', name, *options], cwd=tmp_path), fragment)
