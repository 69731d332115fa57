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
The package's own source files, for the lint and copyright tests.

Lint runs on explicit paths only (never ``.venv/``, ``build/`` or an install space): one target
per top-level folder or file, so that a failure names its owner. The files come from
``git ls-files`` in a git checkout; elsewhere (a source tarball, a colcon copy) from a walk of
the tree that skips hidden, build and install folders.
"""

from __future__ import annotations

from pathlib import Path
import subprocess

REPO = Path(__file__).resolve().parents[1]

#: What the linters check, by target name: folders (their ``*.py`` files) and single files.
LINT_TARGETS: dict[str, list[str]] = {
    'grasp3_core': ['grasp3_core'],
    'grasp3_cli': ['grasp3_cli'],
    'grasp3_ros': ['grasp3_ros'],
    'test': ['test'],
    'bench': ['bench'],
    'launch': ['launch'],
    'setup.py': ['setup.py'],
    'scripts': ['scripts/grasp3', 'scripts/grasp3_node', 'scripts/grasp3_demo'],
}

#: Folders that are never the package's sources.
_NOT_SOURCES = {'build', 'install', 'log', '__pycache__'}


def tracked_files(root: Path = REPO) -> list[str]:
    """Paths (relative, POSIX) of the files of the package: git's list, else a walk."""
    try:
        out = subprocess.run(['git', 'ls-files', '-z'], cwd=root, capture_output=True,
                             check=True, timeout=60).stdout.decode()
        files = [f for f in out.split('\0') if f]
    except (OSError, subprocess.SubprocessError):
        files = []
    if files:
        return sorted(f for f in files if (root / f).is_file())
    return sorted(
        p.relative_to(root).as_posix() for p in root.rglob('*')
        if p.is_file() and not any(part.startswith('.') or part in _NOT_SOURCES
                                   for part in p.relative_to(root).parts[:-1]))


def is_python(root: Path, path: str) -> bool:
    """Whether ``path`` is Python source: a ``.py`` file or a script with a python shebang."""
    if path.endswith('.py'):
        return True
    with open(root / path, 'rb') as f:
        first = f.readline()
    return first.startswith(b'#!') and b'python' in first


def python_sources(root: Path = REPO) -> list[str]:
    """Every Python source file of the package (relative paths)."""
    return [f for f in tracked_files(root) if is_python(root, f)]


def lint_target_of(path: str) -> str | None:
    """Name the :data:`LINT_TARGETS` entry that covers ``path`` (None: no entry)."""
    for name, paths in LINT_TARGETS.items():
        for p in paths:
            if path == p or path.startswith(p + '/'):
                return name
    return None
