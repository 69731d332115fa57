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
The symmetries of a polygon: rotations and reflections mapping its vertices onto its vertices.

Found on the local frame to :data:`~grasp3_core.tolerances.SYMMETRY_TOL` (vertices that close
are one point, as for :data:`~grasp3_core.tolerances.REPEAT_TOL`) and given as maps of the
input's edge indices, so that the planners can search one representative per orbit of edge
pairs or triples (``docs/grippers.md``, "Symmetry").
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

from .validation import Polygon
from .._arrays import FloatArray, IntArray
from ..geometry.wrenches import part_frame
from ..tolerances import SYMMETRY_TOL

__all__ = ['Symmetries', 'edge_orbits', 'symmetries_of']


@dataclass(frozen=True)
class Symmetries:
    """
    The symmetry group of a polygon (cyclic or dihedral) as maps of edge indices.

    Element ``(f, t)`` maps edge e to ``(R^f(e) + t) mod n`` with ``R(e) = (r - 1 - e) mod n``
    (the reflection, which also reverses each edge) and ``t`` a multiple of ``shift``.

    Attributes
    ----------
    n : number of edges.
    shift : the least rotation: edge e -> e + shift (``n`` when the polygon has none).
    reflection : ``r`` of a reflection (vertex i -> r - i), or None.

    """

    n: int
    shift: int
    reflection: int | None

    @property
    def order(self) -> int:
        """Return the number of elements (1: no symmetry)."""
        return (self.n // self.shift) * (2 if self.reflection is not None else 1)

    def elements(self) -> list[tuple[int, int]]:
        """Return every element ``(f, t)``, the identity ``(0, 0)`` first."""
        flips = (0, 1) if self.reflection is not None else (0,)
        return [(f, t) for f in flips for t in range(0, self.n, self.shift)]

    def apply(self, f: int | IntArray, t: int | IntArray, e: IntArray) -> IntArray:
        """Map edges ``e`` by elements ``(f, t)`` (broadcast)."""
        r = 0 if self.reflection is None else self.reflection
        out: IntArray = ((np.where(f, r - 1 - e, e) + t) % self.n).astype(np.intp)
        return out

    def compose(self, f2: IntArray, t2: IntArray, f1: IntArray,
                t1: IntArray) -> tuple[IntArray, IntArray]:
        """Return ``(f2, t2) o (f1, t1)`` (apply the first, then the second)."""
        f = np.asarray(f1) ^ np.asarray(f2)
        t = np.where(f2, t2 - t1, t1 + t2) % self.n
        return f.astype(np.intp), t.astype(np.intp)


def symmetries_of(polygon: Polygon, tol: float = SYMMETRY_TOL) -> Symmetries:
    """
    Find the rotations and reflections of a polygon about its area centroid.

    Parameters
    ----------
    polygon : Polygon
        The validated part.
    tol : float
        Local units: a symmetry maps every vertex to within ``tol`` of a vertex.

    Returns
    -------
    Symmetries
        Rotations by the least ``shift`` (a divisor of n; O(n) per divisor tried) and one
        reflection if any (O(n) per vertex at the same distance from the centroid as vertex 0).

    Examples
    --------
    >>> from grasp3_core.polygon import validate_polygon
    >>> s = symmetries_of(validate_polygon([[0, 0], [2, 0], [2, 1], [0, 1]]))
    >>> s.shift, s.reflection is not None, s.order
    (2, True, 4)

    """
    P = polygon.local
    n = len(P)
    g = np.array(part_frame(P).centroid)
    X = P - g
    rad = np.hypot(X[:, 0], X[:, 1])
    shift = n
    for s in range(1, n):
        if n % s == 0 and abs(rad[s] - rad[0]) <= tol and _rotation_fits(X, s, tol):
            shift = s
            break
    reflection = None
    for r in np.flatnonzero(np.abs(rad - rad[0]) <= tol).tolist():
        if _reflection_fits(X, r, tol):
            reflection = int(r)
            break
    return Symmetries(n=n, shift=shift, reflection=reflection)


def _rotation_fits(X: FloatArray, s: int, tol: float) -> bool:
    """Tell whether the rotation taking vertex 0 to vertex s takes every i to i + s."""
    phi = math.atan2(X[s, 1], X[s, 0]) - math.atan2(X[0, 1], X[0, 0])
    c, sn = math.cos(phi), math.sin(phi)
    Y = np.column_stack((c * X[:, 0] - sn * X[:, 1], sn * X[:, 0] + c * X[:, 1]))
    return bool(np.max(np.hypot(*(Y - np.roll(X, -s, axis=0)).T)) <= tol)


def _reflection_fits(X: FloatArray, r: int, tol: float) -> bool:
    """Tell whether the reflection swapping vertices 0 and r takes every i to r - i."""
    a = math.atan2(X[0, 1], X[0, 0])
    b = math.atan2(X[r, 1], X[r, 0])
    psi = 0.5 * (a + b)                               # the mirror's direction
    c, sn = math.cos(2 * psi), math.sin(2 * psi)
    Y = np.column_stack((c * X[:, 0] + sn * X[:, 1], sn * X[:, 0] - c * X[:, 1]))
    target = X[(r - np.arange(len(X))) % len(X)]
    return bool(np.max(np.hypot(*(Y - target).T)) <= tol)


def edge_orbits(sym: Symmetries, E: IntArray,
                cyclic: bool) -> tuple[IntArray, IntArray, IntArray]:
    """
    Canonical forms of edge tuples under the group, and the element taking each there.

    Parameters
    ----------
    sym : Symmetries
        The group (:func:`symmetries_of`).
    E : (K, k) int array
        Edge tuples: pairs as sorted ``(i < j)`` (``cyclic`` False), or ordered triples
        with the lowest first and the rest in counter-clockwise order of the hand's tips
        (``cyclic`` True: a reflection reverses that order).
    cyclic : bool
        How tuples are put in normal form (see ``E``).

    Returns
    -------
    key : (K,) int array
        The orbit's key (the least normal form, as a base-n number): equal for tuples of one
        orbit, different otherwise.
    f, t : (K,) int arrays
        An element mapping each tuple to the orbit's least normal form.

    """
    K, k = E.shape
    n = sym.n
    best = np.full(K, np.iinfo(np.int64).max, dtype=np.int64)
    bf = np.zeros(K, dtype=np.intp)
    bt = np.zeros(K, dtype=np.intp)
    flips = (0, 1) if sym.reflection is not None else (0,)
    for f in flips:
        M = sym.apply(f, 0, E)
        if f and cyclic:
            M = M[:, [0] + list(range(k - 1, 0, -1))]       # the tips' order reverses
        for base in range(k):                               # that element into [0, shift)
            t = (M[:, base] % sym.shift) - M[:, base]
            key = _normal_key(((M + t[:, None]) % n), cyclic, n)
            better = key < best
            best = np.where(better, key, best)
            bf = np.where(better, f, bf)
            bt = np.where(better, t % n, bt)
    return best, bf, bt


def _normal_key(E: IntArray, cyclic: bool, n: int) -> IntArray:
    """Base-n key of each tuple in normal form: sorted, or rotated to put the least first."""
    if cyclic:
        first = np.argmin(E, axis=1)
        idx = (first[:, None] + np.arange(E.shape[1])[None, :]) % E.shape[1]
        E = np.take_along_axis(E, idx, axis=1)
    else:
        E = np.sort(E, axis=1)
    key = np.zeros(len(E), dtype=np.int64)
    for col in range(E.shape[1]):
        key = key * n + E[:, col]
    out: IntArray = key
    return out
