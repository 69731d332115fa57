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
The installed launch file, run by ``launch.LaunchService`` from plain pytest.

It brings the node up (namespace and polygon topic from its arguments), the node answers
plan_grasp, and it stops with status 0 when the launch shuts down. launch_testing's pytest
plugins do not load with pytest 9 (../shared/ros2-tools/README.md), so the service runs in
``asyncio.run`` and the test talks to the node with rclpy from a worker thread of that loop.
Skips without launch_ros (a user's clone); must run under ``GRASP3_REQUIRE_ROS2_TOOLS=1``.
"""

import asyncio
import uuid

from grasp3_core import DEFAULT_PART, solve
from ros_support import HANG, node_executable, plan, plan_client, require_ros2_tools, wait_for

require_ros2_tools()

LAUNCH_FILE = node_executable().parents[2] / 'share' / 'grasp3' / 'launch' / 'grasp3.launch.py'


class Launched:
    """Names of the launched node's topics and services (as NodeProcess.name gives them)."""

    def __init__(self, namespace: str) -> None:
        self.namespace = namespace

    def name(self, relative: str) -> str:
        return f'{self.namespace}/{relative}'


def run_launch(arguments: dict, work, timeout: float = 60.0):
    """
    Launch grasp3.launch.py with ``arguments``, run ``work()`` meanwhile, then shut down.

    Returns (``work()``'s result, the launch's status, the exit statuses of its processes).
    """
    from launch import LaunchDescription, LaunchService
    from launch.actions import IncludeLaunchDescription, RegisterEventHandler
    from launch.event_handlers import OnProcessExit
    from launch.launch_description_sources import PythonLaunchDescriptionSource

    exits = []
    description = LaunchDescription([
        IncludeLaunchDescription(PythonLaunchDescriptionSource(str(LAUNCH_FILE)),
                                 launch_arguments=list(arguments.items())),
        RegisterEventHandler(OnProcessExit(
            on_exit=lambda event, context: exits.append(event.returncode))),
    ])
    service = LaunchService()
    service.include_launch_description(description)

    async def main():
        running = asyncio.ensure_future(service.run_async())
        try:
            result = await asyncio.wait_for(
                asyncio.get_running_loop().run_in_executor(None, work), timeout)
        finally:
            await service.shutdown()
            status = await asyncio.wait_for(running, timeout)
        return result, status

    result, status = asyncio.run(main())
    return result, status, exits


def test_launch_brings_up_the_node_that_plans_and_stops_on_shutdown(client_node, ament_index):
    namespace = f'/l{uuid.uuid4().hex[:10]}'
    node = Launched(namespace)

    def work():
        return plan(client_node, plan_client(client_node, node), DEFAULT_PART, timeout=30,
                    tries=3)

    response, status, exits = run_launch({'namespace': namespace}, work)
    assert response.success, response.message
    assert list(response.grasp.edges) == list(solve(DEFAULT_PART.astype('float32')).edges)
    assert status == 0
    assert exits == [0], f'the launched node exited with {exits}'


def test_launch_arguments_remap_the_polygon_topic(client_node, ament_index):
    """polygon_topic:=... moves the subscription; the node's own namespace holds the rest."""
    namespace = f'/l{uuid.uuid4().hex[:10]}'
    topic = f'/vision{uuid.uuid4().hex[:6]}/outline'

    def work():
        assert plan(client_node, plan_client(client_node, Launched(namespace)),
                    DEFAULT_PART, timeout=30, tries=3).success
        return wait_for(lambda: client_node.count_subscribers(topic) == 1, timeout=10)

    remapped, status, exits = run_launch({'namespace': namespace, 'polygon_topic': topic}, work)
    assert remapped, f'no subscriber on {topic}'
    assert status == 0 and exits == [0]


def _ros2_launch(*arguments):
    """Start ``ros2 launch grasp3 grasp3.launch.py ARGUMENTS`` in a session of its own."""
    import subprocess
    from ros_support import ros2_environment
    ros2 = require_ros2_tools()
    return subprocess.Popen([str(ros2), 'launch', 'grasp3', 'grasp3.launch.py', *arguments],
                            env=ros2_environment(), stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)


def test_a_node_that_fails_at_start_up_fails_the_launch_with_a_clear_line(tmp_path):
    params = tmp_path / 'bad.yaml'
    params.write_text('/**:\n  ros__parameters:\n    workers: 0\n')
    launch = _ros2_launch(f'namespace:=/lf{uuid.uuid4().hex[:8]}', f'params_file:={params}')
    out, _ = launch.communicate(timeout=HANG)
    assert launch.returncode == 1, out
    assert 'grasp3_node: error: parameter workers must be in [1, 16], got 0' in out
    assert 'exited with status 2 (its error line is above): stopping the launch' in out
    assert 'Traceback' not in out


def test_sigterm_to_ros2_launch_leaves_no_node_and_no_worker(client_node):
    import os
    import signal
    from processes import children, state
    from ros_support import serving
    namespace = f'/ls{uuid.uuid4().hex[:8]}'
    launch = _ros2_launch(f'namespace:={namespace}')
    try:
        assert serving(client_node, plan_client(client_node, Launched(namespace)))

        def tree():
            nodes = children(launch.pid)
            return nodes + [p for n in nodes for p in children(n)]
        assert wait_for(lambda: len(tree()) == 4, timeout=HANG)     # the node, 3 workers
        pids = tree()
        launch.send_signal(signal.SIGTERM)     # launch itself leaves its nodes running
        launch.communicate(timeout=HANG)
        assert wait_for(lambda: all(state(p) in ('gone', 'Z') for p in pids), timeout=HANG), \
            [(p, state(p)) for p in pids]
    finally:
        if launch.poll() is None:
            os.killpg(launch.pid, signal.SIGKILL)
            launch.wait()
