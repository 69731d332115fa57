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
The documentation as the tests read it: pages, sections, fenced code blocks, commands.

The docs tests (test_docs.py, cli/test_cli_docs.py, ros/test_ros_docs.py) check what the
pages say against the code, so that a page cannot drift from what grasp3 does.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
import re

ROOT = Path(__file__).resolve().parents[1]

#: Every page of documentation: the README, the changelog and docs/*.md.
PAGES = sorted([ROOT / 'README.md', ROOT / 'CHANGELOG.md', *(ROOT / 'docs').glob('*.md')])

_FENCE = re.compile(r'^(\s*)(```+|~~~+)\s*([\w+-]*)')


@dataclass(frozen=True)
class Block:
    """A fenced code block: its page, the line of its opening fence (1-based), info, lines."""

    page: Path
    line: int
    info: str
    lines: tuple[str, ...]

    @property
    def where(self) -> str:
        """``page:line`` of the opening fence, for messages."""
        return f'{self.page.relative_to(ROOT)}:{self.line}'


def name(page: Path) -> str:
    """Return a page's path from the repository root (``docs/ros.md``)."""
    return str(page.relative_to(ROOT))


def blocks(page: Path) -> list[Block]:
    """Return the fenced code blocks of ``page``, in order."""
    out: list[Block] = []
    lines = page.read_text(encoding='utf-8').splitlines()
    k = 0
    while k < len(lines):
        m = _FENCE.match(lines[k])
        if m is None:
            k += 1
            continue
        indent, fence, info = m.groups()
        body = []
        j = k + 1
        while j < len(lines) and not lines[j].strip().startswith(fence):
            body.append(lines[j][len(indent):] if lines[j].startswith(indent) else lines[j])
            j += 1
        out.append(Block(page, k + 1, info, tuple(body)))
        k = j + 1
    return out


def prose(page: Path) -> str:
    """Return ``page`` without its fenced code blocks."""
    text, inside = [], None
    for line in page.read_text(encoding='utf-8').splitlines():
        m = _FENCE.match(line)
        if m is not None and (inside is None or line.strip().startswith(inside)):
            inside = m.group(2) if inside is None else None
            continue
        if inside is None:
            text.append(line)
    return '\n'.join(text)


def section(page: Path, heading: str) -> str:
    """Return the text under the heading ``heading`` of ``page``, down to the next heading."""
    text = page.read_text(encoding='utf-8')
    m = re.search(rf'^(#+) {re.escape(heading)}\s*$', text, re.MULTILINE)
    assert m is not None, f'{name(page)} has no heading {heading!r}'
    level = len(m.group(1))
    rest = text[m.end():]
    end = re.search(rf'^#{{1,{level}}} ', rest, re.MULTILINE)
    return rest if end is None else rest[:end.start()]
