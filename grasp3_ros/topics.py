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
The ``polygon`` and ``cloud`` topics: the latest message is planned, one plan at a time.

A message that arrives while a topic plan runs replaces the one waiting (it is counted in
:attr:`TopicPlanner.dropped`); the plans go through the one serving path (kind ``topic``) in a
thread of their own, so the topics hold at most one worker and no executor thread. A failure
is one warning line, at most one a second.
"""

from __future__ import annotations

import threading
from typing import Any

from grasp3.srv import PlanGrasp
from grasp3_ros.serving import Server
from grasp3_ros.tasks import CLOUD, CloudRequest, POLYGON, TopicAnswer
from sensor_msgs.msg import PointCloud2

__all__ = ['TOPIC_WARNING_PERIOD', 'TopicPlanner']

#: Seconds between two warnings about topic messages not planned (a 100 Hz stream of bad
#: polygons would flood the log): at most one a second is logged.
TOPIC_WARNING_PERIOD = 1.0


class TopicPlanner:
    """The topics' latest-only slot and the thread that plans it."""

    def __init__(self, server: Server, logger: Any) -> None:
        self._server, self._logger = server, logger
        self._cond = threading.Condition()
        self._next: Any = None
        self._stopped = False
        self._busy = False
        #: Messages replaced by a newer one before they were planned.
        self.dropped = 0
        self._thread = threading.Thread(target=self._loop, name='grasp3-topics', daemon=True)
        self._thread.start()

    def offer(self, message: Any) -> None:
        """Make ``message`` (a polygon or a cloud) the next one planned."""
        with self._cond:
            if self._next is not None:
                self.dropped += 1
            self._next = message
            self._cond.notify()

    def busy(self) -> bool:
        """Tell whether a topic message waits or is being planned."""
        with self._cond:
            return self._busy or self._next is not None

    def stop(self, timeout: float = 1.0) -> None:
        """Plan nothing more; wait at most ``timeout`` s for the plan in progress to end."""
        with self._cond:
            self._stopped, self._next = True, None
            self._cond.notify()
        self._thread.join(timeout)

    def _loop(self) -> None:
        while True:
            with self._cond:
                self._busy = False
                while self._next is None and not self._stopped:
                    self._cond.wait()
                if self._stopped:
                    return
                message, self._next, self._busy = self._next, None, True
            self._plan(message)

    def _plan(self, message: Any) -> None:
        if isinstance(message, PointCloud2):
            what, task, request, response = 'cloud', CLOUD, CloudRequest(message), TopicAnswer()
        else:
            what, task = 'polygon', POLYGON
            request, response = PlanGrasp.Request(polygon=message, publish=True), TopicAnswer()
        answer = self._server.serve(task, request, response, kind='topic', topic=True)
        if not answer.success and self._server.closing is None:
            self._logger.warning(f'{what} not planned: {answer.message}',
                                 throttle_duration_sec=TOPIC_WARNING_PERIOD)
