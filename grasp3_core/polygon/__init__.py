"""The input polygon: parsing, validation, its plane, the default part, feasible boundary sites.

Everything a planner needs to know about the part before any hand is chosen: the vertex
array checked to be a simple polygon (:func:`validate_polygon`), text formats
(:mod:`.parsing`), the plane of 3-D points (:mod:`.plane`), the embedded default part, and the
parts of the boundary a fingertip may touch (:mod:`.sites`, paper section VI.A).
"""

from .default_part import DEFAULT_PART
from .parsing import parse_polygon_text, parse_polygons_text
from .plane import PlanarPolygon, plane_of_points, points_in_plane
from .sites import feasible_sites
from .validation import DEFAULT_MAX_VERTICES, Polygon, find_self_intersection, validate_polygon

__all__ = [
    'DEFAULT_MAX_VERTICES',
    'DEFAULT_PART',
    'PlanarPolygon',
    'Polygon',
    'feasible_sites',
    'find_self_intersection',
    'parse_polygon_text',
    'parse_polygons_text',
    'plane_of_points',
    'points_in_plane',
    'validate_polygon',
]
