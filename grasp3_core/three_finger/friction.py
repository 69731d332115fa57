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
Friction: the closure quality of an optimal grasp with Coulomb friction (paper, section III).

An optimal frictionless grasp is a closure grasp for any friction ``mu > 0``. This module
measures how good: the exact quality ``Q`` (the largest origin-centred ball inside the hull of
the six cone-edge wrenches ``[F_x, F_y, tau]``, torque about the centre over
``torque_length``), the paper's bound (as printed, and corrected: it lost a square), and a
closed-form lower bound ``max(B1, B2, B3)`` for every ``mu``. Conventions, derivations, where
the paper's claim holds and how tight the bounds are: ``docs/friction.md``.
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np
import numpy.typing as npt

from .._arrays import FloatArray
from .._values import plain
from ..errors import InvalidParameterError
from ..geometry.metrics import alpha_max_of_angles, equilibrium_forces, rho_con_of_alpha
from ..geometry.slabs import normal_angles
from ..geometry.wrenches import (check_array as _check_array, check_contacts as _check_contacts,
                                 check_positive as _check_positive, cone_half_angle,
                                 cone_wrenches, grasp_epsilon, hull_quality, support_function)
from ..result import GraspResult
from ..tolerances import (CONCURRENCY_TOL, TINY, TORQUE_LENGTH_MAX_RELATIVE,
                          TORQUE_LENGTH_MIN_RELATIVE)

__all__ = [
    'InvalidParameterError',
    'FrictionQuality',
    'cone_half_angle',
    'cone_wrenches',
    'hull_quality',
    'support_function',
    'paper_bound',
    'printed_paper_bound',
    'check_torque_length',
    'closure_lower_bound',
    'friction_quality',
]

#: The sign patterns sigma of three contacts, up to a global flip.
_SIGNS = np.array([[1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]], dtype=float)


# --- validation -------------------------------------------------------------

def check_torque_length(torque_length: object, radius: float) -> float:
    """
    Check the friction report's torque length ``L`` against the part's radius.

    ``L`` must be finite and within ``TORQUE_LENGTH_MIN_RELATIVE..TORQUE_LENGTH_MAX_RELATIVE``
    (1e-6..1e6) times ``radius`` (the largest vertex distance from the vertices' mean): there
    the torque and force components of the wrenches keep the hull computation's precision, and
    the guaranteed bound is never above the exact quality (test/core/test_friction.py).

    >>> check_torque_length(0.5, radius=2.0)
    0.5
    """
    L = _check_positive(torque_length, 'torque_length')
    lo, hi = TORQUE_LENGTH_MIN_RELATIVE, TORQUE_LENGTH_MAX_RELATIVE
    if not lo * radius <= L <= hi * radius:
        raise InvalidParameterError(
            f'torque_length {plain(L)} is outside {lo:g}..{hi:g} times '
            f"the part's radius ({plain(radius)})")
    return L


# --- the paper's bound and ours ---------------------------------------------

def _lever_arms(contacts: npt.ArrayLike, center: npt.ArrayLike,
                torque_length: float) -> FloatArray:
    P = _check_array(contacts, (None, 2), 'contacts')
    c = _check_array(center, (2,), 'center')
    if len(P) == 0:
        raise InvalidParameterError('contacts must have at least one point')
    out: FloatArray = np.hypot(*(P - c).T) / _check_positive(torque_length, 'torque_length')
    return out


def paper_bound(contacts: npt.ArrayLike, center: npt.ArrayLike, mu: float,
                torque_length: float = 1.0) -> float:
    """
    Evaluate the paper's quality bound, corrected: ``min_i |p_i - c| mu / sqrt(1 + mu^2) / L``.

    This is the height above the force plane of the torques ``sin(atan mu) |p_i - c| / L``
    of the cone edges (paper, section III).  It bounds :func:`hull_quality`
    only for small enough ``mu`` and only when the centre is on the inner side
    of every contacted edge line; see ``docs/friction.md``.

    >>> round(paper_bound([[1, 0], [0, 2]], [0, 0], mu=0.75), 12)
    0.6
    """
    mu = _check_positive(mu, 'mu')
    d = float(np.min(_lever_arms(contacts, center, torque_length)))
    return d * mu / math.sqrt(1 + mu * mu)


def printed_paper_bound(contacts: npt.ArrayLike, center: npt.ArrayLike, mu: float,
                        torque_length: float = 1.0) -> float:
    """
    Evaluate the bound as printed: ``min_i |p_i - c| mu / sqrt(1 + mu) / L`` (a typo).

    Kept so that the tests can show that the geometry gives :func:`paper_bound` instead.
    """
    mu = _check_positive(mu, 'mu')
    d = float(np.min(_lever_arms(contacts, center, torque_length)))
    return d * mu / math.sqrt(1 + mu)


def closure_lower_bound(contacts: npt.ArrayLike, normals: npt.ArrayLike, center: npt.ArrayLike,
                        mu: float,
                        torque_length: float = 1.0) -> float:
    """
    Bound :func:`hull_quality` of the cone wrenches from below, for every ``mu > 0``.

    ``max(B1, B2, B3)`` of ``docs/friction.md`` (closed form), with
    ``s = sin(atan mu)``, ``k = cos(atan mu)``, ``rho = rho_con``, the
    equilibrium forces ``f_i``, ``t_i = (p_i - c)·n_i`` and ``V_i = [n_i_perp, t_i / L]``:

        B1 = max_sigma s T k rho / sqrt((s T)^2 + (k rho + s u)^2),
             T = |sum sigma_i f_i t_i| / L,  u = |sum sigma_i f_i n_i_perp|,
        B2 = s min_i f_i |det V| / |V_j x V_k|,
        B3 = max(s g rho / (1 + rho), s g - k),  g = 1 / max_sigma |V^-1 sigma|.

    Parameters
    ----------
    contacts, normals : (3, 2) arrays
        Contacts and inner normals of a force-closure grasp (``alpha_max < pi``)
        whose normal lines pass through ``center``.
    center : (2,) array
        The concurrency point.
    mu, torque_length : float
        As in :func:`cone_wrenches`.

    Returns
    -------
    float
        A number ``0 <= B <= hull_quality(cone_wrenches(...))``.

    Raises
    ------
    InvalidParameterError
        Bad ``mu``/``torque_length``/shapes, normals without force closure, or
        normal lines that miss the centre.

    Examples
    --------
    Equilateral normals, contacts at distance 1: for small mu ``B1`` is
    within ``O(mu^3)`` of the exact quality ``sin(atan mu)``.

    >>> t = np.radians([90, 210, 330])
    >>> n = -np.column_stack((np.cos(t), np.sin(t)))
    >>> b = closure_lower_bound(-n, n, [0, 0], mu=0.01)
    >>> q = hull_quality(cone_wrenches(-n, n, [0, 0], mu=0.01))
    >>> bool(b <= q < b * (1 + 1e-3))
    True

    """
    P, N, c = _check_contacts(contacts, normals, center)
    if len(P) != 3:
        raise InvalidParameterError(f'contacts must have shape (3, 2), got {P.shape}')
    a = cone_half_angle(mu)
    L = _check_positive(torque_length, 'torque_length')
    R = P - c
    size = max(1.0, float(np.max(np.abs(P))), float(np.max(np.abs(c))))
    miss = np.abs(R[:, 0] * N[:, 1] - R[:, 1] * N[:, 0])
    if np.any(miss > CONCURRENCY_TOL * size):
        raise InvalidParameterError(
            f'normal lines miss the centre by {float(miss.max()):.3g} (not concurrent)')
    rho = float(rho_con_of_alpha(alpha_max_of_angles(*normal_angles(N))))
    if not rho > 0:
        raise InvalidParameterError('normals are not force closure (alpha_max >= pi)')
    f = equilibrium_forces(N)
    t = np.einsum('ij,ij->i', R, N) / L
    s, k = math.sin(a), math.cos(a)
    Np = np.column_stack((-N[:, 1], N[:, 0]))
    # B1 for every sign pattern (a global flip changes nothing)
    T = np.abs(_SIGNS @ (f * t))
    u = np.linalg.norm(_SIGNS @ (f[:, None] * Np), axis=1)
    b1 = float(np.max(k * rho * s * T / np.maximum(np.hypot(s * T, k * rho + s * u), TINY)))
    V = np.column_stack((Np, t))
    cross = np.linalg.norm(np.cross(V[[1, 2, 0]], V[[2, 0, 1]]), axis=1)
    det = abs(float(np.linalg.det(V)))
    b2 = s * float(np.min(f * det / cross))
    b3 = 0.0
    if det > 0:
        gamma = 1.0 / float(np.max(np.linalg.norm(np.linalg.solve(V, _SIGNS.T), axis=0)))
        b3 = max(s * gamma * rho / (1 + rho), s * gamma - k)
    return max(b1, b2, b3)


# --- the grasp-level report -------------------------------------------------

@dataclass(frozen=True)
class FrictionQuality:
    """
    Closure quality of a grasp with friction (wrench-space units of :func:`cone_wrenches`).

    A value of plain floats: the dataclass's ``==`` and ``hash`` (by value).

    Attributes
    ----------
    mu : float
        Friction coefficient used.
    quality : float
        Exact ``Q``: radius of the largest origin-centred ball in the hull of
        the six cone-edge wrenches (:func:`hull_quality`).
    paper_bound : float
        The paper's corrected claim ``min_i |p_i - c| sin(atan mu) / L``;
        *not* guaranteed to be <= ``quality`` (large mu, mixed-side centres).
    lower_bound : float
        :func:`closure_lower_bound`, guaranteed ``<= quality``.
    torque_length : float
        ``L`` used to divide torques (polygon units).
    epsilon : float
        The quality every hand reports (:func:`~grasp3_core.geometry.wrenches.grasp_epsilon`):
        the same six cone edges with torques about the part's area centroid divided by its
        radius, so that three fingers and grippers compare on one number
        (``docs/grippers.md``).

    """

    mu: float
    quality: float
    paper_bound: float
    lower_bound: float
    torque_length: float
    epsilon: float = math.nan

    def to_dict(self) -> dict[str, float]:
        """Plain-float fields, for JSON."""
        return {'mu': self.mu, 'quality': self.quality, 'paper_bound': self.paper_bound,
                'lower_bound': self.lower_bound, 'torque_length': self.torque_length,
                'epsilon': self.epsilon}


def friction_quality(result: GraspResult, mu: float,
                     torque_length: float = 1.0) -> FrictionQuality | None:
    """
    Closure quality of an optimal frictionless grasp once its contacts have friction ``mu``.

    Parameters
    ----------
    result : GraspResult
        A grasp from :func:`grasp3_core.solve` (contacts, normals, centre).
    mu : float
        Coulomb friction coefficient, finite and > 0.
    torque_length : float
        ``L`` in polygon units (metres for ROS input), finite and > 0.

    Returns
    -------
    FrictionQuality or None
        None when ``result.feasible`` is False (no grasp to rate).

    Raises
    ------
    InvalidParameterError
        ``mu`` or ``torque_length`` not finite and > 0 (checked also for
        infeasible results).

    Examples
    --------
    >>> from grasp3_core import solve
    >>> r = solve([[0, 0], [1, 0], [0.5, 3 ** 0.5 / 2]])
    >>> fq = friction_quality(r, mu=0.1, torque_length=1.0)
    >>> bool(0 < fq.lower_bound <= fq.quality), round(fq.paper_bound, 12) == round(fq.quality, 12)
    (True, True)

    """
    mu = _check_positive(mu, 'mu')
    V = result.vertices
    L = check_torque_length(torque_length, float(np.max(np.hypot(*(V - V.mean(axis=0)).T))))
    if not result.feasible or result.center is None:
        return None
    c = result.center
    W = cone_wrenches(result.contacts, result.normals, c, mu, L)
    return FrictionQuality(
        mu=mu, quality=hull_quality(W),
        paper_bound=paper_bound(result.contacts, c, mu, L),
        lower_bound=closure_lower_bound(result.contacts, result.normals, c, mu, L),
        torque_length=L, epsilon=grasp_epsilon(V, result.contacts, result.normals, mu))
