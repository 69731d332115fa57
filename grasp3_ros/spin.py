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
Spinning the node until a stop signal, then stopping it with every answer out, at once.

The executor spins in a thread of its own; the main thread waits for a signal
(:class:`grasp3_ros.signals.StopSignals`), answers everything in flight (``node shutting
down``), kills the workers, waits until the answers are out (:func:`drain`), and ends the
spinner's wait with a guard condition. Measurements: docs/ros.md, "Shutdown".
"""

from __future__ import annotations

import threading
import time
import traceback
from typing import Any

from grasp3_ros.serving import MAX_HELD
from grasp3_ros.signals import StopSignals
import rclpy
from rclpy.executors import MultiThreadedExecutor

__all__ = ['EXECUTOR_THREADS', 'SHUTDOWN_GRACE', 'SHUTDOWN_QUIET', 'SPARE_THREADS', 'drain',
           'spin_until_stopped']

#: Executor threads beside the ones requests and goals hold: parameter and lifecycle
#: services, goal and cancel callbacks, the topics, diagnostics, ``busy`` answers.
SPARE_THREADS = 8
#: Threads of the node's executor (made as needed, up to this).
EXECUTOR_THREADS = MAX_HELD + SPARE_THREADS
#: Seconds the node waits at most, after SIGINT/SIGTERM, for its answers to go out.
SHUTDOWN_GRACE = 0.6
#: Seconds with nothing in flight after which the answers are out: a request still in DDS's
#: queue when the last one ended is taken by the executor well within it (docs/ros.md).
SHUTDOWN_QUIET = 0.05


def spin_until_stopped(node: Any, signals: StopSignals) -> None:
    """Spin ``node`` until a signal (or rclpy's shutdown); then stop it and drain."""
    executor = MultiThreadedExecutor(num_threads=EXECUTOR_THREADS)
    executor.add_node(node)
    spinning = threading.Event()
    spinning.set()
    # Triggered, it is work for the executor: the spinner's wait ends at once.
    wake = node.create_guard_condition(lambda: None)
    spinner = threading.Thread(target=_spin, args=(executor, spinning), daemon=True)
    spinner.start()
    try:
        while not signals.wait(0.2) and rclpy.ok() and not getattr(node, 'finished', False):
            pass
        node.stop_planning()
        drain(node)
    finally:
        spinning.clear()
        wake.trigger()
        spinner.join(0.5)
        _shutdown_executor(executor)


def drain(node: Any, grace: float = SHUTDOWN_GRACE, quiet: float = SHUTDOWN_QUIET) -> bool:
    """
    Wait until nothing was in flight for ``quiet`` seconds, at most ``grace``; say whether.

    In flight: a request or goal being answered, or a service response not yet sent
    (``node.busy()``); a request still waiting in DDS's queue when the last one ends is taken
    by the executor within ``quiet`` and answered at once.
    """
    end = time.monotonic() + grace
    idle_since: float | None = None
    while True:
        now = time.monotonic()
        if node.busy():
            idle_since = None
        elif idle_since is None:
            idle_since = now
        elif now - idle_since >= quiet:
            return True
        if now >= end:
            return False
        time.sleep(0.005)


def _spin(executor: MultiThreadedExecutor, spinning: threading.Event) -> None:
    while spinning.is_set():
        try:
            executor.spin_once(timeout_sec=0.5)
        except Exception:   # noqa: BLE001 -- a failing callback must not stop the node
            traceback.print_exc()


def _shutdown_executor(executor: MultiThreadedExecutor) -> None:
    """
    Shut the executor down, its worker threads included.

    Up to rclpy 7.1.6 (Jazzy), ``MultiThreadedExecutor.shutdown`` leaves its thread pool
    running (ros2/rclpy#893, fixed by #1309/#1670), and the interpreter's exit may then wait
    for an idle thread forever. Closing the pool lets idle threads go; the callbacks it then
    never runs (a timer's last tick) are cancelled, so that their coroutines are closed, not
    left for the interpreter to warn about ("coroutine ... was never awaited").
    """
    executor.shutdown(timeout_sec=0)
    pool = getattr(executor, '_executor', None)
    if pool is not None:
        pool.shutdown(wait=False, cancel_futures=True)
    for task, _, _ in list(getattr(executor, '_tasks', [])):
        if not task.done() and not task.executing():
            task.cancel()
