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
The grasp3 node as a managed (lifecycle) node: ``grasp3_node --lifecycle``.

Configure starts the workers and makes the publishers and ``/diagnostics``; activate offers
the services and actions and subscribes to the topics; deactivate answers everything in
flight ``node deactivating`` and withdraws them; cleanup kills the workers. The parameters
are declared at construction, as nav2's nodes do. docs/ros.md, "Lifecycle".
"""

from __future__ import annotations

from typing import Any

from grasp3_ros.node import Grasp3Wiring
from grasp3_ros.serving import SHUTDOWN_MESSAGE
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn

__all__ = ['Grasp3LifecycleNode']


class Grasp3LifecycleNode(Grasp3Wiring, LifecycleNode):
    """The managed node: unconfigured until a lifecycle manager or ``ros2 lifecycle`` moves it."""

    def __init__(self, *, node_name: str = 'grasp3', **kwargs: Any) -> None:
        LifecycleNode.__init__(self, node_name, **kwargs)
        self._wiring_init()
        self._active = False
        #: True once shut down (finalized): ``main`` then ends the process.
        self.finished = False

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Start the workers; make the publishers (a failure: one error line, unconfigured)."""
        try:
            self.configure()
        except Exception as exc:   # noqa: BLE001 -- the transition fails, the node stays up
            self.get_logger().error(f'configure failed: {exc}')
            self.cleanup()
            return TransitionCallbackReturn.FAILURE
        return super().on_configure(state)

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Offer the services and actions, subscribe to the topics."""
        self.activate()
        self._active = True
        return super().on_activate(state)

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Answer everything in flight ``node deactivating``; withdraw services and topics."""
        self.deactivate()
        self._active = False
        return super().on_deactivate(state)

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Kill the workers; remove the publishers."""
        self.cleanup()
        return super().on_cleanup(state)

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Whatever the state: answer ``node shutting down``, withdraw everything."""
        self._stop_all()
        self.finished = True
        return super().on_shutdown(state)

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Withdraw everything; the node goes back to unconfigured."""
        self._stop_all()
        return TransitionCallbackReturn.SUCCESS

    def _stop_all(self) -> None:
        if self._active:
            self.deactivate(SHUTDOWN_MESSAGE)
            self._active = False
        if self.server is not None:
            self.cleanup()

    def destroy_node(self) -> None:
        """Stop planning, withdraw what exists, then destroy the node."""
        self.stop_planning()
        self._stop_serving()
        if self.server is not None or self._outputs:
            self.cleanup()
        super().destroy_node()
