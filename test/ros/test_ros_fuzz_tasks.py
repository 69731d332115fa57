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
Fuzzing ``plan_gripper_grasp``, ``plan_fingers`` and ``plan_fixture`` with float32 points.

Each example is a batch of requests sent at once: small random polygons (star-shaped, convex,
thin, tilted out of their frame's plane, far from the origin, with duplicates and collinear
points), rounded to float32 as ``Point32`` rounds them, with odd but legal option values and
some bad ones. Claims: every request is answered with one plain line, never ``internal
error`` (the node answers one, but a valid request must not need it), a failed answer's
floats are NaN, and the fuzzing reached both plans and refusals. One node for the module,
``plan_timeout`` 1 s: a slow plan is an anytime answer at 0.5 s (or, past 1 s, ``timed out``).
``-m slow``: ten times more.
"""

from __future__ import annotations

from datetime import timedelta
import math

from geometry_msgs.msg import Point
from grasp3.srv import PlanFingers, PlanFixture, PlanGripperGrasp
from grasp3_ros.conversions import polygon_msg_from_points
from hypothesis import given, HealthCheck, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from ros_support import HANG, NodeProcess, spin_until

BATCH = 4
NUMPY_REPRS = ('np.', 'array(', 'dtype')


@st.composite
def polygons(draw, scale=(0.02, 0.2)):
    """Draw (n, 3) float32-exact points of a small part, in metres."""
    n = draw(st.sampled_from([3, 3, 4, 4, 5, 5, 6, 7, 8, 10]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    size = draw(st.floats(*scale))
    shape = draw(st.sampled_from(['star', 'star', 'convex', 'thin', 'collinear']))
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = {'star': rng.uniform(0.4, 1.0, n), 'convex': np.ones(n),
         'thin': 1.0 + 0.0 * t, 'collinear': np.ones(n)}[shape]
    P = np.c_[r * np.cos(t), r * np.sin(t)] * size
    if shape == 'thin':
        P[:, 1] *= draw(st.sampled_from([0.05, 1e-3]))
    elif shape == 'collinear' and n > 3:
        P[1] = (P[0] + P[2]) / 2            # a vertex on the segment of its neighbours
    P = np.c_[P, np.zeros(n)]
    if draw(st.integers(0, 4)) == 0:       # tilted out of the frame's xy-plane
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        P = P @ q.T
    P += draw(st.sampled_from([0.0, 0.0, 0.0, 0.5, 100.0, 1e4]))
    if draw(st.integers(0, 9)) == 0 and n > 3:
        P[rng.integers(n)] = P[rng.integers(n)]        # a duplicate point
    return P.astype(np.float32).astype(np.float64)


@st.composite
def gripper_requests(draw):
    request = PlanGripperGrasp.Request(polygon=polygon_msg_from_points(draw(polygons()), 'part'))
    request.hand = draw(st.sampled_from(['', 'parallel', 'three-jaw', 'three-jaw']))
    request.mu = draw(st.sampled_from([0.0, 0.0, 0.2, 1.0, 1e-3]))
    request.finger_radius = draw(st.sampled_from([0.0, 0.0, 0.002, 0.05]))
    request.max_opening = draw(st.sampled_from([0.0, 0.0, 0.5, 1e-3]))
    request.max_radius = draw(st.sampled_from([0.0, 0.0, 0.5]))
    request.top_k = draw(st.sampled_from([0, 0, 2, 5]))
    return request


@st.composite
def finger_requests(draw):
    P = draw(polygons())
    request = PlanFingers.Request(polygon=polygon_msg_from_points(P, 'part'))
    request.m = draw(st.sampled_from([0, 4, 4, 5, 6]))
    perimeter = float(np.linalg.norm(np.roll(P, -1, axis=0) - P, axis=1).sum())
    if draw(st.integers(0, 4)):
        # from one candidate per edge (the spacing longer than every edge) to about 16
        request.spacing = draw(st.sampled_from([1.0, 1.0, perimeter / 8, perimeter / 16]))
    else:
        edges = [int(e) for e in draw(st.lists(st.integers(0, len(P) - 1), min_size=4,
                                               max_size=8))]
        along = draw(st.lists(st.floats(0.1, 0.9), min_size=len(edges), max_size=len(edges)))
        points = [P[e] + a * (P[(e + 1) % len(P)] - P[e]) for e, a in zip(edges, along)]
        request.candidate_edges = edges
        request.candidate_points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2]))
                                    for p in points]
    request.finger_radius = draw(st.sampled_from([0.0, 0.0, 0.001]))
    request.top_k = draw(st.sampled_from([0, 0, 1, 2, 3]))
    return request


@st.composite
def fixture_requests(draw):
    P = draw(polygons(scale=(0.02, 0.06)))
    request = PlanFixture.Request(polygon=polygon_msg_from_points(P, 'plate'))
    request.plate_width = draw(st.sampled_from([0, 4, 6, 8]))
    request.plate_height = draw(st.sampled_from([0, 3, 6]))
    request.top_k = draw(st.sampled_from([0, 0, 2]))
    request.pin_radius = draw(st.sampled_from([0.0, 0.0, 0.003]))
    return request


SERVICES = {'plan_gripper_grasp': (PlanGripperGrasp, gripper_requests),
            'plan_fingers': (PlanFingers, finger_requests),
            'plan_fixture': (PlanFixture, fixture_requests)}
#: Batches per service in the default suite (a gripper plan takes 0.1-1 s, the others ms).
EXAMPLES = {'plan_gripper_grasp': 12, 'plan_fingers': 25, 'plan_fixture': 20}


def nan_when_failed(name, response) -> bool:
    """Tell whether a failed answer's floats are NaN (the service's failure fields)."""
    if name == 'plan_gripper_grasp':
        g = response.grasp
        return all(math.isnan(v) for v in (g.epsilon, g.opening, g.robustness, g.gap))
    if name == 'plan_fingers':
        return math.isnan(response.epsilon)
    return response.count == 0 and not response.poses


@pytest.fixture(scope='module')
def node():
    proc = NodeProcess('-p', 'plan_timeout:=1.0', '-p', 'queue_limit:=8')
    yield proc
    status = proc.stop()
    assert status == 0, proc.stderr
    assert 'Traceback' not in proc.stderr, proc.stderr


@pytest.fixture(scope='module')
def clients(client_node, node):
    made = {name: client_node.create_client(srv, node.name(name))
            for name, (srv, _) in SERVICES.items()}
    for client in made.values():
        assert client.wait_for_service(timeout_sec=HANG)
    yield made
    for client in made.values():
        client_node.destroy_client(client)


def fuzz(client_node, clients, name, examples, derandomize=True):
    """
    Send ``examples`` batches to ``name``; give the answers by kind and the internal errors.

    The default run draws the same batches every time (``derandomize``), so its counts of
    planned and refused answers cannot flake; the slow run explores afresh.
    """
    seen = {'planned': 0, 'refused': 0, 'timed out': 0}
    internal: list[str] = []
    strategy = SERVICES[name][1]

    @settings(max_examples=examples, deadline=timedelta(seconds=HANG), database=None,
              derandomize=derandomize, suppress_health_check=list(HealthCheck))
    @given(batch=st.lists(strategy(), min_size=BATCH, max_size=BATCH))
    def run(batch):
        futures = [clients[name].call_async(r) for r in batch]
        assert spin_until(client_node, lambda: all(f.done() for f in futures), timeout=HANG)
        for future in futures:
            response = future.result()
            message = response.message
            assert message and '\n' not in message, repr(message)
            assert not any(r in message for r in NUMPY_REPRS), message
            assert not message.startswith('busy'), message
            if message.startswith('internal error'):
                internal.append(message)
            elif 'timed out' in message:
                seen['timed out'] += 1
            else:
                seen['planned' if response.success else 'refused'] += 1
            if not response.success:
                assert nan_when_failed(name, response), response
    run()
    return seen, internal


def check(name, seen, internal, least):
    assert not internal, internal
    assert seen['planned'] >= least and seen['refused'] >= 1, seen


@pytest.mark.parametrize('name', sorted(SERVICES))
def test_fuzzed_float32_requests_are_answered_without_internal_errors(client_node, clients,
                                                                      name):
    seen, internal = fuzz(client_node, clients, name, EXAMPLES[name])
    check(name, seen, internal, least=10)


@pytest.mark.slow
@pytest.mark.parametrize('name', sorted(SERVICES))
def test_ten_times_more_fuzzed_float32_requests(client_node, clients, name):
    seen, internal = fuzz(client_node, clients, name, 10 * EXAMPLES[name], derandomize=False)
    check(name, seen, internal, least=100)
