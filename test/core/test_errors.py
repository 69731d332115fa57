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
One error tree: every class of grasp3_core/errors.py is exported and documented in its place.

``from grasp3_core import X`` works for each, and docs/core.md, "The error tree", lists each
once under its parent, so that a caller who reads the page can catch what grasp3 raises.
"""

import importlib
import inspect
import pkgutil
import re

from doc_pages import ROOT, section
import grasp3_core
from grasp3_core import errors
import pytest

CLASSES = [getattr(errors, n) for n in errors.__all__]


def _parent(cls):
    return next((b for b in cls.__bases__ if issubclass(b, errors.Grasp3Error)), None)


def _documented() -> dict[str, str | None]:
    """Return each class of the page's tree and its parent there (None for the root)."""
    out: dict[str, str | None] = {}
    stack: list[str] = []
    for line in section(ROOT / 'docs' / 'core.md', 'The error tree').splitlines():
        m = re.match(r'( *)\* `(\w+)`: \S', line)
        if m is None:
            continue
        depth = len(m.group(1)) // 2
        del stack[depth:]
        assert m.group(2) not in out, f'{m.group(2)} is listed twice'
        out[m.group(2)] = stack[-1] if stack else None
        stack.append(m.group(2))
    return out


def test_errors_all_is_every_error_class_of_the_module():
    defined = {n for n, c in vars(errors).items()
               if inspect.isclass(c) and issubclass(c, errors.Grasp3Error)}
    assert defined == set(errors.__all__)


@pytest.mark.parametrize('cls', CLASSES, ids=lambda c: c.__name__)
def test_every_error_is_exported_from_grasp3_core(cls):
    assert cls.__name__ in grasp3_core.__all__
    assert getattr(grasp3_core, cls.__name__) is cls


def test_the_page_lists_every_error_under_its_parent():
    documented = _documented()
    assert set(documented) == set(errors.__all__)
    for cls in CLASSES:
        parent = _parent(cls)
        assert documented[cls.__name__] == (parent and parent.__name__), (
            f'docs/core.md lists {cls.__name__} under {documented[cls.__name__]}, '
            f'its parent is {parent and parent.__name__}')


def test_no_error_class_of_the_core_lives_outside_errors_py():
    for m in pkgutil.walk_packages(grasp3_core.__path__, 'grasp3_core.'):
        module = importlib.import_module(m.name)
        for cls in vars(module).values():
            if inspect.isclass(cls) and issubclass(cls, errors.Grasp3Error):
                assert cls.__module__ == 'grasp3_core.errors', f'{cls} is defined in {m.name}'
