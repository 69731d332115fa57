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

"""plan(): one request for every variant, as the CLI and the ROS service use it."""

from __future__ import annotations

import importlib
import json
import math

from grasp3_core import (DEFAULT_PART, InvalidCenterError, InvalidParameterError, plan, solve,
                         UnknownAlgorithmError)
from grasp3_core.plan import PlanOptions
import numpy as np
import polygons as pg
import pytest


def test_default_request_is_solve():
    p = plan(DEFAULT_PART)
    r = solve(DEFAULT_PART)
    assert p.best.edges == r.edges and p.best.rho_con == r.rho_con
    assert p.grasps == () and not p.listed and p.friction == ()
    d = p.to_dict()
    assert 'grasps' not in d and 'friction' not in d


def test_listing_keeps_top_level_fields_of_the_best_grasp():
    p = plan(DEFAULT_PART, PlanOptions(all_optimal=True, eps=0.1, mu=0.3, torque_length=0.1))
    d = json.loads(json.dumps(p.to_dict()))
    best = solve(DEFAULT_PART).to_dict()
    for key in ('feasible', 'rho_con', 'rho_max', 'alpha_max', 'edges', 'contacts', 'center'):
        assert d[key] == best[key]
    assert d['grasps'][0]['edges'] == best['edges']
    rhos = [g['rho_con'] for g in d['grasps']]
    assert rhos == sorted(rhos, reverse=True) and rhos[-1] >= rhos[0] - 0.1 - 1e-12
    assert d['friction']['mu'] == 0.3 and d['friction']['torque_length'] == 0.1
    assert all(g['friction']['quality'] > 0 for g in d['grasps'])
    assert set(d['grasps'][0]) == set(best) | {'friction'}


def test_fixed_centre_at_the_optimal_centre_gives_the_optimum():
    r = solve(DEFAULT_PART)
    c = plan(DEFAULT_PART, PlanOptions(center=r.center)).best
    assert c.algorithm == 'fixed-center'
    assert c.rho_con == pytest.approx(r.rho_con, abs=1e-12)
    assert np.allclose(c.center, r.center)


def test_fixed_centre_never_beats_the_free_optimum_and_lists_top_k():
    rng = np.random.default_rng(4)
    for _ in range(40):
        V = pg.random_star(rng, int(rng.integers(4, 15)))
        free = solve(V).rho_con
        c = rng.uniform(-0.7, 0.7, 2)
        p = plan(V, PlanOptions(center=c, top=3))
        assert p.best.rho_con <= free + 1e-12
        if p.best.feasible:
            assert np.allclose(p.best.center, c)
            assert p.grasps[0].rho_con == pytest.approx(p.best.rho_con)
            for q, nrm in zip(p.best.contacts, p.best.normals):   # normal lines through c
                assert abs(nrm[0] * (c[1] - q[1]) - nrm[1] * (c[0] - q[0])) < 1e-9
            assert p.best.tolerance > 0


def test_fixed_centre_with_keep_out_uses_only_feasible_sites():
    V = pg.regular(6)
    free = plan(V, PlanOptions(center=(0, 0))).best
    keep = [free.contacts[0] + 0.05 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1.0]])]
    p = plan(V, PlanOptions(center=(0, 0), keep_out=keep)).best
    assert p.feasible and p.rho_con == pytest.approx(0.5)
    assert free.edges[0] not in p.edges


@pytest.mark.parametrize('options,error,match', [
    ({'algorithm': 'fast'}, UnknownAlgorithmError, "unknown algorithm 'fast'"),
    ({'top': -1}, InvalidParameterError, 'top must be a whole number >= 0'),
    ({'eps': -0.1}, InvalidParameterError, 'eps must be a finite number >= 0'),
    ({'mu': 0.0}, InvalidParameterError, 'mu must be finite and > 0'),
    ({'mu': math.inf}, InvalidParameterError, 'mu must be finite and > 0'),
    ({'torque_length': 0.0}, InvalidParameterError, 'torque_length must be finite and > 0'),
    ({'center': (1, math.nan)}, InvalidCenterError, 'non-finite coordinate'),
    ({'center': (1, 2, 3)}, InvalidCenterError, r'must be a point \[x, y\], got \(1, 2, 3\)'),
])
def test_bad_options_are_specific_errors(options, error, match):
    with pytest.raises(error, match=match):
        plan(DEFAULT_PART, PlanOptions(**options))


def test_infeasible_part_reports_no_friction_and_lists_nothing():
    p = plan(pg.rectangle(3, 1), PlanOptions(all_optimal=True, top=4, mu=0.5))
    d = p.to_dict()
    assert d['feasible'] is False and d['grasps'] == [] and d['friction'] is None


# --- the listing cap: max_grasps ------------------------------------------------------

def test_top_k_beyond_the_cap_is_the_true_best_prefix_and_says_truncated():
    P = pg.regular(12)
    full = plan(P, PlanOptions(top=60, max_grasps=1000))
    cut = plan(P, PlanOptions(top=60, max_grasps=7))
    assert not full.truncated and cut.truncated and len(cut.grasps) == 7
    assert [g.rho_con for g in cut.grasps] == pytest.approx([g.rho_con for g in full.grasps[:7]])


def test_all_optimal_beyond_the_cap_keeps_the_best_first_order():
    P = pg.regular(12)
    full = plan(P, PlanOptions(all_optimal=True, eps=1.0))
    cut = plan(P, PlanOptions(all_optimal=True, eps=1.0, max_grasps=5))
    assert len(full.grasps) > 5 and cut.truncated and not full.truncated
    assert [g.edges for g in cut.grasps] == [g.edges for g in full.grasps[:5]]
    assert cut.to_dict()['truncated'] is True and full.to_dict()['truncated'] is False


def test_a_huge_listing_capped_at_ten_stops_there(monkeypatch):
    """Regular 300-gon, eps = 1 (1.1 million grasps): the cap, not the band, sets the work."""
    plan_module = importlib.import_module('grasp3_core.plan')   # the name plan is the function
    seen: list[dict] = []
    real = plan_module.optimal_band

    def counted(*args, **kwargs):
        kwargs['stats'] = kwargs.get('stats') or {}
        seen.append(kwargs['stats'])
        return real(*args, **kwargs)
    monkeypatch.setattr(plan_module, 'optimal_band', counted)
    P = pg.regular(300)
    cut = plan(P, PlanOptions(all_optimal=True, eps=1.0, max_grasps=10))
    optimal = plan(P, PlanOptions(all_optimal=True))
    assert cut.truncated and len(cut.grasps) == 10 and not optimal.truncated
    assert [g.edges for g in cut.grasps] == [g.edges for g in optimal.grasps[:10]]
    # the listing's first bands, each triple once (the 100 optimal ones are listed once each)
    assert seen[0]['candidates'] <= 8 * seen[1]['candidates']
    assert seen[0]['candidates'] < 2000     # of about 1.1 million by normals


def test_exactly_the_cap_is_not_truncated():
    P = pg.regular(12)
    n_all = len(plan(P, PlanOptions(top=500)).grasps)
    exact = plan(P, PlanOptions(top=n_all + 5, max_grasps=n_all))
    assert len(exact.grasps) == n_all and not exact.truncated
    assert plan(P, PlanOptions(top=n_all, max_grasps=n_all - 1)).truncated


@pytest.mark.parametrize('bad', [0, -1, 2.5, None, 'x'])
def test_max_grasps_must_be_a_whole_number_of_at_least_one(bad):
    with pytest.raises(InvalidParameterError, match='max_grasps'):
        plan(pg.regular(5), PlanOptions(top=2, max_grasps=bad))
