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
Helpers of the CLI tests: the JSON contract, the CLI as a process, files, the one-line error.

The fixtures that run the CLI (``cli``, ``cli_in``) are in conftest.py.
"""

import json
import os
from pathlib import Path
import subprocess
import sys
import types

import numpy as np

ROOT = Path(__file__).resolve().parents[2]

#: DESIGN.md's JSON contract of ``grasp3 plan --json``: every field and its type.
CONTRACT = {
    'feasible': bool, 'rho_con': float, 'rho_max': float, 'alpha_max': float,
    'edges': list, 'contacts': list, 'normals': list, 'center': list, 'forces': list,
    'tolerance': float, 'n_vertices': int, 'algorithm': str, 'time_s': float,
}


def run_subprocess(args, stdin=None, cwd=None):
    """Run ``python -m grasp3_cli args``; return (status, stdout, stderr)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, '-m', 'grasp3_cli', *args], input=stdin,
                       capture_output=True, text=True, cwd=cwd, env=env, timeout=120)
    return p.returncode, p.stdout, p.stderr


def write(tmp_path, name, content):
    """Write ``content`` (bytes, text or a JSON value) to ``tmp_path/name``; return the path."""
    path = tmp_path / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content if isinstance(content, str) else json.dumps(content))
    return str(path)


def as_result(d):
    """Turn the JSON object into an attribute bag that verify_grasp can read."""
    return types.SimpleNamespace(**{k: (np.array(v) if isinstance(v, list) else v)
                                    for k, v in d.items()})


def assert_one_error_line(status, out, err, *fragments):
    """Assert exit status 2, no output, and one error line holding every fragment."""
    assert status == 2
    assert out == ''
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith('grasp3: error: ')
    assert 'Traceback' not in err
    for f in fragments:
        assert f in lines[0]
