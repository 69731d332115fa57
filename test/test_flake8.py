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
flake8 with ament's configuration (ament_flake8), as ROS 2 packages run it in ``colcon test``.

One test per lint target (a top-level folder or file: :data:`sources.LINT_TARGETS`), so that a
failure names the files and their owner. The plugins ament_flake8's configuration expects are
pinned (requirements.txt); :func:`test_every_plugin_reports_its_rule` proves that each one runs
by linting small files that break one rule each.
"""

import re
import textwrap

from ament_flake8.main import main_with_errors
import pytest
from sources import lint_target_of, LINT_TARGETS, python_sources, REPO


def flake8_errors(paths, cwd, monkeypatch):
    """Run ament_flake8 on ``paths`` from ``cwd``; return its error lines."""
    monkeypatch.chdir(cwd)
    rc, errors = main_with_errors(argv=[str(p) for p in paths])
    assert (rc == 0) == (not errors)
    return errors


@pytest.mark.linter
@pytest.mark.flake8
@pytest.mark.parametrize('target', list(LINT_TARGETS))
def test_flake8(target, monkeypatch, capsys):
    errors = flake8_errors(LINT_TARGETS[target], REPO, monkeypatch)
    checked = re.search(r'^(\d+) files checked$', capsys.readouterr().out, re.M)
    assert checked and int(checked.group(1)) > 0, f'flake8 checked no file of {target}'
    assert not errors, f'{len(errors)} flake8 errors in {target}:\n' + '\n'.join(errors)


def test_every_python_source_is_a_lint_target():
    sources = python_sources()
    assert 'grasp3_core/__init__.py' in sources and 'scripts/grasp3_node' in sources
    assert [s for s in sources if lint_target_of(s) is None] == []


#: One file per rule (and per plugin): (code expected, source breaking that rule alone).
VIOLATIONS = {
    'Q000': 'x = "double quotes"\n',                                    # flake8-quotes
    'I100': 'import sys\nimport os\n\nprint(os, sys)\n',                  # flake8-import-order
    'I201': 'import os\nimport numpy\n\nprint(os, numpy)\n',              # (google groups)
    'A001': 'list = [1, 2]\n',                                          # flake8-builtins
    'C408': 'x = dict()\n',                                             # flake8-comprehensions
    'B901': 'try:\n    pass\nexcept:\n    pass\n',                        # flake8-blind-except
    'CNL100': 'class A:\n    def f(self):\n        pass\n',              # flake8-class-newline
    'D001': 'import unittest\n\n\nclass T(unittest.TestCase):\n\n'        # flake8-deprecated
            '    def test(self):\n        self.assertEquals(1, 1)\n',
    'D400': 'def f():\n    """Say no period"""\n',                      # flake8-docstrings
    'E501': f'x = {"1" * 100}\n',                                        # pycodestyle, 99 cols
    'F401': 'import os\n',                                              # pyflakes
}


@pytest.mark.linter
@pytest.mark.flake8
@pytest.mark.parametrize('code', list(VIOLATIONS))
def test_every_plugin_reports_its_rule(code, tmp_path, monkeypatch):
    path = tmp_path / 'violation.py'
    path.write_text(textwrap.dedent(VIOLATIONS[code]))
    errors = flake8_errors([path], tmp_path, monkeypatch)
    assert any(f': {code} ' in e for e in errors), (code, errors)


@pytest.mark.linter
@pytest.mark.flake8
def test_configuration_ignores_what_ament_ignores(tmp_path, monkeypatch):
    """No module docstring (D100) and ``except Exception`` (B902) are allowed, as in ament."""
    path = tmp_path / 'allowed.py'
    path.write_text('try:\n    pass\nexcept Exception:\n    pass\n')
    assert flake8_errors([path], tmp_path, monkeypatch) == []


@pytest.mark.linter
@pytest.mark.flake8
def test_a_clean_file_passes(tmp_path, monkeypatch):
    path = tmp_path / 'clean.py'
    path.write_text('"""A module."""\n\nimport os\n\nprint(os.sep)\n')
    assert flake8_errors([path], tmp_path, monkeypatch) == []
