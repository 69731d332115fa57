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

"""Grasp metrics of three normals (paper, section II), checked against their definitions."""

import math

from grasp3_core.geometry.metrics import (alpha_max_of_angles, equilibrium_forces, gaps_of_angles,
                                          rho_con_of_alpha, rho_max_of_alpha)
from hypothesis import assume, given, settings, strategies as st
import numpy as np
import pytest

TWO_PI = 2 * math.pi
angles3 = st.tuples(*[st.floats(0, TWO_PI, exclude_max=True)] * 3)


def unit(a):
    return np.array([math.cos(a), math.sin(a)])


@st.composite
def closing_angles(draw):
    """Angles of a force-closure triple: every gap at most pi - 1e-6."""
    a = draw(st.floats(0, TWO_PI, exclude_max=True))
    lo, hi = 1e-6, math.pi - 1e-6
    g1, g2 = draw(st.floats(lo, hi)), draw(st.floats(lo, hi))
    if g1 + g2 < math.pi + 1e-6:  # reflect so that the third gap is below pi too
        g1, g2 = math.pi - g1, math.pi - g2
    assume(g1 + g2 >= math.pi + 1e-6)
    return (a, (a + g1) % TWO_PI, (a + g1 + g2) % TWO_PI)


def normals_of(t):
    return np.array([unit(a) for a in t])


def residual_radius_con(Q):
    """Distance from 0 to the boundary of the triangle conv(q1, q2, q3) (0 inside)."""
    d = []
    for i, j in ((0, 1), (1, 2), (2, 0)):
        e = Q[j] - Q[i]
        d.append(abs(Q[i][0] * e[1] - Q[i][1] * e[0]) / np.hypot(*e))
    return min(d)


def residual_radius_max(Q):
    """Distance from 0 to the boundary of the zonotope sum_i [0, q_i] (forces in [0, 1])."""
    dist = []
    for g in Q:
        for m in (np.array([-g[1], g[0]]), np.array([g[1], -g[0]])):
            dist.append(sum(max(0.0, float(m @ q)) for q in Q))  # support function h(m)
    return min(dist)


def test_equilateral_normals_are_optimal():
    t = (0.3, 0.3 + TWO_PI / 3, 0.3 + 2 * TWO_PI / 3)
    alpha = float(alpha_max_of_angles(*t))
    assert alpha == pytest.approx(TWO_PI / 3)
    assert float(rho_con_of_alpha(alpha)) == pytest.approx(0.5)
    assert float(rho_max_of_alpha(alpha)) == pytest.approx(math.sqrt(3) / 2)
    np.testing.assert_allclose(equilibrium_forces(np.array([unit(a) for a in t])),
                               [1 / 3] * 3, atol=1e-12)


@pytest.mark.parametrize('alpha', [math.pi, math.pi + 0.1, 1.9 * math.pi])
def test_no_force_closure_has_zero_radii(alpha):
    assert float(rho_con_of_alpha(alpha)) == 0.0
    assert float(rho_max_of_alpha(alpha)) == 0.0


def test_radii_decrease_in_alpha_max_on_the_feasible_range():
    a = np.linspace(TWO_PI / 3, math.pi - 1e-9, 200)
    assert np.all(np.diff(rho_con_of_alpha(a)) < 0)
    assert np.all(np.diff(rho_max_of_alpha(a)) < 0)


@settings(max_examples=100, deadline=None)
@given(angles3)
def test_gaps_partition_the_circle(t):
    g = gaps_of_angles(*t)
    assert g.shape == (3,)
    assert np.all(g >= 0)
    assert g.sum() == pytest.approx(TWO_PI)
    assert float(alpha_max_of_angles(*t)) >= TWO_PI / 3 - 1e-12
    shifted = [(a + 1.234) % TWO_PI for a in t]
    assert float(alpha_max_of_angles(*shifted)) == pytest.approx(float(alpha_max_of_angles(*t)))


@settings(max_examples=100, deadline=None)
@given(closing_angles())
def test_rho_con_is_the_disk_in_the_triangle_of_normals(t):
    Q = normals_of(t)
    rho = float(rho_con_of_alpha(alpha_max_of_angles(*t)))
    assert rho == pytest.approx(residual_radius_con(Q), abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(closing_angles())
def test_rho_max_is_the_disk_in_the_zonotope_of_normals(t):
    Q = normals_of(t)
    rho = float(rho_max_of_alpha(alpha_max_of_angles(*t)))
    assert rho == pytest.approx(residual_radius_max(Q), abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(closing_angles())
def test_equilibrium_forces_balance_are_non_negative_and_unique(t):
    Q = normals_of(t)
    f = equilibrium_forces(Q)
    assert np.all(f >= 0) and f.sum() == pytest.approx(1.0, abs=1e-12)
    assert np.hypot(*(f @ Q)) <= 1e-9
    # the null space of the 2x3 matrix [q1 q2 q3] is one-dimensional
    _, s, vt = np.linalg.svd(Q.T)
    null = vt[-1] / vt[-1].sum()
    np.testing.assert_allclose(f, null, atol=1e-6)


def test_forces_do_not_depend_on_the_order_of_the_normals():
    Q = np.array([unit(a) for a in (0.1, 2.5, 4.4)])
    f = equilibrium_forces(Q)
    perm = [2, 0, 1]
    np.testing.assert_allclose(equilibrium_forces(Q[perm]), f[perm], atol=1e-15)
    np.testing.assert_allclose(equilibrium_forces(Q[::-1]), f[::-1], atol=1e-15)


def test_metric_functions_are_vectorised():
    a = np.array([0.0, 0.0])
    b = np.array([TWO_PI / 3, 1.0])
    c = np.array([2 * TWO_PI / 3, 2.0])
    alpha = alpha_max_of_angles(a, b, c)
    assert alpha.shape == (2,)
    assert alpha[0] == pytest.approx(TWO_PI / 3)
    assert alpha[1] == pytest.approx(TWO_PI - 2.0)
    assert rho_con_of_alpha(alpha)[1] == 0.0
