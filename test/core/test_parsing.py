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

"""Polygon text formats: JSON, GeoJSON, WKT; every malformed text says what and where."""

import json

from grasp3_core import Grasp3Error, InputFormatError, validate_polygon
from grasp3_core.errors import CoordinateRangeError
from grasp3_core.polygon.parsing import parse_polygon_text
import numpy as np
import pytest

TRI = [[0.0, 0.0], [2.0, 0.0], [1.0, 1.5]]
RING = TRI + [TRI[0]]


def geo_polygon(rings):
    return {'type': 'Polygon', 'coordinates': rings}


def feature(geometry):
    return {'type': 'Feature', 'properties': {'name': 'part'}, 'geometry': geometry}


GOOD = [
    ('vertices object', json.dumps({'vertices': TRI}), TRI),
    ('vertices object, extra keys', json.dumps({'vertices': TRI, 'units': 'm'}), TRI),
    ('bare list', json.dumps(TRI), TRI),
    ('integers', '[[0, 0], [2, 0], [1, 3]]', [[0, 0], [2, 0], [1, 3]]),
    ('pretty JSON with BOM', '\ufeff' + json.dumps({'vertices': TRI}, indent=2), TRI),
    ('GeoJSON Polygon', json.dumps(geo_polygon([RING])), RING),
    ('GeoJSON Feature', json.dumps(feature(geo_polygon([RING]))), RING),
    ('GeoJSON FeatureCollection', json.dumps({
        'type': 'FeatureCollection',
        'features': [feature({'type': 'Point', 'coordinates': [5, 5]}),
                     feature(geo_polygon([RING]))]}), RING),
    ('WKT', 'POLYGON ((0 0, 2 0, 1 1.5, 0 0))', RING),
    ('WKT lower case, no spaces', 'polygon((0 0,2 0,1 1.5,0 0))', RING),
    ('WKT exponents and signs', 'POLYGON ((0e0 -0, 2E+0 0, +1 15e-1))', TRI),
    ('WKT over lines', 'POLYGON (\n  (0 0,\n   2 0,\n   1 1.5)\n)\n', TRI),
]


@pytest.mark.parametrize('text, expected', [g[1:] for g in GOOD], ids=[g[0] for g in GOOD])
def test_accepted_formats(text, expected):
    V = parse_polygon_text(text)
    assert V.dtype == np.float64 and V.shape == (len(expected), 2)
    np.testing.assert_array_equal(V, np.array(expected, dtype=float))


def test_closing_vertex_is_kept_for_validation_to_drop():
    V = parse_polygon_text('POLYGON ((0 0, 2 0, 1 1.5, 0 0))')
    assert len(V) == 4 and validate_polygon(V).n == 3


def test_empty_list_parses_to_no_vertices():
    assert parse_polygon_text('{"vertices": []}').shape == (0, 2)


HOLE = [[0.5, 0.2], [1.0, 0.2], [1.0, 0.5]]
BAD = [
    ('empty', '', r'empty input'),
    ('blank', '  \n\t ', r'empty input'),
    ('not a format', '12 13', r'unrecognised input'),
    ('invalid JSON', '{"vertices": [[0, 0],\n [1, 0],, [0, 1]]}',
     r'invalid JSON at line 2 column 9'),
    ('truncated JSON', '[[0, 0], [1, 0]', r'invalid JSON at line 1 column'),
    ('JSON string', '"POLYGON"', r'unrecognised input'),
    ('object without vertices', '{"points": []}', r'neither a "vertices" list nor a GeoJSON'),
    ('vertices not a list', '{"vertices": 3}', r'"vertices" must be a list .* got a number'),
    ('non-numeric vertex', '{"vertices": [[0, 0], [1, 0], [2, 2], [0, "a"]]}',
     r'vertex 3 of "vertices" is not a pair of numbers: \[0, "a"\]'),
    ('triple', '[[0, 0], [1, 0, 0], [0, 1]]', r'vertex 1 is not a pair of numbers'),
    ('boolean', '[[0, 0], [1, 0], [true, 1]]', r'vertex 2 is not a pair of numbers'),
    ('null', '[[0, 0], null, [0, 1]]', r'vertex 1 is not a pair of numbers: null'),
    ('nested rings in a bare list', json.dumps([RING]), r'vertex 0 is not a pair of numbers'),
    ('GeoJSON holes', json.dumps(geo_polygon([RING, HOLE])),
     r'polygons with holes are not supported \(GeoJSON Polygon has 1 hole\)'),
    ('GeoJSON Feature with holes', json.dumps(feature(geo_polygon([RING, HOLE, HOLE]))),
     r'polygons with holes are not supported \(GeoJSON Polygon has 2 holes\)'),
    ('GeoJSON no rings', json.dumps(geo_polygon([])), r'GeoJSON Polygon has no rings'),
    ('GeoJSON no coordinates', '{"type": "Polygon"}', r'no "coordinates" list'),
    ('GeoJSON bad position', json.dumps(geo_polygon([[[0, 0], [1, 0], [0, 1, 5]]])),
     r'vertex 2 of the GeoJSON exterior ring is not a pair of numbers'),
    ('GeoJSON MultiPolygon', json.dumps({'type': 'MultiPolygon', 'coordinates': [[RING]]}),
     r"GeoJSON type 'MultiPolygon' is not supported"),
    ('GeoJSON Feature of a LineString',
     json.dumps(feature({'type': 'LineString', 'coordinates': TRI})),
     r"Feature geometry is 'LineString', expected 'Polygon'"),
    ('GeoJSON Feature without geometry', json.dumps(feature(None)), r'Feature has no geometry'),
    ('FeatureCollection of two polygons', json.dumps({
        'type': 'FeatureCollection',
        'features': [feature(geo_polygon([RING])), feature(geo_polygon([RING]))]}),
     r'FeatureCollection has 2 Polygon features, expected exactly one'),
    ('empty FeatureCollection', '{"type": "FeatureCollection", "features": []}',
     r'has 0 Polygon features'),
    ('FeatureCollection without features', '{"type": "FeatureCollection"}',
     r'no "features" list'),
    ('GeoJSON type not a string', '{"type": 5}', r'"type" must be a string'),
    ('WKT holes', 'POLYGON ((0 0, 2 0, 1 1.5, 0 0), (0.5 0.2, 1 0.2, 1 0.5, 0.5 0.2))',
     r'polygons with holes are not supported \(WKT POLYGON has 1 hole\)'),
    ('WKT other type', 'LINESTRING (0 0, 1 1)', r'WKT LINESTRING is not supported'),
    ('WKT multipolygon', 'MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)))', r'WKT MULTIPOLYGON'),
    ('WKT empty', 'POLYGON EMPTY', r'POLYGON EMPTY has no vertices'),
    ('WKT Z', 'POLYGON Z ((0 0 0, 1 0 0, 0 1 0))', r'POLYGON Z: only 2-D'),
    ('WKT three numbers', 'POLYGON ((0 0, 1 0 5, 0 1))',
     r'invalid WKT at character 16: vertex 1 of ring 0 is not a pair of numbers \(got 3\)'),
    ('WKT one number', 'POLYGON ((0 0, 1, 0 1))', r'vertex 1 of ring 0 .* \(got 1\)'),
    ('WKT unclosed', 'POLYGON ((0 0, 1 0, 0 1)',
     r"character 25: expected '\)', found the end of the text"),
    ('WKT missing parenthesis', 'POLYGON (0 0, 1 0, 0 1)', r"character 10: expected '\('"),
    ('WKT bad character', 'POLYGON ((0 0, 1 0; 0 1))', r"character 19: unexpected ';'"),
    ('WKT trailing text', 'POLYGON ((0 0, 1 0, 0 1)) extra',
     r"character 27: unexpected 'extra' after the polygon"),
]


@pytest.mark.parametrize('text, match', [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_malformed_text_raises_input_format_error_saying_where(text, match):
    with pytest.raises(InputFormatError, match=match) as info:
        parse_polygon_text(text)
    assert isinstance(info.value, Grasp3Error)
    assert '\n' not in str(info.value)


@pytest.mark.parametrize('text, vertex', [
    ('[[0, 0], [1, 0], [1' + '0' * 400 + ', 1]]', 'vertex 2'),        # past floats, int-able
    ('[[0, 0], [1, 0], [1, -' + '9' * 5001 + ']]', 'vertex 2'),       # past the int-string limit
    ('{"vertices": [[0, 0], [1e400, 0], [0, 1]]}', 'vertex 1 of "vertices"'),
    ('POLYGON ((0 0, 1 0, 0 ' + '9' * 5001 + ', 0 0))', 'vertex 2 of ring 0'),
    ('POLYGON ((0 0, 1 0, -1e999 1, 0 0))', 'vertex 2 of ring 0'),
])
def test_numbers_past_the_float_range_are_out_of_the_exact_range(text, vertex):
    with pytest.raises(CoordinateRangeError) as info:
        parse_polygon_text(text)
    message = str(info.value)
    assert message.startswith(vertex + ' has a coordinate ')
    assert message.endswith('beyond the exact range (|coordinate| <= 1e+150)')
    assert len(message) < 150 and '\n' not in message


def test_long_integers_within_the_float_range_are_read_exactly_as_floats():
    big = '1' + '0' * 305                                    # 1e305: a long literal, a float
    V = parse_polygon_text(f'[[0, 0], [{big}, 0], [0, 12345678901234567890]]')
    assert V.tolist() == [[0.0, 0.0], [1e305, 0.0], [0.0, 12345678901234567890.0]]


def test_non_string_input_is_rejected():
    with pytest.raises(InputFormatError, match='must be a string, got bytes'):
        parse_polygon_text(b'[[0, 0], [1, 0], [0, 1]]')


def test_json_nan_passes_parsing_and_is_caught_by_validation():
    from grasp3_core import NonFiniteCoordinateError
    V = parse_polygon_text('[[0, 0], [1, 0], [NaN, 1]]')
    with pytest.raises(NonFiniteCoordinateError, match='vertex 2'):
        validate_polygon(V)
