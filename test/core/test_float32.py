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
Float32 inputs (the ROS messages' ``Point32``) never make a hand fail inside: a fuzz per hand.

Random parts rounded to float32, far from and near the origin, random options: every plan is
made or refused with a :class:`~grasp3_core.Grasp3Error`; none raises anything else (issue 22:
the m-finger force solve refused near-flat sets of float32 parts, "a residual of 1.55e-09").
"""

from grasp3_core import (FingerOptions, FixtureOptions, Grasp3Error, GripperOptions,
                         plan_fingers, plan_fixture, plan_gripper)
from grasp3_core.fingers.forces import nearest_facet, resisting_forces
from grasp3_core.geometry.wrenches import hull_quality
from grasp3_core.grippers.reference import check_parallel, check_three_jaw
import numpy as np
from polygons import random_convex, random_star, regular
import pytest


def _float32_parts(seed, count, sizes=(4, 5, 6, 7, 9)):
    rng = np.random.default_rng(seed)
    for k in range(count):
        n = int(rng.choice(sizes))
        V = random_star(rng, n) if k % 3 else random_convex(rng, n)
        if k % 7 == 0:
            V = regular(n) + rng.normal(scale=1e-3, size=(n, 2))
        V = V * rng.uniform(0.02, 2.0) + rng.uniform(-60, 60, 2) * (k % 2)
        yield V.astype(np.float32).astype(float)


def _plan_or_refuse(plan, V, o):
    try:
        return plan(V, o)
    except Grasp3Error:
        return None


def test_the_reported_finger_request_plans():
    # issue 22: a 5-vertex part, one candidate per edge, m 4, top_k 2, float32 points
    rng = np.random.default_rng(22)
    for _ in range(200):
        V = (regular(5) + rng.normal(scale=0.05, size=(5, 2))) * rng.uniform(0.5, 2)
        V = (V + rng.uniform(-30, 30, 2)).astype(np.float32).astype(float)
        p = plan_fingers(V, FingerOptions(m=4, spacing=1.0, top=2))
        for g in p.grasps:
            assert np.all(g.forces >= 0) and g.forces.sum() > 0


def test_forces_of_near_flat_sets_balance_relative_to_their_size():
    rng = np.random.default_rng(1)
    done = 0
    while done < 400:
        W = rng.normal(size=(int(rng.integers(4, 7)), 3))
        if hull_quality(W) <= 0:
            continue
        nu, off = nearest_facet(W)
        W = W - (off - rng.choice([1e-4, 1e-8, 1e-10, 1e-11])) * nu    # eps down to 1e-11
        eps = hull_quality(W)
        if eps <= 1e-12:
            continue
        f, _, res = resisting_forces(W)
        assert np.all(f >= 0) and f.sum() * eps == pytest.approx(1.0, rel=1e-3)
        done += 1


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_grippers_on_float32_parts_never_fail_inside(hand):
    check = check_parallel if hand == 'parallel' else check_three_jaw
    rng = np.random.default_rng(5)
    for V in _float32_parts(21, 24):
        L = float(np.ptp(V, axis=0).max())
        o = GripperOptions(hand=hand, mu=float(rng.choice([0.2, 0.5, 1.0])), top=2,
                           max_opening=2 * L, max_radius=L,
                           finger_radius=float(rng.choice([0.0, 0.01 * L])))
        p = _plan_or_refuse(plan_gripper, V, o)
        if p is not None and p.best is not None:
            assert check(V, p.best, o) == []


def test_fingers_on_float32_parts_never_fail_inside():
    rng = np.random.default_rng(6)
    for V in _float32_parts(22, 40):
        L = float(np.ptp(V, axis=0).max())
        o = FingerOptions(m=int(rng.integers(4, 7)), spacing=float(rng.choice([0.1, 0.3, 1.0]))
                          * L, top=int(rng.integers(0, 4)))
        p = _plan_or_refuse(plan_fingers, V, o)
        if p is not None:
            assert all(g.epsilon > 0 and np.all(g.forces >= 0) for g in p.grasps)


def test_fixtures_on_float32_parts_never_fail_inside():
    for V in _float32_parts(23, 10, sizes=(4, 5, 6)):
        V = V - V.mean(axis=0)
        V = 0.05 * V / np.abs(V).max() + (0.0, 0.0)
        p = _plan_or_refuse(plan_fixture, V.astype(np.float32).astype(float),
                            FixtureOptions(plate=(8, 8), top=2))
        if p is not None:
            assert all(f.epsilon > 0 for f in p.fixtures)
