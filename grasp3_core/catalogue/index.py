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
The index of a catalogue: nearest models by shape descriptor, before any fit.

The descriptors (rotation- and mirror-invariant, :func:`~grasp3_core.catalogue.fit.shape_of`)
of all N models are one (N, d) array; a query is one vectorised distance pass and a partial
sort, O(N d) numbers with no Python loop, so the fits after it cost the same at any N.
docs/catalogue.md, "Scale".
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .._arrays import FloatArray, IntArray

__all__ = ['DescriptorIndex']


class DescriptorIndex:
    """
    The descriptors of N models, queried for the ``k`` nearest (Euclidean) to one descriptor.

    >>> index = DescriptorIndex(np.array([[0.0, 0.0], [1.0, 0.0], [5.0, 5.0]]))
    >>> index.nearest(np.array([0.9, 0.1]), 2).tolist()
    [1, 0]
    """

    def __init__(self, descriptors: npt.ArrayLike) -> None:
        """Index the (N, d) ``descriptors`` (copied, read-only)."""
        D = np.array(descriptors, dtype=float, ndmin=2)
        D.flags.writeable = False
        self._D = D

    def __len__(self) -> int:
        """Return N."""
        return len(self._D)

    @property
    def descriptors(self) -> FloatArray:
        """Return the (N, d) read-only descriptors."""
        return self._D

    def nearest(self, query: FloatArray, k: int) -> IntArray:
        """Return the indices of the ``min(k, N)`` nearest descriptors, nearest first."""
        if not len(self._D):
            return np.zeros(0, dtype=np.intp)
        d2 = np.einsum('ij,ij->i', self._D - query, self._D - query)
        k = min(k, len(d2))
        part = np.argpartition(d2, k - 1)[:k] if k < len(d2) else np.arange(len(d2))
        out: IntArray = part[np.argsort(d2[part], kind='stable')]
        return out
