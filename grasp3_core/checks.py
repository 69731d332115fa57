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
Checks of API arguments: clean Python numbers out, a specific Grasp3Error for anything else.

Every public function of grasp3_core that takes a number, a count or a flag checks it here, so
that a bad argument (a string, None, a bool where a number is meant, a complex number, an
integer too large for a float, NaN) is refused with one message that names the argument and
shows its value as plain text, never as a numpy repr. In the style of pytransform3d's
``check_*`` validators.
"""

from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np
import numpy.typing as npt

from .errors import Grasp3Error, InvalidParameterError, MalformedVerticesError

__all__ = ['check_count', 'check_flag', 'check_points', 'check_real', 'describe']


def describe(value: Any, limit: int = 40) -> str:
    """
    Describe ``value`` in short plain text for an error message.

    Numbers print as Python numbers (``nan``, ``1e+400`` for a huge integer), never as
    ``np.float64(...)``; other values as their type and a shortened repr.

    >>> import numpy as np
    >>> describe(np.float64('nan')), describe(10 ** 400), describe('abc'), describe(None)
    ('nan', 'an integer of 401 digits', "'abc'", 'None')
    """
    if isinstance(value, (bool, np.bool_)) or value is None:
        return repr(None if value is None else bool(value))
    if isinstance(value, numbers.Integral):
        text = str(int(value)) if abs(int(value)) < 10 ** 30 else ''
        return text or f'an integer of {len(str(abs(int(value))))} digits'
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, numbers.Complex):
        return f'the complex number {complex(value)!r}'
    if isinstance(value, str):
        text = repr(value)
        return text if len(text) <= limit else text[:limit - 4] + "...'"
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        inner = ', '.join(describe(v, limit) for v in value[:8])
        inner += ', ...' if len(value) > 8 else ''
        if isinstance(value, list):
            text = f'[{inner}]'
        else:
            text = f'({inner},)' if len(value) == 1 else f'({inner})'
    else:
        text = f'{type(value).__name__} {value!r}'
    return text if len(text) <= limit else text[:limit - 3] + '...'


def _number(value: Any, name: str, error: type[Grasp3Error]) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise error(f'{name} must be a number, got {describe(value)}')
    try:
        return float(value)
    except OverflowError:
        raise error(f'{name} is too large: {describe(value)}') from None


def check_real(value: Any, name: str, *, minimum: float | None = None,
               exclusive: bool = False, maximum: float | None = None,
               error: type[Grasp3Error] = InvalidParameterError) -> float:
    """
    ``value`` as a finite Python float within the given bounds, or ``error``.

    Parameters
    ----------
    value : Any
        The argument (a Python or numpy real number; bools are refused).
    name : str
        The argument's name, as the message shows it.
    minimum, maximum : float or None
        Bounds (inclusive unless ``exclusive``, which applies to ``minimum`` only).
    exclusive : bool
        The value must be strictly greater than ``minimum``.
    error : Grasp3Error subclass
        What to raise (default :class:`InvalidParameterError`).

    Examples
    --------
    >>> check_real(2, 'eps', minimum=0.0)
    2.0
    >>> check_real(0, 'mu', minimum=0.0, exclusive=True)
    Traceback (most recent call last):
    ...
    grasp3_core.errors.InvalidParameterError: mu must be finite and > 0, got 0

    """
    x = _number(value, name, error)
    in_range = math.isfinite(x)
    if minimum is not None:
        in_range = in_range and (x > minimum if exclusive else x >= minimum)
    if maximum is not None:
        in_range = in_range and x <= maximum
    if not in_range:
        if minimum is None:
            want = 'finite' if maximum is None else f'a finite number <= {maximum:g}'
        elif exclusive:
            want = f'finite and > {minimum:g}'
        else:
            want = f'a finite number >= {minimum:g}'
        if minimum is not None and maximum is not None:
            want += f' and <= {maximum:g}'
        raise error(f'{name} must be {want}, got {describe(value)}')
    return x


def check_count(value: Any, name: str, *, minimum: int = 0, maximum: int | None = None,
                error: type[Grasp3Error] = InvalidParameterError) -> int:
    """
    ``value`` as a Python int within ``[minimum, maximum]``, or ``error``.

    Whole numbers only: bools, floats (also ``2.0``), strings and None are refused.

    >>> check_count(3, 'top')
    3
    >>> check_count(True, 'top')
    Traceback (most recent call last):
    ...
    grasp3_core.errors.InvalidParameterError: top must be a whole number >= 0, got True
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        upper = '' if maximum is None else f' and <= {maximum}'
        raise error(f'{name} must be a whole number >= {minimum}{upper}, got {describe(value)}')
    k = int(value)
    if k < minimum or (maximum is not None and k > maximum):
        upper = '' if maximum is None else f' and <= {maximum}'
        raise error(f'{name} must be a whole number >= {minimum}{upper}, got {describe(value)}')
    return k


def check_flag(value: Any, name: str,
               error: type[Grasp3Error] = InvalidParameterError) -> bool:
    """
    ``value`` as a bool (Python or numpy bool only), or ``error``.

    >>> check_flag(False, 'all_optimal')
    False
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise error(f'{name} must be true or false, got {describe(value)}')


def _is_real(v: Any) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def check_points(value: Any, name: str = 'vertices', *, dim: int = 2,
                 error: type[Grasp3Error] = MalformedVerticesError) -> npt.NDArray[np.float64]:
    """
    ``value`` as a new (n, dim) float64 array of real coordinates, or ``error``.

    Accepts a numpy array of integers or floats, or a sequence of rows, each a sequence of
    ``dim`` real numbers. Refuses bools, strings, None, complex numbers, ragged or empty rows,
    and integers too large for a float, naming the first bad row. Non-finite values pass
    (the caller names them: a NaN vertex is a different error from a string one).

    >>> check_points([[0, 1], [2.5, 3]]).tolist()
    [[0.0, 1.0], [2.5, 3.0]]
    >>> check_points([[0, 1], [2, True]])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    grasp3_core.errors.MalformedVerticesError: vertices must be a list ...: row 1 is [2, True]
    """
    axes = '[x, y]' if dim == 2 else '[x, y, z]'
    pairs = 'number pairs' if dim == 2 else 'number triples'
    if isinstance(value, np.ndarray) and value.dtype.kind in 'iuf':
        if value.ndim != 2 or value.shape[1] != dim:
            if value.ndim == 2 and value.shape[0] == 0:
                return np.zeros((0, dim))
            raise error(f'{name} must be an (n, {dim}) array of {axes} rows, '
                        f'got shape {value.shape}')
        if value.dtype.kind in 'iu' and value.size and np.abs(value).max() > 2 ** 1023:
            raise error(f'{name}: integer coordinates too large for a float')
        return np.array(value, dtype=np.float64)
    if isinstance(value, (str, bytes)) or not hasattr(value, '__len__'):
        raise error(f'{name} must be a list of {axes} {pairs}, got {describe(value)}')
    rows = list(value)
    out = np.empty((len(rows), dim), dtype=np.float64)
    for i, row in enumerate(rows):
        if isinstance(row, np.ndarray):
            row = row.tolist()
        ok = (not isinstance(row, (str, bytes)) and hasattr(row, '__len__')
              and len(row) == dim and all(_is_real(v) for v in row))
        if not ok:
            raise error(f'{name} must be a list of {axes} {pairs}: row {i} is '
                        f'{describe(row, 60)}')
        try:
            out[i] = [float(v) for v in row]
        except OverflowError:
            raise error(f'{name}: row {i} has a coordinate too large for a float') from None
    return out
