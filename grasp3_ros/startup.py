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
The node's start-up, one line per problem: its arguments, parameters files, unknown parameters.

:func:`init` checks every ``--params-file`` (readable, YAML, a ``ros__parameters`` mapping)
before rclpy does, so that a bad one is one line and exit status 2, not rcl's traceback;
:func:`unknown_parameters` names the parameters given that the node does not know, each with
the nearest name it does.
"""

from __future__ import annotations

import contextlib
import difflib
import os
import tempfile
from typing import Any, Iterator

import rclpy
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.signals import SignalHandlerOptions
from rclpy.utilities import remove_ros_args
import yaml

__all__ = ['StartupError', 'init', 'node_options', 'params_file_problem', 'params_files',
           'unknown_parameters']

#: The node's own command-line options (beside ``--ros-args ...``).
OPTIONS = ('--lifecycle',)


class StartupError(Exception):
    """A start-up problem: the message is the one line the node prints before it exits 2."""


def params_files(args: list[str]) -> list[str]:
    """Give the ``--params-file`` values of the ``--ros-args`` sections of ``args``."""
    files, ros = [], False
    for i, arg in enumerate(args):
        if arg == '--ros-args':
            ros = True
        elif arg == '--':
            ros = False
        elif ros and arg == '--params-file' and i + 1 < len(args):
            files.append(args[i + 1])
    return files


def params_file_problem(path: str) -> str | None:
    """Say what is wrong with a parameters file, or None (rcl may still find more)."""
    try:
        with open(path, encoding='utf-8') as f:
            data = yaml.safe_load(f)
    except OSError as exc:
        return f'cannot read the parameters file {path}: {exc.strerror or exc}'
    except UnicodeDecodeError as exc:
        return f'the parameters file {path} is not UTF-8 text ({exc.reason})'
    except yaml.YAMLError as exc:
        mark = getattr(exc, 'problem_mark', None)
        where = f' (line {mark.line + 1}, column {mark.column + 1})' if mark else ''
        what = getattr(exc, 'problem', None) or str(exc).splitlines()[0]
        return f'the parameters file {path} is not valid YAML: {what}{where}'
    if data is None:
        return None
    if not isinstance(data, dict) or not _has_parameters(data):
        return (f'the parameters file {path} has no "<node>: ros__parameters:" mapping '
                '(see config/grasp3.yaml)')
    mixed = _mixed_list(data)
    if mixed is not None:
        return (f'the parameters file {path}: {mixed} mixes types in one list (a parameter '
                'array holds one type: write 1.0 for a double)')
    return None


def _has_parameters(data: dict) -> bool:
    """Tell whether every branch of node names ends in a ``ros__parameters`` mapping."""
    for key, value in data.items():
        if key == 'ros__parameters':
            if not isinstance(value, dict):
                return False
        elif not isinstance(value, dict) or not _has_parameters(value):
            return False
    return True


def _mixed_list(data: dict, name: str | None = None) -> str | None:
    """Name the first parameter whose list mixes types (rcl refuses it), or None."""
    for key, value in data.items():
        if name is None:            # node names, above ros__parameters
            below = '' if key == 'ros__parameters' else None
        else:
            below = f'{name}.{key}' if name else str(key)
        if isinstance(value, dict):
            found = _mixed_list(value, below)
            if found is not None:
                return found
        elif below is not None and isinstance(value, list) and len({type(v) for v in value}) > 1:
            return below
    return None


@contextlib.contextmanager
def _stderr_held() -> Iterator[None]:
    """Hold what is written to fd 2 meanwhile; write it out unless the block raised."""
    with tempfile.TemporaryFile() as held:
        saved = os.dup(2)
        os.dup2(held.fileno(), 2)
        failed = False
        try:
            yield
        except BaseException:
            failed = True
            raise
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            if not failed:
                held.seek(0)
                os.write(2, held.read())


def init(args: list[str]) -> None:
    """
    Check the arguments and parameters files, then ``rclpy.init`` (signals left to us).

    Raises
    ------
    StartupError
        An unknown option, a parameters file that is missing or not YAML, or what rcl
        refuses (its own error line, the ``at parse.c`` parts cut, is held back).

    """
    for path in params_files(args):
        problem = params_file_problem(path)
        if problem is not None:
            raise StartupError(problem)
    try:
        with _stderr_held():
            own = remove_ros_args(args)[1:]
            unknown = [arg for arg in own if arg not in OPTIONS]
            if not unknown:
                rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except (_rclpy.RCLError, _rclpy.RCLInvalidROSArgsError) as exc:
        text = str(exc).split(', at /')[0]
        for prefix in ('failed to initialize rcl: ', 'Failed to parse ROS arguments: '):
            text = text.replace(prefix, '')
        raise StartupError(text.strip()) from None
    if unknown:
        raise StartupError(f'unknown argument {unknown[0]!r} (usage: grasp3_node [--lifecycle] '
                           '[--ros-args ...])')


def node_options(args: list[str]) -> dict[str, bool]:
    """Give the node's own options: ``{'lifecycle': bool}``."""
    return {'lifecycle': '--lifecycle' in remove_ros_args(args)[1:]}


def unknown_parameters(node: Any) -> str | None:
    """
    Say which parameters given to ``node`` it never declared, each with the nearest known name.

    Call it once everything is declared (the ``qos_overrides.*`` of the topics included).
    """
    overrides = getattr(node, '_parameter_overrides', {})
    unknown = sorted(name for name in overrides if not node.has_parameter(name))
    if not unknown:
        return None
    known = list(node._parameters)
    parts = []
    for name in unknown:
        near = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
        parts.append(f'{name} (did you mean {near[0]}?)' if near else name)
    return 'unknown parameters, ignored: ' + ', '.join(parts)
