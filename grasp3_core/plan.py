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
One planning request, every variant: the entry point of the CLI and the ROS node.

:func:`plan` validates the polygon and the options, builds the contact sites
(forbidden regions, section VI.A), runs the chosen exact solver (or the
fixed-centre method of VI.B), optionally lists all optimal / the epsilon
band / the k best grasps (VI.C), and rates them with friction (III).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Iterable, Sequence, TYPE_CHECKING

import numpy.typing as npt

from ._arrays import FloatArray, IntArray
from ._values import FrozenArrays, plain
from .checks import check_count, check_flag, check_real
from .errors import InvalidKeepOutError, UnknownAlgorithmError
from .geometry.slabs import Slabs
from .polygon import DEFAULT_MAX_VERTICES, Polygon, validate_polygon
from .polygon.sites import feasible_sites
from .result import (best_grasp, grasp_at_center, grasp_from_triple, GraspResult, no_grasp,
                     no_triples)
from .three_finger.brute import brute_optimal_triples
from .three_finger.centered import active_edges_at, check_center, solve_fixed_center
from .three_finger.optima import optimal_band, top_triples
from .three_finger.sweep import sweep_optimal_triples
from .tolerances import TOP_MAX

if TYPE_CHECKING:   # the friction module is imported only when mu is given (start-up time)
    from .three_finger.friction import FrictionQuality

__all__ = ['ALGORITHMS', 'DEFAULT_ALGORITHM', 'DEFAULT_MAX_GRASPS', 'Plan', 'PlanOptions', 'plan']

#: Solver names ('walk': the sweep's walk alone, in pure Python: the readable reference).
ALGORITHMS = ('sweep', 'brute', 'walk')
DEFAULT_ALGORITHM = 'sweep'
#: Default cap on the grasps one request lists (``top``, ``all_optimal``/``eps``).
DEFAULT_MAX_GRASPS = 1000


@dataclass(frozen=True, eq=False)
class PlanOptions(FrozenArrays):
    """
    What to plan.  Lengths are in the polygon's units (metres for ROS).

    ``==`` compares the options by value (arrays in ``keep_out`` and
    ``center`` by shape and elements); not hashable.  The caller's arrays
    are kept as given (not copied: they are read, never written).

    Attributes
    ----------
    algorithm : 'sweep' (O(n^2 log n)), 'brute' (O(n^3) reference) or 'walk' (the
        sweep's walk alone in pure Python, the reference of the compiled walk); all exact.
    max_vertices : largest accepted polygon.
    keep_out : keep-out polygons; boundary inside or on them is forbidden.
    finger_radius : contacts stay at least this far from both ends of their edge.
    center : a fixed concurrency point [x, y], or None (optimise it).
    all_optimal : also list every optimal grasp.
    eps : with ``all_optimal``, list every grasp with rho_con >= rho* - eps.
    top : also list the ``top`` best grasps (0: don't).
    max_grasps : at most this many grasps are listed; a longer listing is cut
        (``Plan.truncated``): ``top`` gives the true best ``min(top, max_grasps)``,
        ``all_optimal``/``eps`` the first ``max_grasps`` in best-first order.
    mu : friction coefficient for the closure-quality report, or None.
    torque_length : torques are divided by it in the friction report.

    """

    algorithm: str = DEFAULT_ALGORITHM
    max_vertices: int = DEFAULT_MAX_VERTICES
    keep_out: Sequence[npt.ArrayLike] = ()
    finger_radius: float = 0.0
    center: npt.ArrayLike | None = None
    all_optimal: bool = False
    eps: float = 0.0
    top: int = 0
    max_grasps: int = DEFAULT_MAX_GRASPS
    mu: float | None = None
    torque_length: float = 1.0


@dataclass(frozen=True, eq=False)
class Plan(FrozenArrays):
    """
    The answer to a :class:`PlanOptions` request.

    ``best`` is the optimal grasp (``feasible = False`` if none); ``grasps``
    the listed grasps, best first, when ``all_optimal`` or ``top`` was asked
    (else empty); ``truncated`` tells that the listing was cut at
    ``options.max_grasps``; ``friction`` the friction report of each listed
    grasp and of ``best`` (``friction[0]`` belongs to ``best``), when ``mu``
    was given.

    A value like its grasps: ``==`` compares every field by value; not
    hashable.
    """

    best: GraspResult
    grasps: tuple[GraspResult, ...] = ()
    listed: bool = False
    truncated: bool = False
    friction: tuple[FrictionQuality | None, ...] = ()
    options: PlanOptions = field(default_factory=PlanOptions)

    def to_dict(self) -> dict[str, Any]:
        """Return the CLI's JSON: the best grasp's fields, ``grasps`` and ``friction`` if asked."""
        out = self.best.to_dict()
        if self.options.mu is not None:
            out['friction'] = _friction_dict(self.friction[0] if self.friction else None)
        if self.listed:
            items = []
            for k, g in enumerate(self.grasps):
                d = g.to_dict()
                if self.options.mu is not None:
                    d['friction'] = _friction_dict(self.friction[k + 1])
                items.append(d)
            out['grasps'] = items
            out['truncated'] = self.truncated
        return out


def _friction_dict(fq: FrictionQuality | None) -> dict[str, float] | None:
    return None if fq is None else fq.to_dict()


def _check_options(o: PlanOptions) -> None:
    """Refuse every option that is not of its documented type and range (a Grasp3Error)."""
    if not (isinstance(o.algorithm, str) and o.algorithm in ALGORITHMS):
        raise UnknownAlgorithmError(
            f"unknown algorithm {plain(o.algorithm)}; choose one of {', '.join(ALGORITHMS)}")
    check_count(o.max_vertices, 'max_vertices', minimum=3)
    if isinstance(o.keep_out, (str, bytes)) or not isinstance(o.keep_out, Iterable):
        raise InvalidKeepOutError(
            f'keep_out must be a list of polygons, got {plain(o.keep_out)}')
    check_real(o.finger_radius, 'finger radius', minimum=0.0, error=InvalidKeepOutError)
    check_flag(o.all_optimal, 'all_optimal')
    check_real(o.eps, 'eps', minimum=0.0)
    check_count(o.top, 'top', minimum=0, maximum=TOP_MAX)
    check_count(o.max_grasps, 'max_grasps', minimum=1)
    if o.mu is not None:
        check_real(o.mu, 'mu', minimum=0.0, exclusive=True)
    check_real(o.torque_length, 'torque_length', minimum=0.0, exclusive=True)


def plan(vertices: object, options: PlanOptions | None = None) -> Plan:
    """
    Plan the optimal three-finger grasp(s) of a simple polygon under ``options``.

    Parameters
    ----------
    vertices : (n, 2) array_like or Polygon
        Vertices in boundary order, either orientation (edge i joins vertex i to vertex
        (i + 1) % n), in any length unit; or a validated :class:`~grasp3_core.Polygon`.
    options : PlanOptions, optional
        The algorithm, the variants (keep-out, finger radius, a fixed centre, every optimum,
        an epsilon band, the top k, friction) and the limits; the defaults when None.

    Returns
    -------
    Plan
        ``best`` (a :class:`~grasp3_core.GraspResult`, ``feasible = False`` when no
        force-closure grasp exists), the listed ``grasps`` best first, ``truncated``, and
        the ``friction`` quality of each when ``options.mu`` is set. In input coordinates.

    Raises
    ------
    Grasp3Error
        The specific subclass for a bad polygon, keep-out polygon, centre or parameter.

    Examples
    --------
    >>> p = plan([[0, 0], [2, 0], [1, 3 ** 0.5]], PlanOptions(top=2, mu=0.2))
    >>> round(p.best.rho_con, 9), len(p.grasps), p.friction[0].mu
    (0.5, 1, 0.2)

    """
    o = options or PlanOptions()
    _check_options(o)
    polygon = vertices if isinstance(vertices, Polygon) else validate_polygon(
        vertices, max_vertices=o.max_vertices)
    if o.mu is not None:
        from .three_finger.friction import check_torque_length
        check_torque_length(o.torque_length, polygon.scale)
    keep_out = list(o.keep_out)
    if keep_out or o.finger_radius:
        slabs = feasible_sites(polygon, keep_out, float(o.finger_radius))
    else:
        slabs = polygon.slabs()
    stats: dict[str, Any] = {'sites': int(len(slabs.lo))}
    if o.center is not None:
        best, listed, truncated = _plan_at_center(polygon, slabs, check_center(o.center), o,
                                                  stats)
    else:
        best, listed, truncated = _plan_free(polygon, slabs, o, stats)
    friction: tuple[FrictionQuality | None, ...] = ()
    if o.mu is not None:
        from .three_finger.friction import friction_quality
        friction = tuple(friction_quality(g, o.mu, o.torque_length) for g in (best, *listed))
    return Plan(best=best, grasps=tuple(listed), listed=bool(o.all_optimal or o.top),
                truncated=truncated, friction=friction, options=o)


def _listing(slabs: Slabs, rho: float, o: PlanOptions,
             stats: dict[str, Any] | None = None) -> tuple[IntArray, bool]:
    """
    Triples to list (best first) for all_optimal / eps / top, and whether the cap cut them.

    The listing streams best first and stops one past the cap (to tell that
    the cap cut it), so its cost follows the number listed, not the band's size.
    """
    cap = o.max_grasps
    if o.all_optimal:
        limit = min(o.top, cap + 1) if o.top else cap + 1
        T = optimal_band(slabs, rho, o.eps, limit=limit, stats=stats)[0]
    elif o.top:
        T = top_triples(slabs, rho, min(o.top, cap + 1), stats=stats)[0]
    else:
        T = no_triples()[0]
    return T[:cap], bool(len(T) > cap)


_Planned = tuple[GraspResult, list[GraspResult], bool]


def _plan_free(polygon: Polygon, slabs: Slabs, o: PlanOptions,
               stats: dict[str, Any]) -> _Planned:
    if len(slabs.lo) < 3:
        return no_grasp(polygon, o.algorithm, stats), [], False
    if o.algorithm == 'brute':
        rho, T, _ = brute_optimal_triples(slabs)
    elif o.algorithm == 'walk':
        rho, T, _ = sweep_optimal_triples(slabs, shortcut=False, kernel='python', stats=stats)
    else:
        rho, T, _ = sweep_optimal_triples(slabs, stats=stats)
    best = best_grasp(polygon, slabs, T, o.algorithm, stats)
    if not best.feasible:
        return best, [], False
    triples, truncated = _listing(slabs, rho, o)
    listed = [grasp_from_triple(polygon, slabs, t, o.algorithm) for t in triples]
    return best, listed, truncated


def _plan_at_center(polygon: Polygon, slabs: Slabs, c: FloatArray, o: PlanOptions,
                    stats: dict[str, Any]) -> _Planned:
    """Paper VI.B: only the sites whose slab holds c; the best triple of their normals."""
    best = solve_fixed_center(polygon, c, slabs=slabs)
    stats.update(best.stats)
    best = replace(best, stats=dict(stats))
    if not best.feasible:
        return best, [], False
    c_local = polygon.to_local(c)
    sub = slabs.subset(active_edges_at(slabs, c_local))
    triples, truncated = _listing(sub, best.rho_con, o)
    listed = [grasp_at_center(polygon, sub, t, c_local, best.algorithm) for t in triples]
    return best, listed, truncated
