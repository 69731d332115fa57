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

"""mypy as a test: strict on grasp3_core, basic on grasp3_cli and grasp3_ros (mypy.ini)."""

from pathlib import Path

import pytest

mypy_api = pytest.importorskip('mypy.api')

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / 'mypy.ini'


def run_mypy(*packages: str) -> tuple[str, int]:
    """Run mypy with the repository's configuration; return (report, exit status)."""
    out, err, status = mypy_api.run(['--config-file', str(CONFIG), '--no-error-summary',
                                     '--no-pretty', *packages])
    return out + err, status


@pytest.mark.mypy
def test_mypy_strict_on_the_core(monkeypatch):
    monkeypatch.chdir(ROOT)
    report, status = run_mypy('grasp3_core')
    errors = [line for line in report.splitlines() if ': error:' in line]
    assert (status, errors) == (0, []), '\n' + report


@pytest.mark.mypy
def test_mypy_basic_on_the_cli_and_the_node(monkeypatch):
    monkeypatch.chdir(ROOT)
    report, status = run_mypy('grasp3_cli', 'grasp3_ros')
    errors = [line for line in report.splitlines() if ': error:' in line]
    assert (status, errors) == (0, []), '\n' + report


def test_the_configuration_is_strict_on_the_core_and_names_its_exceptions():
    text = CONFIG.read_text(encoding='utf-8')
    for flag in ('disallow_untyped_defs', 'disallow_any_generics', 'warn_return_any',
                 'no_implicit_reexport', 'disallow_untyped_calls'):
        assert f'{flag} = True' in text
    # every per-module exemption (there are none now) is one of these, marked as temporary
    exempt = [s for s in text.split('[mypy-') if 'ignore_errors = True' in s]
    for section in exempt:
        assert section.split(']')[0] in ('grasp3_core.three_finger.sweep',
                                         'grasp3_core.three_finger.triples',
                                         'grasp3_core.three_finger.active_set')
    assert not exempt or 'TEMPORARY' in text
