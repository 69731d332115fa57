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
One slot of :class:`grasp3_core.runner.Runner`: a worker process and the thread that feeds it.

The thread starts the worker (and waits until it has imported the runner's ``preload``),
takes the next task its lanes give it, sends it, waits for the reply under the task's
deadline (in a quick slot, first the task's quick time), and answers the task from what came
back or from how the worker died. A worker that goes is reaped and replaced.
"""

from __future__ import annotations

import logging
from multiprocessing.connection import Connection
import os
import pickle
import signal
import socket
import subprocess
import threading
import time
from typing import Any, TYPE_CHECKING

from ._worker import EXIT_OUT_OF_MEMORY

if TYPE_CHECKING:
    from ._runner import Runner, Task

__all__ = ['CLOSED', 'Slot', 'WORKER_CHECK_PERIOD', 'WORKER_START_TIMEOUT']

_MAX_REPLY_BYTES = 2**30
_WORKER_ENV = {'OPENBLAS_NUM_THREADS': '1', 'OMP_NUM_THREADS': '1', 'MKL_NUM_THREADS': '1'}
_WORKER_CODE = ('import signal; signal.signal(signal.SIGINT, signal.SIG_IGN); '
                'from grasp3_core.runner._worker import main; main()')
#: Seconds an idle slot waits before it looks at its worker again: a worker killed from
#: outside while idle is reaped (no ``<defunct>`` entry) and replaced within this.
WORKER_CHECK_PERIOD = 0.5
#: Seconds a new worker may take to import its modules and say it is ready (a loaded machine
#: takes 0.3-2 s); past them it is killed and the slot tries again.
WORKER_START_TIMEOUT = 60.0
_log = logging.getLogger(__name__)

#: What :meth:`Runner._take` gives a slot whose runner shuts down.
CLOSED: Any = object()


class Slot:
    """One worker process and the thread here that feeds it (a quick slot: quick tasks only)."""

    def __init__(self, runner: Runner, index: int, *, quick: bool = False) -> None:
        self.runner = runner
        self.index = index
        self.quick = quick
        self.proc: subprocess.Popen[bytes] | None = None
        self.conn: Connection | None = None
        self.thread = threading.Thread(target=self._loop, name=f'grasp3-runner-{index}',
                                       daemon=True)
        self._retry_at = 0.0            # when an idle slot may try to start a worker again
        self._backoff = 1.0

    # -- the worker process
    def start_worker(self) -> None:
        """Start a fresh worker (the old one, if any, is killed and reaped first)."""
        self.stop_worker()
        ours, theirs = socket.socketpair()
        try:
            env = dict(os.environ)
            for key, value in _WORKER_ENV.items():
                env.setdefault(key, value)
            self.proc = subprocess.Popen(
                [self.runner.python, '-P', '-c', _WORKER_CODE, str(theirs.fileno()),
                 str(os.getpid()), ','.join(self.runner.preload)],
                pass_fds=(theirs.fileno(),), stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL, env=env, process_group=0, close_fds=True)
        except BaseException:
            ours.close()
            raise
        finally:
            theirs.close()
        self.conn = Connection(ours.detach())
        self._wait_ready()

    def _wait_ready(self) -> None:
        """Wait for the new worker's ``ready`` (its imports done); raise OSError if none."""
        assert self.conn is not None
        try:
            if not self.conn.poll(WORKER_START_TIMEOUT):
                problem = f'no word from it within {WORKER_START_TIMEOUT:g} s'
            else:
                hello = pickle.loads(self.conn.recv_bytes())
                if hello[0] == 'ready':
                    return
                problem = str(hello[1])
        except (EOFError, OSError):
            problem = 'it exited at start-up'
        self.stop_worker()
        raise OSError(f'a worker did not start: {problem}')

    def alive(self) -> bool:
        """Tell whether the worker runs (a dead one is reaped by the poll: no zombie)."""
        return self.proc is not None and self.proc.poll() is None

    def kill_worker(self) -> None:
        """SIGKILL the worker now (any thread); the slot's thread reaps it."""
        proc = self.proc
        if proc is not None and proc.poll() is None:
            try:
                proc.kill()
            except OSError:
                pass

    def stop_worker(self) -> int | None:
        """Kill and reap the worker; return its exit status (None: there was none)."""
        proc, conn = self.proc, self.conn
        self.proc = self.conn = None
        if conn is not None:
            conn.close()
        if proc is None:
            return None
        if proc.poll() is None:
            try:
                proc.kill()
            except OSError:
                pass
        return proc.wait()

    # -- the thread
    def _loop(self) -> None:
        # Blocked here, SIGINT stays blocked in the workers this thread starts (the mask is
        # inherited through exec): a Ctrl-C cannot reach a worker even while its interpreter
        # starts, before it sets SIG_IGN. The node's own SIGINT handling is unaffected (Python
        # runs signal handlers in the main thread).
        if hasattr(signal, 'pthread_sigmask'):
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        runner = self.runner
        while True:
            if (not self.alive() and not runner._closing
                    and time.monotonic() >= self._retry_at):
                self._start_idle()
            task = runner._take(self)
            if task is CLOSED:
                break
            if task is None:
                continue        # idle: look at the worker again
            try:
                self._run(task)
            except Exception as exc:   # noqa: BLE001 -- the task is answered whatever happens
                self.stop_worker()
                task._finish('crashed', message=f'internal error of the runner: {exc!r}')
        self.stop_worker()

    def _start_idle(self) -> None:
        """Start a worker before any task asks; after a failure, wait longer each time."""
        try:
            self.start_worker()
            self._backoff = 1.0
        except OSError as exc:
            if not self.runner._closing:
                _log.error('grasp3_core.runner: cannot start a worker (next try in %g s): %s',
                           self._backoff, exc)
            self._retry_at = time.monotonic() + self._backoff
            self._backoff = min(2 * self._backoff, 30.0)

    def _run(self, task: Task[Any]) -> None:
        if not self.alive():
            try:
                self.start_worker()
            except OSError as exc:
                task._finish('crashed', message=f'cannot start a worker process: {exc}')
                return
        assert self.conn is not None
        limit = None if task.memory_mb is None else int(task.memory_mb * 2**20)
        try:
            payload = pickle.dumps((task.fn, task.args, task.kwargs, limit, task.report_keyword),
                                   protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as exc:   # noqa: BLE001 -- e.g. a lambda: the caller's error
            task._finish('error', error=None, message=f'cannot send the task to a worker: {exc}')
            return
        try:
            self.conn.send_bytes(payload)
        except OSError:
            self._died(task)
            return
        del payload
        reply = self._wait_reply(task, limit)
        if reply is not None:
            self._answer(task, reply)

    def _wait_reply(self, task: Task[Any], limit: int | None) -> tuple[Any, ...] | None:
        """
        Wait for the task's reply, taking its reports; None when it ended otherwise.

        The deadline is what ``timeout`` leaves after earlier runs; in a quick slot, the
        task's ``quick`` seconds come first: past them the worker is killed and the task moves
        to the head of its kind's line in the fair lane (:meth:`Runner._move`).
        """
        assert self.conn is not None and task.started is not None
        left = None if task.timeout is None else task.timeout - task._ran
        leash = task.quick if self.quick and task.quick is not None else None
        lasts = [t for t in (left, leash) if t is not None]
        deadline = task.started + min(lasts) if lasts else None
        max_reply = _MAX_REPLY_BYTES if limit is None else max(limit, 2**26)
        while True:
            remaining = None if deadline is None else deadline - time.monotonic()
            if remaining is not None and remaining <= 0:
                self.stop_worker()
                if leash is not None and (left is None or leash < left):
                    self.runner._move(task)
                else:
                    task._finish('timeout', message=f'timed out after {task.timeout:g} s '
                                                    '(the plan was stopped)')
                return None
            if not self.conn.poll(remaining):
                continue
            try:
                reply = pickle.loads(self.conn.recv_bytes(max_reply))
            except (EOFError, ConnectionError):
                self._died(task)
                return None
            except OSError:      # longer than max_reply
                self.stop_worker()
                text = f'ran out of memory: the result is larger than {max_reply / 2**20:g} MB'
                task._finish('memory', message=text)
                return None
            if reply[0] != 'report':
                return tuple(reply)
            task._report = reply[1]

    def _answer(self, task: Task[Any], reply: tuple[Any, ...]) -> None:
        kind = reply[0]
        if kind == 'ok':
            task._finish('ok', value=reply[1], warnings=reply[2])
        elif kind == 'error':
            _, error, name, text, tb, notes = reply
            task._finish('error', error=error, message=text or name, traceback=tb,
                         warnings=notes)
        else:
            self.stop_worker()      # its heap may be fragmented near the limit: a fresh one
            task._finish('memory', message=reply[1])

    def _died(self, task: Task[Any]) -> None:
        """Answer a task whose worker went before replying: cancel, shutdown, memory, crash."""
        status = self.stop_worker()
        if task._cancel_requested:
            task._finish('cancelled', message='cancelled')
        elif self.runner._closing:
            task._finish('shutdown', message='the runner is shutting down')
        elif status == -signal.SIGKILL or status == EXIT_OUT_OF_MEMORY:
            mb = 'none' if task.memory_mb is None else f'{task.memory_mb:g} MB'
            task._finish('memory', message=f'ran out of memory: the worker was killed '
                                           f'(worker limit {mb})')
        else:
            how = (f'signal {signal.Signals(-status).name}' if status is not None and status < 0
                   else f'exit status {status}')
            task._finish('crashed', message=f'the worker process died ({how})')
