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

import json
import sys
from typing import Any, Callable

__all__ = ['duration', 'emit', 'number', 'seconds', 'with_source']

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


def emit(as_json: bool, record: Callable[[], dict[str, Any]], text: Callable[[], str],
         plot: str | None) -> None:
    """
    Print a subcommand's answer on standard output: its JSON record, or its report.

    Parameters
    ----------
    as_json : bool
        ``--json``: the record on one line, nothing else.
    record : callable
        Makes the JSON record (called only with ``as_json``).
    text : callable
        Makes the human-readable report (called only without it).
    plot : str or None
        ``--plot``'s file: the report ends ``plot written to FILE``.

    Returns
    -------
    None

    """
    if as_json:
        print(json.dumps(record()))
    else:
        print(text())
        if plot is not None:
            print(f'plot written to {plot}')
    sys.stdout.flush()


def with_source(record: dict[str, Any], part: Any) -> dict[str, Any]:
    """
    Add the input file's description (``source``: its format, frame, curves) to a record.

    Parameters
    ----------
    record : dict
        A JSON record.
    part : Part or None
        What the reader made of the input file (``formats.Part``); None: no file.

    Returns
    -------
    dict
        ``record``, with ``source`` last when there is a part.

    """
    return record if part is None else {**record, 'source': part.info()}
