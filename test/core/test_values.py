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

"""Results are values: read-only arrays, equality by value, no state shared with callers."""

import ast
import dataclasses
import math
from pathlib import Path

from grasp3_core import (InvalidCenterError, NonFiniteCoordinateError, plan, PlanOptions, Polygon,
                         solve, validate_polygon)
from grasp3_core._values import FrozenArrays, plain, values_equal
from grasp3_core.geometry import (slab_chebyshev_center, slab_chebyshev_radius, SLAB_TOL,
                                  slab_triple_fit, Slabs)
from grasp3_core.polygon import feasible_sites, plane_of_points, points_in_plane
from grasp3_core.polygon.validation import check_finite
from grasp3_core.result import best_grasp, no_grasp, no_optimum, no_triples
from grasp3_core.three_finger.centered import check_center
import grasp3_core.tolerances as tolerances
import numpy as np
import pytest

TRIANGLE = [[0.0, 0.0], [2.0, 0.0], [1.0, 3 ** 0.5]]
RECTANGLE = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]
PENTAGON = [[math.cos(2 * math.pi * k / 5), math.sin(2 * math.pi * k / 5)] for k in range(5)]


# --- equality -----------------------------------------------------------------

@pytest.mark.parametrize('algorithm', ['sweep', 'brute'])
def test_equal_solves_give_equal_results(algorithm):
    r1 = solve(PENTAGON, algorithm=algorithm)
    r2 = solve(np.array(PENTAGON), algorithm=algorithm)
    assert r1 == r2
    assert not (r1 != r2)


def test_different_solves_give_different_results():
    assert solve(PENTAGON) != solve(TRIANGLE)
    assert solve(PENTAGON, algorithm='sweep') != solve(PENTAGON, algorithm='brute')  # algorithm
    shifted = [[x + 1.0, y] for x, y in PENTAGON]
    assert solve(PENTAGON) != solve(shifted)


def test_failed_results_compare_equal():
    r1, r2 = solve(RECTANGLE), solve(list(map(list, RECTANGLE)))
    assert not r1.feasible and r1.center is None
    assert r1 == r2
    assert r1 != solve([[0, 0], [3, 0], [3, 1], [0, 1]])   # another rectangle


def test_nan_fields_compare_equal():
    r = solve(TRIANGLE)
    a = dataclasses.replace(r, alpha_max=math.nan, center=np.array([math.nan, 1.0]))
    b = dataclasses.replace(r, alpha_max=math.nan, center=np.array([math.nan, 1.0]))
    assert a == b
    assert a != r
    assert a != dataclasses.replace(b, center=np.array([math.nan, 2.0]))


def test_arrays_compare_by_shape_and_value():
    r = solve(TRIANGLE)
    assert dataclasses.replace(r, forces=r.forces.reshape(3, 1)) != r
    assert dataclasses.replace(r, forces=r.forces + 1e-15) != r
    assert dataclasses.replace(r, forces=r.forces.copy()) == r


def test_stats_are_not_compared():
    r = solve(TRIANGLE)
    assert dataclasses.replace(r, stats={'anything': 1}) == r


def test_results_are_not_hashable():
    for value in (solve(TRIANGLE), validate_polygon(TRIANGLE), validate_polygon(TRIANGLE).slabs(),
                  plan(TRIANGLE), PlanOptions()):
        with pytest.raises(TypeError):
            hash(value)


def test_a_result_is_not_equal_to_other_types():
    r = solve(TRIANGLE)
    assert r != r.to_dict()
    assert r != validate_polygon(TRIANGLE)


def test_plans_and_options_compare_by_value():
    o1 = PlanOptions(top=3, mu=0.2, keep_out=[np.array([[5.0, 5], [6, 5], [5, 6]])],
                     center=np.array([1.0, 0.5]))
    o2 = PlanOptions(top=3, mu=0.2, keep_out=[np.array([[5.0, 5], [6, 5], [5, 6]])],
                     center=np.array([1.0, 0.5]))
    assert o1 == o2
    assert o1 != dataclasses.replace(o2, center=np.array([1.0, 0.6]))
    assert plan(PENTAGON, o1) == plan(PENTAGON, o2)
    assert plan(PENTAGON, PlanOptions(top=2)) != plan(PENTAGON, PlanOptions(top=3))


def test_polygons_slabs_and_planes_compare_by_value():
    assert validate_polygon(TRIANGLE) == validate_polygon(np.array(TRIANGLE))
    assert validate_polygon(TRIANGLE) != validate_polygon(TRIANGLE[::-1])
    assert validate_polygon(TRIANGLE).slabs() == validate_polygon(TRIANGLE).slabs()
    pts = [[0, 0, 1], [1, 0, 1], [0, 1, 1.5]]
    assert plane_of_points(pts, 1e-6) == plane_of_points(np.array(pts), 1e-6)
    assert plane_of_points(pts, 1e-6) != plane_of_points([[0, 0, 1], [1, 0, 1], [0, 1, 1]], 1e-6)


def test_values_equal_recurses_and_keeps_types_apart():
    assert values_equal({'a': [np.zeros(2), (1, math.nan)]}, {'a': [np.zeros(2), (1, math.nan)]})
    assert not values_equal((1, 2), [1, 2])
    assert not values_equal(np.zeros(2), [0.0, 0.0])
    assert values_equal(np.array(['a', 'b']), np.array(['a', 'b']))


# --- read-only arrays, copies of the caller's ---------------------------------

def test_result_arrays_are_read_only():
    r = solve(TRIANGLE)
    for name in ('contacts', 'normals', 'center', 'forces', 'vertices'):
        with pytest.raises(ValueError, match='read-only'):
            getattr(r, name)[0] = 99
    with pytest.raises(ValueError):
        r.contacts[0, 0] = 99
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.contacts = np.zeros((3, 2))    # type: ignore[misc]


@pytest.mark.parametrize('make', [
    lambda: validate_polygon(TRIANGLE),
    lambda: validate_polygon(TRIANGLE).slabs(),
    lambda: feasible_sites(validate_polygon(PENTAGON), finger_radius=0.1),
    lambda: plane_of_points([[0, 0, 1], [1, 0, 1], [0, 1, 1.5]], 1e-6),
    lambda: solve(RECTANGLE),
])
def test_every_array_field_of_a_value_type_is_read_only(make):
    value = make()
    assert isinstance(value, FrozenArrays)
    arrays = [getattr(value, f.name) for f in dataclasses.fields(value)
              if isinstance(getattr(value, f.name), np.ndarray)]
    assert arrays
    for a in arrays:
        assert not a.flags.writeable


def test_the_callers_arrays_stay_writable_and_unshared():
    V = np.array(TRIANGLE)
    p = validate_polygon(V)
    r = solve(V)
    assert V.flags.writeable
    V[0, 0] = -5.0                       # the caller may change its array afterwards ...
    assert p.vertices[0, 0] == 0.0       # ... without changing the results
    assert r.vertices[0, 0] == 0.0
    u = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, -1.0]]) / [[1], [1], [2 ** 0.5]]
    lo, hi = np.zeros(3), np.ones(3)
    s = Slabs(u=u, lo=lo, hi=hi, normals=u, angles=np.zeros(3), edge=np.arange(3))
    assert lo.flags.writeable and u.flags.writeable
    lo[0] = 7.0
    assert s.lo[0] == 0.0
    pts = np.array([[0, 0, 1], [1, 0, 1], [0, 1, 1.5]])
    plane_of_points(pts, 1e-6)
    assert pts.flags.writeable


def test_a_polygon_revalidated_from_a_polygon_is_equal():
    p = validate_polygon(PENTAGON)
    assert validate_polygon(p) == p
    assert isinstance(validate_polygon(p), Polygon)


# --- the shared helpers -------------------------------------------------------

def test_slabs_subset_keeps_the_selected_sites():
    s = validate_polygon(PENTAGON).slabs()
    sub = s.subset([3, 1])
    assert sub.edge.tolist() == [3, 1]
    np.testing.assert_array_equal(sub.u, s.u[[3, 1]])
    np.testing.assert_array_equal(sub.hi, s.hi[[3, 1]])
    assert sub.closure_eps == s.closure_eps
    assert s.subset(np.ones(5, dtype=bool)) == s


def test_best_grasp_of_no_triples_is_no_grasp():
    p = validate_polygon(TRIANGLE)
    s = p.slabs()
    assert best_grasp(p, s, no_triples()[0], 'brute') == no_grasp(p, 'brute')
    assert best_grasp(p, s, [[0, 1, 2]], 'brute') == solve(TRIANGLE, algorithm='brute')
    T, rho, R = no_triples()
    assert (T.shape, rho.shape, R.shape) == ((0, 3), (0,), (0,))
    assert no_optimum()[0] == 0.0 and no_optimum()[1].shape == (0, 3)


def test_three_concurrent_point_sites_are_feasible_by_flag_not_by_sentinel():
    # three point sites whose normal lines meet at the origin: no disk, but a common point
    ang = np.radians([90.0, 210.0, 330.0])
    n = np.column_stack((np.cos(ang), np.sin(ang)))
    u = np.column_stack((n[:, 1], -n[:, 0]))
    s = Slabs(u=u, lo=np.zeros(3), hi=np.zeros(3), normals=n, angles=ang, edge=np.arange(3))
    fit = slab_triple_fit(s, [0], [1], [2])
    assert fit.feasible.tolist() == [True] and fit.radius.tolist() == [0.0]
    assert slab_chebyshev_radius(s, [0], [1], [2])[0] > SLAB_TOL      # the sweep's test
    c, r = slab_chebyshev_center(s, (0, 1, 2))
    assert r == 0.0 and np.allclose(c, 0.0, atol=1e-8)
    moved = Slabs(u=u, lo=np.array([0.0, 0.0, 1e-3]), hi=np.array([0.0, 0.0, 1e-3]),
                  normals=n, angles=ang, edge=np.arange(3))
    assert slab_triple_fit(moved, [0], [1], [2]).feasible.tolist() == [False]
    assert np.isnan(slab_chebyshev_center(moved, (0, 1, 2))[0]).all()


def test_slab_fit_agrees_with_the_radius_test_for_segments():
    p = validate_polygon(PENTAGON)
    s = p.slabs()
    i, j, k = np.array([0, 0, 1]), np.array([1, 2, 2]), np.array([3, 3, 4])
    fit = slab_triple_fit(s, i, j, k)
    np.testing.assert_array_equal(fit.feasible, slab_chebyshev_radius(s, i, j, k) > SLAB_TOL)
    np.testing.assert_array_equal(fit.radius, slab_chebyshev_radius(s, i, j, k))


# --- messages show plain numbers ---------------------------------------------

@pytest.mark.parametrize('call, match', [
    (lambda: validate_polygon([[0, 0], [1, np.float64('nan')], [0, 1]]),
     r'^vertex 1 has a non-finite coordinate \(1\.0, nan\)$'),
    (lambda: plane_of_points(np.array([[0, 0, 1], [1, 0, np.inf], [0, 1, 1]]), 1e-6),
     r'^point 1 has a non-finite coordinate \(1\.0, 0\.0, inf\)$'),
    (lambda: points_in_plane(np.array([[np.nan, 0, 1]]),
                             plane_of_points([[0, 0, 1], [1, 0, 1], [0, 1, 1]], 1e-6), 1e-6,
                             what='keep-out polygon 0'),
     r'^keep-out polygon 0: point 0 has a non-finite coordinate \(nan, 0\.0, 1\.0\)$'),
])
def test_non_finite_coordinates_are_named_in_plain_numbers(call, match):
    with pytest.raises(NonFiniteCoordinateError, match=match) as info:
        call()
    assert 'np.' not in str(info.value)


def test_empty_point_sets_are_finite():
    check_finite(np.zeros((0, 3)), 'point')
    check_finite(np.zeros((0, 2)))
    assert plane_of_points(np.zeros((0, 3)), 1e-6).xy.shape == (0, 2)


def test_a_non_finite_centre_is_named_in_plain_numbers():
    with pytest.raises(InvalidCenterError, match=r'^centre has a non-finite coordinate '
                                                 r'\(nan, 1\.0\)$'):
        check_center(np.array([np.nan, 1.0]))


@pytest.mark.parametrize('options, match', [
    (PlanOptions(eps=np.float64(-1.0)), r'eps must be a finite number >= 0, got -1\.0$'),
    (PlanOptions(top=np.int64(-2)), r'top must be a whole number >= 0 and <= 4294967295, got -2$'),
    (PlanOptions(mu=np.float64('nan')), r'mu must be finite and > 0, got nan$'),
    (PlanOptions(finger_radius=np.float64(-1.0)), r'finger radius .* got -1\.0$'),
])
def test_parameter_messages_show_plain_numbers(options, match):
    with pytest.raises(Exception, match=match) as info:
        plan(TRIANGLE, options)
    assert 'np.' not in str(info.value)


def test_plain_formats_numbers_without_numpy_reprs():
    assert [plain(x) for x in (np.float64(0.5), np.int32(4), np.bool_(True), 1e-300)] == [
        '0.5', '4', 'True', '1e-300']


# --- tolerances live in one module ---------------------------------------------

def _small_float_literals(path: Path) -> list[tuple[int, float]]:
    tree = ast.parse(path.read_text(encoding='utf-8'))
    docstrings = {id(node.body[0].value) for node in ast.walk(tree)
                  if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef))
                  and node.body and isinstance(node.body[0], ast.Expr)}
    return [(node.lineno, node.value) for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, float)
            and id(node) not in docstrings and 0 < abs(node.value) < 1e-2]


def test_no_unnamed_tolerance_outside_tolerances_py():
    root = Path(tolerances.__file__).parent
    found = {str(p.relative_to(root)): lits for p in sorted(root.rglob('*.py'))
             if p.name != 'tolerances.py'
             for lits in [_small_float_literals(p)] if lits}
    assert found == {}


def test_every_tolerance_is_documented_and_positive():
    source = Path(tolerances.__file__).read_text(encoding='utf-8')
    for name in tolerances.__all__:
        value = getattr(tolerances, name)
        assert value > 0, name
        lines = source.splitlines()
        line = next(k for k, text in enumerate(lines) if text.startswith(f'{name} ='))
        assert lines[line - 1].startswith('#:'), f'{name} has no #: comment'
