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
The README's Layout lists the tree, the pages' links lead somewhere, the README stays short.

The Layout block has two columns: paths (``grasp3_core/``, an indented ``tasks/`` under its
parent) and what they hold, where each ``name.py``, ``name.md`` or ``name/`` is in the path(s)
on its line (a bare word that is a file there, a script, names it too). Every package, every
public module of the packages' top level and of grasp3_ros/tasks/, every doc page, bench
script and script must be named, and everything named must exist: a new module is one more
name on its folder's line.
"""

from __future__ import annotations

from pathlib import Path
import re

from doc_pages import blocks, name, PAGES, prose, ROOT, section

README = ROOT / 'README.md'
#: Where the description column of the Layout block starts.
COLUMN = 30
#: The most lines the README may have: a page a newcomer reads to the end (issue 23).
README_MAX_LINES = 230
#: Folders whose public modules the Layout names one by one; the modules of the other
#: packages are described in words (their pages say more).
MODULE_FOLDERS = ('grasp3_core', 'grasp3_cli', 'grasp3_ros', 'grasp3_ros/tasks')
PACKAGES = ('grasp3_core', 'grasp3_cli', 'grasp3_ros')
_NAME = re.compile(r'(?<![\w./-])([\w.-]+\.(?:py|md|sh|txt|toml|xml|yaml|rviz)|[\w-]+/)'
                   r'(?![\w/])')


def _layout() -> list[tuple[int, tuple[Path, ...], str]]:
    """Return ``(line, folders, description)`` of every line of the Layout block."""
    block = next(b for b in blocks(README) if b.line > _layout_heading_line())
    out: list[tuple[int, tuple[Path, ...], str]] = []
    top: tuple[Path, ...] = (ROOT,)
    for k, line in enumerate(block.lines):
        paths, text = line[:COLUMN], line[COLUMN:]
        if not paths.strip():                       # a continuation: the line above's folders
            out.append((block.line + 1 + k, out[-1][1], text))
            continue
        base = top[0] if paths.startswith(' ') else ROOT
        words = paths.split()
        folders = tuple(base / w for w in words if w.endswith('/'))
        files = [w for w in words if not w.endswith('/')]
        if not paths.startswith(' '):
            top = folders or (ROOT,)
        text = ' '.join(files + [text])
        out.append((block.line + 1 + k, folders or (base,), text))
    return out


def _layout_heading_line() -> int:
    lines = README.read_text(encoding='utf-8').splitlines()
    return next(k + 1 for k, line in enumerate(lines) if line == '## Layout')


def _named() -> tuple[set[Path], list[str]]:
    """Return every path the Layout names and the names that are in none of their folders."""
    named, stale = set(), []
    for line, folders, text in _layout():
        named.update(folders)
        for word in _NAME.findall(text):
            hits = [f / word for f in folders if (f / word).exists()]
            if not hits:
                stale.append(f'README.md:{line}: {word} is not in '
                             + ' or '.join(f'{name(f) if f != ROOT else "."}/' for f in folders))
            named.update(hits)
        for word in re.findall(r'[\w-]+', text):      # a bare name: a script, say
            named.update(f / word for f in folders if (f / word).is_file())
    return {Path(str(p).rstrip('/')) for p in named}, stale


def _tree() -> list[Path]:
    """Return what the Layout must name: packages, modules, pages, bench scripts, scripts."""
    out = [ROOT / d for d in ('docs', 'bench', 'scripts', 'test')]
    for package in PACKAGES:
        out.extend(p.parent for p in (ROOT / package).rglob('__init__.py'))
    for folder in MODULE_FOLDERS:
        out.extend(p for p in (ROOT / folder).glob('*.py') if not p.name.startswith('_'))
    out.extend((ROOT / 'docs').glob('*.md'))
    out.extend((ROOT / 'bench').glob('*.py'))
    out.extend(p for p in (ROOT / 'scripts').iterdir() if p.is_file())
    return sorted(set(out))


def test_the_layout_names_only_what_exists():
    _, stale = _named()
    assert not stale, 'stale names in the Layout:\n' + '\n'.join(stale)


def test_the_layout_names_every_package_module_page_and_script():
    named, _ = _named()
    missing = [name(p) for p in _tree() if p not in named]
    assert not missing, ("README.md, Layout, does not name (add each to its folder's line): "
                         + ', '.join(missing))


def test_the_layout_parser_sees_the_tree():
    """The checks above would pass on an empty block: the layout holds the whole tree."""
    named, _ = _named()
    assert ROOT / 'grasp3_ros' / 'tasks' in named and ROOT / 'grasp3_core' / 'plan.py' in named
    assert len(_tree()) > 60


def test_the_readme_is_short():
    lines = len(README.read_text(encoding='utf-8').splitlines())
    assert lines <= README_MAX_LINES, (
        f'README.md has {lines} lines: move details to docs/*.md (at most {README_MAX_LINES})')


def _slug(heading: str) -> str:
    """Return GitHub's anchor of a heading: lower case, punctuation dropped, spaces to -."""
    text = re.sub(r'[`*]', '', heading.strip().lower())
    return re.sub(r'[^\w\- ]', '', text).replace(' ', '-')


def _anchors(page: Path) -> set[str]:
    return {_slug(m.group(1)) for m in re.finditer(r'^#+ (.+)$', prose(page), re.MULTILINE)}


def test_every_link_between_pages_leads_to_a_page_and_heading():
    bad = []
    for page in PAGES:
        for target in re.findall(r'\]\(([^)\s]+)\)', prose(page)):
            if re.match(r'[a-z]+:', target):
                continue                            # a web address
            path, _, anchor = target.partition('#')
            dest = (page.parent / path).resolve() if path else page
            if not dest.exists():
                bad.append(f'{name(page)}: {target}: no such file')
            elif anchor and dest.suffix == '.md' and anchor not in _anchors(dest):
                bad.append(f'{name(page)}: {target}: no such heading')
    assert not bad, '\n'.join(bad)


def test_the_readme_layout_section_exists():
    assert 'test/test_docs.py' in section(README, 'Layout')
