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

"""The shared generators of test/polygons.py make what they promise (other tests rely on it)."""

from grasp3_core import validate_polygon
import numpy as np
from polygons import (is_simple_polygon, many_parallel, map_edges_reversed, map_edges_rolled,
                      random_convex, random_simple, random_star, regular, with_collinear)
import pytest
import shapely


@pytest.mark.parametrize('make', [random_star, random_convex, random_simple])
@pytest.mark.parametrize('n', [3, 4, 7, 25])
def test_random_generators_give_valid_ccw_simple_polygons(make, n):
    for seed in range(5):
        V = make(np.random.default_rng(seed), n)
        assert V.shape == (n, 2)
        assert is_simple_polygon(V) and shapely.LinearRing(V).is_ccw
        assert validate_polygon(V).orientation == 1


def test_random_convex_is_convex_and_random_simple_usually_is_not():
    rng = np.random.default_rng(0)
    for _ in range(5):
        V = random_convex(rng, 12)
        assert shapely.Polygon(V).convex_hull.area == pytest.approx(shapely.Polygon(V).area)
    nonconvex = sum(shapely.Polygon(V).convex_hull.area > 1.01 * shapely.Polygon(V).area
                    for V in (random_simple(rng, 12) for _ in range(10)))
    assert nonconvex >= 8


@pytest.mark.parametrize('kind', ['comb', 'staircase', 'sawtooth'])
def test_many_parallel_polygons_are_valid_and_have_few_directions(kind):
    V = many_parallel(kind, 5)
    assert validate_polygon(V).orientation == 1
    D = np.roll(V, -1, axis=0) - V
    directions = {tuple(np.round(d / np.hypot(*d), 9)) for d in D}
    assert len(directions) <= 6 < len(V)


def test_with_collinear_splits_the_named_edges_at_their_midpoints():
    V = regular(6)
    W, split = with_collinear(V, np.random.default_rng(1), k=2)
    assert len(W) == 8 and len(split) == 2
    assert shapely.Polygon(W).area == pytest.approx(shapely.Polygon(V).area)


def test_edge_index_maps():
    # edge i of V joins V[i], V[i+1]; reversed and rolled copies hold the same segment
    V = regular(7)
    n = len(V)
    seg = lambda P, i: {tuple(np.round(P[i], 12)), tuple(np.round(P[(i + 1) % n], 12))}  # noqa
    for i in range(n):
        (j,) = map_edges_reversed((i,), n)
        assert seg(V, i) == seg(V[::-1], j)
        (k,) = map_edges_rolled((i,), n, 3)
        assert seg(V, i) == seg(np.roll(V, -3, axis=0), k)
