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
Set-up of the ROS tests: skip (or fail) the folder without ROS, and the shared fixtures.

Without rclpy or the generated ``grasp3`` interfaces every test module here is one skip (it is
not imported), unless
``GRASP3_REQUIRE_ROS=1`` (scripts/test.sh, CI): then a missing piece is an error. Importing
ros_support isolates DDS (``ROS_DOMAIN_ID``, ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``).
"""

import uuid

import pytest
import ros_support
from ros_support import NodeProcess, ros2_environment

try:
    ros_support.require_ros()           # GRASP3_REQUIRE_ROS=1: an ImportError here, loudly
    MISSING = ''
except pytest.skip.Exception as exc:
    MISSING = str(exc)


class _SkippedModule(pytest.Module):
    """A test module of this folder that is not imported (it would need ROS): one skip."""

    def collect(self):
        pytest.skip(MISSING)


def pytest_pycollect_makemodule(module_path, parent):
    """Skip each module here, without importing it, when ROS is missing."""
    if MISSING:
        return _SkippedModule.from_parent(parent, path=module_path)
    return None


@pytest.fixture(autouse=True)
def no_node_outlives_its_test():
    """Kill the node processes a test started and left running (a failure before its stop)."""
    started = len(ros_support.STARTED)
    yield
    ros_support.reap(started)


@pytest.fixture(scope='module')
def rclpy_context():
    """Initialise rclpy for the test process (one context per test module)."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    yield
    rclpy.try_shutdown()


@pytest.fixture(scope='module')
def client_node(rclpy_context):
    """Give a plain rclpy node of the test process, to call services and subscribe."""
    import rclpy
    node = rclpy.create_node(f'grasp3_test_{uuid.uuid4().hex[:8]}')
    yield node
    node.destroy_node()


@pytest.fixture(scope='module')
def grasp3_node():
    """Run the node under test, one process per test module; it must stop cleanly at the end."""
    proc = NodeProcess()
    yield proc
    status = proc.stop()
    assert status == 0, f'node exit status {status}; stderr:\n{proc.stderr}'
    assert 'Traceback' not in proc.stderr, proc.stderr
    assert 'RuntimeWarning' not in proc.stderr + proc.stdout, proc.stderr     # never raw


@pytest.fixture
def ament_index(monkeypatch):
    """Put the package's prefix in ``AMENT_PREFIX_PATH``: launch_ros finds grasp3_node there."""
    for key in ('AMENT_PREFIX_PATH', 'PATH'):
        monkeypatch.setenv(key, ros2_environment()[key])
