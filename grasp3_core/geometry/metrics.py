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
Grasp quality of three contact normals (paper, section II).

Three unit inner normals leave gaps ``alpha_1..3`` around the circle (summing to 2*pi);
``alpha_max`` is the largest. They positively span the plane (force closure) iff
``alpha_max < pi``, and then ``rho_con = cos(alpha_max / 2)`` (sum of finger forces <= 1) and
``rho_max = sin(alpha_max)`` (each finger force <= 1). Both decrease in ``alpha_max`` on
[2*pi/3, pi], so maximising rho_con is minimising alpha_max; the best of all triples is
rho_con = 1/2, an equilateral triangle of normals.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .slabs import TWO_PI
from .._arrays import FloatArray
from ..tolerances import FORCE_CLOSURE_EPS, RHO_TIE

__all__ = [
    'FORCE_CLOSURE_EPS',
    'RHO_TIE',
    'gaps_of_angles',
    'alpha_max_of_angles',
    'rho_con_of_alpha',
    'rho_max_of_alpha',
    'equilibrium_forces',
]


def gaps_of_angles(a: npt.ArrayLike, b: npt.ArrayLike, c: npt.ArrayLike) -> FloatArray:
    """
    Counter-clockwise gaps between three angles, vectorised.

    Parameters
    ----------
    a, b, c : array_like of float
        Angles [rad], any real values, broadcast together to one shape ``(...)``.

    Returns
    -------
    (..., 3) float array
        The gaps [rad] between consecutive angles in counter-clockwise order, from the
        smallest angle (reduced to [0, 2*pi)); they sum to 2*pi.

    Examples
    --------
    >>> np.round(gaps_of_angles(0.0, np.pi / 2, np.pi), 4).tolist()
    [1.5708, 1.5708, 3.1416]

    """
    lo, mid, hi = _sorted3(a, b, c)
    out: FloatArray = np.stack((mid - lo, hi - mid, TWO_PI - (hi - lo)), axis=-1)
    return out


def alpha_max_of_angles(a: npt.ArrayLike, b: npt.ArrayLike, c: npt.ArrayLike) -> FloatArray:
    """
    Largest angular gap between three directions, vectorised.

    Parameters
    ----------
    a, b, c : array_like of float
        Angles [rad], any real values, broadcast together to one shape ``(...)``.

    Returns
    -------
    (...) float array
        The largest of the three counter-clockwise gaps [rad], in [2*pi/3, 2*pi].

    """
    lo, mid, hi = _sorted3(a, b, c)
    out: FloatArray = np.maximum(np.maximum(mid - lo, hi - mid), TWO_PI - (hi - lo))
    return out


def _sorted3(a: npt.ArrayLike, b: npt.ArrayLike,
             c: npt.ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Reduce the three angles to [0, 2*pi) and sort them elementwise: (min, median, max)."""
    x = np.asarray(a, dtype=float) % TWO_PI
    y = np.asarray(b, dtype=float) % TWO_PI
    z = np.asarray(c, dtype=float) % TWO_PI
    lo_xy, hi_xy = np.minimum(x, y), np.maximum(x, y)
    return (np.minimum(lo_xy, z), np.maximum(lo_xy, np.minimum(hi_xy, z)),
            np.maximum(hi_xy, z))


def rho_con_of_alpha(alpha_max: npt.ArrayLike) -> FloatArray:
    """
    Residual radius under the sum-of-forces constraint: ``cos(alpha_max/2)``.

    Parameters
    ----------
    alpha_max : array_like of float
        Largest gaps [rad] (:func:`alpha_max_of_angles`).

    Returns
    -------
    float array, the shape of ``alpha_max``
        ``rho_con`` in (0, 1/2]; 0 where the triple is not force closure
        (``alpha_max >= pi - FORCE_CLOSURE_EPS``).

    Examples
    --------
    >>> rho_con_of_alpha([2 * np.pi / 3, np.pi]).round(6).tolist()
    [0.5, 0.0]

    """
    a = np.asarray(alpha_max, dtype=float)
    out: FloatArray = np.where(a < np.pi - FORCE_CLOSURE_EPS, np.cos(a / 2), 0.0)
    return out


def rho_max_of_alpha(alpha_max: npt.ArrayLike) -> FloatArray:
    """
    Residual radius under the max-force constraint: ``sin(alpha_max)``.

    Parameters
    ----------
    alpha_max : array_like of float
        Largest gaps [rad] (:func:`alpha_max_of_angles`).

    Returns
    -------
    float array, the shape of ``alpha_max``
        ``rho_max``; 0 where the triple is not force closure
        (``alpha_max >= pi - FORCE_CLOSURE_EPS``).

    """
    a = np.asarray(alpha_max, dtype=float)
    out: FloatArray = np.where(a < np.pi - FORCE_CLOSURE_EPS, np.sin(a), 0.0)
    return out


def equilibrium_forces(normals: npt.ArrayLike) -> FloatArray:
    """
    Non-negative finger forces f, sum 1, with ``sum_i f_i n_i = 0``.

    By Lami's theorem each force is proportional to the sine of the angle
    between the other two normals (taken counter-clockwise), which is
    positive for every force-closure triple.

    Parameters
    ----------
    normals : (3, 2) array_like
        Three unit contact normals, positively spanning the plane.

    Returns
    -------
    (3,) float array
        The forces, each in [0, 1], summing to 1.

    Examples
    --------
    >>> import numpy as np
    >>> n = np.array([[1, 0], [-0.5, 3 ** 0.5 / 2], [-0.5, -3 ** 0.5 / 2]])
    >>> np.round(equilibrium_forces(n), 6).tolist()
    [0.333333, 0.333333, 0.333333]

    """
    n = np.asarray(normals, dtype=float)

    def cross(p: FloatArray, q: FloatArray) -> float:
        return float(p[0] * q[1] - p[1] * q[0])

    w = np.array([cross(n[1], n[2]), cross(n[2], n[0]), cross(n[0], n[1])])
    # all three cross products share the sign of the triple's orientation
    w = w * np.sign(w.sum())
    w = np.clip(w, 0.0, None)
    out: FloatArray = w / w.sum()
    return out
