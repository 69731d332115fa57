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

"""How the ``grasp3`` subcommands write numbers and times in their reports and JSON."""

from __future__ import annotations

__all__ = ['duration', 'number', 'seconds']

#: Decimals of the times in the JSON outputs (``time_s``, ``load_s``, ``elapsed_s``), in
#: seconds: a microsecond, far below the run-to-run noise of any plan.
TIME_DECIMALS = 6


def number(x: float) -> str:
    """
    Write ``x`` with six significant digits, ``-0`` as ``0``.

    Parameters
    ----------
    x : float
        Any finite number.

    Returns
    -------
    str
        ``x`` as ``%.6g`` writes it.

    Examples
    --------
    >>> number(0.10250000000000001), number(-0.0), number(2.356194490192345)
    ('0.1025', '0', '2.35619')

    """
    return f'{float(x) + 0.0:.6g}'  # + 0.0 turns -0 into 0


def duration(elapsed: float) -> str:
    """
    Write a time as a reader wants it: milliseconds below a second, seconds above.

    Parameters
    ----------
    elapsed : float
        A time [s], at least 0.

    Returns
    -------
    str
        Three significant digits (whole seconds from 1000 s; ``0 ms`` below 0.1 us) and
        the unit, never an exponent.

    Examples
    --------
    >>> duration(0.0095), duration(0.9996), duration(24.31), duration(1234.5)
    ('9.5 ms', '1 s', '24.3 s', '1234 s')

    """
    if elapsed < 1e-7:                  # below %.3g's fixed notation in ms: noise anyway
        return '0 ms'
    if elapsed * 1e3 < 999.5:           # what rounds to 1000 ms is written 1 s
        return f'{elapsed * 1e3:.3g} ms'
    return f'{elapsed:.3g} s' if elapsed < 999.5 else f'{elapsed:.0f} s'


def seconds(elapsed: float) -> float:
    """
    Round a time for the JSON outputs to :data:`TIME_DECIMALS` decimals.

    Parameters
    ----------
    elapsed : float
        A time [s].

    Returns
    -------
    float
        ``elapsed`` rounded to a microsecond.

    Examples
    --------
    >>> seconds(0.009512345678), seconds(24.3100004)
    (0.009512, 24.31)

    """
    return round(elapsed, TIME_DECIMALS)
