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
The package through the real ``ros2`` command: interfaces, executables, ``ros2 launch``.

``--no-daemon`` wherever a verb would start the ros2 daemon (it would outlive the test). Skips
without the tools (a user's clone); must run under ``GRASP3_REQUIRE_ROS2_TOOLS=1`` (CI).
"""

import os
import signal
import subprocess
import uuid

from grasp3_core import DEFAULT_PART
from processes import interactive
from ros_support import (plan, plan_client, REPO, require_ros2_tools, ros2_environment,
                         spin_until, wait_for)

ROS2 = require_ros2_tools()


def ros2(*args: str, timeout: float = 60.0) -> str:
    """Run ``ros2 args``; return its standard output (fail on a non-zero status)."""
    p = subprocess.run([str(ROS2), *args], env=ros2_environment(), capture_output=True,
                       text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    assert p.returncode == 0, f'ros2 {" ".join(args)}: status {p.returncode}\n{p.stderr}'
    return p.stdout


def test_interface_show_prints_the_plan_grasp_service():
    text = ros2('interface', 'show', 'grasp3/srv/PlanGrasp')
    request, response = text.split('\n---\n')
    assert 'geometry_msgs/PolygonStamped polygon' in request
    assert 'bool publish' in request and 'uint32 top_k' in request
    assert 'bool success' in response and 'Grasp[] grasps' in response


def test_interface_list_holds_the_package_interfaces():
    listed = ros2('interface', 'package', 'grasp3').split()
    # every interface file of the package (action/, msg/, srv/), and nothing else
    want = sorted(f'grasp3/{kind}/{path.stem}' for kind in ('action', 'msg', 'srv')
                  for path in (REPO / kind).glob(f'*.{kind}'))
    assert len(want) >= 4 and 'grasp3/srv/PlanGrasp' in want
    assert sorted(listed) == want


def test_pkg_executables_lists_the_node_and_the_demo():
    assert ros2('pkg', 'executables', 'grasp3').splitlines() == [
        'grasp3 grasp3_demo', 'grasp3 grasp3_node']


class Launch:
    """``ros2 launch grasp3 grasp3.launch.py`` as a process of its own."""

    def __init__(self, *arguments: str) -> None:
        self.process = subprocess.Popen(
            interactive(str(ROS2), 'launch', 'grasp3', 'grasp3.launch.py', *arguments),
            env=ros2_environment(), stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, text=True, start_new_session=True)   # its own group
        self.output = ''

    def stop(self, timeout: float = 30.0) -> int:
        """SIGINT ``ros2 launch`` (it SIGINTs its nodes); return its status."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGINT)
        try:
            self.output, _ = self.process.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.output, _ = self.process.communicate()
            raise AssertionError(f'ros2 launch did not stop within {timeout} s of SIGINT')
        return self.process.returncode


class Names:
    """Fully qualified names in a namespace (as NodeProcess.name gives them)."""

    def __init__(self, namespace: str) -> None:
        self.namespace = namespace

    def name(self, relative: str) -> str:
        return f'{self.namespace}/{relative}'


def test_ros2_launch_serves_plan_grasp_and_stops_on_sigint(client_node):
    namespace = f'/c{uuid.uuid4().hex[:10]}'
    launch = Launch(f'namespace:={namespace}')
    try:
        response = plan(client_node, plan_client(client_node, Names(namespace)), DEFAULT_PART,
                        timeout=60, tries=3)
        assert response.success and response.grasp.force_closure, response.message
        # a fresh CLI node discovers the graph first: give it time, and retry (bounded)
        assert wait_for(lambda: f'{namespace}/plan_grasp' in ros2(
            'service', 'list', '--no-daemon', '--spin-time', '1').split(), timeout=30)
    finally:
        status = launch.stop()
    assert status == 0, launch.output
    assert 'Traceback' not in launch.output, launch.output
    assert 'process has finished cleanly' in launch.output, launch.output
    # and the node has left the graph
    assert wait_for(lambda: ('grasp3', namespace) not in
                    client_node.get_node_names_and_namespaces(), timeout=15)


def test_ctrl_c_under_ros2_launch_mid_plan_needs_no_sigterm(client_node, tmp_path):
    """Ctrl-C (SIGINT to the whole process group) while a long plan runs: a clean stop."""
    from plans_support import request_of, star
    namespace = f'/c{uuid.uuid4().hex[:10]}'
    params = tmp_path / 'brute.yaml'
    params.write_text('/**:\n  ros__parameters:\n    algorithm: brute\n    workers: 1\n')
    launch = Launch(f'namespace:={namespace}', f'params_file:={params}')
    try:
        client = plan_client(client_node, Names(namespace))
        assert plan(client_node, client, DEFAULT_PART, timeout=60).success
        long = client.call_async(request_of(star(600)))
        spin_until(client_node, long.done, timeout=1.0)
        assert not long.done(), 'the long plan ended before Ctrl-C'
        os.killpg(launch.process.pid, signal.SIGINT)          # what a terminal's Ctrl-C does
        assert spin_until(client_node, long.done, timeout=30), 'the request was not answered'
        assert not long.result().success
        assert long.result().message == 'node shutting down'
    finally:
        status = launch.stop()
    assert status == 0, launch.output
    assert 'SIGTERM' not in launch.output and 'escalating' not in launch.output, launch.output
    assert 'process has finished cleanly' in launch.output, launch.output
    assert 'Traceback' not in launch.output, launch.output
