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

"""Fixtures of the CLI tests: the ``grasp3`` command run as a process or through ``main``."""

import io
import sys

from cli_support import run_subprocess
from grasp3_cli.main import main
import pytest


def _runner(kind, capsys, monkeypatch, tmp_path):
    if kind == 'subprocess':
        return lambda args, stdin=None: run_subprocess(args, stdin, cwd=tmp_path)

    def run(args, stdin=None):
        capsys.readouterr()
        monkeypatch.setattr(sys, 'stdin', io.StringIO(stdin or ''))
        status = main(list(args))
        out, err = capsys.readouterr()
        return status, out, err
    monkeypatch.chdir(tmp_path)
    return run


@pytest.fixture(params=['subprocess', 'in-process'])
def cli(request, capsys, monkeypatch, tmp_path):
    """
    Run the CLI both ways: as a process and through ``main``.

    ``cli(args, stdin=None)`` returns ``(status, out, err)``.
    """
    return _runner(request.param, capsys, monkeypatch, tmp_path)


@pytest.fixture
def cli_in(capsys, monkeypatch, tmp_path):
    """Run the CLI through ``main(argv)`` only (fast: for the long error matrices)."""
    return _runner('in-process', capsys, monkeypatch, tmp_path)
