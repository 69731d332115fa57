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
The input polygon: parsing, validation, its plane, the default part, feasible boundary sites.

Everything a planner needs to know about the part before any hand is chosen: the vertex
array checked to be a simple polygon (:func:`validate_polygon`), text formats
(:mod:`.parsing`), the plane of 3-D points (:mod:`.plane`), the embedded default part, and the
parts of the boundary a fingertip may touch (:mod:`.sites`, paper section VI.A).
"""

from .default_part import DEFAULT_PART
from .parsing import parse_polygon_text, parse_polygons_text
from .plane import PlanarPolygon, plane_of_points, points_in_plane
from .sites import feasible_sites
from .validation import DEFAULT_MAX_VERTICES, find_self_intersection, Polygon, validate_polygon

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
