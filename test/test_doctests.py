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
The examples of the docstrings (STYLE.md) and of the pages (README.md, docs/*.md) are tests.

A page's ```` ```python ```` blocks are doctests (``>>>``), run in order in one namespace per
page, in an empty folder; a block that is a sketch, not a program (a client's wait loop), says
so on its first line, ``# sketch: ...``.
"""

import doctest
import importlib
import pkgutil

from doc_pages import blocks, name, PAGES
import grasp3_cli
import grasp3_core
import pytest

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _modules(package) -> list[str]:
    names = [package.__name__]
    for m in pkgutil.walk_packages(package.__path__, package.__name__ + '.'):
        if not m.name.endswith('__main__'):
            names.append(m.name)
    return sorted(names)


MODULES = _modules(grasp3_core) + _modules(grasp3_cli)


def test_every_subpackage_is_collected():
    assert {'grasp3_core.three_finger.sweep', 'grasp3_core.polygon.plane',
            'grasp3_core.geometry.slabs', 'grasp3_cli.main'} <= set(MODULES)


@pytest.mark.parametrize('name', MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=FLAGS)
    assert result.failed == 0, f'{result.failed} of {result.attempted} examples failed in {name}'


def _python_blocks(page):
    return [b for b in blocks(page) if b.info in ('python', 'pycon')]


def _is_sketch(b) -> bool:
    return bool(b.lines) and b.lines[0].startswith('# sketch:')


def test_every_sketch_is_python():
    """A sketch does not run (it needs a node, a client), but it must at least compile."""
    sketches = [b for p in PAGES for b in _python_blocks(p) if _is_sketch(b)]
    for b in sketches:
        compile('\n'.join(b.lines) + '\n', b.where, 'exec')


@pytest.mark.parametrize('page', [p for p in PAGES
                                  if any(not _is_sketch(b) for b in _python_blocks(p))],
                         ids=name)
def test_the_python_examples_of_a_page_run_and_print_what_it_shows(page, tmp_path,
                                                                   monkeypatch):
    monkeypatch.chdir(tmp_path)
    parser, runner = doctest.DocTestParser(), doctest.DocTestRunner(optionflags=FLAGS)
    namespace: dict = {'__name__': name(page)}
    attempted = 0
    for b in _python_blocks(page):
        text = '\n'.join(b.lines) + '\n'
        if _is_sketch(b):
            continue
        assert '>>> ' in text, f'{b.where}: a Python example is a doctest (>>>) or a # sketch:'
        test = parser.get_doctest(text, namespace, b.where, str(page), b.line)
        result = runner.run(test, clear_globs=False)
        assert result.failed == 0, f'{b.where}: {result.failed} of {result.attempted} failed'
        attempted += result.attempted
    assert attempted > 0
