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
The plain m-finger reference: every m-subset of the candidates, O(k^m) exact evaluations.

For tests on small inputs only (k <= 12 or so): each subset's epsilon is
:func:`~grasp3_core.geometry.wrenches.hull_quality` of its unit normal wrenches, one at a
time, with no pruning and no shared state with :mod:`grasp3_core.fingers.search`.
"""

from __future__ import annotations

import itertools

from .._arrays import FloatArray
from ..geometry.wrenches import hull_quality

__all__ = ['reference_sets']


def reference_sets(W: FloatArray, m: int) -> dict[tuple[int, ...], float]:
    """
    Return the epsilon of every m-subset (sorted index tuples) of the wrenches ``W``.

    >>> import numpy as np
    >>> W = np.vstack((np.eye(3), -np.eye(3)))
    >>> len(reference_sets(W, 4)), round(reference_sets(W, 6)[0, 1, 2, 3, 4, 5] * 3 ** 0.5, 12)
    (15, 1.0)
    """
    return {s: hull_quality(W[list(s)]) for s in itertools.combinations(range(len(W)), m)}
