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
Grippers (paper VI.E): the exact planners against plain references, invariances, clearance.

The references (grasp3_core.grippers.reference) try every edge pair or triple on a dense
grid and check every rule with shapely; the certified planners must reach at least their
best and their answers must pass those checks.  Inputs are small (the references are slow).
"""

import math

from grasp3_core import (Grasp3Error, GripperOptions, InvalidGripperError,
                         InvalidParameterError, plan_gripper, UnknownHandError)
from grasp3_core.errors import TooFewVerticesError
from grasp3_core.geometry.wrenches import grasp_epsilon
from grasp3_core.grippers.reference import (check_parallel, check_three_jaw, reference_parallel,
                                            reference_three_jaw)
from grasp3_core.tolerances import EPSILON_CERTIFY
import numpy as np
from polygons import random_convex, random_star, regular, transform
import pytest
import shapely


SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
NOTCHED = np.array([[0, 0], [1, 0], [1, 1], [0.55, 1], [0.55, 0.5], [0.45, 0.5], [0.45, 1],
                    [0, 1]], dtype=float)
CHECK = {'parallel': check_parallel, 'three-jaw': check_three_jaw}


def _options(hand, **kw):
    base = {'hand': hand, 'mu': 0.5, 'max_opening': 1.6, 'max_radius': 1.0}
    base.update(kw)
    return GripperOptions(**base)


def _reference(V, o):
    if o.hand == 'parallel':
        return reference_parallel(V, o, samples=12)
    return reference_three_jaw(V, o, samples=240)


def _parts(seed, count):
    rng = np.random.default_rng(seed)
    return [random_convex(rng, 6) if k % 2 else random_star(rng, 7) for k in range(count)]


# --- closed forms ----------------------------------------------------------------------------

def test_a_square_squeezed_across_its_middle_has_the_closed_form_epsilon():
    # wrenches (+/- s, c, ...) of a symmetric tetrahedron: 1 / sqrt(1/s^2 + 1/c^2 + 1/(h s)^2)
    p = plan_gripper(SQUARE, _options('parallel'))
    s, c = math.sin(math.atan(0.5)), math.cos(math.atan(0.5))
    h = 0.5 / math.sqrt(0.5)
    assert p.best.epsilon == pytest.approx(1 / math.sqrt(1 / s**2 + 1 / c**2 + 1 / (h * s)**2),
                                           abs=EPSILON_CERTIFY)
    assert p.best.opening == pytest.approx(1.0)
    assert p.certified and p.best.margins == pytest.approx([math.atan(0.5)] * 2)


def test_the_pose_follows_rep103_jaw1_on_the_lower_edge_closing_along_x():
    p = plan_gripper(SQUARE, _options('parallel'))
    g = p.best
    assert g.edges[0] < g.edges[1]
    assert g.x_axis @ (g.contacts[1] - g.contacts[0]) == pytest.approx(g.opening)
    assert g.position == pytest.approx(g.contacts.mean(axis=0))


def test_a_regular_hexagon_in_a_three_jaw_chuck_is_held_on_alternate_edges_concurrently():
    p = plan_gripper(regular(6), _options('three-jaw'))
    g = p.best
    assert sorted(np.diff(g.edges) % 6) == [2, 2]
    assert g.rho_con == pytest.approx(0.5)
    assert g.position == pytest.approx([0, 0], abs=1e-9)
    assert g.opening == pytest.approx(math.cos(math.pi / 6))


# --- exact against the references ------------------------------------------------------------

@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
@pytest.mark.parametrize('radius', [0.0, 0.03])
def test_the_certified_optimum_reaches_the_dense_reference_and_passes_every_rule(hand, radius):
    for V in _parts(5 + int(radius * 100), 6):
        o = _options(hand, finger_radius=radius, min_opening=0.2, min_radius=0.1)
        p = plan_gripper(V, o)
        ref = _reference(V, o)
        assert p.certified
        if ref is not None:
            assert p.best is not None and p.best.epsilon >= ref.epsilon - 1e-12
        if p.best is not None:
            assert CHECK[hand](V, p.best, o) == []
            assert p.best.epsilon > 0 and np.all(p.best.margins > 0)


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_every_listed_grasp_passes_every_rule_and_they_are_distinct(hand):
    V = _parts(11, 1)[0]
    o = _options(hand, top=5)
    p = plan_gripper(V, o)
    assert p.grasps and p.grasps[0].epsilon == pytest.approx(p.best.epsilon, abs=1e-9)
    assert len({g.edges for g in p.grasps}) == len(p.grasps)
    assert [g.epsilon for g in p.grasps] == sorted((g.epsilon for g in p.grasps), reverse=True)
    for g in p.grasps:
        assert CHECK[hand](V, g, o) == []


def test_the_listing_obeys_max_grasps():
    p = plan_gripper(regular(12), _options('parallel', top=5, max_grasps=2, max_opening=2.5))
    assert len(p.grasps) == 2 and p.truncated


# --- invariances ------------------------------------------------------------------------------

@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
def test_epsilon_is_invariant_under_motion_scale_orientation_and_relabelling(hand):
    V = _parts(21, 2)[1]
    o = _options(hand)
    e0 = plan_gripper(V, o).best.epsilon
    moved = ((transform(V, angle=0.7, shift=(3.0, -2.0)), 1.0), (transform(V, scale=1e-3), 1e-3),
             (V[::-1], 1.0), (np.roll(V, 3, axis=0), 1.0))
    for W, scale in moved:
        oo = _options(hand, max_opening=1.6 * scale, max_radius=1.0 * scale)
        assert plan_gripper(W, oo).best.epsilon == pytest.approx(e0, abs=2 * EPSILON_CERTIFY)


# --- approach paths ----------------------------------------------------------------------------

def test_a_fingertip_wider_than_a_notch_never_reaches_into_it():
    # the notch bottom (edge 4, y = 0.5) faces the base: only a thin finger gets down there
    wide = _options('parallel', finger_radius=0.06, top=20)
    for g in plan_gripper(NOTCHED, wide).grasps:
        assert 4 not in g.edges
        assert check_parallel(NOTCHED, g, wide) == []
    thin = _options('parallel', finger_radius=0.02, top=20)
    grasps = plan_gripper(NOTCHED, thin).grasps
    assert any(4 in g.edges for g in grasps)
    assert all(check_parallel(NOTCHED, g, thin) == [] for g in grasps)


def test_the_squeezed_chord_stays_inside_a_notched_part():
    notch = shapely.box(0.45, 0.5, 0.55, 1.0)
    o = _options('parallel', top=30)
    grasps = plan_gripper(NOTCHED, o).grasps
    across = [g for g in grasps if g.edges == (1, 7)]      # side to side: below the notch only
    assert across and all(g.contacts[:, 1].max() < 0.5 for g in across)
    for g in grasps:
        assert check_parallel(NOTCHED, g, o) == []
        assert not shapely.LineString(g.contacts).crosses(notch)


def test_a_part_wider_than_the_gripper_has_no_grasp():
    p = plan_gripper(SQUARE, _options('parallel', max_opening=0.5))
    assert p.best is None and not p.feasible and p.to_dict()['feasible'] is False


# --- shared epsilon ------------------------------------------------------------------------------

def test_gripper_epsilon_is_the_shared_definition():
    g = plan_gripper(SQUARE, _options('parallel')).best
    assert g.epsilon == pytest.approx(grasp_epsilon(SQUARE, g.contacts, g.normals, 0.5),
                                      abs=1e-12)


# --- bad parameters ------------------------------------------------------------------------------

@pytest.mark.parametrize('kw, error, text', [
    ({'mu': 0.0}, InvalidGripperError, 'mu must be finite and > 0'),
    ({'mu': -1.0}, InvalidGripperError, 'mu'),
    ({'mu': float('nan')}, InvalidGripperError, 'mu'),
    ({'mu': None}, InvalidGripperError, 'mu must be a number'),
    ({'hand': 'claw'}, UnknownHandError, 'unknown hand'),
    ({'finger_radius': -0.1}, InvalidGripperError, 'finger_radius'),
    ({'min_opening': 0.5, 'max_opening': 0.1}, InvalidGripperError, 'larger than'),
    ({'max_opening': 0.0}, InvalidGripperError, 'max_opening'),
    ({'max_radius': float('inf')}, InvalidGripperError, 'max_radius'),
    ({'min_radius': 2.0, 'max_radius': 1.0}, InvalidGripperError, 'larger than'),
    ({'top': True}, InvalidParameterError, 'top'),
    ({'max_grasps': 0}, InvalidParameterError, 'max_grasps'),
])
def test_every_bad_parameter_is_a_specific_error(kw, error, text):
    with pytest.raises(error, match=text) as info:
        plan_gripper(SQUARE, GripperOptions(**kw))
    assert isinstance(info.value, Grasp3Error) and 'np.' not in str(info.value)


def test_a_bad_polygon_is_the_polygon_error():
    with pytest.raises(TooFewVerticesError):
        plan_gripper([[0, 0], [1, 0]], GripperOptions())
