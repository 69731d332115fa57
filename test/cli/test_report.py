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


"""How the subcommands write times: ``9.5 ms`` or ``24.3 s``, never ``2.4e+04 ms``."""

import json
import re

from grasp3_cli.report import duration, seconds, TIME_DECIMALS
import pytest

_WRITTEN = re.compile(r'^(\d+(?:\.\d+)?) (ms|s)$')


@pytest.mark.parametrize('elapsed', [0.0, 1e-12, 9.9e-8, 1e-7, 0.0004, 0.0095, 0.12, 0.9994,
                                     0.9995, 0.99999, 1.0, 1.04, 9.9999, 59.9, 999.4, 999.5,
                                     24310.0, 1e6])
def test_a_duration_is_plain_digits_and_a_unit_within_half_a_last_digit(elapsed):
    text = duration(elapsed)
    m = _WRITTEN.match(text)
    assert m is not None, f'{elapsed} s written {text!r}'
    value = float(m.group(1)) * (1e-3 if m.group(2) == 'ms' else 1.0)
    digits = len(m.group(1).replace('.', '').lstrip('0')) or 1
    assert digits <= max(3, len(str(round(elapsed)))), text        # 3 significant, or whole
    assert abs(value - elapsed) <= 0.005 * elapsed + 1e-7, f'{elapsed} s written {text}'
    assert (m.group(2) == 'ms') == (elapsed < 0.9995), text


def test_durations_are_ordered_as_the_times():
    times = [k * 10.0 ** e for e in range(-4, 5) for k in (1.0, 2.5, 9.99)]
    values = [float(t.split()[0]) * (1e-3 if t.endswith('ms') else 1.0)
              for t in map(duration, times)]
    assert values == sorted(values)


def test_seconds_round_to_the_microsecond():
    assert seconds(1.23456789) == 1.234568 and TIME_DECIMALS == 6


def test_plan_prints_a_rounded_time_s_and_a_plain_duration(cli_in):
    status, out, _ = cli_in(['plan', '--json'])
    assert status == 0
    t = json.loads(out)['time_s']
    assert t == round(t, TIME_DECIMALS) and t > 0
    status, out, _ = cli_in(['plan'])
    assert status == 0
    assert re.search(r'solved in \d+(\.\d+)? (ms|s)$', out.splitlines()[0]), out
