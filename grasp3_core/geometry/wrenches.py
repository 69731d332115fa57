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
Wrench space, one definition for every hand: contact wrenches and the quality epsilon.

A unit force ``f`` at ``p`` on a part of area centroid ``g`` and radius ``L`` (the largest
vertex distance from ``g``) is the wrench ``[f_x, f_y, ((p - g) x f) / L]``. A contact gives
its two friction-cone edges (Coulomb ``mu``: :func:`cone_wrenches`) or, frictionless, its unit
inner normal (:func:`normal_wrenches`). A grasp's quality ``epsilon`` is the signed distance
from the origin to the boundary of the convex hull of its wrenches (:func:`hull_quality`;
many small hulls: :func:`hull_quality_many`, :func:`hull_facets_many`): positive iff force
closure, dimensionless, scale-free. Every hand shares it; derivation and conventions:
``docs/grippers.md`` and ``docs/friction.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
import itertools
import math

import numpy as np
import numpy.typing as npt

from .sums import dot
from .._arrays import BoolArray, FloatArray
from ..checks import check_real
from ..compiled import chosen, kernels
from ..errors import InvalidParameterError
from ..tolerances import HULL_TOL, TINY

#: Most points per set the compiled hull kernels take (numpy adds 8 or more pairwise).
KERNEL_POINTS = 7

__all__ = [
    'PartFrame',
    'check_array',
    'check_contacts',
    'check_positive',
    'cone_half_angle',
    'cone_wrenches',
    'grasp_epsilon',
    'hull_facets_many',
    'hull_quality',
    'hull_quality_each',
    'hull_quality_many',
    'normal_wrenches',
    'part_frame',
    'support_function',
]


# --- validation -------------------------------------------------------------

def check_positive(value: object, name: str) -> float:
    """Return ``value`` as a float, finite and > 0, or raise InvalidParameterError."""
    return check_real(value, name, minimum=0.0, exclusive=True)


def check_array(value: npt.ArrayLike, shape: tuple[int | None, ...], name: str) -> FloatArray:
    """Return ``value`` as a finite float array of ``shape`` (None: any length), or raise."""
    try:
        a: FloatArray = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InvalidParameterError(f'{name} must be numeric') from None
    if a.ndim != len(shape) or any(s is not None and s != d for s, d in zip(shape, a.shape)):
        want = '(' + ', '.join('k' if s is None else str(s) for s in shape) + ')'
        raise InvalidParameterError(f'{name} must have shape {want}, got {a.shape}')
    if not np.all(np.isfinite(a)):
        raise InvalidParameterError(f'{name} has non-finite entries')
    return a


def check_contacts(contacts: npt.ArrayLike, normals: npt.ArrayLike,
                   center: npt.ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Check k contacts, k non-zero normals (returned unit) and one reference point."""
    P = check_array(contacts, (None, 2), 'contacts')
    N = check_array(normals, (len(P), 2), 'normals')
    c = check_array(center, (2,), 'center')
    norm = np.hypot(N[:, 0], N[:, 1])
    if len(P) == 0 or not np.all(norm > 0):
        raise InvalidParameterError('normals must be non-zero, one per contact (k >= 1)')
    return P, N / norm[:, None], c


def cone_half_angle(mu: float) -> float:
    """
    Half-angle ``atan(mu)`` of the Coulomb friction cone, radians.

    >>> round(cone_half_angle(1.0), 12) == round(math.pi / 4, 12)
    True
    """
    return math.atan(check_positive(mu, 'mu'))


# --- wrenches ---------------------------------------------------------------

def cone_wrenches(contacts: npt.ArrayLike, normals: npt.ArrayLike, center: npt.ArrayLike,
                  mu: float, torque_length: float = 1.0) -> FloatArray:
    """
    Wrenches of the friction-cone edges of point contacts.

    Parameters
    ----------
    contacts : (k, 2) array
        Contact points, input frame and length units.
    normals : (k, 2) array
        Inner normals (finger push directions); normalised here.
    center : (2,) array
        Torque reference point (the concurrency point of an optimal grasp).
    mu : float
        Coulomb friction coefficient, > 0; cone half-angle ``atan(mu)``.
    torque_length : float
        ``L`` (polygon units, > 0): torques are divided by it.

    Returns
    -------
    (2k, 3) array
        Rows ``[F_x, F_y, tau]``: contact i gives rows ``2i`` (edge
        ``cos(a) n_i + sin(a) n_i_perp``) and ``2i + 1`` (``- sin(a) n_i_perp``);
        ``|F| = 1`` and ``tau = ((p_i - c) x F) / L``.

    Raises
    ------
    InvalidParameterError
        ``mu`` or ``torque_length`` not finite and > 0, or bad array shapes.

    Examples
    --------
    >>> W = cone_wrenches([[1, 0]], [[-1, 0]], [0, 0], mu=1.0)
    >>> np.round(W * 2 ** 0.5, 12).tolist()
    [[-1.0, -1.0, -1.0], [-1.0, 1.0, 1.0]]

    """
    P, N, c = check_contacts(contacts, normals, center)
    a = cone_half_angle(mu)
    L = check_positive(torque_length, 'torque_length')
    Np = np.column_stack((-N[:, 1], N[:, 0]))
    F = np.stack((math.cos(a) * N + math.sin(a) * Np,
                  math.cos(a) * N - math.sin(a) * Np), axis=1).reshape(-1, 2)
    R = np.repeat(P - c, 2, axis=0)
    tau = (R[:, 0] * F[:, 1] - R[:, 1] * F[:, 0]) / L
    return np.column_stack((F, tau))


# --- the exact quality ------------------------------------------------------

def support_function(wrenches: npt.ArrayLike, directions: npt.ArrayLike) -> FloatArray:
    """Support function ``h(z) = max_j z·w_j`` of the hull, for each row ``z``."""
    W = np.asarray(wrenches, dtype=float)
    Z = np.atleast_2d(np.asarray(directions, dtype=float))
    out: FloatArray = (Z @ W.T).max(axis=1)
    return out


def _dist_to_triangles(A: FloatArray, B: FloatArray, C: FloatArray) -> float:
    """
    Smallest distance from the origin to the closed triangles ``ABC`` (rows).

    Exact case analysis: the closest point is a vertex, the clamped foot on an
    edge, or the foot on the plane if its barycentric coordinates are all
    non-negative (non-degenerate triangles only).
    """
    best = np.min(np.linalg.norm(np.concatenate((A, B, C)), axis=1))
    for X, Y in ((A, B), (B, C), (C, A)):
        D = Y - X
        dd = np.einsum('ij,ij->i', D, D)
        ok = dd > 0
        t = np.where(ok, -np.einsum('ij,ij->i', X, D) / np.where(ok, dd, 1.0), 0.0)
        foot = X + np.clip(t, 0.0, 1.0)[:, None] * D
        best = min(best, float(np.min(np.linalg.norm(foot, axis=1))))
    E1, E2 = B - A, C - A
    Nrm = np.cross(E1, E2)
    nn = np.einsum('ij,ij->i', Nrm, Nrm)
    scale = np.maximum(np.einsum('ij,ij->i', E1, E1), np.einsum('ij,ij->i', E2, E2))
    ok = nn > (HULL_TOL * scale) ** 2
    if np.any(ok):
        A, E1, E2, Nrm, nn = A[ok], E1[ok], E2[ok], Nrm[ok], nn[ok]
        # foot of the origin on the plane: X = A + u E1 + v E2, with -A = X - A + w Nrm
        u = np.einsum('ij,ij->i', np.cross(-A, E2), Nrm) / nn
        v = np.einsum('ij,ij->i', np.cross(E1, -A), Nrm) / nn
        inside = (u >= 0) & (v >= 0) & (u + v <= 1)
        if np.any(inside):
            d = np.abs(np.einsum('ij,ij->i', A, Nrm))[inside] / np.sqrt(nn[inside])
            best = min(best, float(np.min(d)))
    return float(best)


def hull_quality(wrenches: npt.ArrayLike) -> float:
    """
    Signed distance from the origin to the boundary of the convex hull of points in R^3.

    Exact enumeration for small point sets (O(m^4) for m points; meant for
    the six cone edges): every plane through three of the points that has
    all points on one side is a facet plane.

    Parameters
    ----------
    wrenches : (m, 3) array, m >= 1
        Points of wrench space ``[F_x, F_y, tau]``.

    Returns
    -------
    float
        If the origin is in the hull: the distance to its boundary, the radius
        of the largest ball about the origin inside the hull (>= 0; 0 on the
        boundary, and for every hull without interior: coplanar, collinear or
        single points).  Otherwise minus the distance from the origin to the hull.

    Examples
    --------
    The octahedron ``conv(+/- e_i)`` has inradius ``1/sqrt(3)``:

    >>> W = np.vstack((np.eye(3), -np.eye(3)))
    >>> round(hull_quality(W) * 3 ** 0.5, 12)
    1.0
    >>> hull_quality(W + [2, 0, 0])      # shifted: origin 1 away from the vertex (1, 0, 0)
    -1.0

    """
    W = check_array(wrenches, (None, 3), 'wrenches')
    if len(W) == 0:
        raise InvalidParameterError('wrenches must have at least one point')
    m = len(W)
    if m < 3:
        W = np.vstack((W, np.repeat(W[-1:], 3 - m, axis=0)))
        m = 3
    triples = np.array(list(itertools.combinations(range(m), 3)))
    A, B, C = W[triples[:, 0]], W[triples[:, 1]], W[triples[:, 2]]
    spread = np.linalg.svd(W - W.mean(axis=0), compute_uv=False)
    if spread[0] > 0 and spread[2] > HULL_TOL * spread[0]:
        Nrm = np.cross(B - A, C - A)
        length = np.linalg.norm(Nrm, axis=1)
        ok = length > HULL_TOL * spread[0] ** 2
        Nrm = Nrm[ok] / length[ok, None]
        off = np.einsum('ij,ij->i', Nrm, A[ok])
        S = W @ Nrm.T - off                       # (m, planes): side of each point
        tol = HULL_TOL * spread[0]
        below, above = np.all(S <= tol, axis=0), np.all(S >= -tol, axis=0)
        # outward facet normal: all points on the side -Nrm
        slack = np.concatenate((off[below], -off[above]))
        q = float(np.min(slack))
        if q >= 0:
            return q
    return -_dist_to_triangles(A, B, C)


def hull_facets_many(wrenches: npt.ArrayLike) -> tuple[FloatArray, FloatArray, BoolArray]:
    """
    Facet planes of many small hulls: every plane through three points with all on one side.

    Parameters
    ----------
    wrenches : (B, m, 3) array, m >= 3
        B point sets of wrench space.

    Returns
    -------
    normals : (B, P, 3) float array
        For each of the ``P = C(m, 3)`` triples (lexicographic order), the unit normal of its
        plane pointing away from the points (outward), where ``facet``.
    offsets : (B, P) float array
        The support value ``normal . w`` of the plane (its signed distance from the origin,
        positive when the origin is on the points' side), where ``facet``; a plane with every
        point on it (a flat hull) is oriented to make it ``<= 0``.
    facet : (B, P) bool array
        The triple spans a plane (not collinear) with every point on one side of it, within
        ``HULL_TOL`` of the spread.

    """
    W = np.asarray(wrenches, dtype=float)
    if W.ndim != 3 or W.shape[2] != 3 or W.shape[1] < 3:
        raise InvalidParameterError(f'wrenches must have shape (B, m >= 3, 3), got {W.shape}')
    T = _triples(W.shape[1])
    A, B, C = W[:, T[:, 0]], W[:, T[:, 1]], W[:, T[:, 2]]          # (B, planes, 3)
    N = np.cross(B - A, C - A)
    length = np.linalg.norm(N, axis=2)
    spread = np.max(np.linalg.norm(W - W.mean(axis=1, keepdims=True), axis=2), axis=1)
    ok = length > HULL_TOL * np.maximum(spread, TINY)[:, None] ** 2
    N = N / np.where(ok, length, 1.0)[..., None]
    off = dot(N, A)
    S = dot(W[:, None, :, :], N[:, :, None, :]) - off[..., None]    # (B, planes, m)
    tol = HULL_TOL * spread[:, None, None]
    below = ok & np.all(S <= tol, axis=2)
    above = ok & np.all(S >= -tol, axis=2)
    # outward: the points below the plane; a flat hull (both sides) faces away from the origin
    flip = (above & ~below) | (above & below & (off > 0))
    sign = np.where(flip, -1.0, 1.0)
    return N * sign[..., None], off * sign, below | above


def _triples(m: int) -> npt.NDArray[np.intp]:
    """Return the ``C(m, 3)`` index triples in lexicographic order, (P, 3)."""
    return np.array(list(itertools.combinations(range(m), 3)), dtype=np.intp).reshape(-1, 3)


def hull_quality_many(wrenches: npt.ArrayLike, compiled: bool | None = None) -> FloatArray:
    """
    Evaluate :func:`hull_quality` of many small hulls at once, exactly where it is positive.

    Every plane through three of a hull's m points with all m points on one side (within
    ``HULL_TOL`` of the spread) is a facet plane (:func:`hull_facets_many`); the result is
    the smallest signed distance of the origin to those planes, positive on the points' side.
    When the origin is strictly inside a full-dimensional hull this is its distance to the
    boundary, exactly :func:`hull_quality`.  Otherwise it is an *upper bound* of
    :func:`hull_quality` that is ``<= 0`` (a facet plane separates the origin from the hull,
    or the hull is flat), which is all a planner needs to compare and prune.  O(B m^4) work,
    vectorised over the B hulls; in C++ when the extension is built (``compiled=None``) and
    ``m <= KERNEL_POINTS``, with the same values.

    Parameters
    ----------
    wrenches : (B, m, 3) array, m >= 3
        B point sets of wrench space.
    compiled : bool or None
        The C++ kernel when built (None), never (False: the numpy reference), or required
        (True: RuntimeError without the extension).

    Returns
    -------
    (B,) float array

    Examples
    --------
    >>> W = np.vstack((np.eye(3), -np.eye(3)))
    >>> q = hull_quality_many(np.stack((W, W + [2, 0, 0])))
    >>> round(float(q[0]) * 3 ** 0.5, 12), bool(q[1] <= 0)
    (1.0, True)

    """
    W = np.asarray(wrenches, dtype=float)
    native = chosen(compiled, kernels, 'hull quality')
    if (native is not None and W.ndim == 3 and W.shape[2] == 3
            and 3 <= W.shape[1] <= KERNEL_POINTS):
        q: FloatArray = native.hull_quality(W, HULL_TOL, TINY)
        return q
    if W.ndim == 3 and W.shape[1:] == (4, 3):
        return _tetrahedron_quality(W)
    _, off, facet = hull_facets_many(W)
    out: FloatArray = np.min(np.where(facet, off, np.inf), axis=1)
    return np.where(np.isfinite(out), out, 0.0)


def hull_quality_each(wrenches: npt.ArrayLike) -> FloatArray:
    """
    Return :func:`hull_quality` of each of B point sets (B, m, 3), batched where it is positive.

    :func:`hull_quality_many` is exactly the hull quality where it is positive; the other
    sets (origin outside or on the boundary, flat hulls) are evaluated one by one.

    >>> W = np.vstack((np.eye(3), -np.eye(3)))
    >>> [round(float(q), 6) for q in hull_quality_each(np.stack((W, W + [2, 0, 0])))]
    [0.57735, -1.0]
    """
    W = np.asarray(wrenches, dtype=float)
    out = hull_quality_many(W)
    for b in np.flatnonzero(~(out > 0)):
        out[b] = hull_quality(W[b])
    return out


def _tetrahedron_quality(W: FloatArray) -> FloatArray:
    """
    :func:`hull_quality_many` of tetrahedra (B, 4, 3): the four faces are the facets.

    Each face's plane, oriented away from the opposite vertex, is a facet; the smallest
    signed distance of the origin (positive inside) is epsilon when the origin is inside and
    ``<= 0`` otherwise.  A flat tetrahedron (volume within ``HULL_TOL`` of its size) has no
    interior: 0.
    """
    out = np.full(len(W), np.inf)
    spread = np.max(np.linalg.norm(W - W.mean(axis=1, keepdims=True), axis=2), axis=1)
    flat = np.zeros(len(W), dtype=bool)
    for a, b, c, o in ((0, 1, 2, 3), (0, 1, 3, 2), (0, 2, 3, 1), (1, 2, 3, 0)):
        N = np.cross(W[:, b] - W[:, a], W[:, c] - W[:, a])
        length = np.linalg.norm(N, axis=1)
        off = dot(N, W[:, a])
        side = dot(N, W[:, o]) - off                                    # the volume, x6
        floor = np.maximum(spread, TINY)
        flat |= np.abs(side) <= HULL_TOL * (floor * floor * floor)
        dist = np.where(side < 0, off, -off) / np.maximum(length, TINY)
        out = np.minimum(out, dist)
    result: FloatArray = np.where(flat, 0.0, out)
    return result


# --- the part's frame and the grasp's epsilon -------------------------------

@dataclass(frozen=True)
class PartFrame:
    """
    Torque reference of a part: its area centroid ``g`` and radius ``L``.

    ``L`` is the largest distance of a vertex from ``g`` (same units as the vertices).
    """

    centroid: tuple[float, float]
    radius: float


def part_frame(vertices: npt.ArrayLike) -> PartFrame:
    """
    Compute the area centroid and the radius of a simple polygon (either orientation).

    >>> part_frame([[0, 0], [2, 0], [2, 2], [0, 2]])
    PartFrame(centroid=(1.0, 1.0), radius=1.4142135623730951)
    """
    V = check_array(vertices, (None, 2), 'vertices')
    o = V.mean(axis=0)                       # shift first: areas of far-away parts stay exact
    P = V - o
    Q = np.roll(P, -1, axis=0)
    cross = P[:, 0] * Q[:, 1] - Q[:, 0] * P[:, 1]
    area2 = float(cross.sum())
    if area2 == 0:
        raise InvalidParameterError('vertices enclose no area')
    g = ((P + Q) * cross[:, None]).sum(axis=0) / (3.0 * area2)
    radius = float(np.max(np.hypot(*(P - g).T)))
    c = g + o
    return PartFrame(centroid=(float(c[0]), float(c[1])), radius=radius)


def normal_wrenches(contacts: npt.ArrayLike, normals: npt.ArrayLike, center: npt.ArrayLike,
                    torque_length: float = 1.0) -> FloatArray:
    """
    Wrenches ``[n, ((p - center) x n) / L]`` of frictionless point contacts (unit normals).

    >>> normal_wrenches([[1, 0]], [[-1, 0]], [0, 0]).tolist()
    [[-1.0, 0.0, 0.0]]
    """
    P, N, c = check_contacts(contacts, normals, center)
    L = check_positive(torque_length, 'torque_length')
    R = P - c
    tau = (R[:, 0] * N[:, 1] - R[:, 1] * N[:, 0]) / L
    return np.column_stack((N, tau))


def grasp_epsilon(vertices: npt.ArrayLike, contacts: npt.ArrayLike, normals: npt.ArrayLike,
                  mu: float | None) -> float:
    """
    Epsilon of contacts on a part: the one quality of every hand (see the module docstring).

    Parameters
    ----------
    vertices : (n, 2) array
        The part (its area centroid and radius are the torque reference and length).
    contacts, normals : (k, 2) arrays
        Contact points and inner normals.
    mu : float or None
        Friction coefficient (> 0): the cone edges; None: frictionless unit normals.

    Examples
    --------
    Two frictional contacts squeezing a unit square across its middle:

    >>> sq = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> e = grasp_epsilon(sq, [[0, 0.5], [1, 0.5]], [[1, 0], [-1, 0]], mu=0.5)
    >>> round(e, 6)
    0.248069

    """
    frame = part_frame(vertices)
    if mu is None:
        W = normal_wrenches(contacts, normals, frame.centroid, frame.radius)
    else:
        W = cone_wrenches(contacts, normals, frame.centroid, mu, frame.radius)
    return hull_quality(W)
