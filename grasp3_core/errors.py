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
One error tree for grasp3: callers catch :class:`Grasp3Error`.

Every message says what is wrong and where (which vertex, which edges), so
that the CLI can print it as one line and the ROS service can return it as
``message`` unchanged.
"""

__all__ = [
    'Grasp3Error',
    'InputFormatError',
    'InvalidPolygonError',
    'MalformedVerticesError',
    'TooFewVerticesError',
    'TooManyVerticesError',
    'NonFiniteCoordinateError',
    'CoordinateRangeError',
    'RepeatedVertexError',
    'ZeroAreaError',
    'SelfIntersectionError',
    'NonPlanarError',
    'UnknownAlgorithmError',
    'InvalidParameterError',
    'InvalidCenterError',
    'InvalidKeepOutError',
    'OutlineError',
    'InvalidGripperError',
    'UnknownHandError',
    'InvalidFixtureError',
    'InvalidFingersError',
    'InvalidCandidateError',
    'TooManyCandidatesError',
    'PieceFailedError',
    'CatalogueError',
]


class Grasp3Error(Exception):
    """Base of every error grasp3 raises on purpose."""


class InputFormatError(Grasp3Error):
    """Text that is not a polygon in any accepted format (JSON, GeoJSON, WKT)."""


class UnknownAlgorithmError(Grasp3Error, ValueError):
    """A solver name that is not one of :data:`grasp3_core.ALGORITHMS`."""


class InvalidPolygonError(Grasp3Error, ValueError):
    """The vertices do not describe a simple polygon grasp3 can plan on."""


class MalformedVerticesError(InvalidPolygonError):
    """Not an (n, 2) array of numbers."""


class TooFewVerticesError(InvalidPolygonError):
    """Fewer than three distinct vertices."""


class TooManyVerticesError(InvalidPolygonError):
    """More vertices than the configured limit."""


class NonFiniteCoordinateError(InvalidPolygonError):
    """A coordinate is NaN or infinite."""


class CoordinateRangeError(InvalidPolygonError):
    """Coordinates outside the range the solver is exact for (too large, too small, too far)."""


class RepeatedVertexError(InvalidPolygonError):
    """Two vertices coincide (a zero-length edge or a pinch point)."""


class ZeroAreaError(InvalidPolygonError):
    """All vertices on one line: the polygon encloses no area."""


class SelfIntersectionError(InvalidPolygonError):
    """Two edges cross or touch, or consecutive edges fold back (a spike)."""


class NonPlanarError(InvalidPolygonError):
    """3-D points that do not lie in one plane within the tolerance."""


class InvalidParameterError(Grasp3Error, ValueError):
    """A planning parameter grasp3 cannot use (friction coefficient, band width, k, ...)."""


class InvalidCenterError(InvalidParameterError):
    """A fixed centre that is not one finite point ``[x, y]``."""


class InvalidKeepOutError(InvalidPolygonError):
    """A keep-out polygon that is not a valid simple polygon, or a bad finger radius."""


class OutlineError(Grasp3Error, ValueError):
    """Points from which no outline can be extracted (too few, no object above the table)."""


class InvalidGripperError(InvalidParameterError):
    """A gripper parameter grasp3 cannot use (``mu <= 0``, an opening or radius range, ...)."""


class UnknownHandError(InvalidParameterError):
    """A hand name that is not one of :data:`grasp3_core.grippers.HANDS`."""


class InvalidFixtureError(InvalidParameterError):
    """A fixture parameter grasp3 cannot use (pitch, pin radius, plate, clamp travel, ...)."""


class InvalidFingersError(InvalidParameterError):
    """An m-finger parameter grasp3 cannot use (``m`` outside 4..6, a spacing, a limit, ...)."""


class InvalidCandidateError(InvalidFingersError):
    """An explicit candidate contact: malformed, off its edge's open interior, or forbidden."""


class TooManyCandidatesError(InvalidFingersError):
    """More candidate contacts than the configured limit (``max_candidates``)."""


class PieceFailedError(Grasp3Error):
    """A piece of a split plan did not finish in its worker (timed out, out of memory, ...)."""


class CatalogueError(Grasp3Error, ValueError):
    """A catalogue grasp3 cannot use: not its format, a newer version, a malformed model."""
