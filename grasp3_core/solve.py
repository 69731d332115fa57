"""Solver selection: validate, then run the named exact solver."""

from __future__ import annotations

from .brute import solve_brute
from .errors import UnknownAlgorithmError
from .polygon import DEFAULT_MAX_VERTICES, Polygon, validate_polygon
from .result import GraspResult

__all__ = ['ALGORITHMS', 'DEFAULT_ALGORITHM', 'solve']

#: Solver names accepted by :func:`solve`.
ALGORITHMS = ('sweep', 'brute')
DEFAULT_ALGORITHM = 'sweep'


def solve(vertices, *, algorithm: str = DEFAULT_ALGORITHM,
          max_vertices: int = DEFAULT_MAX_VERTICES) -> GraspResult:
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
    if algorithm not in ALGORITHMS:
        raise UnknownAlgorithmError(
            f"unknown algorithm {algorithm!r}; choose one of {', '.join(ALGORITHMS)}")
    polygon = vertices if isinstance(vertices, Polygon) else validate_polygon(
        vertices, max_vertices=max_vertices)
    if algorithm == 'brute':
        return solve_brute(polygon)
    from .sweep import solve_sweep
    return solve_sweep(polygon)
