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
The ROS tests' skip rule, run in a child pytest with rclpy made unimportable.

Without ROS each module of test/ros is one skip (a user's clone without the build); with
``GRASP3_REQUIRE_ROS=1`` (scripts/test.sh, CI) the same is an error, so CI cannot skip them.
"""

import os
import subprocess
import sys

import pytest
from sources import REPO


def run_ros_tests_without_rclpy(tmp_path, require: str):
    """Run pytest on one ROS test module with rclpy blocked; return (status, output)."""
    (tmp_path / 'sitecustomize.py').write_text("import sys\nsys.modules['rclpy'] = None\n")
    env = dict(os.environ, PYTHONPATH=str(tmp_path), GRASP3_REQUIRE_ROS=require)
    p = subprocess.run([sys.executable, '-m', 'pytest', '-q', '-rs', '-p', 'no:cacheprovider',
                        'test/ros/test_markers.py'], cwd=REPO, env=env, capture_output=True,
                       text=True, timeout=120)
    return p.returncode, p.stdout + p.stderr


@pytest.mark.parametrize('require', ['0', ''])
def test_ros_tests_skip_without_rclpy(tmp_path, require):
    status, out = run_ros_tests_without_rclpy(tmp_path, require)
    assert status in (0, 5), out            # 5: pytest's "no test ran" (all skipped)
    assert '1 skipped' in out and 'rclpy is not installed' in out, out


def test_ros_tests_fail_without_rclpy_when_required(tmp_path):
    status, out = run_ros_tests_without_rclpy(tmp_path, '1')
    assert status != 0, out
    assert 'ImportError while loading conftest' in out and 'rclpy' in out, out
