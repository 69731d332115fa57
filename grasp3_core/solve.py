"""The one-call API: validate, then run the named exact solver."""

from __future__ import annotations

from typing import Sequence

from .plan import ALGORITHMS, DEFAULT_ALGORITHM, PlanOptions, plan
from .polygon import DEFAULT_MAX_VERTICES
from .result import GraspResult

__all__ = ['ALGORITHMS', 'DEFAULT_ALGORITHM', 'solve']


def solve(vertices, *, algorithm: str = DEFAULT_ALGORITHM,
          max_vertices: int = DEFAULT_MAX_VERTICES, keep_out: Sequence = (),
          finger_radius: float = 0.0, center: Sequence[float] | None = None) -> GraspResult:
    """Optimal three-finger frictionless grasp of a simple polygon.

    Parameters
    ----------
    vertices : array-like (n, 2) or Polygon
        Vertices in boundary order, either orientation; edge i joins vertex i
        to vertex (i+1) % n.
    algorithm : {'sweep', 'brute'}
        ``'sweep'``: the O(n^2 log n) arrangement sweep (paper, section V);
        ``'brute'``: the O(n^3) reference (section IV).  Both are exact.
    max_vertices : int
        Largest accepted number of vertices.
    keep_out, finger_radius :
        Forbidden regions (section VI.A): keep-out polygons (their inside and
        boundary may not be touched) and the distance every contact keeps
        from both ends of its edge.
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
