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
Polygon text formats: JSON, GeoJSON and WKT, parsed into a vertex array.

Pure text to numbers, the format detected from the text: JSON ``{"vertices": [[x, y], ...]}``
or a bare list, GeoJSON (a ``Polygon``, a ``Feature`` of one, a ``FeatureCollection`` of exactly
one) and WKT ``POLYGON ((x y, ...))``. No file I/O and no geometric check: the vertices are what
the text says, in its order (a closing vertex, NaN, a crossing are left to
:func:`~grasp3_core.polygon.validate_polygon`). Holes are refused (a full-bodied part, paper II),
and so is a literal beyond the float range (``1e400``, an integer of thousands of digits), with
:class:`~grasp3_core.errors.CoordinateRangeError`. The formats: docs/core.md, "Input formats".
"""

from __future__ import annotations

from collections.abc import Iterator
import json
import math
import re
from typing import Any

import numpy as np

from .._arrays import FloatArray
from ..errors import CoordinateRangeError, InputFormatError
from ..tolerances import COORDINATE_MAX

__all__ = ['parse_polygon_text', 'parse_polygons_text']

_HOLES = 'polygons with holes are not supported'
#: Integer literals up to this many characters are converted with ``int`` (far below
#: Python's int-string limit of 4300 digits); longer ones go through ``float``.
_INT_CHARS = 300


class _Huge:
    """A number literal beyond the float range, kept as its text for the message."""

    __slots__ = ('text',)

    def __init__(self, text: str) -> None:
        self.text = text

    def __str__(self) -> str:
        t = self.text
        return t if len(t) <= 24 else f'{t[:12]}... ({len(t)} characters)'


def _parse_int(text: str) -> int | float | _Huge:
    """Convert a JSON integer literal: an int, a float when long, :class:`_Huge` past floats."""
    if len(text) <= _INT_CHARS:
        return int(text)
    return _parse_float(text)      # float() of digits has no length limit and is linear


def _parse_float(text: str) -> float | _Huge:
    value = float(text)
    return _Huge(text) if math.isinf(value) else value


def _coordinate(v: float | int | _Huge, what: str) -> float:
    """Return a parsed number as a float; refuse one beyond the float range."""
    try:
        if not isinstance(v, _Huge):
            return float(v)
    except OverflowError:
        pass
    raise CoordinateRangeError(f'{what} has a coordinate {v}, beyond the exact range '
                               f'(|coordinate| <= {COORDINATE_MAX:g})')


def parse_polygon_text(text: str) -> FloatArray:
    """
    Parse a polygon written as JSON, GeoJSON or WKT into its vertices.

    Parameters
    ----------
    text : str
        The whole text of the input (leading and trailing white space ignored).

    Returns
    -------
    (n, 2) float64 array
        The vertices in the order written (n may be 0; the closing vertex of
        a ring, if written, is kept).

    Raises
    ------
    InputFormatError
        The text is not a polygon in an accepted format; the message says
        what is wrong and where (JSON line and column, vertex number, WKT
        character offset).

    Examples
    --------
    >>> parse_polygon_text('{"vertices": [[0, 0], [1, 0], [0, 1]]}').tolist()
    [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]
    >>> parse_polygon_text('POLYGON ((0 0, 1 0, 0 1, 0 0))').shape
    (4, 2)

    """
    if not isinstance(text, str):
        raise InputFormatError(f'polygon text must be a string, got {type(text).__name__}')
    s = text.strip()
    if s.startswith('\ufeff'):  # a UTF-8 byte order mark left by some editors
        s = s[1:].lstrip()
    if not s:
        raise InputFormatError('empty input: expected a JSON, GeoJSON or WKT polygon')
    if s[0] in '{[':
        return _from_json(s)
    if re.match(r'[A-Za-z]', s):
        return _from_wkt(s)
    raise InputFormatError(
        'unrecognised input: expected JSON {"vertices": [[x, y], ...]}, '
        'a JSON list of [x, y] pairs, GeoJSON or WKT POLYGON')


def parse_polygons_text(text: str) -> list[FloatArray]:
    """
    Parse a list of polygons (keep-out regions) written as JSON, GeoJSON or WKT.

    Accepts ``{"keep_out": [polygon, ...]}`` (each polygon a list of pairs or
    ``{"vertices": ...}``), a JSON list of such polygons, a GeoJSON
    FeatureCollection (every Polygon feature) or MultiPolygon, and anything
    :func:`parse_polygon_text` accepts (one polygon).

    Parameters
    ----------
    text : str
        The text of a keep-out file.

    Returns
    -------
    list of (n_i, 2) float arrays
        The polygons' vertices as written (not validated), in the file's order.

    Examples
    --------
    >>> two = '[[[0, 0], [1, 0], [0, 1]], [[5, 5], [6, 5], [5, 6]]]'
    >>> [p.shape for p in parse_polygons_text(two)]
    [(3, 2), (3, 2)]

    """
    if not isinstance(text, str):
        raise InputFormatError(f'polygon text must be a string, got {type(text).__name__}')
    s = text.strip().lstrip('\ufeff')
    if not s or s[0] not in '{[':
        return [parse_polygon_text(text)]
    data = _load_json(s)
    if isinstance(data, dict) and 'keep_out' in data:
        items = data['keep_out']
        if not isinstance(items, list):
            raise InputFormatError('"keep_out" must be a list of polygons')
        return [_one_polygon(item, f'keep-out polygon {k}') for k, item in enumerate(items)]
    if isinstance(data, list) and data and isinstance(data[0], (list, dict)) and not (
            isinstance(data[0], list) and data[0] and _is_number(data[0][0])):
        return [_one_polygon(item, f'keep-out polygon {k}') for k, item in enumerate(data)]
    if isinstance(data, dict) and data.get('type') == 'FeatureCollection':
        features = data.get('features')
        if not isinstance(features, list):
            raise InputFormatError('GeoJSON FeatureCollection has no "features" list')
        return [_from_geojson(f) for f in features]
    if isinstance(data, dict) and data.get('type') == 'MultiPolygon':
        polys = data.get('coordinates')
        if not isinstance(polys, list):
            raise InputFormatError('GeoJSON MultiPolygon has no "coordinates" list')
        return [_from_geojson({'type': 'Polygon', 'coordinates': rings}) for rings in polys]
    return [parse_polygon_text(text)]


def _one_polygon(item: object, what: str) -> FloatArray:
    if isinstance(item, dict) and 'vertices' in item:
        return _pairs(item['vertices'], 'vertex', where=f'{what} "vertices"')
    if isinstance(item, dict):
        return _from_geojson(item)
    return _pairs(item, 'vertex', where=what)


# --- JSON and GeoJSON -------------------------------------------------------

def _load_json(s: str) -> Any:
    try:
        return json.loads(s, parse_int=_parse_int, parse_float=_parse_float)
    except json.JSONDecodeError as exc:
        raise InputFormatError(
            f'invalid JSON at line {exc.lineno} column {exc.colno}: {exc.msg}') from None
    except RecursionError:
        raise InputFormatError('invalid JSON: nested too deeply') from None


def _from_json(s: str) -> FloatArray:
    data = _load_json(s)
    if isinstance(data, list):
        return _pairs(data, 'vertex')
    if not isinstance(data, dict):
        raise InputFormatError(
            f'JSON must be an object or a list of [x, y] pairs, got {_json_type(data)}')
    if 'vertices' in data:
        return _pairs(data['vertices'], 'vertex', where='"vertices"')
    if 'type' in data:
        return _from_geojson(data)
    raise InputFormatError(
        'JSON object has neither a "vertices" list nor a GeoJSON "type"')


def _from_geojson(obj: dict[str, Any]) -> FloatArray:
    kind = obj.get('type')
    if kind == 'FeatureCollection':
        features = obj.get('features')
        if not isinstance(features, list):
            raise InputFormatError('GeoJSON FeatureCollection has no "features" list')
        polys = [k for k, f in enumerate(features)
                 if isinstance(f, dict) and isinstance(f.get('geometry'), dict)
                 and f['geometry'].get('type') == 'Polygon']
        if len(polys) != 1:
            raise InputFormatError(
                f'GeoJSON FeatureCollection has {len(polys)} Polygon features, '
                'expected exactly one')
        return _from_geojson(features[polys[0]])
    if kind == 'Feature':
        geometry = obj.get('geometry')
        if not isinstance(geometry, dict):
            raise InputFormatError('GeoJSON Feature has no geometry')
        if geometry.get('type') != 'Polygon':
            raise InputFormatError(
                f'GeoJSON Feature geometry is {geometry.get("type")!r}, expected \'Polygon\'')
        return _from_geojson(geometry)
    if kind == 'Polygon':
        rings = obj.get('coordinates')
        if not isinstance(rings, list):
            raise InputFormatError('GeoJSON Polygon has no "coordinates" list of rings')
        if len(rings) == 0:
            raise InputFormatError('GeoJSON Polygon has no rings')
        if len(rings) > 1:
            raise InputFormatError(f'{_HOLES} (GeoJSON Polygon has {len(rings) - 1} '
                                   f'hole{"s" if len(rings) > 2 else ""})')
        return _pairs(rings[0], 'vertex', where='the GeoJSON exterior ring')
    if isinstance(kind, str):
        raise InputFormatError(
            f'GeoJSON type {kind!r} is not supported; expected Polygon, a Feature '
            'with a Polygon geometry, or a FeatureCollection of one Polygon feature')
    raise InputFormatError(f'GeoJSON "type" must be a string, got {_json_type(kind)}')


def _pairs(items: object, what: str, where: str | None = None) -> FloatArray:
    """Check a JSON list of [x, y] number pairs and return it as an (n, 2) array."""
    suffix = f' of {where}' if where else ''
    if not isinstance(items, list):
        raise InputFormatError(
            f'{where or "vertices"} must be a list of [x, y] pairs, got {_json_type(items)}')
    out = np.empty((len(items), 2), dtype=float)
    for k, p in enumerate(items):
        if not (isinstance(p, list) and len(p) == 2 and all(_is_number(v) for v in p)):
            raise InputFormatError(
                f'{what} {k}{suffix} is not a pair of numbers: {_short(p)}')
        out[k] = (_coordinate(p[0], f'{what} {k}{suffix}'),
                  _coordinate(p[1], f'{what} {k}{suffix}'))
    return out


def _is_number(v: object) -> bool:
    return isinstance(v, (int, float, _Huge)) and not isinstance(v, bool)


def _json_type(v: object) -> str:
    return {dict: 'an object', list: 'a list', str: 'a string', bool: 'a boolean',
            int: 'a number', float: 'a number', _Huge: 'a number',
            type(None): 'null'}.get(type(v), type(v).__name__)


def _short(v: object, limit: int = 40) -> str:
    r = (json.dumps(v, default=str) if not isinstance(v, float) or math.isfinite(v)
         else repr(v))
    return r if len(r) <= limit else r[:limit - 3] + '...'


# --- WKT --------------------------------------------------------------------

_NUMBER = r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?'
_TOKEN = re.compile(rf'\s*(?:(?P<num>{_NUMBER})|(?P<word>[A-Za-z]+)|(?P<punct>[(),]))')


def _wkt_tokens(s: str) -> Iterator[tuple[str, str, int]]:
    """(kind, text, offset) tokens of a WKT string; offsets count from 1."""
    pos = 0
    while True:
        while pos < len(s) and s[pos].isspace():
            pos += 1
        if pos == len(s):
            return
        m = _TOKEN.match(s, pos)
        if not m:
            raise InputFormatError(f'invalid WKT at character {pos + 1}: '
                                   f'unexpected {s[pos]!r}')
        kind = m.lastgroup or ''     # one of the three groups always matches
        yield kind, m.group(kind), m.start(kind) + 1
        pos = m.end()


def _from_wkt(s: str) -> FloatArray:
    reader = _WktReader(s)
    reader.header()
    reader.take('(')
    rings = [reader.ring(0)]
    while reader.peek()[1] == ',':
        reader.at += 1
        rings.append(reader.ring(len(rings)))
    reader.take(')')
    kind, text, off = reader.peek()
    if kind != 'end':
        raise InputFormatError(f'invalid WKT at character {off}: unexpected {text!r} after '
                               'the polygon')
    if len(rings) > 1:
        raise InputFormatError(f'{_HOLES} (WKT POLYGON has {len(rings) - 1} '
                               f'hole{"s" if len(rings) > 2 else ""})')
    return np.array(rings[0], dtype=float).reshape(-1, 2)


class _WktReader:
    """The tokens of a WKT text and the reader's place in them, with one-line errors."""

    def __init__(self, s: str) -> None:
        self.tokens = list(_wkt_tokens(s))
        self.tokens.append(('end', '', len(s) + 1))
        self.at = 0

    def peek(self) -> tuple[str, str, int]:
        return self.tokens[self.at]

    def take(self, expected: str) -> None:
        kind, text, off = self.tokens[self.at]
        if text != expected:
            found = 'the end of the text' if kind == 'end' else repr(text)
            raise InputFormatError(f'invalid WKT at character {off}: expected '
                                   f'{expected!r}, found {found}')
        self.at += 1

    def header(self) -> None:
        """Read ``POLYGON``: refuse other geometries, ``EMPTY`` and Z or M coordinates."""
        kind, word, off = self.peek()
        if kind != 'word':
            raise InputFormatError(f'invalid WKT at character {off}: expected POLYGON')
        word = word.upper()
        if word != 'POLYGON':
            raise InputFormatError(f'WKT {word} is not supported; expected POLYGON')
        self.at += 1
        kind, word, off = self.peek()
        if kind == 'word':
            if word.upper() == 'EMPTY':
                raise InputFormatError('WKT POLYGON EMPTY has no vertices')
            raise InputFormatError(f'WKT POLYGON {word.upper()}: only 2-D [x y] coordinates '
                                   'are supported')

    def ring(self, k: int) -> list[tuple[float, float]]:
        """Read ring ``k``, ``(x y, x y, ...)``: its vertices as pairs of floats."""
        self.take('(')
        ring: list[tuple[float, float]] = []
        while True:
            coords = []
            while self.peek()[0] == 'num':
                coords.append(self.peek())
                self.at += 1
            if len(coords) != 2:
                where = coords[0][2] if coords else self.peek()[2]
                raise InputFormatError(
                    f'invalid WKT at character {where}: vertex {len(ring)} of ring '
                    f'{k} is not a pair of numbers (got {len(coords)})')
            vertex = f'vertex {len(ring)} of ring {k}'
            ring.append((_coordinate(_parse_float(coords[0][1]), vertex),
                         _coordinate(_parse_float(coords[1][1]), vertex)))
            if self.peek()[1] != ',':
                self.take(')')
                return ring
            self.at += 1
