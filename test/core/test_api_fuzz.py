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
The Python API refuses every bad argument with a Grasp3Error subclass (hypothesis fuzzing).

Claims: whatever ``plan()`` and ``solve()`` are given (strings, None, bools where numbers are
meant, complex numbers, integers too large for a float, NaN limits, empty or ragged rows,
coordinates outside the exact range), they either answer or raise a ``Grasp3Error`` subclass
whose message holds no numpy repr; and no numpy warning escapes.
"""

from __future__ import annotations

import math
import warnings

from grasp3_core import Grasp3Error, plan, PlanOptions, solve
from hypothesis import given, HealthCheck, settings
from hypothesis import strategies as st
import numpy as np
import pytest

BASE = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.3, 1.4]]

junk = st.one_of(
    st.none(), st.booleans(), st.text(max_size=3), st.just([]), st.just([[]]), st.just({}),
    st.complex_numbers(allow_nan=False, max_magnitude=10), st.just(10 ** 400),
    st.just(-10 ** 400), st.just(2 ** 64), st.sampled_from([math.nan, math.inf, -math.inf]),
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-5, 5),
    st.just(np.float64(2.0)), st.just(b'ab'), st.just([1, 2]), st.just((1,)),
    st.just(np.array([1.0])), st.just(object()),
)
scale = st.sampled_from([1.0, 1e-320, 1e-200, 1e-160, 1e140, 1e160, 1e300])


@st.composite
def vertices(draw):
    kind = draw(st.sampled_from(['good', 'row', 'value', 'junk', 'scaled', 'shifted']))
    rows = [list(p) for p in BASE]
    if kind == 'row':
        rows[draw(st.integers(0, 3))] = draw(junk)
    elif kind == 'value':
        rows[draw(st.integers(0, 3))][draw(st.integers(0, 1))] = draw(junk)
    elif kind == 'junk':
        return draw(junk)
    elif kind == 'scaled':
        s = draw(scale)
        rows = [[x * s, y * s] for x, y in rows]
    elif kind == 'shifted':
        d = draw(st.sampled_from([1e10, 1e13, 1e100]))
        rows = [[x + d, y] for x, y in rows]
    return rows


def option(values):
    return st.one_of(st.sampled_from(values), junk)


options = st.fixed_dictionaries({}, optional={
    'algorithm': option(['sweep', 'brute']),
    'max_vertices': option([5000, 3, 4]),
    'keep_out': option([(), [[[0.5, 0.5], [0.6, 0.5], [0.6, 0.6]]], [[[0, 0]]], 5]),
    'finger_radius': option([0.0, 0.01, 0.2]),
    'center': option([None, (0.5, 0.5), (1, 2, 3), (math.nan, 0.0), (10 ** 400, 0)]),
    'all_optimal': option([False, True]),
    'eps': option([0.0, 0.1]),
    'top': option([0, 3]),
    'max_grasps': option([1000, 1, 5]),
    'mu': option([None, 0.3]),
    'torque_length': option([1.0, 1e-300, 1e300, 1e-3]),
})


def _call(v, kw, use_plan):
    with warnings.catch_warnings():
        warnings.simplefilter('error')   # no numpy RuntimeWarning may escape
        try:
            if use_plan:
                plan(v, PlanOptions(**kw))
            else:
                solve(v, **{k: kw[k] for k in ('algorithm', 'max_vertices') if k in kw})
        except Grasp3Error as exc:
            assert 'np.' not in str(exc) and 'array(' not in str(exc), str(exc)
            assert '\n' not in str(exc)


@settings(max_examples=3000, deadline=None, suppress_health_check=list(HealthCheck))
@given(vertices(), options, st.booleans())
def test_plan_and_solve_answer_or_raise_a_grasp3_error(v, kw, use_plan):
    _call(v, kw, use_plan)


@pytest.mark.slow
@settings(max_examples=30000, deadline=None, suppress_health_check=list(HealthCheck))
@given(vertices(), options, st.booleans())
def test_plan_and_solve_fuzzed_long(v, kw, use_plan):
    _call(v, kw, use_plan)


@pytest.mark.parametrize('v', [
    [[], [], [], []], [[10 ** 400, 0], [1, 0], [0, 1]], [[0, 0], [1, 0], [0, True]],
    [[0, 0], [1, 0], [0, 1j]], None, [[0, 0], [1, 0], [0, '1']], 'abc',
])
def test_bad_vertices_are_malformed(v):
    with pytest.raises(Grasp3Error):
        solve(v)


@pytest.mark.parametrize('kw, match', [
    ({'mu': 'x'}, 'mu must be a number'),
    ({'finger_radius': 10 ** 400}, 'finger radius is too large: an integer of 401 digit'),
    ({'keep_out': 5}, 'keep_out'),
    ({'max_vertices': None}, 'max_vertices'),
    ({'max_vertices': math.nan}, 'max_vertices'),
    ({'top': True}, 'top must be a whole number'),
    ({'top': 2 ** 64},
     r'top must be a whole number >= 0 and <= 4294967295, got 18446744073709551616'),
    ({'eps': math.nan}, 'eps must be a finite number >= 0, got nan'),
])
def test_bad_options_name_the_option(kw, match):
    with pytest.raises(Grasp3Error, match=match):
        plan(BASE, PlanOptions(**kw))


@pytest.mark.parametrize('radius', [1e308, 1e200, 1e16])
def test_a_huge_finger_radius_leaves_no_site_and_no_warning(radius):
    with warnings.catch_warnings():
        warnings.simplefilter('error')
        p = plan(BASE, PlanOptions(finger_radius=radius))
    assert not p.best.feasible and p.best.stats['sites'] == 0
