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
Values, not objects: read-only arrays and equality by value for the result dataclasses.

The result types (``GraspResult``, ``Polygon``, ``Slabs``, ...) are frozen dataclasses of numpy
arrays, whose generated ``==`` is elementwise (ambiguous in ``bool``) and whose arrays anyone
could still write. :class:`FrozenArrays` copies the listed array fields at construction and
makes them read-only, and ``==`` compares by value (shape and elements, NaN equal to NaN); not
hashable, like numpy arrays. Also :func:`plain`: a number for an error message, no numpy repr
(``nan``, not ``np.float64(nan)``).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, ClassVar

import numpy as np
import numpy.typing as npt

from .checks import describe

__all__ = ['FrozenArrays', 'frozen_copy', 'plain', 'values_equal']


def frozen_copy(value: npt.ArrayLike, dtype: npt.DTypeLike | None = None) -> npt.NDArray[Any]:
    """
    Copy ``value`` into a read-only numpy array (the input is left writable).

    >>> a = np.zeros(2)
    >>> b = frozen_copy(a)
    >>> b.flags.writeable, a.flags.writeable
    (False, True)
    """
    out = np.array(value, dtype=dtype, copy=True)
    out.flags.writeable = False
    return out


def values_equal(a: object, b: object) -> bool:
    """
    Equality by value: arrays by shape and elements, NaN equal to NaN, recursively.

    Arrays (and array-likes inside tuples, lists and dicts) are equal when they have the same
    shape and equal elements, NaN matching NaN; floats likewise; everything else by ``==``.

    >>> values_equal((np.array([1.0, np.nan]), None), (np.array([1.0, np.nan]), None))
    True
    >>> values_equal(np.zeros((0, 2)), np.zeros(0))
    False
    """
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        if not (isinstance(a, np.ndarray) and isinstance(b, np.ndarray)):
            return False
        if a.shape != b.shape:
            return False
        try:
            return bool(np.array_equal(a, b, equal_nan=True))
        except TypeError:           # non-numeric dtypes have no NaN
            return bool(np.array_equal(a, b))
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return (type(a) is type(b) and len(a) == len(b)
                and all(values_equal(x, y) for x, y in zip(a, b)))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(values_equal(a[k], b[k]) for k in a)
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return bool(a == b)


class FrozenArrays:
    """
    Mixin for ``@dataclass(frozen=True, eq=False)`` classes holding numpy arrays.

    Subclasses list their array fields in ``_array_fields``; ``__post_init__`` replaces each
    (when not None) by a read-only copy (:func:`frozen_copy`).  ``==`` is
    :func:`values_equal` over the fields with ``compare=True``, between instances of the same
    class.  Not hashable (``__hash__ = None``).
    """

    _array_fields: ClassVar[tuple[str, ...]] = ()

    def __post_init__(self) -> None:
        """Copy and freeze the array fields."""
        for name in self._array_fields:
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, frozen_copy(value))

    def __eq__(self, other: object) -> bool:
        """Equal when of the same class with every compared field equal by value."""
        if type(other) is not type(self):
            return NotImplemented
        return all(values_equal(getattr(self, f.name), getattr(other, f.name))
                   for f in dataclasses.fields(self)  # type: ignore[arg-type]
                   if f.compare)

    __hash__ = None  # type: ignore[assignment]


def plain(x: object) -> str:
    """
    Format a value for messages: ``nan``, ``1.5``, ``3``, never ``np.float64(...)``.

    >>> plain(np.float64('nan')), plain(np.int64(3)), plain(2.5), plain('a')
    ('nan', '3', '2.5', "'a'")
    """
    return describe(x)
