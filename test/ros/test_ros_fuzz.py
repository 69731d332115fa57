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
Fuzzing the running node: hypothesis over ``PolygonStamped`` contents, on topic and service.

Each example is a batch of polygons (NaN, inf, float32's largest and subnormal values,
duplicates, 0-2 points, collinear, non-planar, tilted, tiny, huge, far from the origin, counts
past ``max_vertices``, odd frame ids) with odd request variants; every polygon is published on
``polygon`` and sent to ``plan_grasp`` at once (the service runs ``workers`` of them, the rest
wait in DDS's queue). Claims: every call is answered, ``success`` true or false with one plain
line (no numpy repr); the answer is the core's own for the same float32 points (the node adds
nothing and loses nothing); a failed answer's floats are NaN; the node stays up and serves the
default part exactly afterwards. One node for the module (the ``grasp3_node`` fixture).
``-m slow``: 10^4 polygons, then a 100 Hz flood of 200-vertex polygons with calls during it.
"""

from __future__ import annotations

from datetime import timedelta
import math
import threading
import time

from geometry_msgs.msg import Point, Polygon, PolygonStamped
from grasp3.msg import Grasp
from grasp3.srv import PlanGrasp
from grasp3_core import DEFAULT_PART, Grasp3Error, plan, solve
from grasp3_ros.conversions import (plan_options_from_request, planar_polygon_from_msg,
                                    polygon_msg_from_points)
from grasp3_ros.qos import LATCHED_QOS
from hypothesis import given, HealthCheck, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from ros_support import HANG, plan as call_plan, plan_client, spin_until

#: The node's defaults (config-free NodeProcess): the oracle plans with the same.
MAX_VERTICES, TOLERANCE, MAX_GRASPS = 1000, 0.001, 1000
BATCH = 5
F32_MAX = float(np.finfo(np.float32).max)
SPECIAL = [math.nan, math.inf, -math.inf, F32_MAX, -F32_MAX, 1.4e-45, -1e-40,
           float(np.finfo(np.float32).tiny), 0.0, -0.0]
FRAMES = ['part', '', ' ', 'x' * 300, 'cell/ü', '/leading', 'a b', '\t', 'part']
NUMPY_REPRS = ('np.', 'array(', 'dtype')


@st.composite
def points(draw):
    """Draw (n, 3) float32-exact points: a shape, special values, duplicates, a far offset."""
    n = draw(st.sampled_from([0, 1, 2, 3, 3, 4, 5, 6, 8, 12, 30, 60, MAX_VERTICES + 1, 3000]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    shape = draw(st.sampled_from(['star', 'star', 'random', 'tilted', 'nonplanar', 'collinear',
                                  'tiny', 'subnormal', 'huge']))
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.5, 1.0, n)
    P = np.c_[r * np.cos(t), r * np.sin(t), np.full(n, rng.normal())]
    if shape == 'random':
        P = rng.normal(size=(n, 3))
    elif shape == 'tilted':
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        P = P @ q.T
    elif shape == 'nonplanar':
        P[:, 2] += rng.uniform(-1, 1, n) * draw(st.sampled_from([1e-4, 0.01, 1.0]))
    elif shape == 'collinear':
        P = np.c_[np.linspace(0, 1, n), np.zeros(n), np.zeros(n)]
    elif shape in ('tiny', 'subnormal', 'huge'):
        P *= {'tiny': 1e-30, 'subnormal': 1e-42, 'huge': 1e37}[shape]
    P[:, 0] += draw(st.sampled_from([0.0, 0.0, 1e5, 1e7]))
    if n:
        for _ in range(draw(st.sampled_from([0, 0, 0, 1, 2]))):
            P[rng.integers(n), rng.integers(3)] = draw(st.sampled_from(SPECIAL))
        if draw(st.integers(0, 3)) == 0 and n > 1:
            P[rng.integers(n)] = P[rng.integers(n)]          # a duplicate point
    with np.errstate(all='ignore'):
        return P.astype(np.float32).astype(np.float64)


@st.composite
def requests(draw):
    """Draw a ``PlanGrasp.Request``: fuzzed polygon and frame, odd variant values."""
    P = draw(points())
    request = PlanGrasp.Request(polygon=polygon_msg_from_points(P, draw(st.sampled_from(FRAMES))))
    if draw(st.integers(0, 3)):
        return request                      # plain: most requests fuzz the polygon only
    request.top_k = draw(st.sampled_from([0, 0, 3, 2**32 - 1]))
    request.mu = draw(st.sampled_from([0.0, 0.0, 0.3, math.nan, -1.0, math.inf]))
    request.torque_length = draw(st.sampled_from([0.0, 0.0, 1e-300, math.nan, 2.0]))
    request.finger_radius = draw(st.sampled_from([0.0, 0.0, 0.01, math.nan, -1.0, 1e30]))
    request.all_optimal = draw(st.booleans())
    request.eps = draw(st.sampled_from([0.0, 0.0, 0.1, math.nan, -1.0]))
    if draw(st.integers(0, 9)) == 0:
        request.use_center = True
        request.center = Point(x=draw(st.sampled_from([0.0, math.nan, 1e300])), y=0.0, z=0.0)
    if draw(st.integers(0, 9)) == 0:
        corner = draw(st.sampled_from([0.0, math.nan, 1e30]))
        request.keep_out = [Polygon(points=polygon_msg_from_points(
            [[corner, 0.0], [0.1, 0.0], [0.0, 0.1]]).polygon.points)]
    return request


def oracle(request):
    """
    Return ``(success, message or None, rho_con or None)``: the core's answer, planned here.

    The node's path (conversions, the core) on the same float32 points. A non-flat polygon's
    plane is fitted by an SVD, whose last bits may differ between processes: there only
    ``success`` is compared.
    """
    polygon = request.polygon
    if not polygon.header.frame_id.strip():   # empty or blank: refused
        return False, None, None
    try:
        plane = planar_polygon_from_msg(polygon, TOLERANCE)
        options, _ = plan_options_from_request(
            request, plane, algorithm='sweep', max_vertices=MAX_VERTICES, tolerance=TOLERANCE,
            max_grasps=MAX_GRASPS)
        result = plan(plane.xy, options)
    except Grasp3Error as exc:
        return False, str(exc), None
    return True, None, float(result.best.rho_con)


def flat(request) -> bool:
    zs = {p.z for p in request.polygon.polygon.points}
    return len(zs) <= 1


def check_answer(request, response, seen):
    """Assert the node's answer is one plain line and the core's own answer; count it."""
    message = response.message
    assert message and '\n' not in message, repr(message)
    assert not any(r in message for r in NUMPY_REPRS), message
    if not request.polygon.polygon.points:      # plans the latest topic polygon: any answer
        return
    success, expected, rho_con = oracle(request)
    assert response.success == success, (message, expected)
    seen['planned' if success else 'refused'] += 1
    seen['compared exactly'] += flat(request)
    if not success:
        assert math.isnan(response.grasp.rho_con) and math.isnan(response.grasp.tolerance)
        if expected is not None and flat(request):
            assert message == expected
    elif flat(request):
        assert response.grasp.rho_con == rho_con, (response.grasp.rho_con, rho_con)
    else:
        assert response.grasp.rho_con == pytest.approx(rho_con, rel=1e-9, abs=1e-12)


@pytest.fixture(scope='module')
def wire(client_node, grasp3_node):
    """Give the fuzzers' client, publisher and an inbox of the node's ``grasp`` results."""
    client = plan_client(client_node, grasp3_node)
    assert client.wait_for_service(timeout_sec=30)
    pub = client_node.create_publisher(PolygonStamped, grasp3_node.name('polygon'), 10)
    assert spin_until(client_node, lambda: pub.get_subscription_count() > 0, timeout=15)
    grasps: list = []
    sub = client_node.create_subscription(Grasp, grasp3_node.name('grasp'), grasps.append,
                                          LATCHED_QOS)
    yield client, pub, grasps
    client_node.destroy_subscription(sub)
    client_node.destroy_publisher(pub)
    client_node.destroy_client(client)


def fuzz_batch(client_node, wire, batch, seen):
    """Publish every polygon of ``batch``, call the service with all at once, check answers."""
    client, pub, _ = wire
    for request in batch:
        pub.publish(request.polygon)
    futures = [client.call_async(request) for request in batch]
    assert spin_until(client_node, lambda: all(f.done() for f in futures), timeout=HANG), \
        'the node did not answer every call'
    for request, future in zip(batch, futures):
        check_answer(request, future.result(), seen)


def assert_still_serving(client_node, wire, grasp3_node):
    """Assert the node is up and plans the default part exactly, like the core."""
    assert grasp3_node.alive()
    response = call_plan(client_node, wire[0], DEFAULT_PART)
    assert response.success, response.message
    best = solve(DEFAULT_PART)
    assert list(response.grasp.edges) == list(best.edges)
    assert response.grasp.rho_con == pytest.approx(best.rho_con, rel=1e-6)   # float32 points
    for g in wire[2]:                 # empty or blank frames are refused: every result has one
        assert g.header.frame_id.strip()


def fuzz(client_node, wire, examples, derandomize=True):
    """
    Run ``examples`` hypothesis batches against the node; give the answers seen, by kind.

    The default run draws the same batches every time (``derandomize``): its counts cannot
    flake. The slow run explores afresh.
    """
    seen = {'planned': 0, 'refused': 0, 'compared exactly': 0}

    @settings(max_examples=examples, deadline=timedelta(seconds=HANG), database=None,
              derandomize=derandomize, suppress_health_check=list(HealthCheck))
    @given(batch=st.lists(requests(), min_size=BATCH, max_size=BATCH))
    def run(batch):
        fuzz_batch(client_node, wire, batch, seen)
    run()
    return seen


@pytest.fixture(scope='module')
def fuzzed(client_node, wire):
    """Fuzz the module's node once (300 batches of 5), for whichever test asks first."""
    return fuzz(client_node, wire, 300)


def test_fuzzed_polygons_on_the_topic_and_the_service(fuzzed):
    # every answer was checked as it came; and the fuzzing was not vacuous: plenty of plans,
    # refusals and bit-exact comparisons
    # (the fixed 1,500 requests: about 100 planned, 1,280 refused, 820 compared bit for bit)
    assert fuzzed['planned'] >= 80 and fuzzed['refused'] >= 500, fuzzed
    assert fuzzed['compared exactly'] >= 500, fuzzed


def test_the_node_survived_the_fuzzing_and_serves_exactly(client_node, wire, grasp3_node,
                                                          fuzzed):
    assert_still_serving(client_node, wire, grasp3_node)
    assert wire[2], 'no topic polygon was planned'


@pytest.mark.slow
def test_ten_thousand_fuzzed_polygons(client_node, wire):
    seen = fuzz(client_node, wire, 2000, derandomize=False)
    assert seen['planned'] + seen['refused'] >= 9000, seen


@pytest.mark.slow
def test_a_100_hz_flood_of_200_vertex_polygons_fails_no_call(client_node, wire, grasp3_node):
    client, pub, grasps = wire
    rng = np.random.default_rng(5)
    t = np.sort(rng.uniform(0, 2 * np.pi, 200))
    r = rng.uniform(0.5, 1.0, 200)
    flood = polygon_msg_from_points(np.c_[r * np.cos(t), r * np.sin(t)], 'flood')
    stop = threading.Event()
    sent = [0]

    def publish():
        next_at = time.monotonic()
        while not stop.is_set():
            pub.publish(flood)
            sent[0] += 1
            next_at += 0.01
            time.sleep(max(0.0, next_at - time.monotonic()))
    publisher = threading.Thread(target=publish, daemon=True)
    before = len(grasps)
    publisher.start()
    try:
        best = solve(DEFAULT_PART)
        calls, end = 0, time.monotonic() + HANG
        while (calls < 50 or sent[0] < 300) and time.monotonic() < end:   # >= 3 s of flood
            response = call_plan(client_node, client, DEFAULT_PART, timeout=HANG)
            assert response.success, response.message
            assert list(response.grasp.edges) == list(best.edges)
            calls += 1
    finally:
        stop.set()
        publisher.join()
    assert calls >= 50 and sent[0] >= 300, (calls, sent[0])
    assert spin_until(client_node, lambda: len(grasps) > before, timeout=HANG)   # it planned
    assert_still_serving(client_node, wire, grasp3_node)
