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
A fresh node answers an adversarial part on its first try, under the default parameters.

No request pays a compile (the kernels are built at install, docs/kernels.md): the first plan
of a node just started, on the costliest 1000-vertex family of ``test/polygons.py`` (the
kinked regular 3k-gon, decided by the walk), is answered within the default
``plan_timeout`` and equals the library's answer.
"""

import math

from grasp3.srv import PlanGrasp
from grasp3_core import validate_polygon
from grasp3_core.three_finger.sweep import solve_sweep
from grasp3_ros.conversions import polygon_msg_from_points
from grasp3_ros.params import DEFAULTS
import numpy as np
import polygons as pg
import ros_support
from ros_support import call, NodeProcess

ros_support.require_ros()


def test_a_fresh_node_answers_a_1000_vertex_adversarial_part_on_its_first_try(client_node):
    # geometry_msgs/Point32 holds float32: the node solves the rounded part
    V = pg.TIES['kinked'](1000, np.random.default_rng(7)).astype(np.float32).astype(float)
    assert len(V) <= DEFAULTS['max_vertices']
    expected = solve_sweep(validate_polygon(V))
    assert expected.stats['path'] == 'walk'           # the part the shortcut cannot decide
    node = NodeProcess()                               # the default plan_timeout
    try:
        client = client_node.create_client(PlanGrasp, node.name('plan_grasp'))
        request = PlanGrasp.Request(polygon=polygon_msg_from_points(V, 'part'))
        # tries: a lost first answer is sent again (ros_support.call); a plan that timed out
        # is an answer, not a lost one, and fails here.
        response = call(client_node, client, request, timeout=3 * DEFAULTS['plan_timeout'],
                        tries=3)
        assert response.success, response.message
        assert math.isclose(response.grasp.rho_con, expected.rho_con, abs_tol=1e-9)
        assert math.isclose(response.grasp.tolerance, expected.tolerance, rel_tol=1e-9)
    finally:
        status = node.stop()
    assert status == 0, node.stderr
    assert 'Traceback' not in node.stderr, node.stderr
