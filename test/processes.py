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


"""Processes and waits in tests: whether a process is gone, waiting on conditions (no sleeps)."""

import os
import sys
import time

#: Ceiling for waits that must not hang (never a performance claim): every test's.
HANG = 60.0


#: Runs the Python script or module after it (``-m name``) with SIGINT as a terminal gives it to
#: a foreground program: the default handler, unblocked. A child inherits an ignored or
#: blocked SIGINT from its parent, and a test process may have one (something in a pytest
#: worker left SIGINT ignored: seen twice, each time failing every test that stops a child
#: with SIGINT); Python keeps an inherited SIG_IGN, so such a child never sees the signal.
_INTERACTIVE = (
    'import runpy, signal, sys; '
    'signal.signal(signal.SIGINT, signal.default_int_handler); '
    'signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT}); '
    'module = sys.argv[1] == "-m"; del sys.argv[0]; '
    'sys.argv = sys.argv[1:] if module else sys.argv; '
    'runpy.run_module(sys.argv[0], run_name="__main__", alter_sys=True) if module '
    'else runpy.run_path(sys.argv[0], run_name="__main__")')


def interactive(*argv: str) -> list[str]:
    """Give the command that runs ``argv`` (a script path, or ``-m module``) as a user would."""
    return [sys.executable, '-c', _INTERACTIVE, *argv]


def gone(pid: int) -> bool:
    """Tell whether process ``pid`` no longer exists."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


def wait_gone(pid: int, timeout: float = HANG) -> bool:
    """Wait until process ``pid`` is gone; False if it still runs after ``timeout`` seconds."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if gone(pid):
            return True
        time.sleep(0.02)
    return False


def state(pid: int) -> str:
    """Give the state letter of process ``pid`` (``Z``: a zombie), or ``gone``."""
    try:
        with open(f'/proc/{pid}/stat') as f:
            return f.read().rsplit(')', 1)[1].split()[0]
    except OSError:
        return 'gone'


def catches(pid: int, sig: int) -> bool:
    """Tell whether process ``pid`` has a handler for signal ``sig`` (``SigCgt`` in /proc)."""
    try:
        with open(f'/proc/{pid}/status') as f:
            for line in f:
                if line.startswith('SigCgt:'):
                    return bool(int(line.split()[1], 16) >> (sig - 1) & 1)
    except OSError:
        pass
    return False


def wait_for(predicate, timeout: float = HANG, interval: float = 0.02):
    """
    Poll ``predicate()`` until it is true or ``timeout`` seconds pass; return its last value.

    The condition-based wait of the tests (no fixed sleeps): it returns as soon as the
    condition holds, and ``timeout`` only bounds a hang.
    """
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value or time.monotonic() > deadline:
            return value
        time.sleep(interval)


def children(pid: int) -> list[int]:
    """Give the pids of the children of process ``pid``, started by any of its threads."""
    try:
        tasks = os.listdir(f'/proc/{pid}/task')
    except OSError:
        return []
    found = []
    for task in tasks:
        try:
            with open(f'/proc/{pid}/task/{task}/children') as f:
                found += [int(p) for p in f.read().split()]
        except OSError:
            continue
    return found
