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
The actions: one goal path for every task, through :meth:`grasp3_ros.serving.Server.serve`.

A goal is its service's request and its result the response, field for field; feedback has
one shape for every action (:meth:`Server._feedback`), every ``FEEDBACK_PERIOD`` s. A cancel
kills the goal's worker at once; the goal ends CANCELED when the client asked, SUCCEEDED on
success, ABORTED otherwise (a bad goal, busy, a time-out, the node stopping). docs/ros.md.
"""

from __future__ import annotations

import time
from typing import Any

from grasp3_ros.serving import MAX_HELD, Run, Server
from grasp3_ros.tasks import PlanTask
from rclpy.action import CancelResponse, GoalResponse

__all__ = ['CANCEL_SETTLE', 'Goals']

#: Seconds a goal whose plan was cancelled waits at most for the cancel request's state
#: change to reach its handle (it is on its way: the cancel callback ran first).
CANCEL_SETTLE = 1.0


class _Goal:
    """The hooks :meth:`Server.serve` calls for one goal."""

    def __init__(self, handle: Any, action: Any, runs: dict[bytes, Run]) -> None:
        self.handle, self.action, self._runs = handle, action, runs
        self.key = bytes(handle.goal_id.uuid)
        self.accepted_at = time.monotonic()

    def accepted(self, run: Run) -> None:
        self._runs[self.key] = run
        if self.handle.is_cancel_requested:
            run.cancel()

    def feedback(self, fields: dict[str, Any]) -> None:
        try:
            self.handle.publish_feedback(self.action.Feedback(**fields))
        except Exception:   # noqa: BLE001 -- the goal may be gone (shutdown): no feedback
            pass


class Goals:
    """The goal, cancel and execute callbacks of the node's action servers."""

    def __init__(self, server: Server) -> None:
        self._server = server
        self._runs: dict[bytes, Run] = {}

    def on_goal(self, goal: Any) -> GoalResponse:
        """Accept a goal, unless the node stops or holds all it can (a full kind: ABORTED)."""
        if self._server.closing is not None or self._server.held() >= MAX_HELD:
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    def on_cancel(self, handle: Any) -> CancelResponse:
        """Accept a cancel: the goal's plan leaves its queue, or its worker is killed."""
        run = self._runs.get(bytes(handle.goal_id.uuid))
        if run is not None:
            run.cancel()
        return CancelResponse.ACCEPT

    def execute(self, task: PlanTask, handle: Any) -> Any:
        """Plan an accepted goal of ``task`` through the server; end it; give its result."""
        goal = _Goal(handle, task.action, self._runs)
        try:
            result = self._server.serve(task, handle.request, task.action.Result(), goal=goal)
            run = self._runs.get(goal.key)
            cancelled = (run is not None and run.outcome is not None
                         and run.outcome.status == 'cancelled' and self._server.closing is None)
            end = time.monotonic() + CANCEL_SETTLE
            while cancelled and not handle.is_cancel_requested and time.monotonic() < end:
                time.sleep(0.005)      # the cancel request's state change is on its way
            if cancelled and handle.is_cancel_requested:
                handle.canceled()
            elif result.success:
                handle.succeed()
            else:
                handle.abort()
            return result
        finally:
            self._runs.pop(goal.key, None)
