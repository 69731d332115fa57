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
The ROS pages as the node answers them: docs/ros.md's parameters, the README's example.

Every declared parameter has a row and every row (but the QoS overrides) is declared; the type,
the default, the closed range or the choices, and "read only" are those the node declares. The
README's ``ros2 service call`` and ``ros2 action send_goal`` requests, read as those commands
read them (YAML into the message), get the answer the README shows.
"""

from __future__ import annotations

import json
import re

from doc_pages import blocks, prose, ROOT, section
from grasp3_core import ALGORITHMS, HANDS
from grasp3_core.tolerances import FIXTURE_PLATE_MAX
from grasp3_ros.params import CLOUD_HULLS, DEFAULTS, LIMITS, READ_ONLY
import pytest
from ros_support import call, HANG, plan_client, require_ros2_tools, spin_until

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
    if kind is str:
        return '' if text == "''" else text      # the empty string as YAML writes it
    return kind(text)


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


def _readme_requests() -> dict[str, dict]:
    """Return the YAML of the README's ``ros2 service call`` and ``ros2 action send_goal``."""
    import yaml
    node = section(ROOT / 'README.md', 'The node')
    lines = [b for b in blocks(ROOT / 'README.md') if '\n'.join(b.lines) in node][0].lines
    out, current = {}, None
    for line in lines:
        m = re.match(r'ros2 (service call|action send_goal) ', line)
        if m is not None:
            current = m.group(1)
            out[current] = line
        elif line.startswith('ros2 '):
            current = None
        elif current is not None:
            out[current] += ' ' + line.strip()
    return {verb: yaml.safe_load(text[text.index('"') + 1:text.rindex('"')])
            for verb, text in out.items()}


@pytest.fixture(scope='module')
def ros2_tools():
    """
    Require the ros2-tools kit (rosidl_runtime_py fills requests as ``ros2 service call`` does).

    Asked for before ``grasp3_node``: without the kit the tests skip before the node starts.
    """
    return require_ros2_tools()


def _set_fields(message, values: dict) -> None:
    """Fill ``message`` from YAML values as ``ros2 service call`` does."""
    from rosidl_runtime_py.set_message import set_message_fields
    set_message_fields(message, values)


def _readme_answer() -> tuple[bool, str]:
    m = re.search(r"answers `success=(True|False), message='([^']*)'", ' '.join(
        prose(ROOT / 'README.md').split()))
    assert m is not None, 'the README does not say what the service answers'
    return m.group(1) == 'True', m.group(2)


def test_the_readme_service_call_gets_the_answer_it_shows(ros2_tools, client_node, grasp3_node):
    from grasp3.srv import PlanGrasp
    request = PlanGrasp.Request()
    _set_fields(request, _readme_requests()['service call'])
    got = call(client_node, plan_client(client_node, grasp3_node), request, tries=3)
    assert (got.success, got.message) == _readme_answer()
    assert got.grasp.header.frame_id == request.polygon.header.frame_id == 'part'


def test_the_readme_action_goal_succeeds_with_the_same_answer(ros2_tools, client_node,
                                                              grasp3_node):
    from action_msgs.msg import GoalStatus
    from grasp3.action import PlanGrasp
    from rclpy.action import ActionClient
    goal = PlanGrasp.Goal()
    _set_fields(goal, _readme_requests()['action send_goal'])
    actions = ActionClient(client_node, PlanGrasp, grasp3_node.name('plan_grasp'))
    try:
        assert actions.wait_for_server(timeout_sec=20)
        sent = actions.send_goal_async(goal)
        assert spin_until(client_node, sent.done, timeout=HANG) and sent.result().accepted
        result = sent.result().get_result_async()
        assert spin_until(client_node, result.done, timeout=HANG)
    finally:
        actions.destroy()
    assert result.result().status == GoalStatus.STATUS_SUCCEEDED
    got = result.result().result
    assert (got.success, got.message) == _readme_answer()
