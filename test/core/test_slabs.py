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

"""Edge geometry (paper, section IV): inner normals, open slabs, largest disk in three slabs."""

import itertools
import math

from grasp3_core import validate_polygon
from grasp3_core.geometry import (edge_slabs, feet_on_edges, inner_normals, normal_angles,
                                  slab_chebyshev_center, slab_chebyshev_radius, Slabs)
from grasp3_core.geometry.metrics import alpha_max_of_angles
from hypothesis import given, settings
import numpy as np
from polygons import inner_normals_shapely, random_simple, regular, slab_chebyshev_lp, st_polygons
import pytest
import shapely


def slabs_of(V):
    p = validate_polygon(V)
    return p, edge_slabs(p.local, p.orientation)


@settings(max_examples=40, deadline=None)
@given(st_polygons(max_n=12))
def test_inner_normals_point_inside_in_both_orientations(V):
    for W in (V, V[::-1].copy()):
        p = validate_polygon(W)
        N = inner_normals(p.local, p.orientation)
        np.testing.assert_allclose(N, inner_normals_shapely(p.local), atol=1e-12)
        np.testing.assert_allclose(np.hypot(*N.T), 1.0)
        poly = shapely.Polygon(p.local)
        mids = 0.5 * (p.local + np.roll(p.local, -1, axis=0))
        eps = 1e-7
        for m, nrm in zip(mids, N):
            assert poly.contains(shapely.Point(m + eps * nrm))
            assert not poly.contains(shapely.Point(m - eps * nrm))


def test_normal_angles_are_the_directions_of_the_normals():
    N = inner_normals_shapely(regular(8, phase=0.1))
    a = normal_angles(N)
    assert np.all((0 <= a) & (a < 2 * np.pi))
    np.testing.assert_allclose(np.column_stack((np.cos(a), np.sin(a))), N, atol=1e-15)


@settings(max_examples=30, deadline=None)
@given(st_polygons(max_n=10))
def test_slab_is_where_the_perpendicular_foot_is_inside_the_open_edge(V):
    p, S = slabs_of(V)
    P = p.local
    n = p.n
    np.testing.assert_allclose(np.hypot(*S.u.T), 1.0)
    np.testing.assert_allclose(S.hi - S.lo, np.hypot(*(np.roll(P, -1, axis=0) - P).T))
    rng = np.random.default_rng(n)
    pts = rng.uniform(-1.5, 1.5, (60, 2))
    for i in range(n):
        seg = shapely.LineString([P[i], P[(i + 1) % n]])
        inside = (S.lo[i] < pts @ S.u[i]) & (pts @ S.u[i] < S.hi[i])
        for c, flag in zip(pts, inside):
            t = seg.project(shapely.Point(c))
            # shapely clamps to the closed segment: strictly inside <=> not at an end
            assert flag == (1e-12 < t < seg.length - 1e-12)


def force_closure_triples(S, limit=400):
    n = len(S.lo)
    out = []
    for t in itertools.combinations(range(n), 3):
        if float(alpha_max_of_angles(*S.angles[list(t)])) < math.pi - 1e-9:
            out.append(t)
    return out[:limit]


@pytest.mark.parametrize('seed', range(6))
def test_chebyshev_radius_matches_an_independent_lp(seed):
    rng = np.random.default_rng(seed)
    p, S = slabs_of(random_simple(rng, 9))
    triples = force_closure_triples(S)
    assert triples, 'the generator should give some force-closure triple'
    T = np.array(triples)
    R = slab_chebyshev_radius(S, T[:, 0], T[:, 1], T[:, 2])
    n_feasible = 0
    for t, r in zip(triples, R):
        r_lp, _ = slab_chebyshev_lp(p.local, t)
        if r_lp > 1e-9:
            n_feasible += 1
            assert r == pytest.approx(r_lp, rel=1e-9, abs=1e-12)
        elif r_lp < -1e-9:
            assert r <= 0, f'{t}: slabs are disjoint (LP {r_lp}) but radius {r} > 0'
    assert n_feasible > 0


@pytest.mark.parametrize('seed', range(4))
def test_chebyshev_center_is_the_centre_of_a_largest_disk(seed):
    rng = np.random.default_rng(100 + seed)
    p, S = slabs_of(random_simple(rng, 8))
    for t in force_closure_triples(S):
        c, r = slab_chebyshev_center(S, t)
        r_lp, _ = slab_chebyshev_lp(p.local, t)
        if r_lp <= 1e-9:
            assert r <= 0
            continue
        assert r == pytest.approx(r_lp, rel=1e-9)
        s = S.u[list(t)] @ c
        slack = np.minimum(s - S.lo[list(t)], S.hi[list(t)] - s)
        assert slack.min() >= r * (1 - 1e-9), 'the disk at the centre leaves a slab'
        feet = feet_on_edges(S, p.local, t, c)
        for e, f in zip(t, feet):
            a, b = p.local[e], p.local[(e + 1) % p.n]
            lam = (f - a) @ (b - a) / ((b - a) @ (b - a))
            assert 0 < lam < 1
            assert abs((f - a)[0] * (b - a)[1] - (f - a)[1] * (b - a)[0]) < 1e-12
            assert abs(float((c - f) @ S.u[e])) < 1e-12  # c - foot is normal to the edge


def make_slabs(u, lo, hi):
    u = np.asarray(u, dtype=float)
    u = u / np.hypot(*u.T)[:, None]
    normals = np.column_stack((-u[:, 1], u[:, 0]))
    return Slabs(u=u, lo=np.asarray(lo, float), hi=np.asarray(hi, float), normals=normals,
                 angles=normal_angles(normals), edge=np.arange(len(u)))


def test_sliding_largest_disk_is_centred_on_its_segment_of_centres():
    # narrow vertical strip 0 < x < 1 and two wide slanted strips: the largest disk
    # (r = 1/2) slides along x = 1/2 between the slanted strips' limits
    S = make_slabs([(1, 0), (1, 1), (-1, 1)], lo=[0, -3, -5], hi=[1, 3, 5])
    c, r = slab_chebyshev_center(S, (0, 1, 2))
    assert r == pytest.approx(0.5)
    assert c[0] == pytest.approx(0.5)
    # along x = 1/2 the disk fits while |(x + y)/sqrt2| <= 3 - r and |(y - x)/sqrt2| <= 5 - r
    y_hi = min((3 - r) * math.sqrt(2) - 0.5, (5 - r) * math.sqrt(2) + 0.5)
    y_lo = max(-(3 - r) * math.sqrt(2) - 0.5, -(5 - r) * math.sqrt(2) + 0.5)
    assert c[1] == pytest.approx(0.5 * (y_lo + y_hi), abs=1e-9)


def test_slabs_touching_at_a_corner_do_not_intersect():
    # open strips 0 < x < 1 and -1 < y < 1, and x + y < h: for h = -1 the third
    # touches the rectangle only at its corner (0, -1), so the open slabs are disjoint
    r2 = math.sqrt(2)
    radius = {}
    for h in (-1.0, -2.0, -0.5):
        S = make_slabs([(1, 0), (0, 1), (1, 1)], lo=[0, -1, -10], hi=[1, 1, h / r2])
        radius[h] = float(slab_chebyshev_radius(S, [0], [1], [2])[0])
    assert radius[-1.0] <= 1e-15
    assert radius[-2.0] < 0
    # h = -1/2 cuts off a right triangle with legs 1/2: inradius (1/2)(2 - sqrt2)/2
    assert radius[-0.5] == pytest.approx(0.25 * (2 - r2))
