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
Modular fixtures (paper VI.F): the complete search against the brute reference, every contact.

The brute reference (grasp3_core.fixtures.reference) tries every edge triple x every hole
triple of the plate and every clamp hole and direction; the complete search must find exactly
the same fixture classes.  Every listed fixture is then checked on its own with shapely:
tangency, open edge interiors, no overlap, inside the plate, travel in range, epsilon > 0.
"""

import math

from grasp3_core import (FixtureOptions, Grasp3Error, InvalidFixtureError,
                         InvalidParameterError, plan_fixture)
from grasp3_core.errors import TooFewVerticesError
from grasp3_core.fixtures._part import part_of
from grasp3_core.fixtures.clamp import check_clamps, clamp_candidates
from grasp3_core.fixtures.closure import clamp_edges
from grasp3_core.fixtures.planner import plate_of
from grasp3_core.fixtures.poses import solve_poses
from grasp3_core.fixtures.reference import brute_fixtures
from grasp3_core.fixtures.search import search_fixtures
from grasp3_core.geometry.wrenches import grasp_epsilon
from grasp3_core.polygon import validate_polygon
from grasp3_core.tolerances import EPSILON_TIE, FIXTURE_EPSILON_MIN
import numpy as np
import polygons as pg
from polygons import transform
import pytest
import shapely

#: A unit-pitch plate (the model is scale-free): small enough for the brute reference.
SMALL = {'pitch': 1.0, 'pin_radius': 0.2, 'clamp_travel': 1.5, 'clamp_radius': 0.4}
TRIANGLE = [[0, 0], [2.3, 0.2], [0.9, 1.9]]
QUAD = [[0, 0], [2.2, 0.3], [1.9, 1.8], [0.3, 1.5]]
RECT = [[0, 0], [2, 0], [2, 1], [0, 1]]
L_SHAPE = [[0, 0], [3, 0], [3, 1], [1.2, 1], [1.2, 2.6], [0, 2.6]]
#: Fits on any plate, but its diameter plus two pin radii is below the pitch: no two holes
#: can both touch it, so no three locators do (docs/fixtures.md, "A part with no fixture").
TINY = [[0, 0], [0.3, 0], [0.1, 0.25]]


def _classes(catalogue):
    return [(key, round(angle, 6), round(rec.epsilon, 9))
            for key, angle, rec in catalogue.records()]


def _both(vertices, plate):
    o = FixtureOptions(plate=plate, **SMALL)
    part = part_of(validate_polygon(vertices), o)
    found = search_fixtures(part, plate_of(part, o), 10 ** 9)
    return found, brute_fixtures(part, plate_of(part, o))


@pytest.mark.parametrize('vertices', [RECT, QUAD], ids=['rectangle', 'quad'])
def test_complete_search_equals_brute_reference(vertices):
    found, brute = _both(vertices, (5, 4))
    assert found.complete
    assert brute.count > 0
    assert _classes(found.catalogue) == _classes(brute)


@pytest.mark.slow
@pytest.mark.parametrize('vertices', [TRIANGLE, QUAD, RECT, L_SHAPE,
                                      [[0, 0], [2.5, -0.4], [3.4, 1.5], [1.7, 3.0], [-0.3, 1.8]]],
                         ids=['triangle', 'quad', 'rectangle', 'L', 'pentagon'])
def test_complete_search_equals_brute_reference_6x6(vertices):
    found, brute = _both(vertices, (6, 6))
    assert found.complete and brute.count > 0
    assert _classes(found.catalogue) == _classes(brute)


def test_unfixturable_part_has_no_fixture_and_says_so():
    found, brute = _both(TINY, (5, 5))
    assert brute.count == 0 and found.catalogue.count == 0 and found.complete
    p = plan_fixture(TINY, FixtureOptions(plate=(5, 5), **SMALL))
    assert not p.feasible and p.complete and p.count == 0 and p.best is None
    assert p.to_dict()['fixtures'] == []


def _check_fixture(f, vertices, o):
    """Check one listed fixture with shapely, independently of the planner's predicates."""
    d, r, W, H = o.pitch, o.pin_radius, o.plate[0], o.plate[1]
    tol = 1e-7 * d
    x, y, th = f.pose
    R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    placed = np.asarray(vertices, float) @ R.T + [x, y]
    assert np.allclose(placed, f.vertices)
    part = shapely.Polygon(placed)
    lo, hi = np.array([-d / 2, -d / 2]), np.array([(W - 0.5) * d, (H - 0.5) * d])
    assert np.all(placed >= lo - tol) and np.all(placed <= hi + tol)
    n = len(placed)
    holes = [*f.locator_holes, f.clamp_hole]
    assert len({tuple(h) for h in holes}) == 4
    assert all(0 <= h[0] < W and 0 <= h[1] < H for h in holes)
    u = np.asarray(f.clamp_direction, float)
    assert 0 <= f.travel <= o.clamp_travel + tol
    tip = d * np.asarray(f.clamp_hole, float) + f.travel * u
    centres = [d * np.asarray(h, float) for h in f.locator_holes] + [tip]
    for q, (e, centre) in enumerate(zip([*f.locator_edges, f.clamp_edge], centres)):
        a, b = placed[e], placed[(e + 1) % n]
        edge = shapely.LineString([a, b])
        assert abs(edge.distance(shapely.Point(centre)) - r) < tol       # tangent
        t = np.dot(centre - a, b - a) / np.dot(b - a, b - a)
        assert 0 < t < 1                                                   # open interior
        foot = a + t * (b - a)
        assert np.allclose(f.contacts[q], foot, atol=tol)
        inward = shapely.Point(foot + 1e-6 * d * f.normals[q])
        assert part.contains(inward)                                       # inner normal
        assert not part.contains(shapely.Point(centre))
        assert part.exterior.distance(shapely.Point(centre)) > r - tol    # no overlap
    assert np.dot(u, f.normals[3]) > 0                                     # pushes into it
    body = shapely.Point(d * np.asarray(f.clamp_hole, float))
    assert not part.contains(body) and part.exterior.distance(body) > o.clamp_radius - tol
    plunger = shapely.LineString([d * np.asarray(f.clamp_hole, float), tip])
    assert part.exterior.distance(plunger) > r - tol and not part.intersects(
        shapely.Point(d * np.asarray(f.clamp_hole, float)))
    eps = grasp_epsilon(placed, f.contacts, f.normals, None)
    assert eps > 0 and abs(eps - f.epsilon) < 1e-9


@pytest.mark.parametrize('vertices', [TRIANGLE, QUAD, L_SHAPE], ids=['triangle', 'quad', 'L'])
def test_every_listed_fixture_checks_out(vertices):
    o = FixtureOptions(plate=(7, 7), top=40, **SMALL)
    p = plan_fixture(vertices, o)
    assert p.feasible and p.complete and len(p.fixtures) == min(40, p.count)
    eps = [f.epsilon for f in p.fixtures]
    # best first by the tie rule: epsilon within EPSILON_TIE of each other is a tie
    assert all(b <= a + EPSILON_TIE for a, b in zip(eps, eps[1:]))
    for f in p.fixtures:
        _check_fixture(f, vertices, o)


def _signature(p):
    return p.count, [round(f.epsilon, 7) for f in p.fixtures]


def test_input_pose_and_labelling_do_not_change_the_fixtures():
    o = FixtureOptions(plate=(7, 7), top=1000, **SMALL)
    base = _signature(plan_fixture(QUAD, o))
    V = np.asarray(QUAD, float)
    moved = transform(V, angle=0.7, shift=(123.0, -45.0))
    assert _signature(plan_fixture(moved, o)) == base
    assert _signature(plan_fixture(V[::-1], o)) == base                   # other orientation
    assert _signature(plan_fixture(np.roll(V, 2, axis=0), o)) == base     # relabelled
    assert _signature(plan_fixture(V @ [[0, -1], [1, 0]], o)) == base     # turned 90 degrees


def test_scaling_the_whole_request_scales_the_answer():
    o = FixtureOptions(plate=(7, 7), top=5, **SMALL)
    k = 0.025
    small = FixtureOptions(plate=(7, 7), top=5, **{key: v * k for key, v in SMALL.items()})
    a, b = plan_fixture(QUAD, o), plan_fixture(np.asarray(QUAD) * k, small)
    assert _signature(a) == _signature(b)
    assert np.allclose(a.best.contacts * k, b.best.contacts)


def test_rectilinear_part_is_fixtured_also_axis_aligned():
    """
    A rectilinear part has fixtures, among them axis-aligned ones (the paper's easy case).

    Turned by a multiple of 90 degrees its edges are axis-parallel, so the clamp pushes
    exactly along an edge normal; turned otherwise it is held too (the clamp's push only needs
    a positive component along the normal: docs/fixtures.md, "Clamp").
    """
    o = FixtureOptions(plate=(8, 8), top=1000, **SMALL)
    p = plan_fixture(L_SHAPE, o)
    assert p.feasible and p.complete and len(p.fixtures) == p.count
    aligned = [f for f in p.fixtures if abs(math.sin(2 * f.pose[2])) < 1e-9]
    assert 0 < len(aligned) < p.count
    for f in aligned:
        assert abs(np.dot(f.clamp_direction, f.normals[3]) - 1) < 1e-9
        _check_fixture(f, L_SHAPE, o)


def test_work_limit_stops_the_search_and_says_incomplete():
    p = plan_fixture(QUAD, FixtureOptions(plate=(7, 7), max_work=1000, **SMALL))
    assert not p.complete and p.stats['work'] > 1000


def test_listing_cut_at_max_grasps():
    p = plan_fixture(TRIANGLE, FixtureOptions(plate=(6, 6), top=50, max_grasps=3, **SMALL))
    assert len(p.fixtures) == 3 and p.truncated and p.count > 3


def test_solver_roots_satisfy_the_three_line_equations():
    rng = np.random.default_rng(7)
    a = rng.uniform(0, 2 * np.pi, (500, 3))
    n = np.stack((np.cos(a), np.sin(a)), axis=-1)
    c = rng.uniform(-1, 1, (500, 3))
    h = rng.integers(-3, 4, (500, 3, 2)).astype(float)
    sol = solve_poses(n, c, h)
    assert len(sol.which) > 100
    R = np.stack((np.cos(sol.theta), np.sin(sol.theta)), axis=-1)
    m = np.stack((R[:, None, 0] * n[sol.which, :, 0] - R[:, None, 1] * n[sol.which, :, 1],
                  R[:, None, 1] * n[sol.which, :, 0] + R[:, None, 0] * n[sol.which, :, 1]),
                 axis=-1)
    res = np.einsum('bkj,bkj->bk', m, h[sol.which] - sol.t[:, None]) - c[sol.which]
    assert np.abs(res).max() < 1e-8
    # a problem has 0, 1 or 2 roots, and shifting all its holes leaves the angles alone
    assert np.bincount(sol.which).max() <= 2
    moved = solve_poses(n, c, h + [5.0, -2.0])
    assert np.array_equal(moved.which, sol.which)
    assert np.allclose(moved.theta, sol.theta, atol=1e-9)


@pytest.mark.parametrize('kw, error, text', [
    ({'pitch': 0.0}, InvalidFixtureError, 'pitch'),
    ({'pitch': math.nan}, InvalidFixtureError, 'pitch'),
    ({'pin_radius': -1.0}, InvalidFixtureError, 'pin_radius'),
    ({'pin_radius': 0.6}, InvalidFixtureError, 'half the pitch'),
    ({'plate': (1, 5)}, InvalidFixtureError, 'plate W'),
    ({'plate': (5, 2.5)}, InvalidFixtureError, 'plate H'),
    ({'plate': (5,)}, InvalidFixtureError, 'plate'),
    ({'clamp_travel': -0.1}, InvalidFixtureError, 'clamp_travel'),
    ({'clamp_radius': 0.9}, InvalidFixtureError, 'clamp_radius'),
    ({'clamp_radius': 0.1}, InvalidFixtureError, 'clamp_radius'),
    ({'top': -1}, InvalidParameterError, 'top'),
    ({'max_work': 0}, InvalidParameterError, 'max_work'),
])
def test_bad_parameters_are_answered_with_specific_errors(kw, error, text):
    o = FixtureOptions(**{**SMALL, 'plate': (5, 5), **kw})
    with pytest.raises(error, match=text) as info:
        plan_fixture(TRIANGLE, o)
    assert 'np.' not in str(info.value)


def test_bad_polygon_is_a_polygon_error():
    with pytest.raises(TooFewVerticesError):
        plan_fixture([[0, 0], [1, 0]], FixtureOptions(**SMALL))
    with pytest.raises(Grasp3Error):
        plan_fixture('not a polygon', FixtureOptions(**SMALL))


def test_results_are_read_only_values_with_json():
    p = plan_fixture(TRIANGLE, FixtureOptions(plate=(6, 6), top=2, **SMALL))
    assert p == plan_fixture(TRIANGLE, FixtureOptions(plate=(6, 6), top=2, **SMALL))
    with pytest.raises(ValueError):
        p.best.contacts[0, 0] = 1.0
    out = p.to_dict()
    assert out['count'] == p.count and len(out['fixtures']) == 2
    f = out['fixtures'][0]
    assert set(f) == {'pose', 'locators', 'clamp', 'contacts', 'normals', 'epsilon'}
    assert f['clamp']['direction'] in ('+x', '+y', '-x', '-y')
    assert all(isinstance(v, int) for loc in f['locators'] for v in loc['hole'])


# --- the pruned search stays exact (docs/fixtures.md, "Speed") --------------------------------

U_SHAPE = [[0, 0], [2.6, 0], [2.6, 2.2], [1.9, 2.2], [1.9, 0.8], [0.7, 0.8], [0.7, 2.2],
           [0, 2.2]]
T_SHAPE = [[0, 0], [3, 0], [3, 0.8], [1.9, 0.8], [1.9, 2.4], [1.1, 2.4], [1.1, 0.8], [0, 0.8]]
#: A slot exactly two pin radii wide: a pin in it touches both walls (allowed), its line runs
#: along the other wall's stadium at distance exactly the radius (blocked intervals: _part.py).
U_SLOT = [[0, 0], [2.6, 0], [2.6, 2.2], [1.5, 2.2], [1.5, 0.8], [1.1, 0.8], [1.1, 2.2], [0, 2.2]]


def _star(seed, n, size):
    return pg.random_star(np.random.default_rng(seed), n) * size


@pytest.mark.parametrize('vertices', [_star(11, 5, 1.4), U_SHAPE, U_SLOT],
                         ids=['star5', 'U', 'slot'])
def test_pruned_search_equals_brute_reference_small(vertices):
    found, brute = _both(vertices, (4, 4))
    assert found.complete and brute.count > 0
    assert _classes(found.catalogue) == _classes(brute)


@pytest.mark.slow
@pytest.mark.parametrize('seed', range(4))
def test_pruned_search_equals_brute_reference_random_stars(seed):
    found, brute = _both(_star(seed, 6, 1.5), (5, 5))
    assert found.complete
    assert _classes(found.catalogue) == _classes(brute)


@pytest.mark.slow
@pytest.mark.parametrize('vertices', [U_SHAPE, RECT, T_SHAPE], ids=['U', 'rect', 'T'])
def test_rectilinear_parts_equal_brute_reference_5x5(vertices):
    found, brute = _both(vertices, (5, 5))
    assert found.complete and brute.count > 0
    assert _classes(found.catalogue) == _classes(brute)


def _placements(part, cos, sin, t, pins, pose, hole, k, e):
    chk = check_clamps(part, cos[pose], sin[pose], t[pose], pins[pose], hole, k, e)
    idx = np.flatnonzero(chk.ok)
    return [(int(pose[i]), int(hole[i, 0]), int(hole[i, 1]), int(k[i]), int(e[i]))
            for i in idx], chk.travel[idx]


@pytest.mark.parametrize('vertices', [_star(5, 9, 1.8), U_SHAPE], ids=['star', 'U'])
def test_clamp_generator_lists_every_placement_the_check_accepts(vertices):
    """The tight generator against every hole x direction x edge of the plate, in order."""
    rng = np.random.default_rng(3)
    W = 9
    o = FixtureOptions(plate=(W, W), **SMALL)
    part = part_of(validate_polygon(vertices), o)
    M = 60
    theta = rng.uniform(0, 2 * np.pi, M)
    theta[:8] = [0.0, 1e-12, -1e-12, np.pi / 2, np.pi / 2 + 1e-10, np.pi, 1e-8, 3 * np.pi / 2]
    cos, sin = np.cos(theta), np.sin(theta)
    t = rng.uniform(2.0, 6.0, (M, 2))
    pins = rng.integers(0, W, (M, 3, 2))
    lo = np.zeros((M, 2), dtype=np.intp)
    hi = np.full((M, 2), W - 1, dtype=np.intp)
    holes = plate_of(part, o).holes()
    pose, hole, k, e = (a.ravel() for a in np.meshgrid(
        np.arange(M), np.arange(len(holes)), np.arange(4), np.arange(part.n), indexing='ij'))
    brute, brute_travel = _placements(part, cos, sin, t, pins, pose, holes[hole], k, e)
    gen = clamp_candidates(part, cos, sin, t, lo, hi)
    tight, tight_travel = _placements(part, cos, sin, t, pins, *gen)
    assert len(brute) > 50
    assert sorted(tight) == sorted(brute)
    order = sorted(range(len(tight)), key=lambda i: (tight[i][0], tight[i][4], tight[i][3]))
    assert order == list(range(len(tight)))              # by pose, edge, direction
    assert len(gen[2]) < len(pose) / 50                   # and far fewer than the plate's
    assert np.allclose(sorted(tight_travel), sorted(brute_travel))


def test_pin_clearance_near_edges_equals_the_full_test():
    rng = np.random.default_rng(8)
    o = FixtureOptions(plate=(6, 6), **SMALL)
    part = part_of(validate_polygon(_star(2, 14, 1.6)), o)
    e = rng.integers(0, part.n, 4000)
    lo, hi = part.offset_ends
    s = rng.uniform(0.001, 0.999, len(e))
    x = lo[e] + s[:, None] * (hi[e] - lo[e])
    x[:400] += rng.normal(0, part.rho, (400, 2))         # off the line: the fallback
    got = part.pin_clear(x, e)
    want = part.disk_clear(x, part.rho)
    assert np.array_equal(got, want)
    assert 0 < got.sum() < len(got)


def test_closure_pruning_only_drops_clamp_edges_without_form_closure():
    rng = np.random.default_rng(4)
    o = FixtureOptions(plate=(6, 6), **SMALL)
    part = part_of(validate_polygon(_star(9, 12, 1.6)), o)
    n = part.n
    E = rng.integers(0, n, (400, 3))
    E[:20] = [0, 0, 0]
    mask = clamp_edges(part, E)
    assert mask.any() and not mask.all()
    mid = (part.P + part.Q) / 2
    rows, cols = np.nonzero(~mask)
    contacts = np.concatenate((mid[E[rows]], mid[cols][:, None]), axis=1)
    normals = np.concatenate((part.N[E[rows]], part.N[cols][:, None]), axis=1)
    assert np.all(part.epsilon(contacts, normals) <= FIXTURE_EPSILON_MIN)
    # a triple of normals that already spans the plane keeps every clamp edge
    a = np.sort(np.mod(np.arctan2(part.N[E, 1], part.N[E, 0]), 2 * np.pi), axis=1)
    gaps = np.column_stack((a[:, 1] - a[:, 0], a[:, 2] - a[:, 1], a[:, 0] + 2 * np.pi - a[:, 2]))
    spans = gaps.max(axis=1) < np.pi - 1e-6
    assert spans.any() and mask[spans].all()
    assert not mask[:20].any()                 # one normal and a clamp: never a closure


def _filed(result):
    """Every class of a search in filing order, each record's fields exactly, and the stats."""
    out = []
    for key, items in result.catalogue.classes.items():
        for angles, r in items:
            out.append((key, angles, r.edges, r.pins.tolist(), r.clamp_edge, r.hole.tolist(), r.k,
                        r.theta, r.t.tolist(), r.travel, r.contacts.tolist(), r.epsilon))
    return out, result.complete, dict(result.stats)


@pytest.mark.parametrize('vertices, plate', [
    pytest.param(_star(3, 12, 2.4), (8, 8), id='star12'),
    pytest.param(L_SHAPE, (6, 6), id='L'),
    pytest.param(_star(8, 20, 2.0), (7, 5), id='star20', marks=pytest.mark.slow)])
def test_batched_search_equals_chunk_by_chunk(vertices, plate, monkeypatch):
    """Batches of many edge pairs file what one chunk at a time does, bit for bit, in order."""
    import grasp3_core.fixtures.search as search
    o = FixtureOptions(plate=plate, **SMALL)
    part = part_of(validate_polygon(vertices), o)
    full = search_fixtures(part, plate_of(part, o), 10 ** 9)
    cuts = [1] + [full.stats['work'] * q // 7 for q in range(1, 7)] + [full.stats['work'] - 1]
    runs = [(None, full)] + [(w, search_fixtures(part, plate_of(part, o), w)) for w in cuts]
    pairs = search.edge_pairs(part)[1::3]
    runs.append(('split', search_fixtures(part, plate_of(part, o), 10 ** 9, pairs=pairs)))
    monkeypatch.setattr(search, 'FIXTURE_BATCH', 1)          # flush after every chunk
    for w, batched in runs:
        one = search_fixtures(part, plate_of(part, o), 10 ** 9 if w in (None, 'split') else w,
                              pairs=pairs if w == 'split' else None)
        assert _filed(batched) == _filed(one), w
    assert full.catalogue.count > 0 and not runs[1][1].complete
