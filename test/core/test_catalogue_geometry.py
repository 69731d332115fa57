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

"""The catalogue's geometry against plain references: signatures, nearest points, symmetry."""

import math

from grasp3_core.catalogue import Pose, symmetry_group
from grasp3_core.catalogue.fit import descriptors, shape_of
from grasp3_core.catalogue.refine import refine
from grasp3_core.catalogue.shape import (_nearest_all, nearest, resample, segments_of,
                                         signature, signatures)
from grasp3_core.catalogue.symmetry import drop_straight_vertices
from hypothesis import given, settings, strategies as st
import numpy as np
import parts
from polygons import random_simple, random_star, regular, with_collinear
import pytest
import shapely


def _wedge_areas(V, center, bins):
    """Return the polygon's area in each wedge around ``center`` by shapely (the reference)."""
    poly = shapely.Polygon(V)
    R = 10 * float(np.abs(np.asarray(V) - center).max())
    out = []
    for k in range(bins):
        t = np.linspace(2 * math.pi * k / bins, 2 * math.pi * (k + 1) / bins, 64)
        wedge = shapely.Polygon(np.vstack([center, center + R * np.c_[np.cos(t), np.sin(t)]]))
        out.append(poly.intersection(wedge).area)
    return np.array(out)


@pytest.mark.parametrize('seed', range(12))
def test_the_signature_is_the_area_of_each_wedge_for_any_simple_polygon(seed):
    rng = np.random.default_rng(seed)
    V = random_simple(rng, 25) if seed % 2 else random_star(rng, 20)
    V = V[::-1] if seed % 3 == 0 else V          # either orientation
    s = signature(V, 32)
    ref = _wedge_areas(V, s.center, 32)
    assert np.allclose(s.area, ref, atol=1e-12)
    assert s.total_area == pytest.approx(shapely.Polygon(V).area, rel=1e-12)
    assert np.all(s.moment >= -1e-15)


def test_the_moment_signature_sums_to_the_polar_moment():
    # a w x h rectangle about its centre: J = w h (w^2 + h^2) / 12
    w, h = 3.0, 2.0
    s = signature([[0, 0], [w, 0], [w, h], [0, h]], 64)
    assert s.total_moment == pytest.approx(w * h * (w * w + h * h) / 12, rel=1e-12)
    assert s.center.tolist() == pytest.approx([w / 2, h / 2])


def test_batched_signatures_equal_one_at_a_time():
    rng = np.random.default_rng(1)
    rings = [random_simple(rng, int(n)) for n in rng.integers(3, 40, 30)]
    rings += [regular(7), parts.SYMMETRIC['C4'][0], regular(3)[::-1]]
    centers, area, moment = signatures(rings, 64)
    for k, V in enumerate(rings):
        s = signature(V, 64)
        assert np.allclose(centers[k], s.center, atol=1e-14)
        assert np.allclose(area[k], s.area, atol=1e-15)
        assert np.allclose(moment[k], s.moment, atol=1e-15)
    assert np.allclose(descriptors(rings), [shape_of(V).descriptor for V in rings],
                       rtol=1e-12, atol=1e-12)


def test_the_descriptor_ignores_start_direction_and_mirror_exactly_and_pose_nearly():
    # exactly: a start or direction change, a mirror image, a turn by whole wedges; nearly
    # (the wedges alias high harmonics, ~1e-4 on a notched plate): any other turn
    rng = np.random.default_rng(4)
    V = parts.plate(rng)
    d = shape_of(V).descriptor
    for seen in (np.roll(V, 5, axis=0), V[::-1], parts.mirror(V),
                 parts.move(V, 3.0, -1.0, 2 * math.pi * 37 / 256)):
        assert np.allclose(shape_of(seen).descriptor, d, rtol=1e-10, atol=1e-12)
    for seen in (parts.move(V, 3.0, -1.0, 2.3), parts.move(V, 0.2, 0.1, -1.0, True)):
        assert np.allclose(shape_of(seen).descriptor, d, rtol=1e-3, atol=1e-4)
    other = shape_of(parts.add_notch(V, rng, 0.01, 0.01)).descriptor
    assert np.abs(other - d).max() > 1e-3


def _brute_nearest(Q, V):
    """Distance of each point to the closed ring by shapely (the reference)."""
    ring = shapely.LinearRing(V)
    return np.array([ring.distance(shapely.Point(q)) for q in Q])


@pytest.mark.parametrize('seed', range(8))
def test_nearest_equals_every_edge_and_shapely(seed):
    rng = np.random.default_rng(seed)
    V = parts.noisy_outline(parts.plate(rng), rng, noise=0.0005 * (1 + seed % 3), outliers=3,
                            patch=0.015)
    segs = segments_of(V)
    assert len(segs.lo) > 6            # the pruned path runs
    Q = np.concatenate([rng.uniform(V.min(0) - 0.05, V.max(0) + 0.05, (300, 2)), V[::7],
                        resample(V, 100)[0], (V[:40] + np.roll(V, -1, 0)[:40]) / 2])
    pruned, full = nearest(Q, segs), _nearest_all(Q, segs, np.arange(len(Q)), 1 << 15)
    for a, b in zip(pruned, full):
        assert np.array_equal(a, b)
    assert np.allclose(pruned[0], _brute_nearest(Q, V), atol=1e-15)
    assert np.allclose(np.hypot(*(pruned[1] - Q).T), pruned[0], atol=1e-15)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2 ** 31), st.integers(20, 200), st.floats(1e-3, 1e3))
def test_nearest_is_exact_on_dense_rings_at_any_scale(seed, n, scale):
    rng = np.random.default_rng(seed)
    V = random_star(rng, n) * scale
    segs = segments_of(V)
    Q = np.concatenate([rng.normal(0, scale, (50, 2)), V[:10], V[:10] * 1.0000001])
    pruned, full = nearest(Q, segs), _nearest_all(Q, segs, np.arange(len(Q)), 1 << 15)
    assert np.array_equal(pruned[0], full[0]) and np.array_equal(pruned[2], full[2])


def test_resample_spaces_points_evenly_on_the_boundary():
    V = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]])
    P, w = resample(V, 20)
    assert P[0].tolist() == [0.0, 0.0] and w.sum() == pytest.approx(10.0)
    steps = np.hypot(*(np.roll(P, -1, 0) - P).T)
    assert np.allclose(steps[[0, 1, 2, 5, 6]], 0.5)       # along the long edges
    assert np.allclose(_brute_nearest(P, V), 0.0, atol=1e-15)


def _maps_onto_itself(V, g, tol):
    moved = shapely.LinearRing(g.apply(V))
    return shapely.hausdorff_distance(moved, shapely.LinearRing(V), densify=0.05) <= tol


@pytest.mark.parametrize('name', sorted(parts.SYMMETRIC))
@pytest.mark.parametrize('flips', [False, True])
def test_the_symmetry_group_of_every_class(name, flips):
    V, rotations, reflections = parts.SYMMETRIC[name]
    tol = 1e-9
    group = symmetry_group(V, tol, flips=flips)
    assert group[0].is_identity()
    assert sum(not g.flipped for g in group) == rotations
    assert sum(g.flipped for g in group) == (reflections if flips else 0)
    assert all(_maps_onto_itself(V, g, 1e-9) for g in group)
    # closed under composition, up to rounding
    for a in group:
        for b in group:
            c = a @ b
            assert any(c.flipped == g.flipped
                       and abs(math.remainder(c.theta - g.theta, 2 * math.pi)) < 1e-9
                       and math.hypot(c.x - g.x, c.y - g.y) < 1e-9 for g in group)


def test_symmetries_survive_straight_vertices_a_start_shift_and_a_pose():
    rng = np.random.default_rng(2)
    V, _ = with_collinear(parts.SYMMETRIC['D4'][0], rng, k=3)
    V = parts.move(np.roll(V, 2, axis=0), 0.3, -0.7, 0.4)
    assert len(drop_straight_vertices(V, 1e-12)) == 4
    assert len(symmetry_group(V, 1e-9, flips=True)) == 8


@pytest.mark.parametrize('k', [2, 3, 5, 7])
def test_a_replicated_random_piece_has_exactly_k_rotations(k):
    # k copies of a random radial profile: C_k, never more, and no mirror axis
    rng = np.random.default_rng(k)
    t = np.sort(rng.uniform(0, 2 * math.pi / k, 5))
    r = rng.uniform(0.5, 1.0, 5)
    a = np.concatenate([t + 2 * math.pi * m / k for m in range(k)])
    V = np.column_stack([np.tile(r, k) * np.cos(a), np.tile(r, k) * np.sin(a)])
    group = symmetry_group(V, 1e-9, flips=True)
    assert len(group) == k and not any(g.flipped for g in group)
    V[0] *= 1.001                                           # one vertex moved: C_1
    assert len(symmetry_group(V, 1e-9, flips=True)) == 1
    assert len(symmetry_group(V, 2e-3, flips=True)) == k    # within a stated tolerance


@pytest.mark.parametrize('seed', range(20))
def test_random_polygons_have_only_the_identity(seed):
    rng = np.random.default_rng(seed)
    assert len(symmetry_group(random_simple(rng, 12), 1e-9, flips=True)) == 1


def test_pose_algebra():
    p, q = Pose(1.0, -2.0, 0.7, True), Pose(-0.3, 0.5, -2.0)
    P = np.array([[0.3, 0.4], [-1.0, 2.0]])
    assert np.allclose((p @ q).apply(P), p.apply(q.apply(P)), atol=1e-14)
    assert np.allclose(p.inverse().apply(p.apply(P)), P, atol=1e-14)
    assert np.allclose(p.apply_vectors([[1.0, 0.0]]), [[math.cos(0.7), math.sin(0.7)]])
    heading = 0.2
    u = p.apply_vectors([[math.cos(heading), math.sin(heading)]])[0]
    assert p.apply_angle(heading) == pytest.approx(math.atan2(u[1], u[0]))
    assert Pose.from_matrix(p.matrix, p.translation) == p
    assert Pose(0, 0, 3 * math.pi).theta == pytest.approx(math.pi)


def test_batched_refinement_equals_one_pose_at_a_time():
    rng = np.random.default_rng(5)
    shapes = [shape_of(parts.plate(rng)) for _ in range(4)]
    truth = Pose(0.1, 0.2, 0.5)
    points, _ = resample(truth.apply(shapes[0].vertices), 200)
    starts = [Pose(0.102, 0.199, 0.52), Pose(0.1, 0.2, 0.4), Pose(0.09, 0.21, 0.5),
              Pose(0.1, 0.2, 0.55)]
    together = refine(points, [shapes[0]] + shapes[1:], starts, iterations=30)
    alone = [refine(points, [s], [p], iterations=30)[0]
             for s, p in zip([shapes[0]] + shapes[1:], starts)]
    for (a, da), (b, db) in zip(together, alone):
        assert abs(a.theta - b.theta) < 1e-12 and abs(a.x - b.x) < 1e-12
        assert np.allclose(da, db, atol=1e-12)
    pose, d = together[0]
    assert abs(pose.theta - 0.5) < 1e-12 and abs(pose.x - 0.1) < 1e-12 and d.max() < 1e-12
