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
Docstring conventions with ament's rules (ament_pep257), as ROS 2 packages run it.

One test per lint target (:data:`sources.LINT_TARGETS`). ament_pep257 reads only ``*.py``
names, so the extension-less scripts are checked through ``.py`` links in a temporary folder.
"""

import logging
import re

from ament_pep257.main import main
import pytest
from sources import LINT_TARGETS, REPO


def pep257_errors(paths, capsys):
    """Run ament_pep257 on ``paths``; return (files checked, its error lines)."""
    capsys.readouterr()
    # pydocstyle logs every file it reads: keep the report of a failure to the errors
    logging.getLogger('pydocstyle.utils').setLevel(logging.WARNING)
    rc = main(argv=[str(p) for p in paths])
    out, err = capsys.readouterr()
    # stderr: one line per error (or unreadable file), then the count
    errors = [line for line in err.splitlines() if not re.fullmatch(r'\d+ errors', line)]
    assert (rc == 0) == (not errors), err
    return out.count('checking '), errors


def as_python_names(target, tmp_path):
    """List the target's paths, with a ``.py`` link for each file without that ending."""
    paths = []
    for rel in LINT_TARGETS[target]:
        path = REPO / rel
        if path.is_file() and path.suffix != '.py':
            link = tmp_path / rel.replace('/', '__')
            link = link.with_name(link.name + '.py')
            link.symlink_to(path)
            path = link
        paths.append(path)
    return paths


@pytest.mark.linter
@pytest.mark.pep257
@pytest.mark.parametrize('target', list(LINT_TARGETS))
def test_pep257(target, tmp_path, capsys):
    checked, errors = pep257_errors(as_python_names(target, tmp_path), capsys)
    assert checked > 0, f'ament_pep257 checked no file of {target}'
    assert not errors, f'{len(errors)} pep257 errors in {target}:\n' + '\n'.join(errors)


#: Docstrings breaking one of ament's rules each: (code expected, source).
VIOLATIONS = {
    'D400': 'def f():\n    """Say no period"""\n',
    'D213': 'def f():\n    """Say more.\n\n    Details.\n    """\n',
    'D401': 'def f():\n    """Returns a value."""\n',
    'D300': "def f():\n    '''Say single quotes.'''\n",
}


@pytest.mark.linter
@pytest.mark.pep257
@pytest.mark.parametrize('code', list(VIOLATIONS))
def test_pep257_reports_a_broken_rule(code, tmp_path, capsys):
    path = tmp_path / 'violation.py'
    path.write_text(VIOLATIONS[code])
    checked, errors = pep257_errors([path], capsys)
    assert checked == 1 and any(f': {code}: ' in e for e in errors), (code, errors)


@pytest.mark.linter
@pytest.mark.pep257
def test_pep257_checks_a_script_through_its_link(tmp_path, capsys):
    script = tmp_path / 'tool'
    script.write_text('#!/usr/bin/env python3\ndef f():\n    """Say no period"""\n')
    (tmp_path / 'links').mkdir()
    link = tmp_path / 'links' / 'tool.py'
    link.symlink_to(script)
    assert pep257_errors([script], capsys) == (0, [])      # why the links are needed
    checked, errors = pep257_errors([link], capsys)
    assert checked == 1 and any(': D400: ' in e for e in errors), errors


@pytest.mark.linter
@pytest.mark.pep257
def test_pep257_allows_what_ament_allows(tmp_path, capsys):
    """No module or function docstring (D100, D103): allowed, as in ament."""
    path = tmp_path / 'allowed.py'
    path.write_text('def f():\n    pass\n')
    assert pep257_errors([path], capsys) == (1, [])
