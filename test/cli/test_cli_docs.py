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
The CLI as the docs show it: every synopsis equals ``--help``, every transcript runs.

A synopsis is a line of a fenced code block starting ``grasp3 SUBCOMMAND`` with options in
brackets, and its indented continuation lines. Every option it names must exist (with the same
choices when it writes them, ``--algorithm sweep|brute|walk``); one that does not end in
``[...]`` must name every option of its subcommand (``[input options]`` stands for the
options of point, mask and drawing files). Each subcommand has a complete synopsis on its own
page and in the README. A transcript (``$ grasp3 ...`` and the lines up to the next ``$``) is
run and must print what the page shows, up to the times (numbers in JSON to the digits it
shows).
"""

from __future__ import annotations

import argparse
from decimal import Decimal
import json
import re

from doc_pages import Block, blocks, name, PAGES, prose, ROOT
from grasp3_cli.formats import add_input_arguments
from grasp3_cli.main import _build_parser, _GRIPPER_ONLY, _THREE_FINGER_ONLY
import pytest

#: The page that documents each subcommand, holding its complete synopsis (the gripper form
#: of ``grasp3 plan`` is at home in grippers.md).
HOME = {
    'plan': 'docs/core.md', 'plan --gripper': 'docs/grippers.md', 'batch': 'docs/inputs.md',
    'fingers': 'docs/fingers.md', 'fixture': 'docs/fixtures.md',
    'catalogue build': 'docs/catalogue.md', 'locate': 'docs/catalogue.md',
}
#: Options every subcommand has and no synopsis writes.
IMPLIED = {'--help'}
_FLAG = re.compile(r'(--[a-z0-9][a-z0-9-]*)(?:[ =]([a-z0-9][\w-]*(?:\|[\w-]+)+)\b)?')
_TIME = re.compile(r'\b(solved|planned|searched) in [0-9.e+-]+ m?s\b')


def _subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


def _parser_of(command: str) -> argparse.ArgumentParser:
    """Return the full parser of a subcommand (``plan``, ``catalogue build``)."""
    words = command.split()
    parser = _subparsers(_build_parser(words[0]))[words[0]]
    for word in words[1:]:
        parser = _subparsers(parser)[word]
    return parser


def _commands() -> list[str]:
    """Return every subcommand, nested ones as ``catalogue build``."""
    out = []
    for top in _subparsers(_build_parser(None)):
        nested = _subparsers(_parser_of(top))
        out.extend(f'{top} {verb}' for verb in nested) if nested else out.append(top)
    return sorted(out)


COMMANDS = _commands()


def _options(command: str) -> dict[str, argparse.Action]:
    return {flag: action for action in _parser_of(command)._actions
            for flag in action.option_strings if flag.startswith('--')}


def _input_options() -> set[str]:
    parser = argparse.ArgumentParser()
    add_input_arguments(parser)
    return {f for a in parser._actions for f in a.option_strings if f.startswith('--')} - IMPLIED


INPUT_OPTIONS = _input_options()


def _expected(command: str, entry: str) -> set[str]:
    """Return the options a complete synopsis ``entry`` of ``command`` names."""
    flags = set(_options(command)) - IMPLIED
    if command != 'plan':
        return flags
    gripper_only = {flag: hand for _, flag, hand in _GRIPPER_ONLY}
    if '--gripper' not in entry:    # three fingers: no gripper options, not anytime
        return flags - {'--gripper', '--time-limit', '--jobs'} - set(gripper_only)
    named = re.search(r'--gripper ([\w|-]+)', entry)
    hands = set(named.group(1).split('|')) if named else set()
    three_finger = {flag for _, flag, _ in _THREE_FINGER_ONLY} | {'--keep-out', '--center'}
    return flags - three_finger - {f for f, hand in gripper_only.items() if hand not in hands}


def _entries(block: Block) -> list[tuple[str, str, int]]:
    """Return ``(command, text, line)`` of every synopsis and command line in ``block``."""
    out: list[tuple[str, str, int]] = []
    for k, raw in enumerate(block.lines):
        line = raw.split(' # ')[0].rstrip()
        m = re.match(r'(?:\$ )?grasp3 (\w+)(?: (build))?\b', line)
        if m is not None:
            command = ' '.join(w for w in m.groups() if w)
            out.append((command, line, block.line + 1 + k))
        elif out and raw[:1].isspace() and line.strip().startswith(('[', '(')):
            command, text, where = out[-1]
            out[-1] = (command, f'{text} {line.strip()}', where)
        elif line.strip():
            out.append(('', '', 0))                 # output or another command: entry ends
    return [e for e in out if e[0]]


def _synopses() -> list[tuple[str, str, str]]:
    """Return ``(page:line, command, text)`` of every synopsis and command line of the docs."""
    return [(f'{name(b.page)}:{line}', command, text)
            for page in PAGES for b in blocks(page) for command, text, line in _entries(b)]


SYNOPSES = _synopses()


def _flags(text: str) -> list[tuple[str, str | None]]:
    return [(m.group(1), m.group(2)) for m in _FLAG.finditer(text)]


def test_every_subcommand_is_known_to_the_test():
    assert set(COMMANDS) == set(HOME) - {'plan --gripper'}


@pytest.mark.parametrize('where, command, text', SYNOPSES, ids=[s[0] for s in SYNOPSES])
def test_every_option_a_page_names_exists(where, command, text):
    """Every option exists, with the choices it writes; a synopsis is complete or says so."""
    assert command in COMMANDS, f'{where}: no subcommand {command!r}'
    options = _options(command)
    for flag, choices in _flags(text):
        assert flag in options, f'{where}: grasp3 {command} has no option {flag}'
        action = options[flag]
        if choices is not None and action.choices is not None:
            assert set(choices.split('|')) == {str(c) for c in action.choices}, (
                f'{where}: {flag} takes {"|".join(map(str, action.choices))}, not {choices}')
    if '[' not in text or text.startswith('$') or '[...]' in text:
        return                                      # an example command, or a partial synopsis
    named = {flag for flag, _ in _flags(text)}
    if '[input options]' in text:
        named |= INPUT_OPTIONS
    missing = sorted(_expected(command, text) - named)
    assert not missing, (f'{where}: the synopsis of grasp3 {command} lacks {", ".join(missing)}'
                         ' (or end it in [...] and give the full one on its page)')


def _complete(page: str, command: str, gripper: bool | None = None) -> bool:
    for where, c, text in SYNOPSES:
        if (where.startswith(page + ':') and c == command and '[' in text
                and not text.startswith('$') and '[...]' not in text
                and (gripper is None or ('--gripper' in text) == gripper)):
            return True
    return False


@pytest.mark.parametrize('key', sorted(HOME))
def test_every_subcommand_has_a_complete_synopsis_on_its_page_and_in_the_readme(key):
    command, gripper = (key, None)
    if key.startswith('plan'):
        command, gripper = 'plan', key == 'plan --gripper'
    for page in (HOME[key], 'README.md'):
        if page == 'README.md' and gripper is None:
            assert any(w.startswith('README.md:') and c == command for w, c, _ in SYNOPSES), (
                f'README.md has no synopsis of grasp3 {command}')
            continue
        assert _complete(page, command, gripper), (
            f'{page} has no complete synopsis of grasp3 {key}')


def test_synopses_are_in_fenced_blocks():
    """A synopsis outside a fenced block (inline or indented) would escape these checks."""
    loose = re.compile(r'^(?: {4,}|.*`)grasp3 (?:plan|batch|fingers|fixture|catalogue|locate)'
                       r'\b[^`\n]*\[--', re.MULTILINE)
    for page in PAGES:
        hits = loose.findall(prose(page))
        assert not hits, f'{name(page)}: synopsis outside a fenced block: {hits[0].strip()}'


def _transcripts() -> list[tuple[str, str, list[str]]]:
    """Return ``(page:line, command, output lines)`` of every ``$ grasp3`` transcript."""
    out = []
    for page in PAGES:
        for b in blocks(page):
            for k, line in enumerate(b.lines):
                if not line.startswith('$ grasp3 '):
                    continue
                shown = []
                for later in b.lines[k + 1:]:
                    if later.startswith('$ '):
                        break
                    shown.append(later)
                while shown and not shown[-1].strip():
                    shown.pop()
                out.append((f'{name(page)}:{b.line + 1 + k}', line[len('$ grasp3 '):], shown))
    return out


TRANSCRIPTS = _transcripts()


def _shown(got, want) -> bool:
    """Tell whether ``got`` is ``want`` to the digits the page shows (numbers as strings)."""
    if isinstance(want, dict):
        return isinstance(got, dict) and got.keys() == want.keys() and all(
            _shown(got[k], want[k]) for k in want)
    if isinstance(want, list):
        return isinstance(got, list) and len(got) == len(want) and all(
            _shown(x, y) for x, y in zip(got, want))
    if isinstance(want, str) and isinstance(got, (int, float)) and not isinstance(got, bool):
        last = 10.0 ** Decimal(want).as_tuple().exponent    # the last digit shown
        return abs(got - float(want)) <= 0.5 * last + 1e-12 * abs(got)
    return got == want


def test_the_docs_have_transcripts():
    assert len(TRANSCRIPTS) >= 4


@pytest.mark.parametrize('where, args, shown', TRANSCRIPTS, ids=[t[0] for t in TRANSCRIPTS])
def test_every_transcript_prints_what_the_page_shows(where, args, shown, cli_in):
    status, out, err = cli_in(args.split())
    assert status == 0, f'{where}: grasp3 {args} failed: {err}'
    if shown and shown[0].startswith('{'):        # JSON, maybe wrapped on the page
        got = json.loads(out)
        want = json.loads(' '.join(shown), parse_float=str, parse_int=str)
        for d in (got, want):
            d.pop('time_s', None)
        assert _shown(got, want), f'{where}: grasp3 {args} prints\n{json.dumps(got)}'
        return
    got_lines = [_TIME.sub(r'\1 in TIME', line).rstrip() for line in out.splitlines()]
    want_lines = [_TIME.sub(r'\1 in TIME', line).rstrip() for line in shown]
    assert got_lines == want_lines, f'{where}: grasp3 {args} prints\n{out}'


def test_the_root_is_the_repository():
    assert (ROOT / 'package.xml').is_file()
