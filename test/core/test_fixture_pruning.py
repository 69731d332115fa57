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
The fixture search's pruning against its plain search: the same catalogue, bit for bit.

``search_fixtures(plain=True)`` leaves out the plate's pruning (``Plate.may_hold``, offsets
and hole boxes within the plate) and the clamps' closure intervals (``closure.closing_feet``);
both must file the same classes with the same records in the same order, on random parts,
ties (squares, regular polygons), parts tiny and huge against the pitch and parts larger
than the plate.  The two necessary conditions are also tested on their own.
"""

from grasp3_core import FixtureOptions, plan_fixture
from grasp3_core.fixtures._part import part_of
from grasp3_core.fixtures.closure import closing_feet
from grasp3_core.fixtures.lattice import min_width, Plate
from grasp3_core.fixtures.planner import fixture_plan, plate_of
from grasp3_core.fixtures.search import search_fixtures
from grasp3_core.polygon import validate_polygon
from grasp3_core.tolerances import FIXTURE_EPSILON_MIN
from hypothesis import given, HealthCheck, settings, strategies as st
import numpy as np
import polygons as pg
import pytest

SMALL = {'pitch': 1.0, 'pin_radius': 0.2, 'clamp_travel': 1.5, 'clamp_radius': 0.4}


def _filed(result):
    """Every class in filing order with each record's fields exactly, and completeness."""
    out = []
    for key, items in result.catalogue.classes.items():
        for angles, r in items:
            out.append((key, angles, r.edges, r.pins.tolist(), r.clamp_edge, r.hole.tolist(),
                        r.k, r.theta, r.t.tolist(), r.travel, r.contacts.tolist(), r.epsilon))
    return out, result.complete


def _pruned_and_plain(vertices, plate, **kw):
    o = FixtureOptions(plate=plate, **(kw or SMALL))
    part = part_of(validate_polygon(vertices), o)
    fast = search_fixtures(part, plate_of(part, o), 10 ** 9)
    plain = search_fixtures(part, plate_of(part, o), 10 ** 9, plain=True)
    return fast, plain


def _star(seed, n, size):
    return pg.random_star(np.random.default_rng(seed), n) * size


CASES = [
    pytest.param(_star(1, 7, 1.8), (6, 5), id='star7'),
    pytest.param(pg.rectangle(2.0, 2.0), (5, 5), id='square-ties'),
    pytest.param(pg.regular(6, 1.5), (6, 6), id='hexagon-ties'),
    pytest.param(pg.regular(8, 2.2), (4, 4), id='octagon-larger-than-plate'),
    pytest.param(pg.rectangle(4.5, 0.9, angle=0.3), (4, 4), id='bar-across-the-diagonal'),
    pytest.param(_star(2, 9, 0.9), (5, 5), id='star-below-two-pitches'),
    pytest.param(_star(3, 6, 6.0), (3, 4), id='star-larger-than-plate')]


@pytest.mark.parametrize('vertices, plate', CASES)
def test_pruned_search_files_what_the_plain_one_does(vertices, plate):
    fast, plain = _pruned_and_plain(vertices, plate)
    assert _filed(fast) == _filed(plain)
    assert fast.stats['work'] <= plain.stats['work']


def test_pruning_keeps_fixtures_and_cuts_clamps():
    fast, plain = _pruned_and_plain(_star(4, 10, 2.4), (8, 8))
    assert fast.catalogue.count > 100
    assert _filed(fast) == _filed(plain)
    assert fast.stats['clamps'] < plain.stats['clamps'] / 2


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10 ** 6), n=st.integers(3, 9), size=st.floats(0.4, 9.0),
       W=st.integers(2, 7), H=st.integers(2, 7), kind=st.sampled_from(['star', 'convex']))
def test_pruned_search_equals_plain_on_random_parts(seed, n, size, W, H, kind):
    rng = np.random.default_rng(seed)
    V = (pg.random_star(rng, n) if kind == 'star' else pg.random_convex(rng, n)) * size
    fast, plain = _pruned_and_plain(V, (W, H))
    assert _filed(fast) == _filed(plain)


def test_pruned_plan_equals_plain_on_metre_parts():
    """The default plate (25 mm pitch): the listing, the count and the best epsilon."""
    V = _star(6, 12, 0.05)
    o = FixtureOptions(plate=(10, 10), top=40)
    part = part_of(validate_polygon(V), o)
    plain = fixture_plan(part, o, [search_fixtures(part, plate_of(part, o), 10 ** 9,
                                                   plain=True)], 0.0)
    p = plan_fixture(V, o)
    assert p.count == plain.count > 0 and len(p.fixtures) == 40
    assert [f.to_dict() for f in p.fixtures] == [f.to_dict() for f in plain.fixtures]


def test_part_larger_than_the_plate_is_answered_at_once():
    """The reviewer's star, 1.25 m across, on a 0.2 m plate: no fixture, complete, no work."""
    rng = np.random.default_rng(9)
    pg.random_star(rng, 60)
    V = pg.random_star(rng, 12)
    p = plan_fixture(V, FixtureOptions(plate=(8, 8)))
    assert not p.feasible and p.complete and p.count == 0
    assert p.stats['work'] == 0


def test_plate_may_hold_only_parts_that_fit_some_rotation():
    plate = Plate(W=4, H=3, pitch=1.0)                    # a 4 x 3 rectangle, diagonal 5
    assert plate.may_hold(pg.rectangle(3.9, 2.9))
    assert plate.may_hold(pg.rectangle(2.9, 3.9))         # turned a quarter
    assert not plate.may_hold(pg.rectangle(3.1, 3.1))     # wider than the short side
    assert not plate.may_hold(pg.rectangle(5.2, 0.01))    # longer than the diagonal
    assert plate.may_hold(pg.rectangle(4.9, 0.01, angle=0.6))
    # a part that fits at some angle: its box inside the plate there
    rng = np.random.default_rng(5)
    for _ in range(200):
        V = pg.random_star(rng, 8) * rng.uniform(0.5, 4.0)
        th = rng.uniform(0, 2 * np.pi)
        R = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        X = V @ R.T
        if np.all(np.ptp(X, axis=0) <= [4.0, 3.0]):
            assert plate.may_hold(V)


def test_min_width_is_the_least_extent_over_directions():
    rng = np.random.default_rng(7)
    phi = np.linspace(0, np.pi, 20001)
    U = np.column_stack((np.cos(phi), np.sin(phi)))
    for _ in range(20):
        V = pg.random_star(rng, int(rng.integers(3, 15))) * rng.uniform(0.1, 10)
        ext = np.ptp(V @ U.T, axis=0)
        w = min_width(V)
        assert w <= ext.min() + 1e-12
        assert w >= ext.min() - 2e-4 * np.ptp(V, axis=0).max()     # the sampling's step
    assert min_width(pg.rectangle(5.0, 2.0, angle=0.4)) == pytest.approx(2.0)


def test_closing_feet_contain_every_closing_clamp_foot():
    """Random locator triples: a foot outside the interval never has epsilon above the bound."""
    rng = np.random.default_rng(11)
    o = FixtureOptions(plate=(6, 6), **SMALL)
    part = part_of(validate_polygon(_star(12, 11, 1.6)), o)
    n, B = part.n, 3000
    E = rng.integers(0, n, (B, 3))
    e = rng.integers(0, n, B)
    u = rng.uniform(0, 1, (B, 4)) * part.ell[np.column_stack((E, e))]
    x = part.P[np.column_stack((E, e))] + u[..., None] * part.T[np.column_stack((E, e))]
    normals = part.N[np.column_stack((E, e))]
    eps = part.epsilon(x, normals)
    from grasp3_core.fixtures.search import _wrenches
    W = np.stack([_wrenches(part, x[:, q], E[:, q]) for q in range(3)], axis=1)
    lo, hi = closing_feet(part, W, e)
    inside = (u[:, 3] >= lo) & (u[:, 3] <= hi)
    closes = eps > FIXTURE_EPSILON_MIN
    assert closes.sum() > 100 and (~inside).sum() > 100
    assert np.all(inside[closes])
