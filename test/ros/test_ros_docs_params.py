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

"""docs/ros.md's parameter table is the node's: every parameter, its type and its default."""

import ast
import re

from grasp3_ros.params import DEFAULTS
from ros_support import REPO

#: The type column's words for a default's Python type.
TYPES = {bool: 'bool', int: 'int', float: 'double', str: 'string'}


def documented() -> dict[str, tuple[str, str]]:
    """Read the table of docs/ros.md, "Parameters": name -> (type, default) as written."""
    text = (REPO / 'docs' / 'ros.md').read_text()
    section = text.split('\n## Parameters\n', 1)[1].split('\n## ', 1)[0]
    rows = {}
    for line in section.splitlines():
        m = re.match(r'\| `([a-z_]+)` \| ([a-z ]+), (.+?) \|', line)
        if m:
            rows[m.group(1)] = (m.group(2), m.group(3))
    return rows


def type_name(value) -> str:
    if isinstance(value, list):
        return TYPES[type(value[0])] + ' array'
    return TYPES[type(value)]


def parsed(written: str):
    """Read a written default: `x` quoted, units after a number dropped."""
    if written.startswith('`'):
        inner = written.strip('`')
        return ast.literal_eval(inner) if inner[0] in "['" else inner
    word = written.split()[0]
    return {'true': True, 'false': False}.get(word) if word in ('true', 'false') else (
        ast.literal_eval(word))


def test_the_documented_parameters_are_the_nodes():
    rows = documented()
    assert sorted(rows) == sorted(DEFAULTS)
    for name, (kind, written) in rows.items():
        assert kind == type_name(DEFAULTS[name]), name
        assert parsed(written) == DEFAULTS[name], name
