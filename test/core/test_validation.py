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

"""Polygon validation: every bad input gets its own error, naming what and where."""

from grasp3_core import (Grasp3Error, InvalidPolygonError, MalformedVerticesError,
                         NonFiniteCoordinateError, RepeatedVertexError, SelfIntersectionError,
                         TooFewVerticesError, TooManyVerticesError, validate_polygon,
                         ZeroAreaError)
from hypothesis import given, settings
import numpy as np
from polygons import random_simple, regular, st_polygons, with_collinear
import pytest

NAN, INF = float('nan'), float('inf')

BAD = [
    # (id, vertices, error, message pattern)
    ('two vertices', [(0, 0), (1, 0)], TooFewVerticesError, r'at least 3 vertices, got 2'),
    ('no vertices', np.zeros((0, 2)), TooFewVerticesError, r'got 0'),
    ('two after closing duplicate', [(0, 0), (1, 0), (0, 0)], TooFewVerticesError,
     r'at least 3 vertices, got 2'),
    ('NaN', [(0, 0), (1, 0), (NAN, 1)], NonFiniteCoordinateError,
     r'vertex 2 has a non-finite coordinate \(nan, 1\.0\)'),
    ('inf', [(0, 0), (1, 0), (1, 1), (0, -INF)], NonFiniteCoordinateError,
     r'vertex 3 has a non-finite coordinate \(0\.0, -inf\)'),
    ('string', [('a', 0), (1, 0), (1, 1)], MalformedVerticesError,
     r'list of \[x, y\] number pairs'),
    ('ragged', [(0, 0), (1,), (1, 1)], MalformedVerticesError, r'\[x, y\] number pairs'),
    ('flat list', [0, 1, 2, 3], MalformedVerticesError, r'got shape \(4,\)'),
    ('3-D points', [(0, 0, 0), (1, 0, 0), (0, 1, 0)], MalformedVerticesError, r'3-D points'),
    ('(n, 4)', np.zeros((5, 4)), MalformedVerticesError, r'got shape \(5, 4\)'),
    ('consecutive repeat', [(0, 0), (1, 0), (1, 0), (0, 1)], RepeatedVertexError,
     r'vertices 1 and 2 coincide \(zero-length edge 1\)'),
    ('non-consecutive repeat', [(0, 0), (2, 0), (1, 1), (2, 2), (0, 2), (1, 1)],
     RepeatedVertexError, r'vertices 2 and 5 coincide \(the boundary touches itself\)'),
    ('all equal', [(1, 1), (1, 1), (1, 1), (1, 1.0)], RepeatedVertexError,
     r'all vertices coincide'),
    ('collinear', [(0, 0), (1, 1), (3, 3)], ZeroAreaError, r'zero area \(all vertices on one'),
    ('collinear back and forth', [(0, 0), (2, 0), (1, 0)], ZeroAreaError, r'zero area'),
    ('bowtie', [(0, 0), (1, 1), (1, 0), (0, 1)], SelfIntersectionError, r'edges 0 and 2 cross'),
    ('figure eight, unequal lobes', [(0, 0), (2, 2), (2, 0), (0, 1)], SelfIntersectionError,
     r'edges 0 and 2 cross'),
    ('vertex on another edge', [(0, 0), (4, 0), (4, 4), (2, 0), (0, 4)],
     SelfIntersectionError, r'edges 0 and 2 touch'),
    ('overlapping collinear edges', [(0, 0), (3, 0), (3, 1), (2, 1), (2, 0), (1, 0), (1, 1),
                                     (0, 1)], SelfIntersectionError, r'edges 0 and \d+ touch'),
    ('zero-width spike', [(0, 0), (4, 0), (4, 4), (2, 4), (2, 6), (2, 5), (0, 4)],
     SelfIntersectionError, r'edges 3 and 4 fold back .* at vertex 4 \(a zero-width spike\)'),
    ('spike along an edge', [(0, 0), (4, 0), (6, 0), (5, 0), (4, 3)], SelfIntersectionError,
     r'fold back onto each other at vertex 2'),
]


@pytest.mark.parametrize('vertices, error, match', [b[1:] for b in BAD],
                         ids=[b[0] for b in BAD])
def test_bad_polygon_raises_its_specific_error(vertices, error, match):
    with pytest.raises(error, match=match) as info:
        validate_polygon(vertices)
    assert isinstance(info.value, InvalidPolygonError)
    assert isinstance(info.value, Grasp3Error)
    assert '\n' not in str(info.value)


def test_too_many_vertices_names_the_count_and_the_limit():
    with pytest.raises(TooManyVerticesError, match=r'has 11 vertices, more than the limit of 10'):
        validate_polygon(regular(11), max_vertices=10)
    assert validate_polygon(regular(10), max_vertices=10).n == 10


def test_closing_duplicate_is_dropped():
    ring = [(0, 0), (2, 0), (1, 2), (0, 0)]
    p = validate_polygon(ring)
    assert p.n == 3
    np.testing.assert_array_equal(p.vertices, np.array(ring[:3], dtype=float))


def test_collinear_consecutive_vertices_are_valid():
    square_with_midpoints = [(0, 0), (1, 0), (2, 0), (2, 2), (2, 3), (0, 3)]
    p = validate_polygon(square_with_midpoints)
    assert p.n == 6 and p.orientation == 1


@pytest.mark.parametrize('reverse, orientation', [(False, 1), (True, -1)])
def test_both_orientations_are_accepted(reverse, orientation):
    V = regular(7)
    p = validate_polygon(V[::-1] if reverse else V)
    assert p.orientation == orientation
    assert p.n == 7


def test_local_frame_is_centred_and_unit_sized_and_round_trips():
    V = regular(5, r=3e4, center=(1e6, -2e6))
    p = validate_polygon(V)
    assert np.allclose(p.local.mean(axis=0), 0, atol=1e-12)
    assert np.isclose(np.hypot(*p.local.T).max(), 1.0)
    np.testing.assert_allclose(p.to_world(p.local), V, rtol=1e-12)
    np.testing.assert_allclose(p.to_local(V), p.local, atol=1e-12)


def test_input_is_not_modified_and_lists_work():
    V = [[0, 0], [2, 0], [1, 2], [0, 0]]
    validate_polygon(V)
    assert V == [[0, 0], [2, 0], [1, 2], [0, 0]]


@settings(max_examples=40, deadline=None)
@given(st_polygons(max_n=14))
def test_generated_polygons_are_valid_in_both_orientations(V):
    assert validate_polygon(V).orientation == 1
    assert validate_polygon(V[::-1]).orientation == -1


def test_generated_polygon_with_collinear_vertices_is_valid():
    rng = np.random.default_rng(3)
    V, split = with_collinear(random_simple(rng, 9), rng, k=3)
    assert validate_polygon(V).n == 12 and len(split) == 3
