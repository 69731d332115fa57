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
The worker process of :mod:`grasp3_core.runner`: runs one task at a time, sends the outcome.

A fresh interpreter (nothing of the parent's modules, threads or locks) that imports its
preload modules before it says it is ready, so that no task's deadline pays for them. It
ignores SIGINT (Ctrl-C is the parent's), dies with its parent (``PR_SET_PDEATHSIG`` on Linux,
and the end of its connection everywhere), and runs each task under the task's memory limit
(``RLIMIT_DATA``: heap and anonymous mappings, what numpy arrays take; docs/ros.md). The
command line and the wire format: :func:`main`.
"""

from __future__ import annotations

from dataclasses import dataclass
import importlib
from multiprocessing.connection import Connection
import os
import pickle
import signal
import sys
import traceback
from typing import Any, Callable
import warnings

__all__ = ['EXIT_OUT_OF_MEMORY', 'WorkerInfo', 'main', 'worker_info']

#: Exit status of a worker that could not even report that it ran out of memory.
EXIT_OUT_OF_MEMORY = 75
#: Warnings kept per task (distinct messages, first seen first).
_MAX_WARNINGS = 20
#: The modules this worker imported before it said it was ready.
_PRELOADED: tuple[str, ...] = ()

try:
    import resource
except ImportError:     # not Unix: no memory limit
    resource = None     # type: ignore[assignment]


@dataclass(frozen=True)
class WorkerInfo:
    """
    What a worker process looks like from inside (:func:`worker_info`).

    Attributes
    ----------
    pid : int
        The worker's process id.
    preloaded : tuple of str
        The modules it imported before it was ready (the runner's ``preload``).
    modules : tuple of str
        Top-level names of the imported modules, sorted.
    sigint_ignored : bool
        SIGINT's disposition is ``SIG_IGN``.
    data_limit_mb : float or None
        The soft ``RLIMIT_DATA`` [MiB]; None when unlimited or unknown.
    vm_data_mb, rss_mb : float or None
        ``VmData`` (what ``RLIMIT_DATA`` counts) and ``VmRSS`` of the process [MiB], from
        ``/proc/self/status``; None where there is no ``/proc``.

    """

    pid: int
    preloaded: tuple[str, ...]
    modules: tuple[str, ...]
    sigint_ignored: bool
    data_limit_mb: float | None
    vm_data_mb: float | None
    rss_mb: float | None


def _status_mb(field: str) -> float | None:
    try:
        with open('/proc/self/status', encoding='ascii') as f:
            for line in f:
                if line.startswith(field + ':'):
                    return int(line.split()[1]) / 1024.0     # kB
    except OSError:
        pass
    return None


def worker_info() -> WorkerInfo:
    """
    Describe the calling process; meant to be run in a worker (``runner.run(worker_info)``).

    Returns
    -------
    WorkerInfo
        Its process id, preloaded and imported modules, SIGINT disposition and memory
        limit [MiB] (None: unlimited).

    Examples
    --------
    >>> info = worker_info()
    >>> info.pid == os.getpid()
    True

    """
    limit = None
    if resource is not None:
        soft = resource.getrlimit(resource.RLIMIT_DATA)[0]
        limit = None if soft == resource.RLIM_INFINITY else soft / 2**20
    return WorkerInfo(
        pid=os.getpid(), preloaded=_PRELOADED,
        modules=tuple(sorted({name.partition('.')[0] for name in list(sys.modules)})),
        sigint_ignored=signal.getsignal(signal.SIGINT) == signal.SIG_IGN,
        data_limit_mb=limit, vm_data_mb=_status_mb('VmData'), rss_mb=_status_mb('VmRSS'))


def _set_data_limit(limit: int | None) -> None:
    """Set the soft ``RLIMIT_DATA`` (the hard limit stays, so a later task may raise it)."""
    if resource is None:
        return
    hard = resource.getrlimit(resource.RLIMIT_DATA)[1]
    soft = resource.RLIM_INFINITY if limit is None else limit
    if hard != resource.RLIM_INFINITY:
        soft = hard if soft == resource.RLIM_INFINITY else min(soft, hard)
    resource.setrlimit(resource.RLIMIT_DATA, (soft, hard))


def _die_with_parent(parent: int) -> None:
    """Have the kernel SIGKILL this process when its parent goes (Linux; a no-op elsewhere)."""
    if sys.platform.startswith('linux'):
        try:
            import ctypes
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)     # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass
    if os.getppid() != parent:      # the parent went before prctl took effect
        os._exit(0)


def _run_one(fn: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any]) -> bytes:
    """Run one task and pickle its reply (see the module docstring)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter('always')
        try:
            value = fn(*args, **kwargs)
            error = None
        except MemoryError:
            raise
        except Exception as exc:    # noqa: BLE001 -- every error is the caller's to see
            value, error = None, exc
    seen: dict[str, None] = {}
    for w in caught:
        seen.setdefault(f'{w.category.__name__}: {w.message}', None)
    notes = tuple(seen)[:_MAX_WARNINGS]
    if error is None:
        return pickle.dumps(('ok', value, notes), protocol=pickle.HIGHEST_PROTOCOL)
    text = ''.join(traceback.format_exception(error))
    error.__traceback__ = None
    try:
        sent: BaseException | None = pickle.loads(pickle.dumps(error))
    except Exception:   # noqa: BLE001 -- an exception that does not pickle: type and text
        sent = None
    return pickle.dumps(('error', sent, type(error).__name__, str(error), text, notes),
                        protocol=pickle.HIGHEST_PROTOCOL)


def _reporter(conn: Connection) -> Callable[[Any], None]:
    """Give a task's ``report(value)``: it sends ``('report', value)`` to the parent now."""
    def report(value: Any) -> None:
        conn.send_bytes(pickle.dumps(('report', value), protocol=pickle.HIGHEST_PROTOCOL))
    return report


def serve(conn: Connection) -> None:
    """Answer tasks on ``conn`` until it closes (the parent went or shut the worker down)."""
    while True:
        try:
            fn, args, kwargs, limit, keyword = pickle.loads(conn.recv_bytes())
        except (EOFError, OSError):
            return
        if keyword is not None:
            kwargs = {**kwargs, keyword: _reporter(conn)}
        try:
            _set_data_limit(limit)
            reply = _run_one(fn, args, kwargs)
        except MemoryError:
            fn = args = kwargs = None       # let the task's memory go before reporting
            _set_data_limit(None)
            mb = 'unknown' if limit is None else f'{limit / 2**20:g} MB'
            reply = pickle.dumps(('memory', f'ran out of memory (worker limit {mb})'))
        try:
            conn.send_bytes(reply)
        except MemoryError:
            os._exit(EXIT_OUT_OF_MEMORY)
        except OSError:
            return
        del reply


def main() -> None:
    """
    Run a worker process: ``sys.argv[1:]`` are the connection fd, parent pid, preload.

    The runner starts it as ``python -P -c 'from grasp3_core.runner._worker import main;
    main()' FD PARENT_PID PRELOAD`` (``PRELOAD``: comma-separated module names). Wire format,
    both ways: one pickled tuple per ``Connection.send_bytes`` message.

    - parent → worker: ``(fn, args, kwargs, data_limit_bytes or None, report keyword or
      None)``;
    - worker → parent: ``('ready',)`` once, at start (or ``('failed', message)``, and it
      exits); then per task any number of ``('report', value)`` while it runs, then one of
      ``('ok', value, warnings)``, ``('error', exception or None, type name, message,
      traceback text, warnings)`` or ``('memory', message)``.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # Warnings outside a task (unpickling, say) are dropped: the worker's stderr is the
    # node's. A task's own warnings are recorded and sent back (_run_one).
    warnings.simplefilter('ignore')
    global _PRELOADED
    fd, parent = int(sys.argv[1]), int(sys.argv[2])
    _die_with_parent(parent)
    conn = Connection(fd)
    names = tuple(n for n in (sys.argv[3] if len(sys.argv) > 3 else '').split(',') if n)
    try:
        for name in names:
            importlib.import_module(name)
        hello: tuple[str, ...] = ('ready',)
    except Exception as exc:   # noqa: BLE001 -- said to the runner, which logs it
        hello = ('failed', f'cannot import {name}: {type(exc).__name__}: {exc}')
    _PRELOADED = names
    try:
        conn.send_bytes(pickle.dumps(hello))
    except OSError:
        return
    if hello[0] == 'ready':
        serve(conn)
