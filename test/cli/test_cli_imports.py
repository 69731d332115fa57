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
What ``import grasp3_core`` and ``grasp3 plan`` load: nothing the default plan does not use.

The optional planners (fingers, fixtures, grippers, outline) load on first use of their names
(PEP 562 ``__getattr__`` in grasp3_core/__init__.py), the subcommand modules of the CLI only
for their own subcommand, plotting only with ``--plot``; scipy, numba and ROS never (the
compiled kernels are a C++ extension, which a walk imports). Each check runs in a fresh
child process (``sys.modules`` of this one is shared by every test). Every public name must
still resolve exactly as before.
"""

import json
import os
import subprocess
import sys

from cli_support import ROOT
import grasp3_core
import pytest

#: Never loaded by ``import grasp3_core``.
NOT_BY_IMPORT = ('matplotlib', 'scipy', 'numba', 'rclpy', 'grasp3_core._kernels',
                 'grasp3_core.fingers', 'grasp3_core.fixtures',
                 'grasp3_core.grippers', 'grasp3_core.outline', 'grasp3_core.runner')
#: Never loaded by ``grasp3 plan`` on the default part (grasp3_core.grippers.options is: the
#: plan parser's --gripper options take their choices and defaults from it; not its planner).
NOT_BY_PLAN = ('matplotlib', 'scipy', 'numba', 'rclpy', 'grasp3_core.fingers',
               'grasp3_core.fixtures', 'grasp3_core.grippers.planner',
               'grasp3_core.grippers.results',
               'grasp3_core.outline', 'grasp3_core.runner', 'grasp3_cli.batch',
               'grasp3_cli.fingers', 'grasp3_cli.fixture', 'grasp3_cli.plot',
               'grasp3_cli.plot_gripper')

_CHILD = """
import contextlib, io, json, sys
{body}
print(json.dumps({{'loaded': sorted(m for m in {names!r} if m in sys.modules),
                  'result': result}}))
"""


def _child(body, names):
    """Run ``body`` in a fresh interpreter; return (loaded names of ``names``, its result)."""
    code = _CHILD.format(body=body, names=tuple(names))
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, env=env,
                       cwd=str(ROOT), timeout=120)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout.splitlines()[-1])
    return out['loaded'], out['result']


def test_import_grasp3_core_loads_no_optional_planner():
    body = ('import grasp3_core\n'
            'names = set(dir(grasp3_core))\n'
            'result = sorted(n for n in grasp3_core.__all__ if n not in names)')
    loaded, missing = _child(body, NOT_BY_IMPORT)
    assert loaded == []
    assert missing == []     # dir() lists the lazy names before they are imported


def test_grasp3_plan_on_the_default_part_loads_only_what_it_uses():
    body = ('from grasp3_cli.main import main\n'
            'out = io.StringIO()\n'
            'with contextlib.redirect_stdout(out):\n'
            '    status = main(["plan", "--json"])\n'
            'result = [status, json.loads(out.getvalue())["feasible"]]')
    loaded, (status, feasible) = _child(body, NOT_BY_PLAN)
    assert status == 0 and feasible is True
    assert loaded == []


def test_a_lazy_name_loads_only_its_own_package():
    body = ('from grasp3_core import plan_fixture\n'
            'import grasp3_core.fixtures as f\n'
            'result = plan_fixture is f.plan_fixture')
    loaded, same = _child(body, NOT_BY_IMPORT)
    assert same is True
    assert loaded == ['grasp3_core.fixtures']


@pytest.mark.parametrize('name', grasp3_core.__all__)
def test_every_public_name_resolves_and_is_listed(name):
    value = getattr(grasp3_core, name)
    assert name in dir(grasp3_core)
    module = getattr(value, '__module__', None)
    if module is not None and name in grasp3_core._LAZY:   # the subpackage's own object
        package = f'grasp3_core.{grasp3_core._LAZY[name]}'
        assert getattr(sys.modules[package], name) is value


def test_the_lazy_names_are_all_public():
    assert set(grasp3_core._LAZY) <= set(grasp3_core.__all__)


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        getattr(grasp3_core, 'no_such_name')
    assert not hasattr(grasp3_core, 'no_such_name')


def test_top_level_help_lists_every_subcommand(cli_in):
    status, out, _ = cli_in(['--help'])
    assert status == 0
    for word in ('plan', 'batch', 'fingers', 'fixture', 'plan many parts',
                 'm-finger form-closure', 'modular fixtures'):
        assert word in out


@pytest.mark.parametrize('command, option', [('batch', '--jobs'), ('fingers', '--spacing'),
                                             ('fixture', '--pitch')])
def test_a_subcommand_parser_is_complete_when_it_runs(cli_in, command, option):
    status, out, _ = cli_in([command, '--help'])
    assert status == 0
    assert option in out
