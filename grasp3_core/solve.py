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

"""The one-call API: validate, then run the named exact solver."""

from __future__ import annotations

from collections.abc import Sequence

import numpy.typing as npt

from .plan import ALGORITHMS, DEFAULT_ALGORITHM, plan, PlanOptions
from .polygon import DEFAULT_MAX_VERTICES
from .result import GraspResult

__all__ = ['ALGORITHMS', 'DEFAULT_ALGORITHM', 'solve']


def solve(vertices: object, *, algorithm: str = DEFAULT_ALGORITHM,
          max_vertices: int = DEFAULT_MAX_VERTICES, keep_out: Sequence[npt.ArrayLike] = (),
          finger_radius: float = 0.0, center: npt.ArrayLike | None = None) -> GraspResult:
    """
    Optimal three-finger frictionless grasp of a simple polygon.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
        Vertices in boundary order, either orientation; edge i joins vertex i
        to vertex (i+1) % n.
    algorithm : {'sweep', 'brute', 'walk'}
        ``'sweep'``: the O(n^2 log n) arrangement sweep (paper, section V);
        ``'brute'``: the O(n^3) reference (section IV); ``'walk'``: the
        sweep's walk alone in pure Python (the compiled walk's reference).
        All are exact.
    max_vertices : int
        Largest accepted number of vertices.
    keep_out : sequence of (m_i, 2) array_like
        Forbidden regions (section VI.A): keep-out polygons in input coordinates,
        whose inside and boundary no contact may touch.
    finger_radius : float
        The distance every contact keeps from both ends of its edge (input units),
        so that a fingertip fits.
    center : [x, y] or None
        Fixed concurrency point (section VI.B, last paragraph).

    Returns
    -------
    GraspResult
        ``feasible = False`` (not an error) when no force-closure grasp exists.

    Raises
    ------
    InvalidPolygonError
        The vertices are not a simple polygon (a specific subclass says why).
    UnknownAlgorithmError
        ``algorithm`` is not one of :data:`ALGORITHMS`.

    Examples
    --------
    >>> r = solve([[0, 0], [1, 0], [0.5, 3 ** 0.5 / 2]], algorithm='brute')
    >>> round(r.rho_con, 12), r.edges
    (0.5, (0, 1, 2))

    """
    return plan(vertices, PlanOptions(algorithm=algorithm, max_vertices=max_vertices,
                                      keep_out=keep_out, finger_radius=finger_radius,
                                      center=center)).best
