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

"""The shared geometry of the hands: batch hull quality, segment separation, part frame."""

from grasp3_core.geometry.segments import is_convex_polygon, segment_separation
from grasp3_core.geometry.wrenches import hull_quality, hull_quality_many, part_frame
import numpy as np
from polygons import random_star, regular
import pytest
import shapely


def test_batch_hull_quality_is_exact_where_positive_and_an_upper_bound_elsewhere():
    rng = np.random.default_rng(3)
    for m in (4, 6):
        W = rng.normal(size=(400, m, 3)) + rng.normal(scale=0.6, size=(400, 1, 3))
        q = hull_quality_many(W)
        exact = np.array([hull_quality(w) for w in W])
        pos = exact > 0
        assert pos.any() and (~pos).any()
        assert q[pos] == pytest.approx(exact[pos], abs=1e-12)
        assert np.all(q[~pos] <= 0) and np.all(q[~pos] >= exact[~pos] - 1e-12)


def test_segment_separation_is_the_distance_or_minus_the_crossing_depth():
    rng = np.random.default_rng(4)
    S = rng.uniform(-1, 1, size=(500, 4, 2))
    sep = segment_separation(S[:, 0], S[:, 1], S[:, 2], S[:, 3])
    for s, v in zip(S, sep):
        a, b = shapely.LineString(s[:2]), shapely.LineString(s[2:])
        if a.crosses(b):
            assert v < 0
        else:
            assert v == pytest.approx(a.distance(b), abs=1e-12)


def test_segment_separation_is_one_lipschitz_in_the_endpoints():
    rng = np.random.default_rng(5)
    S = rng.uniform(-1, 1, size=(500, 4, 2))
    D = rng.uniform(-1, 1, size=(500, 2, 2)) * 1e-3
    a = segment_separation(S[:, 0], S[:, 1], S[:, 2], S[:, 3])
    b = segment_separation(S[:, 0] + D[:, 0], S[:, 1] + D[:, 1], S[:, 2], S[:, 3])
    move = np.linalg.norm(D, axis=2).max(axis=1)
    assert np.all(np.abs(a - b) <= move + 1e-12)


def test_part_frame_is_the_area_centroid_and_its_largest_vertex_distance():
    V = random_star(np.random.default_rng(6), 9)
    f = part_frame(V)
    p = shapely.Polygon(V)
    assert f.centroid == pytest.approx((p.centroid.x, p.centroid.y), abs=1e-12)
    assert f.radius == pytest.approx(np.max(np.hypot(*(V - f.centroid).T)))


def test_convexity():
    assert is_convex_polygon(regular(7), 0.0) and is_convex_polygon(regular(7)[::-1], 0.0)
    assert not is_convex_polygon([[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]], 0.0)
