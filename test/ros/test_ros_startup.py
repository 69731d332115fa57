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
Start-up, as a ROS user meets it: bad parameters files, unknown names, a parent that dies.

A missing or malformed ``--params-file`` and an unknown option are one line
``grasp3_node: error: ...`` and exit status 2; parameters the node does not know are one
warning line naming each with the nearest known name, and the node serves; when the process
that started the node dies (a launch killed with SIGKILL or SIGTERM), the node and its
workers go too (``PR_SET_PDEATHSIG``).
"""

import os
import signal
import subprocess
import sys
import textwrap

from processes import children, state
import pytest
import ros_support
from ros_support import HANG, node_executable, NodeProcess, plan_client, serving, wait_for

ros_support.require_ros()


@pytest.mark.parametrize('content, line', [
    (None, 'cannot read the parameters file {path}: No such file or directory'),
    ('/**:\n  ros__parameters:\n    workers: 2\n   bad: : :\n',
     'the parameters file {path} is not valid YAML: expected <block end>, but found '
     "'<block mapping start>' (line 4, column 4)"),
    ('grasp3:\n  workers: 2\n',
     'the parameters file {path} has no "<node>: ros__parameters:" mapping '
     '(see config/grasp3.yaml)'),
    ('/**:\n  ros__parameters:\n    cloud_plane: [0, 0, 1.0, 0]\n',
     'the parameters file {path}: cloud_plane mixes types in one list (a parameter array '
     'holds one type: write 1.0 for a double)'),
    ('/**:\n  ros__parameters:\n    workers: 0\n',
     'parameter workers must be in [1, 16], got 0'),
], ids=['missing', 'not-yaml', 'no-ros__parameters', 'mixed-list', 'out-of-range'])
def test_a_bad_params_file_is_one_line_and_exit_2(tmp_path, content, line):
    path = tmp_path / 'params.yaml'
    if content is not None:
        path.write_text(content)
    node = NodeProcess('--params-file', str(path))
    assert node.wait_exit(timeout=HANG) == 2
    assert node.stderr.strip() == 'grasp3_node: error: ' + line.format(path=path)
    assert node.stdout == ''


def test_an_unknown_option_is_one_line_and_exit_2():
    node = NodeProcess(options=('--lifecycel',))
    assert node.wait_exit(timeout=HANG) == 2
    assert node.stderr.strip() == ("grasp3_node: error: unknown argument '--lifecycel' "
                                   '(usage: grasp3_node [--lifecycle] [--ros-args ...])')


def test_unknown_parameters_are_one_warning_line_with_the_nearest_names(client_node):
    node = NodeProcess('-p', 'plan_timout:=3.0', '-p', 'workerz:=3', '-p', 'zzz:=1',
                       '-p', 'use_sim_time:=false')
    try:
        assert serving(client_node, plan_client(client_node, node))    # it runs and serves
    finally:
        assert node.stop() == 0, node.stderr
    warnings = [line for line in node.stderr.splitlines() if 'unknown parameters' in line]
    assert len(warnings) == 1, node.stderr
    assert warnings[0].endswith('unknown parameters, ignored: plan_timout (did you mean '
                                'plan_timeout?), workerz (did you mean workers?), zzz')
    assert '[WARN]' in warnings[0]


def _gone(pid):
    return state(pid) in ('gone', 'Z')


@pytest.mark.parametrize('sig', [signal.SIGKILL, signal.SIGTERM], ids=['SIGKILL', 'SIGTERM'])
def test_the_node_and_its_workers_end_when_their_parent_dies(sig):
    # The parent: starts the node, prints its pid, waits for its ready line, then waits.
    parent = subprocess.Popen([sys.executable, '-c', textwrap.dedent(f"""
        import subprocess, sys
        node = subprocess.Popen([sys.executable, {str(node_executable())!r}, '--ros-args',
                                 '-r', '__ns:=/pd{os.getpid()}_{int(sig)}'],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        print(node.pid, flush=True)
        for line in node.stderr:
            if 'ready:' in line:
                print('ready', flush=True)
        node.wait()
    """)], stdout=subprocess.PIPE, text=True)
    try:
        node = int(parent.stdout.readline())
        assert parent.stdout.readline().strip() == 'ready'
        assert wait_for(lambda: len(children(node)) == 3)          # 2 workers, 1 quick
        workers = children(node)
        parent.send_signal(sig)                # SIGTERM: not forwarded, as ros2 run does
        parent.wait(timeout=HANG)
        assert wait_for(lambda: _gone(node), timeout=HANG), 'the node outlived its parent'
        assert wait_for(lambda: all(_gone(p) for p in workers), timeout=HANG)
    finally:
        if parent.poll() is None:
            parent.kill()
            parent.wait()
