"""The docstring examples of grasp3_core are tests too (STYLE.md: a doctest Example)."""

import doctest
import importlib
import pkgutil

import pytest

import grasp3_core

MODULES = sorted(m.name for m in pkgutil.iter_modules(grasp3_core.__path__, 'grasp3_core.')
                 if m.name != 'grasp3_core.__main__')


@pytest.mark.parametrize('name', ['grasp3_core'] + MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, f'{result.failed} of {result.attempted} examples failed in {name}'
