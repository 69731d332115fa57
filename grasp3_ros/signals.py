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
Why the node handles SIGINT and SIGTERM itself, and how it dies with its parent.

rclpy 7.1.6's own handlers now and then missed a signal and left the executor waiting
forever; :class:`StopSignals` only notes a signal and wakes the main thread at once
(``signal.set_wakeup_fd``), which then answers everything in flight and stops
(:mod:`grasp3_ros.spin`). :func:`die_with_parent` has the kernel send SIGTERM when the parent
(``ros2 launch``, ``ros2 run``) dies: ``ros2 launch`` itself leaves its nodes running when it
gets SIGTERM. docs/ros.md, "Shutdown".
"""

from __future__ import annotations

import os
import select
import signal
import sys
from typing import Any

__all__ = ['PR_SET_PDEATHSIG', 'StopSignals', 'die_with_parent']

#: prctl(2)'s option: the signal the kernel sends this process when its parent thread exits.
PR_SET_PDEATHSIG = 1


class StopSignals:
    """
    SIGINT and SIGTERM noted, not raised, and a wake-up for the thread that waits on them.

    A context manager: the handlers and the wake-up fd are installed on entry, restored on
    exit. :attr:`received` lists the signals seen; :meth:`wait` returns when one came.
    """

    def __init__(self) -> None:
        self.received: list[int] = []     # a handler only appends: no lock to deadlock on
        self._read = self._write = -1
        self._previous: dict[int, Any] = {}
        self._previous_fd = -1

    def __enter__(self) -> StopSignals:
        self._read, self._write = os.pipe()
        for fd in (self._read, self._write):
            os.set_blocking(fd, False)
        self._previous_fd = signal.set_wakeup_fd(self._write, warn_on_full_buffer=False)
        for sig in (signal.SIGINT, signal.SIGTERM):
            self._previous[sig] = signal.signal(sig, self._note)
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        signal.set_wakeup_fd(self._previous_fd)
        os.close(self._read)
        os.close(self._write)

    def _note(self, signum: int, frame: Any) -> None:
        self.received.append(signum)

    def wait(self, timeout: float) -> bool:
        """Wait at most ``timeout`` s for a signal (its byte on the pipe wakes this at once)."""
        if not self.received:
            select.select([self._read], [], [], timeout)
            try:
                os.read(self._read, 64)
            except BlockingIOError:
                pass
        return bool(self.received)


def die_with_parent(sig: int = signal.SIGTERM) -> None:
    """
    Have the kernel send ``sig`` to this process when its parent goes (Linux; else nothing).

    The parent is the thread that started this process: ``ros2 launch`` and ``ros2 run``
    start nodes from their main thread. The parent pid is read first: when it changed once
    the request is in place, the parent went in between, and ``sig`` is sent now.
    """
    if not sys.platform.startswith('linux'):
        return
    parent = os.getppid()
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, int(sig), 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:
        os.kill(os.getpid(), sig)
