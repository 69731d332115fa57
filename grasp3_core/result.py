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

"""The result type shared by every solver, and its assembly from an edge triple."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from ._arrays import FloatArray, IntArray
from ._values import FrozenArrays
from .geometry.metrics import (alpha_max_of_angles, equilibrium_forces, rho_con_of_alpha,
                               rho_max_of_alpha)
from .geometry.slabs import feet_on_edges, slab_chebyshev_center, Slabs
from .polygon import Polygon

__all__ = ['GraspResult', 'best_grasp', 'grasp_at_center', 'grasp_from_triple', 'no_grasp',
           'no_optimum', 'no_triples']


@dataclass(frozen=True, eq=False)
class GraspResult(FrozenArrays):
    """
    An optimal three-finger frictionless grasp, or the finding that none exists.

    All coordinates are in the input frame and units (metres for ROS input).

    A value: the arrays are read-only copies (writing raises ``ValueError``),
    ``==`` compares every field but ``stats`` by value (arrays by shape and
    elements, NaN equal to NaN; two failed results of the same polygon and
    algorithm are equal).  Not hashable (``__hash__ = None``), like a numpy
    array; key dicts by ``id`` or by :meth:`to_dict` contents instead.

    Attributes
    ----------
    feasible : bool
        True iff the polygon has a force-closure three-finger grasp.  When
        False: ``edges == ()``, ``contacts`` and ``normals`` have shape (0, 2),
        ``center`` is None, ``forces`` has shape (0,), ``alpha_max = pi`` and
        ``rho_con = rho_max = tolerance = 0``.
    edges : tuple of 3 ints, ascending
        Contacted edges; edge i joins input vertex i to vertex (i+1) % n.
    contacts : (3, 2) array
        Contact points, strictly inside their (open) edges, same order as ``edges``.
    normals : (3, 2) array
        Unit inner normals (finger push directions) at the contacts.
    center : (2,) array
        The common point of the three normal lines (torque equilibrium).
    forces : (3,) array
        Equilibrium finger force magnitudes, non-negative, summing to 1.
    alpha_max : float
        Largest angular gap between the three normals, radians.
    rho_con, rho_max : float
        ``cos(alpha_max / 2)`` and ``sin(alpha_max)``.
    tolerance : float
        Radius of the largest disk inside the triple's slab intersection,
        centred at ``center``: every finger may slide this far along its edge
        (and the centre move this far) while equilibrium stays reachable.
    algorithm : str
        Solver that produced the result.
    vertices : (n, 2) array
        The validated input vertices (input order, closing duplicate dropped).
    stats : dict
        Solver operation counts (for benchmarks); not part of the contract,
        not compared.

    Examples
    --------
    >>> from grasp3_core import solve
    >>> r = solve([[0, 0], [1, 0], [0.5, 3 ** 0.5 / 2]])
    >>> r == solve([[0, 0], [1, 0], [0.5, 3 ** 0.5 / 2]]), r.contacts.flags.writeable
    (True, False)

    """

    feasible: bool
    edges: tuple[int, ...]
    contacts: FloatArray
    normals: FloatArray
    center: FloatArray | None
    forces: FloatArray
    alpha_max: float
    rho_con: float
    rho_max: float
    tolerance: float
    algorithm: str
    vertices: FloatArray = field(repr=False)
    stats: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    _array_fields = ('contacts', 'normals', 'center', 'forces', 'vertices')

    @property
    def n_vertices(self) -> int:
        """Return the number of polygon vertices."""
        return len(self.vertices)

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON fields of the CLI contract (plain Python types)."""
        return {
            'feasible': bool(self.feasible),
            'rho_con': float(self.rho_con),
            'rho_max': float(self.rho_max),
            'alpha_max': float(self.alpha_max),
            'edges': [int(e) for e in self.edges],
            'contacts': np.asarray(self.contacts, dtype=float).tolist(),
            'normals': np.asarray(self.normals, dtype=float).tolist(),
            'center': None if self.center is None else np.asarray(self.center).tolist(),
            'forces': np.asarray(self.forces, dtype=float).tolist(),
            'tolerance': float(self.tolerance),
            'n_vertices': int(self.n_vertices),
            'algorithm': self.algorithm,
        }


def no_triples() -> tuple[IntArray, FloatArray, FloatArray]:
    """Return an empty listing ``(triples, rho, radii)``: shapes (0, 3), (0,) and (0,)."""
    return np.zeros((0, 3), dtype=np.intp), np.zeros(0), np.zeros(0)


def no_optimum() -> tuple[float, IntArray, FloatArray]:
    """Return the optimum ``(rho_star, triples, radii)`` of no grasp: 0.0, (0, 3), (0,)."""
    triples, _, radii = no_triples()
    return 0.0, triples, radii


def no_grasp(polygon: Polygon, algorithm: str,
             stats: dict[str, Any] | None = None) -> GraspResult:
    """Return the result for a polygon without any force-closure three-finger grasp."""
    return GraspResult(
        feasible=False, edges=(), contacts=np.zeros((0, 2)), normals=np.zeros((0, 2)),
        center=None, forces=np.zeros(0), alpha_max=float(np.pi), rho_con=0.0, rho_max=0.0,
        tolerance=0.0, algorithm=algorithm, vertices=polygon.vertices, stats=dict(stats or {}))


def _ordered_sites(slabs: Slabs, triple: npt.ArrayLike) -> list[int]:
    """Order the triple's sites by their edge (the result's ``edges`` ascend)."""
    return sorted((int(t) for t in np.asarray(triple).ravel()),
                  key=lambda t: (int(slabs.edge[t]), t))


def _assemble(polygon: Polygon, slabs: Slabs, sites: list[int], center_local: FloatArray,
              tolerance_local: float, algorithm: str,
              stats: dict[str, Any] | None) -> GraspResult:
    """Assemble the grasp of ``sites`` (ordered) concurrent at ``center_local``."""
    normals = slabs.normals[sites]
    alpha = float(alpha_max_of_angles(*slabs.angles[sites]))
    return GraspResult(
        feasible=True, edges=tuple(int(e) for e in slabs.edge[sites]),
        contacts=polygon.to_world(feet_on_edges(slabs, polygon.local, sites, center_local)),
        normals=normals, center=polygon.to_world(center_local),
        forces=equilibrium_forces(normals), alpha_max=alpha,
        rho_con=float(rho_con_of_alpha(alpha)), rho_max=float(rho_max_of_alpha(alpha)),
        tolerance=tolerance_local * polygon.scale,
        algorithm=algorithm, vertices=polygon.vertices, stats=dict(stats or {}))


def grasp_from_triple(polygon: Polygon, slabs: Slabs, triple: npt.ArrayLike, algorithm: str,
                      stats: dict[str, Any] | None = None) -> GraspResult:
    """
    Assemble the grasp of a feasible force-closure triple of sites.

    ``triple`` indexes ``slabs`` (sites; for plain polygons site i is edge i).
    The centre is the centre of the largest disk inside the open slab
    intersection (see :func:`~grasp3_core.geometry.slab_chebyshev_center`),
    the contacts are the feet of the normals from it.  The tolerance is that
    disk's radius, or 0 when a site is a single point (that finger cannot
    slide).
    """
    sites = _ordered_sites(slabs, triple)
    center_local, radius = slab_chebyshev_center(slabs, sites)
    if not np.all(np.isfinite(center_local)):
        raise AssertionError(f'site triple {sites} has no common slab point')
    point_site = bool(np.any(slabs.hi[sites] <= slabs.lo[sites]))
    return _assemble(polygon, slabs, sites, center_local, 0.0 if point_site else radius,
                     algorithm, stats)


def best_grasp(polygon: Polygon, slabs: Slabs, triples: npt.ArrayLike, algorithm: str,
               stats: dict[str, Any] | None = None) -> GraspResult:
    """
    Assemble the grasp of the first (best) ranked triple, or :func:`no_grasp` if none.

    The last step of every solver: ``triples`` (k, 3) indexes ``slabs``, best
    first (as the solvers' ``*_optimal_triples`` return them).
    """
    T = np.asarray(triples).reshape(-1, 3)
    if len(T) == 0:
        return no_grasp(polygon, algorithm, stats)
    return grasp_from_triple(polygon, slabs, T[0], algorithm, stats)


def grasp_at_center(polygon: Polygon, slabs: Slabs, triple: npt.ArrayLike,
                    center_local: npt.ArrayLike, algorithm: str,
                    stats: dict[str, Any] | None = None) -> GraspResult:
    """
    Assemble the grasp of a force-closure triple whose normals meet at a given centre.

    Like :func:`grasp_from_triple`, but the centre is given (local frame; it
    must lie in the three slabs) and the tolerance is the largest disk *at
    that centre* inside them: the distance to the nearest slab boundary line
    (0 for a point site).
    """
    sites = _ordered_sites(slabs, triple)
    c = np.asarray(center_local, dtype=float)
    s = slabs.u[sites] @ c
    margin = np.minimum(s - slabs.lo[sites], slabs.hi[sites] - s)
    margin = np.where(slabs.hi[sites] > slabs.lo[sites], margin, 0.0)
    return _assemble(polygon, slabs, sites, c, max(0.0, float(margin.min())), algorithm, stats)
