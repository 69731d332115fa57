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
Every source file carries the BSD-3-Clause header of LICENSE; package.xml says the same.

ament_copyright is not on PyPI, so this is the package's own check (in a ROS workspace
ament_copyright runs as well). The header is LICENSE's text as ``#`` comments, after an
optional shebang line, at the top of every Python file, script, CMakeLists.txt and CMake module;
as ``//`` comments at the top of every C++ source (src/kernels/).
"""

from pathlib import Path
import re
import xml.etree.ElementTree as ET

import pytest
from sources import REPO, tracked_files


def expected_header(license_text: str, mark: str = '#') -> list[str]:
    """Turn the lines of LICENSE into comment lines (an empty line: a bare ``#`` or ``//``)."""
    return [f'{mark} {line}'.rstrip() for line in license_text.strip('\n').splitlines()]


def has_header(path: Path, header: list[str]) -> bool:
    """Whether ``path`` opens with ``header`` (after a ``#!`` line, if any)."""
    lines = path.read_text(encoding='utf-8').splitlines()
    if lines and lines[0].startswith('#!'):
        lines = lines[1:]
    return [line.rstrip() for line in lines[:len(header)]] == header


def needs_header(path: str) -> bool:
    """Source files: Python, the scripts, CMake."""
    return (path.endswith(('.py', '.cmake', '.cpp', '.hpp')) or path.endswith('CMakeLists.txt')
            or path.startswith('scripts/'))


LICENSE = (REPO / 'LICENSE').read_text(encoding='utf-8')
HEADER = expected_header(LICENSE)
CXX_HEADER = expected_header(LICENSE, '//')
SOURCES = [f for f in tracked_files() if needs_header(f)]


def test_license_is_bsd_3_clause_and_matches_package_xml():
    assert LICENSE.startswith('Copyright ')
    assert 'Neither the name of' in LICENSE and 'Redistribution and use' in LICENSE
    licenses = [e.text for e in ET.parse(REPO / 'package.xml').getroot().iter('license')]
    assert licenses == ['BSD-3-Clause']
    assert re.search(r"license='BSD-3-Clause'", (REPO / 'setup.py').read_text())


def test_the_source_list_covers_every_kind():
    assert {'setup.py', 'CMakeLists.txt', 'scripts/test.sh', 'scripts/grasp3_node',
            'cmake/drop_missing_include_dirs.cmake', 'grasp3_core/__init__.py',
            'test/conftest.py', 'src/kernels/CMakeLists.txt', 'src/kernels/walk.cpp',
            'src/kernels/walk.hpp'} <= set(SOURCES)


@pytest.mark.linter
@pytest.mark.copyright
@pytest.mark.parametrize('path', SOURCES)
def test_source_file_has_the_license_header(path):
    header = CXX_HEADER if path.endswith(('.cpp', '.hpp')) else HEADER
    assert has_header(REPO / path, header), f'{path}: no BSD-3-Clause header (copy LICENSE)'


@pytest.mark.linter
@pytest.mark.copyright
def test_header_check_rejects_a_missing_or_altered_header(tmp_path):
    good = '#!/usr/bin/env python3\n' + '\n'.join(HEADER) + '\n\n"""A module."""\n'
    (tmp_path / 'good.py').write_text(good)
    assert has_header(tmp_path / 'good.py', HEADER)
    (tmp_path / 'none.py').write_text('"""A module without a header."""\n')
    assert not has_header(tmp_path / 'none.py', HEADER)
    (tmp_path / 'apache.py').write_text(good.replace('Redistribution', 'Licensed'))
    assert not has_header(tmp_path / 'apache.py', HEADER)
    (tmp_path / 'late.py').write_text('import os\n' + '\n'.join(HEADER) + '\n')
    assert not has_header(tmp_path / 'late.py', HEADER)
