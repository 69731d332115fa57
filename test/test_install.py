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
The ROS-free install: a wheel of the package in a clean venv (issue 20, item 2).

Claims: ``pip install`` of the wheel into a new venv (no ROS wheel, no extra) gives
``grasp3 plan`` and ``grasp3 plan --json`` on the default part and the compiled walk; the venv
holds no ROS, matplotlib, scipy or numba; ``--plot`` and a DXF file without their extras are one
error line naming the extra, exit 2.  The wheel is built once per state of the sources (kept
under build/test-wheel/); pip's cache serves numpy and shapely.  Needs the package registry.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
import subprocess
import sys

import pytest
from sources import REPO, tracked_files

_PIP = ('-m', 'pip', '--disable-pip-version-check', '--no-input', '-q')


def _sources_hash() -> str:
    """Hash everything the wheel is built from."""
    h = hashlib.sha256()
    for f in tracked_files():
        if f.startswith(('grasp3_core/', 'grasp3_cli/', 'grasp3_ros/', 'src/kernels/',
                         'requirements/')) or f in ('setup.py', 'pyproject.toml',
                                                    'MANIFEST.in'):
            h.update(f.encode() + b'\0' + (REPO / f).read_bytes())
    return h.hexdigest()[:16]


def _run(cmd: list[str], **kw) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(('PYTHON', 'AMENT', 'VIRTUAL_ENV', 'GRASP3_SKIP'))}
    return subprocess.run(cmd, capture_output=True, text=True, env=env, **kw)


@pytest.fixture(scope='module')
def core_venv(tmp_path_factory) -> Path:
    """Make a new venv with the package's wheel and nothing else but numpy and shapely."""
    cache = REPO / 'build' / 'test-wheel' / _sources_hash()
    wheels = sorted(cache.glob('grasp3_planner-*.whl'))
    if not wheels:
        cache.mkdir(parents=True, exist_ok=True)
        out = _run([sys.executable, *_PIP, 'wheel', '--no-deps', '-w', str(cache), str(REPO)],
                   timeout=900)
        assert out.returncode == 0, out.stderr[-3000:]
        wheels = sorted(cache.glob('grasp3_planner-*.whl'))
    assert len(wheels) == 1
    venv = tmp_path_factory.mktemp('core') / 'venv'
    out = _run([sys.executable, '-m', 'venv', str(venv)], timeout=300)
    assert out.returncode == 0, out.stderr
    out = _run([str(venv / 'bin' / 'python'), *_PIP, 'install', '-c',
                str(REPO / 'requirements' / 'constraints.txt'), str(wheels[0])], timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    return venv


def test_the_core_install_plans_the_default_part(core_venv):
    grasp3 = str(core_venv / 'bin' / 'grasp3')
    text = _run([grasp3, 'plan'], timeout=120)
    assert text.returncode == 0, text.stderr
    assert 'force-closure grasp on edges 2, 4, 9' in text.stdout
    out = _run([grasp3, 'plan', '--json'], timeout=120)
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert got['feasible'] and got['edges'] == [2, 4, 9]
    assert got['rho_con'] == pytest.approx(0.38268343236508984, abs=1e-12)


_PROBE = r"""
import json, sys
import numpy as np
import grasp3_core
from grasp3_core.three_finger.sweep import solve_sweep
k = 24
t = np.linspace(0, 2 * np.pi, k, endpoint=False)
r = np.where(np.arange(k) % 2, 1.0, 0.55)
walk = solve_sweep(grasp3_core.validate_polygon(np.c_[r * np.cos(t), r * np.sin(t)]),
                   shortcut=False)
print(json.dumps({'kernel': walk.stats['kernel'], 'feasible': walk.feasible,
                  'loaded': sorted(m for m in ('rclpy', 'matplotlib', 'scipy', 'numba')
                                   if m in sys.modules)}))
"""


def test_the_core_install_walks_compiled_and_holds_no_ros_or_extras(core_venv):
    python = str(core_venv / 'bin' / 'python')
    out = _run([python, '-c', _PROBE], timeout=120, cwd=str(core_venv))
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert got == {'kernel': 'compiled', 'feasible': True, 'loaded': []}
    listed = _run([python, *_PIP[:-1], 'list', '--format=json'], timeout=120)
    names = {p['name'].lower() for p in json.loads(listed.stdout)}
    assert not {n for n in names if n.startswith('ros-')}
    assert not names & {'matplotlib', 'scipy', 'numba', 'llvmlite', 'scikit-image', 'ezdxf',
                        'dask', 'pytest'}
    assert {'grasp3-planner', 'numpy', 'shapely'} <= names


def test_a_missing_extra_is_one_line_naming_it(core_venv, tmp_path):
    grasp3 = str(core_venv / 'bin' / 'grasp3')
    out = _run([grasp3, 'plan', '--plot', str(tmp_path / 'grasp.png')], timeout=120)
    assert out.returncode == 2
    assert out.stderr == ("grasp3: error: --plot needs the 'plot' extra: "
                          'pip install grasp3-planner[plot]\n')
    assert not (tmp_path / 'grasp.png').exists()
    dxf = tmp_path / 'part.dxf'
    dxf.write_text('0\nEOF\n')
    out = _run([grasp3, 'plan', str(dxf)], timeout=120)
    assert out.returncode == 2
    assert len(out.stderr.splitlines()) == 1
    assert out.stderr.startswith('grasp3: error: ')
    assert 'ezdxf' in out.stderr and 'pip install grasp3-planner[inputs]' in out.stderr
