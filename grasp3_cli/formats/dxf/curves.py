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
The curves of a drawing, exactly: circular arcs, elliptic arcs and (rational) B-splines.

Each curve flattens itself into chords whose distance from the curve is provably at most a
given chord tolerance (with a vertex count known before any point is made, so that a bound
refuses a huge curve at once), and finds the points where its normal passes through a given
point (the contacts of a grasp placed on the true curve). Derivations: docs/inputs.md,
"Curves held to the curve".
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
import math

import numpy as np
import numpy.typing as npt

__all__ = ['FOOT_WINDOW', 'MIN_CHORDS_PER_TURN', 'Arc', 'Curve', 'EllipseArc', 'Spline']

FloatArray = npt.NDArray[np.float64]

#: Chords.  At least this many per full turn of an arc or an ellipse (a chord spans at most
#: a quarter turn), however large the chord tolerance.
MIN_CHORDS_PER_TURN = 4
#: Grid steps.  A foot of a normal is searched this far on either side of the planned contact.
FOOT_WINDOW = 64
#: Most Newton (or bisection) steps of a foot of a normal; 5 to 8 reach machine precision.
_FOOT_STEPS = 60


@dataclass(frozen=True)
class Curve:
    """
    A parametric plane curve ``P(t)``, ``t`` in ``[t0, t1]``, in metres.

    Attributes
    ----------
    kind : str
        The DXF entity it came from (``ARC``, ``CIRCLE``, ``ELLIPSE``, ``SPLINE``, or
        ``LWPOLYLINE``/``POLYLINE`` for a bulge).
    handle, layer : str
        The entity's handle ('' inside a block reference) and effective layer.
    t0, t1 : float
        The parameter range, ``t0 < t1``.

    """

    kind: str
    handle: str
    layer: str
    t0: float
    t1: float

    def chords(self, tolerance: float) -> int:
        """
        Return how many chords keep every chord within ``tolerance`` of the curve.

        Parameters
        ----------
        tolerance : float
            Largest distance between a chord and its piece of curve [m].

        Returns
        -------
        int
            The count, known before any point is made (the caller bounds it).

        """
        raise NotImplementedError

    def points(self, t: FloatArray) -> FloatArray:
        """
        Return the curve's points.

        Parameters
        ----------
        t : (k,) float64 array
            Parameters in ``[t0, t1]``.

        Returns
        -------
        (k, 2) float64 array
            ``P(t)`` [m].

        """
        raise NotImplementedError

    def tangents(self, t: FloatArray) -> FloatArray:
        """Return ``P'(t)``, (k, 2) [m per parameter unit], for parameters (k,)."""
        raise NotImplementedError

    def params(self, tolerance: float) -> FloatArray:
        """
        Return the parameters of the chord ends.

        Parameters
        ----------
        tolerance : float
            The chord tolerance [m].

        Returns
        -------
        (chords(tolerance) + 1,) float64 array
            Increasing, from t0 to t1.

        """
        return np.linspace(self.t0, self.t1, self.chords(tolerance) + 1)

    def second(self, t: FloatArray) -> FloatArray:
        """Return ``P''(t)``, (k, 2), for parameters (k,)."""
        raise NotImplementedError

    def foot(self, x: FloatArray, grid: FloatArray, near: int) -> float | None:
        """
        Return the parameter nearest ``grid[near]`` where the normal passes through ``x``.

        Parameters
        ----------
        x : (2,) float64 array
            The point [m].
        grid : (k,) float64 array
            Increasing parameters from t0 to t1 (the flattening's).
        near : int
            Index in ``grid`` to search around: roots of ``g(t) = (P(t) - x) . P'(t)`` are
            bracketed in the :data:`FOOT_WINDOW` steps on either side (so that a foot is
            tracked, and the cost bounded, however long the curve).

        Returns
        -------
        float or None
            The root, by safeguarded Newton steps to machine precision, strictly inside
            ``(t0, t1)`` (a finger needs a normal: no end point); None when there is none.

        """
        lo, hi = max(0, near - FOOT_WINDOW), min(len(grid) - 1, near + FOOT_WINDOW)
        window = grid[lo:hi + 1]
        g = self._g(window, x)
        flips = np.flatnonzero(np.sign(g[:-1]) * np.sign(g[1:]) <= 0)
        if len(flips) == 0:
            return None
        k = int(flips[np.argmin(np.abs(flips + lo - near))])
        t = self._root(x, float(window[k]), float(window[k + 1]), float(g[k]))
        return t if self.t0 < t < self.t1 else None

    def derivatives(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Return ``P(t), P'(t), P''(t)`` at one parameter, each (2,)."""
        T = np.array([t])
        return self.points(T)[0], self.tangents(T)[0], self.second(T)[0]

    def _root(self, x: FloatArray, a: float, b: float, ga: float) -> float:
        """Newton steps on g in the bracket [a, b], bisecting when a step leaves it."""
        t = 0.5 * (a + b)
        for _ in range(_FOOT_STEPS):
            P, d1, d2 = self.derivatives(t)
            P = P - x
            g = float(P @ d1)
            if abs(g) <= 1e-15 * float(np.hypot(*P) * np.hypot(*d1)) or b - a <= 1e-15 * (
                    abs(a) + abs(b)):
                return t
            if (g < 0) == (ga < 0):
                a, ga = t, g
            else:
                b = t
            dg = float(d1 @ d1 + P @ d2)
            step = t - g / dg if dg != 0.0 else 0.5 * (a + b)
            t = step if a < step < b else 0.5 * (a + b)
        return t

    def _g(self, t: FloatArray, x: FloatArray) -> FloatArray:
        out: FloatArray = np.einsum('ij,ij->i', self.points(t) - x, self.tangents(t))
        return out


@dataclass(frozen=True)
class Arc(Curve):
    """
    A circular arc: ``P(t) = centre + radius (cos t, sin t)``, ``t`` from t0 to t1 [rad].

    A clockwise arc (a mirrored or negatively extruded one) is the same set with its range
    taken counter-clockwise; the direction of travel does not matter for the outline.
    """

    centre: tuple[float, float] = (0.0, 0.0)
    radius: float = 1.0

    def chords(self, tolerance: float) -> int:
        """Return the chord count whose sagitta ``r (1 - cos(phi / 2))`` is within tolerance."""
        sweep = self.t1 - self.t0
        ratio = tolerance / (2.0 * self.radius)
        phi = 4.0 * math.asin(math.sqrt(ratio)) if ratio < 1.0 else 2.0 * math.pi
        phi = min(phi, 2.0 * math.pi / MIN_CHORDS_PER_TURN)
        return _count(sweep / phi)

    def points(self, t: FloatArray) -> FloatArray:
        """Return ``P(t)``."""
        out: FloatArray = np.asarray(self.centre) + self.radius * np.column_stack(
            [np.cos(t), np.sin(t)])
        return out

    def tangents(self, t: FloatArray) -> FloatArray:
        """Return ``P'(t)``."""
        out: FloatArray = self.radius * np.column_stack([-np.sin(t), np.cos(t)])
        return out

    def second(self, t: FloatArray) -> FloatArray:
        """Return ``P''(t)``."""
        out: FloatArray = -self.radius * np.column_stack([np.cos(t), np.sin(t)])
        return out

    def foot(self, x: FloatArray, grid: FloatArray, near: int) -> float | None:
        """Return the foot in closed form: of the two on the line through centre and x."""
        d = np.asarray(x, dtype=np.float64) - np.asarray(self.centre)
        a = math.atan2(float(d[1]), float(d[0]))
        turn = 2.0 * math.pi
        inside = [t for t in (self.t0 + (base - self.t0) % turn for base in (a, a + math.pi))
                  if self.t0 < t < self.t1]
        if not inside:
            return None
        ref = float(grid[near])
        return min(inside, key=lambda t: abs(math.remainder(t - ref, turn)))


@dataclass(frozen=True)
class EllipseArc(Curve):
    """
    An elliptic arc: ``P(t) = centre + cos t * major + sin t * minor``, t from t0 to t1.

    ``major`` and ``minor`` are the semi-axis vectors (perpendicular; ``minor`` to the left of
    ``major`` for a counter-clockwise ellipse, to the right for a mirrored one).
    """

    centre: tuple[float, float] = (0.0, 0.0)
    major: tuple[float, float] = (1.0, 0.0)
    minor: tuple[float, float] = (0.0, 1.0)

    def chords(self, tolerance: float) -> int:
        """
        Return the chord count of steps ``h`` with ``h^2 / 8 * max|P''| <= tolerance``.

        ``|P''(t)| = |P(t) - centre| <= |major|``: the interpolation error of a chord over a
        parameter step h is at most ``h^2 / 8`` times that.
        """
        a = math.hypot(*self.major)
        h = math.sqrt(8.0 * tolerance / a)
        h = min(h, 2.0 * math.pi / MIN_CHORDS_PER_TURN)
        return _count((self.t1 - self.t0) / h)

    def points(self, t: FloatArray) -> FloatArray:
        """Return ``P(t)``."""
        out: FloatArray = (np.asarray(self.centre) + np.outer(np.cos(t), self.major)
                           + np.outer(np.sin(t), self.minor))
        return out

    def tangents(self, t: FloatArray) -> FloatArray:
        """Return ``P'(t)``."""
        out: FloatArray = -np.outer(np.sin(t), self.major) + np.outer(np.cos(t), self.minor)
        return out

    def second(self, t: FloatArray) -> FloatArray:
        """Return ``P''(t)``."""
        out: FloatArray = -np.outer(np.cos(t), self.major) - np.outer(np.sin(t), self.minor)
        return out


@dataclass(frozen=True)
class Spline(Curve):
    """
    A (rational) B-spline of the drawing: degree, knots, control points and weights.

    Evaluated in homogeneous coordinates ``(w x, w y, w)`` by de Boor's algorithm; its
    chords are bounded span by span with the derivative control polygons (convex hull
    property), so the bound holds for rational splines too (positive weights).
    """

    degree: int = 3
    knots: tuple[float, ...] = ()
    control: tuple[tuple[float, float], ...] = ()
    weights: tuple[float, ...] = ()

    @cached_property
    def _homogeneous(self) -> FloatArray:
        C = np.asarray(self.control, dtype=np.float64)
        w = np.asarray(self.weights, dtype=np.float64)
        out: FloatArray = np.column_stack([C * w[:, None], w])
        return out

    @cached_property
    def _derivatives(self) -> tuple[tuple[FloatArray, FloatArray], tuple[FloatArray, FloatArray]]:
        """Return the first and second derivatives' control points and knots (homogeneous)."""
        U, p = np.asarray(self.knots, dtype=np.float64), self.degree
        D1, U1 = _derivative(self._homogeneous, U, p)
        D2, U2 = _derivative(D1, U1, p - 1) if p >= 2 else (np.zeros((0, 3)), U1)
        return (D1, U1), (D2, U2)

    def _spans(self) -> list[tuple[int, float, float]]:
        U = self.knots
        p = self.degree
        return [(i, U[i], U[i + 1]) for i in range(p, len(U) - p - 1)
                if U[i + 1] > U[i] and U[i + 1] > self.t0 and U[i] < self.t1]

    def chords_per_span(self, tolerance: float) -> list[tuple[float, float, int]]:
        """Return ``(start, end, chords)`` of each knot span, each chord within tolerance."""
        p = self.degree
        H = self._homogeneous
        (D1, _), (D2, _) = self._derivatives
        out = []
        for i, lo, hi in self._spans():
            lo, hi = max(lo, self.t0), min(hi, self.t1)
            bound = _second_derivative_bound(H[i - p:i + 1], D1[i - p:i], D2[max(0, i - p):i - 1])
            steps = 1.0 if bound == 0.0 else (hi - lo) / math.sqrt(8.0 * tolerance / bound)
            out.append((lo, hi, _count(steps)))
        return out

    def chords(self, tolerance: float) -> int:
        """Return the total chord count of :meth:`chords_per_span`."""
        return sum(n for _, _, n in self.chords_per_span(tolerance))

    def params(self, tolerance: float) -> FloatArray:
        """Return the chord ends: equal steps within each knot span."""
        pieces = [np.linspace(lo, hi, n + 1)[:-1] for lo, hi, n in
                  self.chords_per_span(tolerance)]
        return np.concatenate(pieces + [np.array([self.t1])])

    def _evaluate(self, t: FloatArray, order: int) -> list[FloatArray]:
        """Return ``[A, A', A'']`` (homogeneous, up to ``order``) at ``t``."""
        U = np.asarray(self.knots, dtype=np.float64)
        (D1, U1), (D2, U2) = self._derivatives
        out = [_deboor(self._homogeneous, U, self.degree, t)]
        if order >= 1:
            out.append(_deboor(D1, U1, self.degree - 1, t))
        if order >= 2:
            out.append(_deboor(D2, U2, self.degree - 2, t) if self.degree >= 2
                       else np.zeros_like(out[0]))
        return out

    def derivatives(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Return ``P, P', P''`` at one parameter from one evaluation of ``A, A', A''``."""
        A, dA, ddA = (v[0] for v in self._evaluate(np.array([t]), 2))
        w, dw, ddw = A[2], dA[2], ddA[2]
        P = A[:2] / w
        dP = (dA[:2] - dw * P) / w
        return P, dP, (ddA[:2] - 2.0 * dw * dP - ddw * P) / w

    def points(self, t: FloatArray) -> FloatArray:
        """Return ``P(t) = A / w`` of the homogeneous curve ``(A, w)``."""
        (A,) = self._evaluate(t, 0)
        out: FloatArray = A[:, :2] / A[:, 2:]
        return out

    def tangents(self, t: FloatArray) -> FloatArray:
        """Return ``P'(t) = (A' - w' P) / w``."""
        A, dA = self._evaluate(t, 1)
        P = A[:, :2] / A[:, 2:]
        out: FloatArray = (dA[:, :2] - dA[:, 2:] * P) / A[:, 2:]
        return out

    def second(self, t: FloatArray) -> FloatArray:
        """Return ``P''(t) = (A'' - 2 w' P' - w'' P) / w``."""
        A, dA, ddA = self._evaluate(t, 2)
        w = A[:, 2:]
        P = A[:, :2] / w
        dP = (dA[:, :2] - dA[:, 2:] * P) / w
        out: FloatArray = (ddA[:, :2] - 2.0 * dA[:, 2:] * dP - ddA[:, 2:] * P) / w
        return out


def _count(steps: float) -> int:
    """Return ``ceil(steps)``, at least 1 (inf and nan count as 1e300: refused by any bound)."""
    if not steps < 1e300:
        return 10**300
    return max(1, math.ceil(steps - 1e-9))


def _derivative(C: FloatArray, U: FloatArray, p: int) -> tuple[FloatArray, FloatArray]:
    """Return the control points and knots of the derivative of a degree-p B-spline."""
    if p == 0 or len(C) < 2:
        return np.zeros((max(0, len(C) - 1), C.shape[1])), U[1:-1]
    span = U[p + 1:p + len(C)] - U[1:len(C)]
    safe = np.where(span > 0, span, 1.0)
    D = p * (C[1:] - C[:-1]) / safe[:, None]
    D[span <= 0] = 0.0        # a repeated knot: that basis function is zero
    return D, U[1:-1]


def _second_derivative_bound(H: FloatArray, D1: FloatArray, D2: FloatArray) -> float:
    """
    Bound ``|P''|`` over one span of ``P = A / w`` from its active homogeneous control points.

    With ``A`` shifted to the span's control centroid ``c`` (``P''`` is shift invariant):
    ``|P - c| <= R``, ``w >= w_min``, ``|A'|, |w'| <= A1, W1``, ``|A''|, |w''| <= A2, W2``
    (convex hull property of each derivative's control points); then ``|P'| <= V`` with
    ``V = (A1 + W1 R) / w_min`` and ``|P''| <= (A2 + 2 W1 V + W2 R) / w_min``.
    """
    w = H[:, 2]
    P = H[:, :2] / w[:, None]
    c = P.mean(axis=0)
    R = float(np.max(np.hypot(*(P - c).T)))
    w_min = float(w.min())

    def shifted(D: FloatArray) -> tuple[float, float]:
        if len(D) == 0:
            return 0.0, 0.0
        A = D[:, :2] - D[:, 2:] * c
        return float(np.max(np.hypot(*A.T))), float(np.max(np.abs(D[:, 2])))
    A1, W1 = shifted(D1)
    A2, W2 = shifted(D2)
    V = (A1 + W1 * R) / w_min
    return (A2 + 2.0 * W1 * V + W2 * R) / w_min


def _deboor(C: FloatArray, U: FloatArray, p: int, t: FloatArray) -> FloatArray:
    """Evaluate the degree-p B-spline with control points C and knots U at t (vectorised)."""
    t = np.atleast_1d(np.asarray(t, dtype=np.float64))
    n = len(C)
    if len(t) == 1 and p > 0:
        return _deboor_one(C, U, p, float(t[0]))[None, :]
    if p == 0:
        k = np.clip(np.searchsorted(U, t, side='right') - 1, 0, n - 1)
        out0: FloatArray = C[k]
        return out0
    k = np.clip(np.searchsorted(U, t, side='right') - 1, p, n - 1)
    d = np.stack([C[k - p + j] for j in range(p + 1)], axis=1)    # (m, p + 1, dim)
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = k - p + j
            den = U[i + p - r + 1] - U[i]
            a = np.where(den > 0, (t - U[i]) / np.where(den > 0, den, 1.0), 0.0)
            d[:, j] = (1.0 - a)[:, None] * d[:, j - 1] + a[:, None] * d[:, j]
    out: FloatArray = d[:, p]
    return out


def _deboor_one(C: FloatArray, U: FloatArray, p: int, t: float) -> FloatArray:
    """De Boor's algorithm at one parameter, in plain floats (the Newton steps' case)."""
    n = len(C)
    k = min(max(int(np.searchsorted(U, t, side='right')) - 1, p), n - 1)
    u = U.tolist()
    d = [list(C[k - p + j]) for j in range(p + 1)]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = k - p + j
            den = u[i + p - r + 1] - u[i]
            a = (t - u[i]) / den if den > 0 else 0.0
            d[j] = [(1.0 - a) * x + a * y for x, y in zip(d[j - 1], d[j])]
    return np.asarray(d[p])
