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
What an m-finger request asks for: how many fingers, where they may touch, how much to list.

:class:`FingerOptions` is checked by :func:`check_finger_options`, which raises a specific
:class:`~grasp3_core.errors.Grasp3Error` subclass for every bad value.  The candidates are
either generated (``spacing``) or given (``candidates``), never both; docs/fingers.md.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
import math
import numbers
from typing import Any

import numpy.typing as npt

from .._values import plain
from ..anytime import check_time_limit
from ..checks import check_count, check_real
from ..errors import InvalidCandidateError, InvalidFingersError
from ..plan import DEFAULT_MAX_GRASPS
from ..polygon import DEFAULT_MAX_VERTICES
from ..tolerances import FINGER_MAX_CANDIDATES, FINGER_MAX_EVALUATIONS, TOP_MAX

__all__ = ['FINGER_COUNTS', 'FingerOptions', 'check_finger_options', 'normalize_candidates']

#: The finger counts :func:`~grasp3_core.fingers.plan_fingers` plans for (planar form closure
#: with frictionless point contacts needs at least four).
FINGER_COUNTS = (4, 5, 6)

#: One explicit candidate: its edge (input order) and its point (input coordinates).
Candidate = tuple[int, tuple[float, float]]


@dataclass(frozen=True)
class FingerOptions:
    """
    An m-finger request.  Lengths are in the polygon's units (metres for ROS).

    Attributes
    ----------
    m : number of fingers, 4, 5 or 6.
    spacing : generate candidates: every edge's feasible sites sampled at this spacing (> 0);
        see :func:`~grasp3_core.fingers.candidates.generate_candidates` for the offsets.
    candidates : or give them: a sequence of ``(edge, (x, y))`` pairs or
        ``{'edge': i, 'point': [x, y]}`` mappings, each point on its edge's open interior
        (stored normalised to a tuple of ``(edge, (x, y))``).
    finger_radius : fingertip radius, >= 0: no contact nearer than this to an edge's end.
    keep_out : keep-out polygons (input coordinates; closed): no contact inside or on them.
    top : also list the ``top`` best distinct candidate sets (0: only the best).
    max_grasps : at most this many sets are listed (a longer listing is cut, ``truncated``).
    max_vertices : largest accepted polygon.
    max_candidates : largest accepted number of candidates (TooManyCandidatesError).
    max_evaluations : work bound of the exact search (nodes plus m-sets evaluated); past it
        the plan is the best found, ``certified = False``.
    time_limit : seconds (> 0) or None: past it the search stops likewise (an anytime
        answer with its ``gap``).

    """

    m: int = 4
    spacing: float | None = None
    candidates: Sequence[Any] | None = None
    finger_radius: float = 0.0
    keep_out: Sequence[npt.ArrayLike] = ()
    top: int = 0
    max_grasps: int = DEFAULT_MAX_GRASPS
    max_vertices: int = DEFAULT_MAX_VERTICES
    max_candidates: int = FINGER_MAX_CANDIDATES
    max_evaluations: int = FINGER_MAX_EVALUATIONS
    time_limit: float | None = None


def check_finger_options(o: FingerOptions) -> None:
    """
    Refuse every option that is not of its documented type and range.

    Parameters
    ----------
    o : FingerOptions
        The options to check.

    Returns
    -------
    None
        The options are valid.

    Raises
    ------
    InvalidFingersError
        ``m`` not in :data:`FINGER_COUNTS`; neither or both of ``spacing`` and
        ``candidates``; ``spacing`` not finite and > 0; ``finger_radius`` negative or not
        finite; ``top``, ``max_grasps``, ``max_vertices``, ``max_candidates`` or
        ``max_evaluations`` not a whole number in range.
    InvalidCandidateError
        ``candidates`` not a sequence of ``(edge, point)`` entries (see
        :func:`normalize_candidates`).

    Examples
    --------
    >>> check_finger_options(FingerOptions(m=3, spacing=0.1))
    Traceback (most recent call last):
    ...
    grasp3_core.errors.InvalidFingersError: m must be 4, 5 or 6 fingers, got 3

    """
    if isinstance(o.m, bool) or not isinstance(o.m, numbers.Integral) or o.m not in FINGER_COUNTS:
        raise InvalidFingersError(f'm must be 4, 5 or 6 fingers, got {plain(o.m)}')
    if (o.spacing is None) == (o.candidates is None):
        raise InvalidFingersError('give exactly one of spacing (generated candidates) and '
                                  'candidates (explicit points)')
    if o.spacing is not None:
        check_real(o.spacing, 'spacing', minimum=0.0, exclusive=True, error=InvalidFingersError)
    else:
        normalize_candidates(o.candidates)
    check_real(o.finger_radius, 'finger_radius', minimum=0.0, error=InvalidFingersError)
    if isinstance(o.keep_out, (str, bytes)) or not hasattr(o.keep_out, '__len__'):
        raise InvalidFingersError(f'keep_out must be a list of polygons, got {plain(o.keep_out)}')
    check_count(o.top, 'top', minimum=0, maximum=TOP_MAX, error=InvalidFingersError)
    check_count(o.max_grasps, 'max_grasps', minimum=1, error=InvalidFingersError)
    check_count(o.max_vertices, 'max_vertices', minimum=3, error=InvalidFingersError)
    check_count(o.max_candidates, 'max_candidates', minimum=1, error=InvalidFingersError)
    check_count(o.max_evaluations, 'max_evaluations', minimum=1, error=InvalidFingersError)
    check_time_limit(o.time_limit)


def normalize_candidates(value: object) -> tuple[Candidate, ...]:
    """
    Return explicit candidates as a tuple of ``(edge, (x, y))`` with Python ints and floats.

    Each entry is a pair ``(edge, [x, y])`` or a mapping with keys ``edge`` and ``point``.
    Only the form is checked here (edge a whole number >= 0, point two finite numbers); that
    the point lies on its edge's open interior is checked against the polygon
    (:func:`~grasp3_core.fingers.candidates.explicit_candidates`).

    Parameters
    ----------
    value : sequence
        The entries, as the caller wrote them.

    Returns
    -------
    tuple of (int, (float, float))
        One ``(edge, (x, y))`` per entry, in order.

    Raises
    ------
    InvalidCandidateError
        Not a sequence of such entries.

    Examples
    --------
    >>> normalize_candidates([{'edge': 1, 'point': [0.5, 0]}, (2, (1, 1.5))])
    ((1, (0.5, 0.0)), (2, (1.0, 1.5)))

    """
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, '__len__'):
        raise InvalidCandidateError(
            f'candidates must be a list of {{"edge": i, "point": [x, y]}}, got {plain(value)}')
    out: list[Candidate] = []
    entries: Sequence[Any] = value  # type: ignore[assignment]
    for i, entry in enumerate(entries):
        if isinstance(entry, dict):
            if set(entry) != {'edge', 'point'}:
                raise InvalidCandidateError(
                    f'candidate {i} must have exactly the keys "edge" and "point", '
                    f'got {plain(sorted(map(str, entry)))}')
            edge, point = entry['edge'], entry['point']
        elif (not isinstance(entry, (str, bytes)) and hasattr(entry, '__len__')
              and len(entry) == 2):
            edge, point = entry
        else:
            raise InvalidCandidateError(f'candidate {i} must be (edge, [x, y]), '
                                        f'got {plain(entry)}')
        if isinstance(edge, bool) or not isinstance(edge, numbers.Integral) or edge < 0:
            raise InvalidCandidateError(f'candidate {i}: edge must be a whole number >= 0, '
                                        f'got {plain(edge)}')
        ok = (not isinstance(point, (str, bytes)) and hasattr(point, '__len__')
              and len(point) == 2
              and all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in point))
        if not ok:
            raise InvalidCandidateError(f'candidate {i}: point must be [x, y], '
                                        f'got {plain(point)}')
        try:
            x, y = (float(v) for v in point)
        except OverflowError:
            raise InvalidCandidateError(f'candidate {i}: point has a coordinate too large') \
                from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise InvalidCandidateError(f'candidate {i}: point has a non-finite coordinate')
        out.append((int(edge), (x, y)))
    return tuple(out)
