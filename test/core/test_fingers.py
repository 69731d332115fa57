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
m fingers on preselected points (paper VI.D): the exact optimiser against the plain reference.

The reference (grasp3_core.fingers.reference) evaluates every m-subset of the candidates; the
branch and bound must reach its optimal epsilon within EPSILON_CERTIFY and report one of its
optimal sets.  Also invariances, forces, candidates and every bad parameter.
"""

import json
import math

from grasp3_core import FingerOptions, FingerPlan, Grasp3Error, plan_fingers
from grasp3_core.errors import (InvalidCandidateError, InvalidFingersError, InvalidKeepOutError,
                                TooFewVerticesError, TooManyCandidatesError)
from grasp3_core.fingers import candidate_wrenches, place_candidates
from grasp3_core.fingers.reference import reference_sets
from grasp3_core.geometry.wrenches import grasp_epsilon
from grasp3_core.polygon import validate_polygon
from grasp3_core.tolerances import EPSILON_CERTIFY, FINGER_CLOSURE_MIN
import numpy as np
from polygons import random_convex, random_star, regular, transform
import pytest


SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
L_SHAPE = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float)


def _perimeter(V):
    V = np.asarray(V, dtype=float)
    return float(np.sum(np.hypot(*(np.roll(V, -1, axis=0) - V).T)))


def _reference(V, o):
    poly = validate_polygon(V)
    return reference_sets(candidate_wrenches(poly, place_candidates(poly, o)), o.m)


def _check_against_reference(V, o):
    plan = plan_fingers(V, o)
    ref = _reference(V, o)
    best = max(ref.values(), default=-math.inf)
    assert plan.certified
    if best <= FINGER_CLOSURE_MIN:
        assert not plan.feasible
        return plan, ref
    assert plan.feasible
    assert abs(plan.best.epsilon - best) <= EPSILON_CERTIFY
    assert ref[plan.best.candidates] >= best - EPSILON_CERTIFY
    return plan, ref


def _parts(seed, count):
    rng = np.random.default_rng(seed)
    return [random_convex(rng, 5) if k % 2 else random_star(rng, 6) for k in range(count)]


# --- the exact optimum against the plain O(k^m) reference ------------------------------------

@pytest.mark.parametrize('m', [4, 5, 6])
def test_branch_and_bound_equals_reference_on_random_parts(m):
    for V in _parts(10 + m, 3):
        _check_against_reference(V, FingerOptions(m=m, spacing=_perimeter(V) / 10))


@pytest.mark.slow
@pytest.mark.parametrize('m', [4, 5, 6])
def test_branch_and_bound_equals_reference_on_many_random_parts(m):
    rng = np.random.default_rng(100 + m)
    for V in _parts(200 + m, 40):
        k = int(rng.integers(m + 1, 13))
        _check_against_reference(V, FingerOptions(m=m, spacing=_perimeter(V) / k))


def test_branch_and_bound_equals_reference_with_ties_on_a_regular_hexagon():
    # symmetric candidates: many optimal sets; the reported one must be among them
    V = regular(6)
    plan, ref = _check_against_reference(V, FingerOptions(m=4, spacing=_perimeter(V) / 12))
    best = max(ref.values())
    tied = sorted(s for s, v in ref.items() if v >= best - EPSILON_CERTIFY)
    assert len(tied) > 1
    assert plan.best.candidates == tied[0]          # ties: the first sorted index tuple


def test_top_k_lists_the_reference_top_values_distinct_and_sorted():
    V = L_SHAPE
    o = FingerOptions(m=4, spacing=_perimeter(V) / 12, top=5)
    plan, ref = _check_against_reference(V, o)
    want = sorted(ref.values(), reverse=True)[:5]
    got = [g.epsilon for g in plan.grasps]
    assert len({g.candidates for g in plan.grasps}) == 5
    assert got == sorted(got, reverse=True)
    assert np.allclose(got, want, atol=EPSILON_CERTIFY)
    assert not plan.truncated


def test_listing_is_cut_at_max_grasps_and_says_truncated():
    o = FingerOptions(m=4, spacing=_perimeter(L_SHAPE) / 12, top=10, max_grasps=3)
    plan = plan_fingers(L_SHAPE, o)
    assert len(plan.grasps) == 3 and plan.truncated


def test_work_bound_gives_an_uncertified_answer_with_an_honest_gap():
    V = _parts(5, 1)[0]
    o = FingerOptions(m=4, spacing=_perimeter(V) / 12)
    best = max(_reference(V, o).values())
    cut = plan_fingers(V, FingerOptions(m=4, spacing=o.spacing, max_evaluations=3))
    assert not cut.certified
    assert cut.gap >= 0
    found = cut.best.epsilon if cut.feasible else 0.0
    assert found + cut.gap >= best - EPSILON_CERTIFY


# --- closed forms, infeasible parts, forces --------------------------------------------------

def test_square_with_one_finger_per_edge_near_the_corners_is_optimal():
    p = plan_fingers(SQUARE, FingerOptions(m=4, spacing=0.25))
    assert p.best.edges == (0, 1, 2, 3)
    # a pinwheel: each contact 1/8 from a corner, all torques of one size
    assert np.allclose(np.abs(p.best.wrenches[:, 2]), 0.375 / math.sqrt(0.5))


def test_candidates_on_two_edges_have_no_form_closure():
    cands = [(0, (x, 0.0)) for x in (0.2, 0.4, 0.6, 0.8)] + [(1, (1.0, y)) for y in (0.3, 0.7)]
    p = plan_fingers(SQUARE, FingerOptions(m=4, candidates=cands))
    assert not p.feasible and p.certified and p.best is None
    assert max(_reference(SQUARE, FingerOptions(m=4, candidates=cands)).values()) <= 0
    assert p.to_dict()['feasible'] is False


def test_a_disk_like_part_with_candidates_only_at_edge_midpoints_has_no_form_closure():
    # midpoints of a regular polygon: every normal line passes the centroid, no torque
    V = regular(8)
    mids = [(i, tuple((V[i] + V[(i + 1) % 8]) / 2)) for i in range(8)]
    p = plan_fingers(V, FingerOptions(m=6, candidates=mids))
    assert not p.feasible


@pytest.mark.parametrize('m', [4, 5, 6])
def test_forces_are_nonnegative_and_resist_the_worst_unit_disturbance(m):
    V = _parts(3, 2)[1]
    p = plan_fingers(V, FingerOptions(m=m, spacing=_perimeter(V) / 14))
    g = p.best
    assert g.forces.shape == (m,) and np.all(g.forces >= 0)
    assert math.isclose(np.linalg.norm(g.disturbance), 1.0, rel_tol=1e-12)
    assert np.allclose(g.forces @ g.wrenches, -g.disturbance, atol=1e-9)
    assert math.isclose(g.forces.sum(), 1.0 / g.epsilon, rel_tol=1e-9)
    # the disturbance is the worst one: no unit direction of the grid is harder
    z = np.random.default_rng(0).normal(size=(2000, 3))
    z /= np.linalg.norm(z, axis=1)[:, None]
    assert (z @ g.wrenches.T).max(axis=1).min() >= g.epsilon - 1e-12
    assert math.isclose((-g.disturbance @ g.wrenches.T).max(), g.epsilon, rel_tol=1e-9)


def test_epsilon_is_the_shared_definition():
    p = plan_fingers(L_SHAPE, FingerOptions(m=5, spacing=0.4))
    e = grasp_epsilon(L_SHAPE, p.best.contacts, p.best.normals, mu=None)
    assert math.isclose(e, p.best.epsilon, rel_tol=1e-12)


# --- invariances -------------------------------------------------------------------------------

@pytest.mark.parametrize('change', ['shift', 'rotate', 'scale', 'roll', 'reverse'])
def test_optimum_is_invariant_under_motions_scaling_and_relabelling(change):
    V = _parts(8, 1)[0]
    spacing = _perimeter(V) / 11
    base = plan_fingers(V, FingerOptions(m=4, spacing=spacing))
    if change == 'shift':
        W, s = transform(V, shift=(123.0, -45.0)), spacing
    elif change == 'rotate':
        W, s = transform(V, angle=1.1), spacing
    elif change == 'scale':
        W, s = transform(V, scale=0.003), spacing * 0.003
    elif change == 'roll':
        W, s = np.roll(V, -2, axis=0), spacing
    else:
        W, s = V[::-1], spacing
    other = plan_fingers(W, FingerOptions(m=4, spacing=s))
    assert other.n_candidates == base.n_candidates
    assert abs(other.best.epsilon - base.best.epsilon) <= EPSILON_CERTIFY


# --- candidates ---------------------------------------------------------------------------------

def test_generated_candidates_avoid_vertices_finger_radius_and_keep_out():
    keep_out = [[[0.4, -0.1], [0.6, -0.1], [0.6, 0.1], [0.4, 0.1]]]
    o = FingerOptions(m=4, spacing=0.05, finger_radius=0.1, keep_out=keep_out)
    p = plan_fingers(SQUARE, o)
    P, E = p.candidate_points, p.candidate_edges
    ends = np.stack((SQUARE[E], SQUARE[(E + 1) % 4]), axis=1)
    assert np.all(np.linalg.norm(P[:, None] - ends, axis=2) >= 0.1)
    bottom = P[E == 0]
    assert not np.any((bottom[:, 0] >= 0.4) & (bottom[:, 0] <= 0.6))
    # one site: 0.1..0.4 of edge 0 -> floor(0.3 / 0.05) = 6 points, cell centres
    left = bottom[bottom[:, 0] < 0.5, 0]
    assert np.allclose(left, 0.1 + 0.025 + 0.05 * np.arange(6))
    assert np.all(np.abs(np.diff(np.sort(left))) >= 0.05 - 1e-12)


def test_explicit_candidates_keep_their_order_and_points():
    cands = [{'edge': 2, 'point': [0.5, 1.0]}, {'edge': 0, 'point': [0.3, 0.0]},
             {'edge': 1, 'point': [1.0, 0.2]}, {'edge': 3, 'point': [0.0, 0.9]},
             {'edge': 0, 'point': [0.8, 0.0]}]
    p = plan_fingers(SQUARE, FingerOptions(m=4, candidates=cands))
    assert p.candidate_edges.tolist() == [2, 0, 1, 3, 0]
    assert np.allclose(p.candidate_points, [c['point'] for c in cands])
    assert p.options.candidates == tuple((c['edge'], tuple(c['point'])) for c in cands)


# --- values and JSON ------------------------------------------------------------------------

def test_plan_is_a_value_with_read_only_arrays_and_json():
    o = FingerOptions(m=4, spacing=0.25, top=2, keep_out=[np.array([[2, 2], [3, 2], [3, 3]])])
    a, b = plan_fingers(SQUARE, o), plan_fingers(SQUARE, o)
    assert isinstance(a, FingerPlan) and a == b
    with pytest.raises(ValueError):
        a.best.contacts[0, 0] = 5.0
    d = json.loads(json.dumps(a.to_dict()))
    assert d['m'] == 4 and d['feasible'] and len(d['contacts']) == 4 and len(d['grasps']) == 2
    assert d['certified'] is True and d['n_candidates'] == 16


# --- bad parameters -------------------------------------------------------------------------

@pytest.mark.parametrize('kw, error, match', [
    ({'m': 3, 'spacing': 0.1}, InvalidFingersError, 'm must be 4, 5 or 6'),
    ({'m': 7, 'spacing': 0.1}, InvalidFingersError, 'm must be 4, 5 or 6'),
    ({'m': True, 'spacing': 0.1}, InvalidFingersError, 'm must be'),
    ({'m': 4.0, 'spacing': 0.1}, InvalidFingersError, 'm must be'),
    ({'m': 4}, InvalidFingersError, 'exactly one of spacing'),
    ({'m': 4, 'spacing': 0.1, 'candidates': []}, InvalidFingersError, 'exactly one'),
    ({'spacing': 0.0}, InvalidFingersError, 'spacing must be finite and > 0'),
    ({'spacing': -1.0}, InvalidFingersError, 'spacing must be'),
    ({'spacing': math.nan}, InvalidFingersError, 'spacing must be'),
    ({'spacing': '0.1'}, InvalidFingersError, 'spacing must be a number'),
    ({'spacing': 0.1, 'finger_radius': -1.0}, InvalidFingersError, 'finger_radius'),
    ({'spacing': 0.1, 'top': -1}, InvalidFingersError, 'top must be'),
    ({'spacing': 0.1, 'max_grasps': 0}, InvalidFingersError, 'max_grasps must be'),
    ({'spacing': 0.1, 'max_candidates': 0}, InvalidFingersError, 'max_candidates must be'),
    ({'spacing': 0.1, 'max_evaluations': 1.5}, InvalidFingersError, 'max_evaluations'),
    ({'spacing': 0.1, 'keep_out': 'x'}, InvalidFingersError, 'keep_out must be a list'),
    ({'spacing': 0.1, 'keep_out': [[[0, 0], [1, 1]]]}, InvalidKeepOutError, 'keep-out polygon 0'),
    ({'spacing': 1e-9}, TooManyCandidatesError, 'more than max_candidates'),
    ({'spacing': 0.1, 'max_candidates': 5}, TooManyCandidatesError, 'max_candidates 5'),
    ({'candidates': 'abc'}, InvalidCandidateError, 'candidates must be a list'),
    ({'candidates': [(0, (0.5,))]}, InvalidCandidateError, 'candidate 0: point must be'),
    ({'candidates': [(-1, (0.5, 0))]}, InvalidCandidateError, 'edge must be a whole number'),
    ({'candidates': [{'edge': 0}]}, InvalidCandidateError, 'exactly the keys'),
    ({'candidates': [(0, (0.5, math.inf))]}, InvalidCandidateError, 'non-finite'),
    ({'candidates': [(9, (0.5, 0))]}, InvalidCandidateError, 'edge 9 does not exist'),
    ({'candidates': [(0, (0.5, 0.1))]}, InvalidCandidateError, 'is not on edge 0'),
    ({'candidates': [(0, (0.0, 0.0))]}, InvalidCandidateError, 'not inside edge 0'),
    ({'candidates': [(0, (1.5, 0.0))]}, InvalidCandidateError, 'not inside edge 0'),
    ({'candidates': [(0, (0.05, 0.0))], 'finger_radius': 0.1}, InvalidCandidateError,
     'forbidden'),
    ({'candidates': [(0, (0.5, 0.0))], 'keep_out': [[[0.4, -1], [0.6, -1], [0.5, 1]]]},
     InvalidCandidateError, 'forbidden'),
    ({'candidates': [(0, (0.5, 0.0)), (0, (0.5, 0.0))]}, InvalidCandidateError,
     'candidates 0 and 1 are the same point'),
    ({'candidates': [(0, (0.5, 0.0))] * 3, 'max_candidates': 2}, TooManyCandidatesError,
     '3 candidates'),
])
def test_every_bad_parameter_is_a_specific_error(kw, error, match):
    with pytest.raises(error, match=match) as info:
        plan_fingers(SQUARE, FingerOptions(**kw))
    assert isinstance(info.value, Grasp3Error) and 'np.' not in str(info.value)


def test_a_bad_polygon_is_a_polygon_error():
    with pytest.raises(TooFewVerticesError):
        plan_fingers([[0, 0], [1, 0]], FingerOptions(spacing=0.1))


def test_fewer_candidates_than_fingers_is_infeasible_not_an_error():
    p = plan_fingers(SQUARE, FingerOptions(m=6, candidates=[(0, (0.5, 0.0)), (1, (1.0, 0.5))]))
    assert not p.feasible and p.certified
