"""The docstring examples of grasp3_core and grasp3_cli are tests too (STYLE.md)."""

import doctest
import importlib
import pkgutil

import pytest

import grasp3_cli
import grasp3_core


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
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0, f'{result.failed} of {result.attempted} examples failed in {name}'
