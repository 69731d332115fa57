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
The tie rule every hand's listing follows: epsilon in tie classes first, then a tie-breaker.

Values within :data:`~grasp3_core.tolerances.EPSILON_TIE` of each other are one class, formed
greedily from the top; inside a class the hand's tie-breaker decides (grippers: the larger
robustness; m fingers: the smaller candidate indices; fixtures: the smaller class key).  The
cut at K comes after this order, so the first listed is always the reported best.  See
``docs/grippers.md``, "Ties".
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from ._arrays import IntArray
from .tolerances import EPSILON_TIE

__all__ = ['tie_classes', 'tie_order']


def tie_classes(values: npt.ArrayLike, count: int | None = None,
                tol: float = EPSILON_TIE) -> list[IntArray]:
    """
    Split items into tie classes, best first, until ``count`` items are covered.

    Parameters
    ----------
    values : (N,) array
        The items' values (larger is better); ``-inf`` and NaN items are left out.
    count : int or None
        Stop once the classes hold at least this many items (None: all items).
    tol : float
        The class of the best remaining value ``v`` holds every remaining item whose value
        is ``>= v - tol``.

    Returns
    -------
    list of int arrays
        Item indices of each class, in descending order of value inside it.

    Examples
    --------
    >>> [c.tolist() for c in tie_classes([0.5, 0.7, 0.7 - 1e-12, 0.3], tol=1e-9)]
    [[1, 2], [0], [3]]

    """
    v = np.asarray(values, dtype=float)
    keep = np.flatnonzero(np.isfinite(v))
    order = keep[np.argsort(-v[keep], kind='stable')]
    sv = -v[order]                                       # ascending
    out: list[IntArray] = []
    i, covered = 0, 0
    while i < len(order) and (count is None or covered < count):
        j = int(np.searchsorted(sv, sv[i] + tol, side='right'))
        out.append(order[i:j])
        covered += j - i
        i = j
    return out


def tie_order(values: npt.ArrayLike, keys: Sequence[Any], count: int | None = None,
              tol: float = EPSILON_TIE) -> IntArray:
    """
    Order items by the tie rule: tie classes best first, each sorted by ``keys``.

    Parameters
    ----------
    values : (N,) array
        Values, larger is better (:func:`tie_classes`).
    keys : sequence of N sort keys
        The tie-breaker of each item, smaller first (tuples compare lexicographically).
    count : int or None
        Order at least this many items (the classes covering them), None: all.
    tol : float
        The tie tolerance.

    Returns
    -------
    int array
        Item indices, best first; ``[:count]`` is the listing and ``[0]`` the best.

    Examples
    --------
    Two grasps tied in epsilon go by robustness (here the key is minus it):

    >>> tie_order([0.7, 0.7 + 1e-12, 0.5], [(-0.1,), (-0.3,), (0.0,)]).tolist()
    [1, 0, 2]

    """
    out = [int(i) for c in tie_classes(values, count, tol)
           for i in sorted(c.tolist(), key=lambda k: keys[k])]
    return np.array(out, dtype=np.intp)
