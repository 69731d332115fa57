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
Helpers of the ROS tests: skip rules, DDS isolation, the node as a process, waiting, a client.

The fixtures (``rclpy_context``, ``client_node``, ``grasp3_node``) and the skip of the whole
folder are in conftest.py.

The node runs as a separate process started from its installed executable
(``<venv>/lib/grasp3/grasp3_node``); the test process is the client. DDS is isolated: a random
``ROS_DOMAIN_ID`` (unless one is set, as scripts/test.sh does) and
``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``, and every node process gets a namespace of its own.

Without rclpy or the generated ``grasp3`` interfaces the ROS tests skip, except when
``GRASP3_REQUIRE_ROS=1`` (scripts/test.sh, CI): then a missing piece is an error.
"""

from __future__ import annotations

import atexit
import os
from pathlib import Path
import random
import shutil
import signal
import subprocess
import sys
import time
import uuid
import warnings

from processes import HANG, wait_for  # noqa: F401 -- the ROS tests' waits, shared
import pytest

os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(1, 101)))
if os.environ.get('PYTEST_XDIST_WORKER', '').startswith('gw'):
    # pytest-xdist (scripts/test.sh runs one worker per core): a domain per worker, so that
    # parallel test processes never see each other's nodes (ids 1..101 are all valid).
    _worker = int(os.environ['PYTEST_XDIST_WORKER'][2:])
    os.environ['ROS_DOMAIN_ID'] = str((int(os.environ['ROS_DOMAIN_ID']) + _worker) % 101 + 1)
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

REPO = Path(__file__).resolve().parents[2]


def require_ros() -> None:
    """Skip the calling test module when rclpy or the grasp3 interfaces are missing."""
    for module in ('rclpy', 'grasp3.msg', 'grasp3.srv'):
        if os.environ.get('GRASP3_REQUIRE_ROS') == '1':
            __import__(module)      # must be there: fail loudly
        else:
            pytest.importorskip(module, reason=f'{module} is not installed (run '
                                               'scripts/bootstrap.sh)')


def node_executable() -> Path:
    """Find the installed node executable: this venv's, else the ament index's (colcon)."""
    from grasp3_ros.demo import DemoError, node_executable as find
    try:
        return find()
    except DemoError as exc:
        if os.environ.get('GRASP3_REQUIRE_ROS') == '1':
            raise FileNotFoundError(str(exc)) from None
        pytest.skip(str(exc))


def require_ros2_tools() -> Path:
    """
    Skip (module or test) without launch_ros and the ``ros2`` command; return ``ros2``.

    They come from ../shared/ros2-tools (scripts/test.sh installs them when that folder is
    there, and sets ``GRASP3_REQUIRE_ROS2_TOOLS=1``: then a missing piece is an error).
    """
    required = os.environ.get('GRASP3_REQUIRE_ROS2_TOOLS') == '1'
    if required:
        __import__('launch_ros')            # must be there: fail loudly
    else:
        pytest.importorskip('launch_ros', reason='launch_ros is not installed (CI installs '
                                                 '../shared/ros2-tools: scripts/test.sh)')
    local = Path(sys.executable).parent / 'ros2'
    found = local if local.is_file() else shutil.which('ros2')
    if found is None:
        if required:
            raise FileNotFoundError('GRASP3_REQUIRE_ROS2_TOOLS=1 but no ros2 command')
        pytest.skip('the ros2 command is not installed', allow_module_level=True)
    return Path(found)


def ros2_environment() -> dict[str, str]:
    """
    Copy this environment, with the node's install prefix first in ``AMENT_PREFIX_PATH``.

    The ``ros2`` verbs and launch_ros find the package through the ament index; the tools'
    folder goes first on ``PATH``, as the kit's env.sh does.
    """
    prefix = str(node_executable().parents[2])
    env = dict(os.environ)
    paths = [p for p in env.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if p]
    if prefix not in paths:
        env['AMENT_PREFIX_PATH'] = os.pathsep.join([prefix, *paths])
    env['PATH'] = os.pathsep.join([str(Path(sys.executable).parent), env.get('PATH', '')])
    return env


#: Every node process the tests started, in order (see :func:`reap`).
#: The feedback of every grasp3 action: one shape (docs/ros.md, "Feedback").
FEEDBACK_FIELDS = {'phase': 'string', 'elapsed': 'double', 'waited': 'double',
                   'time_left': 'double', 'queue_position': 'uint32', 'queue_length': 'uint32',
                   'progress': 'double', 'best': 'double', 'gap': 'double'}

STARTED: list['NodeProcess'] = []


def reap(since: int = 0) -> int:
    """
    Kill the node processes started after the first ``since`` that are still running.

    A test that fails before its own ``stop()`` must not leave a node behind (its workers die
    with it: ``PR_SET_PDEATHSIG``). Returns how many were killed.
    """
    killed = 0
    for node in STARTED[since:]:
        if node.alive():
            node.process.kill()
            node.process.wait(timeout=10)
            killed += 1
    del STARTED[since:]
    return killed


atexit.register(reap)


def fresh_namespace() -> str:
    """Give a namespace no other node of the run uses (a test's node starts in one)."""
    return f'/t{uuid.uuid4().hex[:10]}'


class NodeProcess:
    """
    The grasp3 node in a process of its own, in a fresh namespace.

    ``name(x)`` gives the fully qualified name of the node's topic/service ``x``.
    """

    def __init__(self, *ros_args: str, namespace: str | None = None,
                 options: tuple[str, ...] = ()) -> None:
        self.namespace = namespace or fresh_namespace()
        self.args = [sys.executable, str(node_executable()), *options, '--ros-args',
                     '-r', f'__ns:={self.namespace}', *ros_args]
        self.process = subprocess.Popen(self.args, stdin=subprocess.DEVNULL,
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                        text=True)
        self.stdout = self.stderr = ''
        STARTED.append(self)

    def name(self, relative: str) -> str:
        return f'{self.namespace}/{relative}'

    @property
    def node_name(self) -> str:
        return self.name('grasp3')

    def alive(self) -> bool:
        return self.process.poll() is None

    def stop(self, sig: int = signal.SIGINT, timeout: float = 15.0) -> int:
        """Send ``sig``, wait, collect the output; kill after ``timeout`` (then it's a fail)."""
        if self.process.poll() is None:
            self.process.send_signal(sig)
        try:
            self.stdout, self.stderr = self.process.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.stdout, self.stderr = self.process.communicate()
            raise AssertionError(f'the node did not stop within {timeout} s of signal {sig}')
        return self.process.returncode

    def cpu_seconds(self) -> float:
        """
        CPU time (user + system, seconds) of the node and its live workers so far (Linux /proc).

        Plans run in the worker processes (the node's children), so they count.
        """
        total = 0
        pids = [self.process.pid]
        for task in Path(f'/proc/{self.process.pid}/task').glob('*/children'):
            pids += [int(p) for p in task.read_text().split()]
        for pid in pids:
            try:
                fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
            except OSError:             # a worker that just went
                continue
            total += int(fields[11]) + int(fields[12])
        return total / os.sysconf('SC_CLK_TCK')

    def wait_busy(self, cpu_seconds: float = 0.2, timeout: float = 20.0) -> bool:
        """Wait until the node and its workers used ``cpu_seconds`` more CPU: a plan runs."""
        start = self.cpu_seconds()
        return wait_for(lambda: not self.alive() or self.cpu_seconds() - start >= cpu_seconds,
                        timeout)

    def wait_exit(self, timeout: float = 15.0) -> int:
        """Wait for the process to end by itself; return its status."""
        self.stdout, self.stderr = self.process.communicate(timeout=timeout)
        return self.process.returncode


def spin_until(node, predicate, timeout: float = 10.0, executor=None) -> bool:
    """Spin ``node`` until ``predicate()`` is true or ``timeout`` passes; return the predicate."""
    import rclpy
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        if executor is not None:
            executor.spin_once(timeout_sec=0.05)
        else:
            rclpy.spin_once(node, timeout_sec=0.05)
    return True


def call(node, client, request, timeout: float = 20.0, executor=None, tries: int = 1):
    """
    Call a service and return its response (fail the test on a time-out).

    ``executor``: spin that one instead of rclpy's global executor (needed in a second thread).
    ``tries`` > 1: a quick request sent again after ``timeout / tries`` s without an answer. A
    new client's first request can lose its answer to DDS discovery on a loaded machine: the
    service is seen before the server's response writer has matched this client's reader,
    and the server drops the response (Fast DDS waits 100 ms for it, docs/ros.md); sent again,
    it arrives. A node that really hangs fails every try.
    """
    import rclpy
    assert client.wait_for_service(timeout_sec=timeout), f'no service {client.srv_name}'
    wait = timeout / tries
    for _ in range(tries):
        future = client.call_async(request)
        if executor is not None:
            executor.spin_until_future_complete(future, timeout_sec=wait)
        else:
            rclpy.spin_until_future_complete(node, future, timeout_sec=wait)
        if future.done():
            return future.result()
        client.remove_pending_request(future)
        warnings.warn(f'{client.srv_name}: no answer within {wait:g} s, sent again '
                      '(a lost first answer: see ros_support.call)', stacklevel=2)
    raise AssertionError(f'{client.srv_name} did not answer within {timeout} s '
                         f'({tries} tries)')


def published_markers(node, topic: str, send, ns: str, timeout: float = 15.0):
    """
    Subscribe to the latched marker topic, ``send()`` a request, wait for a marker of ``ns``.

    Returns ``(response, markers)``: ``send()``'s result and the markers of the last
    MarkerArray received (empty if none with ``ns`` came within ``timeout``).
    """
    from grasp3_ros.qos import LATCHED_QOS
    from visualization_msgs.msg import MarkerArray
    got: list = []
    sub = node.create_subscription(MarkerArray, topic, got.append, LATCHED_QOS)
    try:
        response = send()
        if response.success:
            spin_until(node, lambda: any(m.ns == ns for a in got for m in a.markers),
                       timeout=timeout)
    finally:
        node.destroy_subscription(sub)
    return response, (list(got[-1].markers) if got else [])


def plan_client(node, grasp3):
    from grasp3.srv import PlanGrasp
    return node.create_client(PlanGrasp, grasp3.name('plan_grasp'))


def plan(node, client, points, frame_id: str = 'part', timeout: float = 20.0, tries: int = 1):
    """Call plan_grasp with ``points`` ((n, 2) or (n, 3); [] for the empty polygon)."""
    from grasp3.srv import PlanGrasp
    from grasp3_ros.conversions import polygon_msg_from_points
    request = PlanGrasp.Request(polygon=polygon_msg_from_points(points, frame_id))
    return call(node, client, request, timeout, tries=tries)


def serving(node, client, tries: int = 3, wait: float = 10.0) -> bool:
    """Plan the default part, sent again on a lost answer (:func:`call`): the node serves."""
    from grasp3_core import DEFAULT_PART
    return bool(plan(node, client, DEFAULT_PART, timeout=tries * wait, tries=tries).success)


def set_parameter(node, grasp3, name, value, type_=None):
    """Set one parameter of the node under test; return its SetParametersResult."""
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import SetParameters
    if type_ is None:
        type_ = {bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
                 float: ParameterType.PARAMETER_DOUBLE,
                 str: ParameterType.PARAMETER_STRING,
                 list: ParameterType.PARAMETER_INTEGER_ARRAY}[type(value)]
    client = node.create_client(SetParameters, grasp3.name('grasp3/set_parameters'))
    field = {ParameterType.PARAMETER_STRING: 'string_value',
             ParameterType.PARAMETER_INTEGER: 'integer_value',
             ParameterType.PARAMETER_DOUBLE: 'double_value',
             ParameterType.PARAMETER_BOOL: 'bool_value',
             ParameterType.PARAMETER_INTEGER_ARRAY: 'integer_array_value'}[type_]
    value_msg = ParameterValue(type=type_, **{field: value})
    response = call(node, client, SetParameters.Request(
        parameters=[Parameter(name=name, value=value_msg)]))
    node.destroy_client(client)
    return response.results[0]


def matrix_of_quaternion(q):
    """
    Give the rotation matrix (columns: the rotated x, y, z axes) of a quaternion.

    ``q``: a ``geometry_msgs/Quaternion`` or a sequence (x, y, z, w).
    """
    import numpy as np
    x, y, z, w = (q.x, q.y, q.z, q.w) if hasattr(q, 'w') else q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
