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
docs/ros.md's parameter table equals grasp3_ros/params.py: names, types, defaults, ranges.

Every declared parameter has a row and every row (but the QoS overrides) is declared; the type,
the default, the closed range or the choices, and "read only" are those the node declares.
"""

from __future__ import annotations

import json
import re

from doc_pages import ROOT, section
from grasp3_core import ALGORITHMS, HANDS
from grasp3_core.tolerances import FIXTURE_PLATE_MAX
from grasp3_ros.params import CLOUD_HULLS, DEFAULTS, LIMITS, READ_ONLY
import pytest

_TYPES = {'string': str, 'int': int, 'double': float, 'bool': bool,
          'double array': float, 'int array': int}
_CHOICES = {'algorithm': ALGORITHMS, 'cloud_hull': CLOUD_HULLS, 'gripper_hand': HANDS}
_RANGE = re.compile(r'(-?[0-9.]+(?:e-?[0-9]+)?) – (-?[0-9.]+(?:e-?[0-9]+)?)')


def _rows() -> dict[str, list[str]]:
    rows = {}
    for line in section(ROOT / 'docs' / 'ros.md', 'Parameters').splitlines():
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if line.startswith('| `') and not cells[0].startswith('`qos_overrides'):
            rows[cells[0].strip('`')] = cells[1:]
    return rows


ROWS = _rows()


def _value(text: str, kind: type):
    """Read a default as the table writes it: ``0.001 m``, ``true``, ```[20, 20]```."""
    text = re.sub(r' (m|s|MiB)$', '', text.strip()).strip('`')
    if kind is bool:
        return {'true': True, 'false': False}[text]
    if text.startswith('['):
        return [kind(v) for v in json.loads(text)]
    return kind(text) if kind is not str else text


def _number(text: str, like):
    return type(like)(float(text)) if isinstance(like, int) else float(text)


def test_every_parameter_has_a_row_and_every_row_is_a_parameter():
    assert sorted(ROWS) == sorted(DEFAULTS)


@pytest.mark.parametrize('parameter', sorted(DEFAULTS))
def test_the_row_says_the_type_default_range_and_read_only(parameter):
    type_default, limits, meaning = ROWS[parameter][:3]
    kind_name, default = type_default.split(', ', 1) if ', ' in type_default else (
        type_default, '')
    kind = _TYPES[kind_name]
    want = DEFAULTS[parameter]
    assert isinstance(want, list) == kind_name.endswith('array'), parameter
    assert isinstance(want if not isinstance(want, list) else want[0], kind), (
        f'{parameter} is declared {type(want).__name__}, documented {kind_name}')
    assert _value(default, kind) == want, f'{parameter}: default {default} is not {want!r}'
    if parameter in LIMITS:
        lo, hi = LIMITS[parameter]
        found = _RANGE.search(limits)
        assert found is not None, f'{parameter}: no range in {limits!r}'
        assert (_number(found.group(1), lo), _number(found.group(2), hi)) == (lo, hi), (
            f'{parameter}: documented {found.group(0)}, declared [{lo}, {hi}]')
    elif parameter == 'fixture_plate':
        found = _RANGE.search(limits)
        assert found is not None and (int(found.group(1)), int(found.group(2))) == (
            2, FIXTURE_PLATE_MAX)
    if parameter in _CHOICES:
        assert re.findall(r'`([\w-]+)`', limits) == list(_CHOICES[parameter])
    assert ('read only' in meaning) == (parameter in READ_ONLY), (
        f'{parameter}: "read only" documented {"read only" in meaning}, declared '
        f'{parameter in READ_ONLY}')
