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
Sums of a few terms in index order: the numpy references the compiled kernels match.

numpy's ``einsum`` adds short contractions in an order that depends on the CPU's vector units
(three terms as ``(x0 + x2) + x1`` under AVX-512), so a reference written with it would not
give the same bits everywhere; these add ``((x0 + x1) + x2) + ...`` on every machine, as the
C++ loops do (``docs/kernels.md``, "Bounds").
"""

from __future__ import annotations

import numpy as np

from .._arrays import FloatArray

__all__ = ['dot', 'ordered_sum']


def ordered_sum(x: FloatArray, axis: int = -1) -> FloatArray:
    """
    Sum ``x`` over ``axis`` in index order, ``((x_0 + x_1) + x_2) + ...``.

    >>> ordered_sum(np.array([[1e16, 1.0, -1e16]])).tolist()
    [0.0]
    """
    y = np.moveaxis(np.asarray(x, dtype=float), axis, -1)
    out: FloatArray = y[..., 0].copy()
    for k in range(1, y.shape[-1]):
        out += y[..., k]
    return out


def dot(a: FloatArray, b: FloatArray) -> FloatArray:
    """Return ``sum_k a[..., k] b[..., k]`` (broadcast), the products added in index order."""
    return ordered_sum(np.asarray(a) * np.asarray(b))
