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

"""Located grasps: each hand's plan moved into the pose, checked, equal to planning there."""

import json
import math

from grasp3_core import (Catalogue, CatalogueError, FingerOptions, FixtureOptions,
                         GripperOptions, plan, plan_gripper, PlanOptions)
from grasp3_core.catalogue import FORMAT_VERSION, Pose
from grasp3_core.catalogue.shape import nearest, segments_of
from grasp3_core.errors import Grasp3Error, InvalidParameterError, InvalidPolygonError
import numpy as np
import parts
import pytest

#: A pentagon-like part with grasps for every hand (metres).
PART = np.array([[0.0, 0.0], [0.06, -0.005], [0.075, 0.04], [0.035, 0.07], [-0.01, 0.045]])
HANDS = {'three-finger': PlanOptions(top=3), 'parallel': GripperOptions(hand='parallel'),
         'three-jaw': GripperOptions(hand='three-jaw', max_radius=0.06),
         'fingers': FingerOptions(m=4, spacing=0.01),
         'fixture': FixtureOptions(plate=(8, 8), top=2)}


@pytest.fixture(scope='module')
def catalogue():
    return Catalogue.build({'part': PART}, HANDS, allow_flip=True)


def _seen(pose):
    V = parts.move(PART, pose.x, pose.y, pose.theta, pose.flipped)
    return V[::-1] if pose.flipped else V


def _on_outline(points, V):
    return nearest(np.asarray(points, dtype=float).reshape(-1, 2), segments_of(V))[0].max()


@pytest.mark.parametrize('flipped', [False, True])
def test_three_finger_grasps_move_with_the_part_and_equal_a_plan_on_it(catalogue, flipped):
    pose = Pose(0.4, -0.2, 2.1, flipped)
    seen = _seen(pose)
    loc = catalogue.locate(seen)
    g, stored = loc.grasps['three-finger'], catalogue['part'].plans['three-finger']
    assert np.allclose(g['contacts'], pose.apply(stored['contacts']), atol=1e-12)
    assert np.allclose(g['normals'], pose.apply_vectors(stored['normals']), atol=1e-12)
    assert np.allclose(g['center'], pose.apply(stored['center']), atol=1e-12)
    assert g['forces'] == stored['forces'] and g['edges'] == stored['edges']
    assert g['check']['within_tolerance'] and g['check']['force_closure']
    assert g['check']['observed'] and g['check']['normal_error'] < 1e-9
    assert all(e['check']['force_closure'] for e in g['grasps'])
    # planning once on the model is planning on the part where it lies
    assert plan(seen).best.rho_con == pytest.approx(g['rho_con'], abs=1e-12)
    assert _on_outline(g['contacts'], seen) < 1e-12


@pytest.mark.parametrize('hand', ['parallel', 'three-jaw'])
@pytest.mark.parametrize('flipped', [False, True])
def test_gripper_poses_move_with_the_part(catalogue, hand, flipped):
    pose = Pose(-0.1, 0.3, -0.8, flipped)
    seen = _seen(pose)
    g = catalogue.locate(seen).grasps[hand]
    assert g['feasible'] and g['check']['within_tolerance']
    direct = plan_gripper(seen, HANDS[hand])
    assert direct.best.epsilon == pytest.approx(g['epsilon'], rel=1e-9)
    gp = g['gripper_pose']
    assert gp['x_axis'] == pytest.approx([math.cos(gp['yaw']), math.sin(gp['yaw'])], abs=1e-12)
    assert _on_outline(g['contacts'], seen) < 1e-12
    closing = np.asarray(g['closing'])
    assert closing[0] == pytest.approx(gp['x_axis'], abs=1e-12)        # jaw 1 closes along x
    if hand == 'three-jaw':
        # jaws counter-clockwise around the chuck, whatever the reflection did
        a = [math.atan2(*(np.asarray(c) - gp['position'])[::-1]) for c in g['contacts']]
        turns = [math.remainder(a[(k + 1) % 3] - a[k], 2 * math.pi) for k in range(3)]
        assert all(t > 0 for t in turns)
        lo, hi = g['theta_arc']
        assert lo <= gp['yaw'] + 1e-9 <= hi + 2e-9 or lo - 1e-9 <= gp['yaw'] <= hi + 1e-9


def test_finger_contacts_and_disturbance_move_with_the_part(catalogue):
    for flipped in (False, True):
        pose = Pose(0.05, 0.05, 1.0, flipped)
        g = catalogue.locate(_seen(pose)).grasps['fingers']
        stored = catalogue['part'].plans['fingers']
        assert _on_outline(g['contacts'], _seen(pose)) < 1e-12
        assert np.allclose(g['disturbance'][:2], pose.apply_vectors(stored['disturbance'][:2]))
        assert g['disturbance'][2] == pytest.approx(
            -stored['disturbance'][2] if flipped else stored['disturbance'][2])


def test_fixtures_stay_on_the_plate_with_the_transfer_from_where_the_part_lies(catalogue):
    pose = Pose(1.0, 2.0, 0.6)
    g = catalogue.locate(_seen(pose)).grasps['fixture']
    assert g['fixtures']
    for f in g['fixtures']:
        t = Pose(**f['transfer'])
        on_plate = Pose(f['pose']['x'], f['pose']['y'], f['pose']['theta'])
        assert np.allclose(t.apply(_seen(pose)), on_plate.apply(PART), atol=1e-12)
        assert _on_outline(f['contacts_observed'], _seen(pose)) < 1e-12
        assert np.allclose(t.apply(f['contacts_observed']), f['contacts'], atol=1e-12)
        assert f['check']['within_tolerance']


def test_a_noisy_observation_checks_the_grasps_on_what_was_seen(catalogue):
    rng = np.random.default_rng(2)
    pose = Pose(0.2, 0.1, 0.3)
    seen = parts.move(parts.noisy_outline(PART, rng, noise=0.0005), pose.x, pose.y,
                      pose.theta)
    loc = catalogue.locate(seen)
    tol = loc.score.tolerance
    for hand, g in loc.grasps.items():
        entries = g['fixtures'] if hand == 'fixture' else [g]
        for e in entries:
            pts = e['contacts_observed'] if hand == 'fixture' else e['contacts']
            assert e['check']['max_distance'] == pytest.approx(_on_outline(pts, seen))
            assert e['check']['within_tolerance'] == (e['check']['max_distance'] <= tol)


def test_plan_unknown_plans_the_observation_itself(catalogue):
    tri = [[0.0, 0.0], [0.3, 0.0], [0.1, 0.2]]
    loc = catalogue.locate(tri, plan_unknown=True)
    assert loc.part is None and loc.planned_on == 'observation'
    assert loc.grasps['three-finger'] == plan(tri, HANDS['three-finger']).to_dict()
    assert set(loc.grasps) == set(HANDS)


#: DESIGN.md's contract of ``grasp3 locate --json`` (Known parts) and the documented extras.
CONTRACT = {'part': (str, type(None)), 'score': (dict, type(None)), 'pose': (dict, type(None)),
            'equivalent_poses': list, 'grasps': dict, 'candidates': list,
            'planned_on': (str, type(None)), 'outline': (list, type(None)), 'n_models': int}
SCORE = ('cost', 'rms', 'inliers', 'coverage', 'max_gap', 'noise', 'tolerance', 'median',
         'margin', 'pose_margin')


def test_the_json_answer_holds_the_contract(catalogue):
    out = json.loads(json.dumps(catalogue.locate(_seen(Pose(0.1, 0.2, 0.3))).to_dict()))
    assert set(out) == set(CONTRACT)
    for key, kind in CONTRACT.items():
        assert isinstance(out[key], kind), key
    assert set(out['pose']) == {'x', 'y', 'theta', 'flipped'}
    assert set(out['score']) == set(SCORE)
    assert set(out['grasps']) == set(HANDS)
    none = json.loads(json.dumps(catalogue.locate([[0, 0], [9, 0], [0, 1]]).to_dict()))
    assert none['part'] is None and none['pose'] is None and none['grasps'] == {}


def test_the_catalogue_file_round_trips(catalogue):
    text = json.dumps(catalogue.to_dict())
    again = Catalogue.from_dict(json.loads(text))
    assert json.dumps(again.to_dict()) == text
    assert again['part'] == catalogue['part']
    seen = _seen(Pose(0.3, 0.3, 0.3, True))
    a, b = catalogue.locate(seen), again.locate(seen)
    assert a == b and a.to_dict() == b.to_dict()
    data = json.loads(text)
    assert data['format'] == 'grasp3-catalogue' and data['version'] == FORMAT_VERSION


def _broken(catalogue, change):
    data = json.loads(json.dumps(catalogue.to_dict()))
    change(data)
    return data


@pytest.mark.parametrize('change, message', [
    (lambda d: d.update(format='other'), 'not a grasp3 catalogue'),
    (lambda d: d.update(version=FORMAT_VERSION + 1), 'newer than this grasp3 reads'),
    (lambda d: d.update(version='1'), 'whole number'),
    (lambda d: d.pop('models'), '"models" must be a JSON list'),
    (lambda d: d['models'][0].pop('symmetry'), 'model part: "symmetry"'),
    (lambda d: d['models'][0]['symmetry'][0].update(theta=0.5), 'start with the identity'),
    (lambda d: d['models'][0]['symmetry'].append({'x': 'a', 'y': 0, 'theta': 0}),
     'finite numbers'),
    (lambda d: d['models'][0]['plans'].pop('fixture'), 'plans for'),
    (lambda d: d['hands'].update(gear={}), 'unknown hand'),
    (lambda d: d['hands']['parallel'].update(mu=-1), 'mu'),
    (lambda d: d['hands']['fixture'].update(plates=3), "unknown option 'plates'"),
    (lambda d: (d.update(allow_flip=False), d['models'][0]['symmetry'].append(
        {'x': 0, 'y': 0, 'theta': 0, 'flipped': True})), 'does not allow flips'),
])
def test_a_bad_catalogue_file_is_one_specific_error(catalogue, change, message):
    with pytest.raises(Grasp3Error, match=message) as info:
        Catalogue.from_dict(_broken(catalogue, change))
    assert isinstance(info.value, (CatalogueError, InvalidParameterError))


def test_a_bad_outline_in_the_file_names_the_model(catalogue):
    data = _broken(catalogue, lambda d: d['models'][0].update(vertices=[[0, 0], [1, 1], [1, 0],
                                                                        [0, 1]]))
    with pytest.raises(InvalidPolygonError, match='catalogue: model part: edges'):
        Catalogue.from_dict(data)


def test_vertices_of_plain_json_numbers_load_fast_and_anything_else_as_checked():
    from grasp3_core.catalogue.model import _json_vertices
    assert isinstance(_json_vertices([[0, 1.5], [2, 3]]), np.ndarray)
    for other in ([[0, True], [1, 0], [0, 1]], [[0, '1'], [1, 0], [0, 1]], [[0, 10 ** 400]],
                  [[0, 1, 2]], 'text'):
        assert _json_vertices(other) is other      # validate_polygon's own messages
