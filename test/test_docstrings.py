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
Docstrings say what, docs say why: short module docstrings, numpydoc on the public API.

Every module of the three packages has a docstring of at most :data:`MODULE_LINES` lines
(derivations, proofs and measurements belong in docs/). Every public function of grasp3_core
(in ``grasp3_core.__all__`` or a subpackage's) has numpydoc Parameters, naming each argument,
and Returns (or Yields) sections. grasp3_core's grippers/, fingers/ and fixtures/ are being
rewritten (issue 21) and are checked once that lands.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import re

from doc_pages import ROOT
import pytest

#: The most lines of a module docstring (STYLE.md).
MODULE_LINES = 10
#: Paths left out of the checks (none: every package is held to them).
NOT_YET: tuple[str, ...] = ()
SUBPACKAGES = ('catalogue', 'fingers', 'fixtures', 'geometry', 'grippers', 'outline', 'polygon',
               'runner', 'three_finger')


def _modules() -> list[str]:
    paths = (str(p.relative_to(ROOT)) for package in ('grasp3_core', 'grasp3_cli', 'grasp3_ros')
             for p in (ROOT / package).rglob('*.py'))
    return sorted(p for p in paths if not p.startswith(NOT_YET))


MODULES = _modules()


@pytest.mark.parametrize('path', MODULES)
def test_module_docstrings_are_short(path):
    doc = ast.get_docstring(ast.parse((ROOT / path).read_text(encoding='utf-8')))
    assert doc, f'{path} has no module docstring'
    lines = len(doc.splitlines())
    assert lines <= MODULE_LINES, (
        f'{path}: module docstring of {lines} lines (at most {MODULE_LINES}; move the why '
        'to docs/)')


def _public_functions() -> list[tuple[str, object]]:
    out = {}
    for module in ['grasp3_core', *(f'grasp3_core.{s}' for s in SUBPACKAGES)]:
        m = importlib.import_module(module)
        for n in m.__all__:
            f = getattr(m, n)
            where = inspect.getsourcefile(f) if inspect.isfunction(f) else None
            if where and not str(f'{f.__module__.replace(".", "/")}/').startswith(NOT_YET):
                out[f'{f.__module__}.{f.__name__}'] = f
    return sorted(out.items())


FUNCTIONS = _public_functions()


def _section(doc: str, title: str) -> str | None:
    m = re.search(rf'^{title}\n-{{{len(title)}}}\n(.*?)(?=^\w[\w ]*\n-+\n|\Z)', doc,
                  re.MULTILINE | re.DOTALL)
    return None if m is None else m.group(1)


def test_the_public_api_is_collected():
    names = {n for n, _ in FUNCTIONS}
    assert {'grasp3_core.solve.solve', 'grasp3_core.plan.plan',
            'grasp3_core.outline.extract.extract_outline'} <= names
    assert len(FUNCTIONS) > 30


@pytest.mark.parametrize('qualname, function', FUNCTIONS, ids=[n for n, _ in FUNCTIONS])
def test_public_functions_have_numpydoc_parameters_and_returns(qualname, function):
    doc = inspect.getdoc(function) or ''
    arguments = [p for p in inspect.signature(function).parameters.values()
                 if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    if arguments:
        params = _section(doc, 'Parameters')
        assert params is not None, f'{qualname}: no Parameters section'
        documented = {n.strip().lstrip('*') for line in params.splitlines()
                      if re.match(r'\w', line) and ' : ' in line
                      for n in line.split(' : ')[0].split(',')}
        missing = [p.name for p in arguments if p.name not in documented]
        assert not missing, f'{qualname}: Parameters lacks {", ".join(missing)}'
    assert _section(doc, 'Returns') is not None or _section(doc, 'Yields') is not None, (
        f'{qualname}: no Returns section')
