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
The O(n^2 log n) arrangement sweep (paper, section V), exact, and its entry point.

The walk visits the cells of the slab boundaries' arrangement (:mod:`.arrangement`) along
every line, keeps the active set in angular order and, after each addition, tests the
candidate radii above the best so far (the amortised LP/RP test).  It runs in C++ when the
extension is built, else here in Python (the reference).  In front of it, the exact paths of
:mod:`.shortcut` (chosen by :mod:`.cost_model`); behind it, the tie-break of :mod:`.ties`.
Derivation, the gaps the paper leaves and the bounds: docs/sweep.md; the kernels:
docs/kernels.md.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
import logging
from math import cos, pi
from typing import Any

import numpy as np

from .active_set import ActiveSet
from .arrangement import chunk_rows, count_crossings, Lines
from .cost_model import CIRCULAR_MIN_N, FIRST_ROUND_PER_SITE, shortcut_budget
from .shortcut import circular_optimum, EQUILATERAL_DONE, equilateral_optimum, listed_optimum
from .ties import most_robust_near
from .triples import AngleIndex
from ..compiled import kernels
from ..geometry.slabs import slab_chebyshev_radius, SLAB_TOL, Slabs, TWO_PI
from ..polygon import Polygon
from ..result import grasp_from_triple, GraspResult, no_grasp
from ..tolerances import GAP_EPS, T_EPS, THRESHOLD_SLACK

__all__ = ['KERNELS', 'solve_sweep', 'sweep_optimal_triples']

_log = logging.getLogger('grasp3_core')
_Found = tuple[float, np.ndarray, np.ndarray]
_Walked = tuple[float, 'tuple[int, int, int] | None']

#: Walk implementations: ``'auto'`` (compiled whenever the extension imports, else Python),
#: ``'compiled'``, ``'python'``.
KERNELS = ('auto', 'compiled', 'python')

# Tolerances (named once, with units, in grasp3_core/tolerances.py).
_GAP_EPS = GAP_EPS
_MIN_ALPHA = 2 * pi / 3
_LOW_ALPHA = _MIN_ALPHA - THRESHOLD_SLACK   # smallest candidate alpha_max


def _direction_keys(angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """
    One key per distinct normal angle (on the ANGLE_GRID), keys in increasing angle.

    Returns ``(key of each edge, angle of each key)``: the direction classes of
    :class:`~.ties.DirectionClasses`.
    """
    A, labels = np.unique(angles, return_inverse=True)
    return labels.astype(np.int64), A


def _pair_thresholds(key_angles: np.ndarray, closure_eps: float) -> np.ndarray:
    """
    List the candidate values of alpha_max: pair gaps in [2pi/3, pi), decreasing.

    O(K^2) memory: the Python walk's reference list (the compiled walk draws
    the same values from a heap, the extension's ``ThresholdHeap``).
    """
    A = np.asarray(key_angles)
    a, b = np.triu_indices(len(A), 1)
    d = A[b] - A[a]
    gap = np.minimum(d, TWO_PI - d)
    gap = gap[(gap >= _LOW_ALPHA) & (gap < pi - closure_eps)]
    gap = np.unique(gap)
    return gap[::-1]


def sweep_optimal_triples(slabs: Slabs, *, shortcut: bool = True, kernel: str = 'auto',
                          stats: dict[str, Any] | None = None,
                          ) -> tuple[float, np.ndarray, np.ndarray]:
    """
    Optimal value and triple(s) of the arrangement sweep.

    Parameters
    ----------
    slabs : Slabs
        The sites (edges, or sub-segments of them), local frame.
    shortcut : bool, optional
        Try the exact shortcuts (circular, equilateral level, listing) before the walk;
        False runs the paper's walk alone (tests and benchmarks).
    kernel : str, optional
        The walk's implementation, one of :data:`KERNELS`.
    stats : dict, optional
        Receives operation counts: ``lines``, ``cells``, ``events``, ``tests_passed``,
        ``tests_failed``, ``shortcut_triples``, ``tie_triples``, ``path``, ``kernel``.

    Returns
    -------
    rho_star : float
        Largest ``rho_con`` of a feasible force-closure triple, 0.0 if none.
    triples : (m, 3) int array
        Optimal site triples (within RHO_TIE), ``triples[0]`` the reference's choice (the
        largest tolerance, then lexicographically first, as brute's); none when there is no
        grasp.
    radii : (m,) float array
        Their inscribed-disk radii, local units.

    """
    if kernel not in KERNELS:
        raise ValueError(f'kernel must be one of {KERNELS}, got {kernel!r}')
    st = stats if stats is not None else {}
    n = len(slabs.lo)
    st.update(lines=0, cells=0, events=0, tests_passed=0, tests_failed=0, shortcut_triples=0,
              tie_triples=0)
    if n < 3:
        st['path'] = 'none'
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    index = AngleIndex(slabs.angles)
    if shortcut:
        found = _shortcuts(slabs, index, kernel, st)
        if found is not None:
            return found
    st['path'] = 'walk'
    lines = Lines(slabs)
    impl = _choose_kernel(kernel, lines.crossings())
    st['kernel'] = impl
    walk = _walk_compiled if impl == 'compiled' else _walk_python
    alpha, triple = walk(slabs, lines, st)
    if triple is None:
        return 0.0, np.zeros((0, 3), dtype=int), np.zeros(0)
    # the reference's choice among the ties, by direction classes (cost independent of the
    # number of ties); the walk's own triple if the band holds nothing feasible by the
    # reference's test (a touching triple the walk's tolerances admitted)
    rho, T, R = most_robust_near(slabs, alpha, st)
    mine = np.array([sorted(triple)], dtype=np.int64)
    R_mine = slab_chebyshev_radius(slabs, mine[:, 0], mine[:, 1], mine[:, 2])
    if len(T) or not R_mine[0] > SLAB_TOL:
        return rho, T, R
    return cos(alpha / 2), mine, R_mine


def _shortcuts(slabs: Slabs, index: AngleIndex, kernel: str, st: dict[str, Any]) -> _Found | None:
    """
    Try the exact paths in front of the walk (:mod:`.shortcut`) in order; None: walk.

    Circular parts (from CIRCULAR_MIN_N sites), the equilateral level, then the best-first
    listing within :func:`~.cost_model.shortcut_budget`.
    """
    n = len(slabs.lo)
    found = circular_optimum(slabs, st) if n >= CIRCULAR_MIN_N else None
    if found is not None:
        st['path'] = 'circular'
        return found
    found = equilateral_optimum(slabs, index, st)
    if found is not None:
        st['path'] = 'equilateral'
        return found
    total = index.count_within(pi - slabs.closure_eps)
    if total <= FIRST_ROUND_PER_SITE * n:
        budget = total      # the first round lists them all: no need to price the walk
    else:
        crossings = count_crossings(slabs)
        budget = shortcut_budget(n, total, crossings, _predict_kernel(kernel, crossings))
    found = listed_optimum(slabs, index, st, budget, total=total, after=EQUILATERAL_DONE)
    if found is not None:
        st['path'] = 'shortcut'
    return found


def _predict_kernel(kernel: str, crossings: int) -> str:
    """Predict the walk :func:`_choose_kernel` picks (importing the extension: about 1 ms)."""
    if kernel == 'python' or kernels() is None:
        return 'python'
    return 'compiled'


def _choose_kernel(kernel: str, crossings: int) -> str:
    """
    Choose the walk: compiled whenever the extension imports, unless ``kernel='python'``.

    ``kernel='compiled'`` without the extension raises RuntimeError.
    """
    impl = _predict_kernel(kernel, crossings)
    if impl == 'python' and kernel == 'compiled':
        raise RuntimeError('the compiled sweep kernels are unavailable (grasp3_core._kernels '
                           'was not built)')
    return impl


class _PythonWalk:
    """
    The walk's state in plain Python (the reference of the C++ ``Walk``).

    ``thresholds``: the candidate ``alpha_max`` values, decreasing (pair gaps of the keys);
    ``passed``: how many of them a visited cell's triple reached so far, so that
    ``thresholds[passed - 1]`` is the ``alpha_max`` of the best triple ``best``.
    """

    def __init__(self, slabs: Slabs):
        self.n = len(slabs.lo)
        keys, angles = _direction_keys(slabs.angles)
        self.keys = keys.tolist()
        self.angles = angles.tolist()
        self.thresholds = _pair_thresholds(angles, slabs.closure_eps).tolist()
        self.passed = 0
        self.failed = 0
        self.best: tuple[int, int, int] | None = None
        self.active = ActiveSet(len(self.angles))
        self.members: list[set[int]] = [set() for _ in self.angles]

    def zone(self, start: list[int], events: list[int]) -> None:
        """Walk one zone: the start set, then each event (site e added, ``e + n`` removed)."""
        self.active = ActiveSet(len(self.angles))
        self.members = [set() for _ in self.angles]
        for site in start:
            self._join(site)
        for event in events:
            if event >= self.n:                 # deletion: rho~ cannot improve
                site = event - self.n
                self.active.remove(self.keys[site])
                self.members[self.keys[site]].discard(site)
            else:
                self._join(event)
                self._tests(event)

    def _join(self, site: int) -> None:
        self.active.add(self.keys[site])
        self.members[self.keys[site]].add(site)

    def _tests(self, site: int) -> None:
        """Run the threshold tests after adding ``site``, in increasing radius (paper, V)."""
        A, key = self.angles, self.keys[site]
        theta = A[key]
        while self.passed < len(self.thresholds):
            gap = self.thresholds[self.passed] + _GAP_EPS
            # the leftmost and rightmost partners within the gap, and whether they see
            # each other across the rest of the circle
            lp = self.active.next_from(bisect_left(A, (theta - gap) % TWO_PI))
            if lp != key:
                rp = self.active.prev_from(bisect_right(A, (theta + gap) % TWO_PI) - 1)
                if rp != key and (A[lp] - A[rp]) % TWO_PI <= gap:
                    self.passed += 1
                    self.best = (site, min(self.members[lp]), min(self.members[rp]))
                    continue
            self.failed += 1
            break


def _walk_python(slabs: Slabs, lines: Lines, st: dict[str, Any]) -> _Walked:
    """
    Walk the zones with the amortised threshold test, in plain Python (the reference).

    Returns ``(alpha_star, (e1, e2, e3))`` or ``(pi, None)``.
    """
    walk = _PythonWalk(slabs)
    cells = events = 0
    for z in lines.zones(slabs):
        cells += z.cells
        sptr, sidx = z.sptr.tolist(), z.sidx.tolist()
        for r in range(len(z.nlive)):
            seq = z.seq[r, :z.nlive[r]].tolist()
            events += len(seq)
            walk.zone(sidx[sptr[r]:sptr[r + 1]], seq)
    st.update(lines=len(lines), cells=cells, events=events,
              tests_passed=walk.passed, tests_failed=walk.failed)
    if walk.best is None:
        return pi, None
    return walk.thresholds[walk.passed - 1], walk.best


def _arrangement(kern: Any, slabs: Slabs, lines: Lines) -> Any:
    """Copy the lines and slabs into the extension's ``Arrangement`` (O(n + lines))."""
    return kern.Arrangement(
        slabs.u, slabs.lo, slabs.hi, lines.edge_class, lines.span_lo, lines.span_hi, lines.w,
        lines.c, lines.cls, lines.up_ptr, lines.up_idx, lines.on_ptr, lines.on_idx,
        lines.own_ptr, lines.own_idx, T_EPS)


def _walk_compiled(slabs: Slabs, lines: Lines, st: dict[str, Any]) -> _Walked:
    """
    Walk the zones in C++ (:mod:`grasp3_core._kernels`): each line's crossings, order, walk.

    The same arithmetic, events and order as :meth:`Lines.zones` and
    :func:`_walk_python`, one line at a time (O(n) memory); docs/kernels.md.
    """
    kern = kernels()
    key_arr, A = _direction_keys(slabs.angles)
    walk = kern.Walk(key_arr, A, pi - slabs.closure_eps, _LOW_ALPHA, _GAP_EPS)
    cells, events = walk.lines(_arrangement(kern, slabs, lines), chunk_rows(len(slabs.lo)))
    st.update(lines=len(lines), cells=cells, events=events,
              tests_passed=walk.passed, tests_failed=walk.failed)
    if walk.best is None:
        return pi, None
    alpha, triple = walk.best
    return float(alpha), triple


def solve_sweep(polygon: Polygon, *, shortcut: bool = True, kernel: str = 'auto') -> GraspResult:
    """
    Optimal grasp of a validated polygon by the arrangement sweep.

    Parameters
    ----------
    polygon : Polygon
        A validated polygon (:func:`~grasp3_core.validate_polygon`).
    shortcut : bool, optional
        False runs the paper's walk alone (for tests and benchmarks).
    kernel : str, optional
        The walk's implementation, one of :data:`KERNELS`.

    Returns
    -------
    GraspResult
        The optimal grasp in input coordinates (``feasible = False`` if none), ``algorithm
        'sweep'``, the operation counts in ``stats`` (:func:`sweep_optimal_triples`).

    """
    slabs = polygon.slabs()
    stats: dict[str, Any] = {}
    rho, triples, _ = sweep_optimal_triples(slabs, shortcut=shortcut, kernel=kernel,
                                            stats=stats)
    if len(triples) == 0:
        return no_grasp(polygon, 'sweep', stats)
    return grasp_from_triple(polygon, slabs, triples[0], 'sweep', stats)
