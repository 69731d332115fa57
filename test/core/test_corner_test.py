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
The corner test (docs/sweep.md, "Corner test").

Claims: for three normals in counter-clockwise order with every gap below
pi, the third edge direction takes its extremes over the parallelogram of
the first two slabs at the pair's ``lo`` and ``hi`` corners, so the third
slab meets it iff it straddles those corners; the test drops a triple only
when :func:`slab_triple_fit` finds it infeasible (random triples, point
sites, slabs touching a corner within a hair, polygons of every family and
their sub-segment sites) and drops every clearly infeasible triple of a
well-conditioned pair; the listings with the test are the listings without
it less dropped triples, in the same order with the same ``alpha_max``; on
the thin band the shortcut slab-tests few of the triples it lists.
"""

from __future__ import annotations

from grasp3_core import validate_polygon
from grasp3_core.geometry.slabs import (misses_corners, normal_angles, pair_corners,
                                        slab_triple_fit, Slabs)
from grasp3_core.polygon.sites import feasible_sites
from grasp3_core.three_finger import sweep
from grasp3_core.three_finger.triples import _band_chunks, AngleIndex
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import polygons as pg
import pytest

SLAB_TOL = 1e-9


def _triples_of(angles: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> Slabs:
    """Slabs of m triples (rows), sites 3t, 3t + 1, 3t + 2; normals at the given angles."""
    N = np.stack((np.cos(angles), np.sin(angles)), axis=-1).reshape(-1, 2)
    U = np.column_stack((N[:, 1], -N[:, 0]))
    return Slabs(u=U, lo=lo.ravel(), hi=hi.ravel(), normals=N, angles=normal_angles(N),
                 edge=np.arange(len(N)))


def _ccw_angles(rng: np.random.Generator, m: int) -> np.ndarray:
    """Draw m rows of three counter-clockwise normal angles, every gap in (0, pi)."""
    g = rng.dirichlet([1, 1, 1], 4 * m) * 2 * np.pi
    g = g[(g < np.pi).all(axis=1)][:m]
    a0 = rng.uniform(0, 2 * np.pi, len(g))
    return np.column_stack((a0, a0 + g[:, 0], a0 + g[:, 0] + g[:, 1])) % (2 * np.pi)


def _rows(m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    i = 3 * np.arange(m)
    return i, i + 1, i + 2


def test_the_third_direction_is_extreme_at_the_two_corners():
    rng = np.random.default_rng(1)
    A = _ccw_angles(rng, 5000)
    lo = rng.uniform(-1, 1, A.shape)
    S = _triples_of(A, lo, lo + rng.uniform(0, 0.5, A.shape))
    i, j, k = _rows(len(A))
    C = pair_corners(S, i, j)
    assert C.sharp.mean() > 0.9
    s = C.sharp
    for corner, side in ((C.lo, S.lo), (C.hi, S.hi)):      # the corners lie on the pair's lines
        for e in (i, j):
            d = np.einsum('ij,ij->i', S.u[e], corner) - side[e]
            assert np.abs(d[s]).max() < 1e-12
    # the parallelogram's four vertices (lo|hi of i) x (lo|hi of j), solved independently
    M = np.stack((S.u[i], S.u[j]), axis=1)

    def vertex(bi: np.ndarray, bj: np.ndarray) -> np.ndarray:
        return np.linalg.solve(M, np.column_stack((bi[i], bj[j]))[..., None])[..., 0]
    vals = np.column_stack([np.einsum('ij,ij->i', S.u[k], vertex(bi, bj))
                            for bi, bj in ((S.lo, S.lo), (S.hi, S.hi), (S.lo, S.hi),
                                           (S.hi, S.lo))])
    assert np.abs(vals[:, 0] - vals.max(axis=1))[s].max() < 1e-12    # largest at the lo corner
    assert np.abs(vals[:, 1] - vals.min(axis=1))[s].max() < 1e-12    # smallest at the hi corner


def test_random_triples_are_dropped_exactly_when_clearly_apart():
    rng = np.random.default_rng(2)
    A = _ccw_angles(rng, 60000)
    lo = rng.uniform(-1, 1, A.shape)
    w = rng.uniform(0, 0.5, A.shape)
    w[rng.random(A.shape) < 0.15] = 0.0          # point sites
    S = _triples_of(A, lo, lo + w)
    i, j, k = _rows(len(A))
    C = pair_corners(S, i, j)
    miss = misses_corners(S, C, k)
    fit = slab_triple_fit(S, i, j, k)
    assert not (miss & fit.feasible).any()
    assert 0.5 < miss.mean() and fit.feasible.mean() > 0.1
    # a sharp pair drops every infeasible triple whose slabs are apart by more than a hair
    clear = C.sharp & ~fit.feasible & (fit.radius < -1e-8)
    assert clear.sum() > 10000 and miss[clear].all()
    # never a pair of two point sites, nor a nearly parallel pair
    cross = np.abs(S.u[i, 0] * S.u[j, 1] - S.u[i, 1] * S.u[j, 0])
    assert not C.sharp[((w[:, 0] == 0) & (w[:, 1] == 0)) | (cross < 0.1)].any()


@settings(max_examples=300, deadline=None)
@given(g1=st.floats(0.05, 3.09), g2=st.floats(0.05, 3.09), turn=st.floats(0, 6.28),
       widths=st.tuples(*[st.sampled_from([0.0, 1e-9, 1e-3, 0.3, 1.0])] * 3),
       offset=st.sampled_from([-1e-6, -3e-9, -1.1e-9, -1e-9, -9e-10, -1e-10, 0.0, 1e-12,
                               1e-10, 9e-10, 1e-9, 1.1e-9, 3e-9, 1e-6]),
       side=st.sampled_from(['hi', 'lo']), x=st.floats(-0.7, 0.7), y=st.floats(-0.7, 0.7))
def test_a_slab_touching_a_corner_is_dropped_only_when_infeasible(g1, g2, turn, widths, offset,
                                                                  side, x, y):
    """The third slab's bound passes within a hair of a corner: the hardest inputs."""
    if g1 + g2 <= np.pi + 0.05:
        return      # the third gap would reach pi: not a force-closure triple
    A = (turn + np.array([[0.0, g1, g1 + g2]])) % (2 * np.pi)
    N = np.stack((np.cos(A), np.sin(A)), axis=-1)[0]
    U = np.column_stack((N[:, 1], -N[:, 0]))
    h = np.array(widths)
    centre = np.array([x, y])
    lo = U @ centre - h
    hi = U @ centre + h
    S = _triples_of(A, lo[None], hi[None])
    C = pair_corners(S, [0], [1])
    # move the third slab so that its hi (lo) bound passes `offset` beyond the hi (lo) corner
    if side == 'hi':
        hi[2] = float(U[2] @ C.hi[0]) - offset
        lo[2] = min(lo[2], hi[2])
    else:
        lo[2] = float(U[2] @ C.lo[0]) + offset
        hi[2] = max(hi[2], lo[2])
    S = _triples_of(A, lo[None], hi[None])
    C = pair_corners(S, [0], [1])
    miss = bool(misses_corners(S, C, [2])[0])
    fit = slab_triple_fit(S, [0], [1], [2])
    if miss:
        assert not fit.feasible[0]
    if C.sharp[0] and offset >= 1.1e-9:
        assert miss             # apart by more than SLAB_TOL: dropped


def _parts():
    rng = np.random.default_rng(7)
    families = sorted(pg.ADVERSARIAL)
    for t in range(48):
        n = int(rng.integers(8, 40))
        if t % 4 == 0:
            V = pg.random_star(rng, n)
        elif t % 4 == 1:
            V = pg.random_simple(rng, n)
        else:
            V = pg.ADVERSARIAL[families[t % len(families)]](n + 8, rng)
        P = validate_polygon(V)
        yield P.slabs()
        if t % 3 == 0:      # sub-segment and point sites
            edge = float(np.min(np.linalg.norm(np.diff(P.local, axis=0), axis=1)))
            yield feasible_sites(P, [], (0.5 if t % 6 == 0 else 0.3) * edge)


def _rows_of(chunks) -> tuple[np.ndarray, np.ndarray]:
    T, a = [], []
    for c in chunks:
        T.append(c[0])
        a.append(c[1])
    if not T:
        return np.zeros((0, 3), dtype=int), np.zeros(0)
    return np.concatenate(T), np.concatenate(a)


def _is_subsequence(sub: np.ndarray, full: np.ndarray) -> np.ndarray:
    """Locate sub's rows in full, in order (fails if sub is not a subsequence of full)."""
    at, out = 0, []
    for row in sub:
        while not np.array_equal(full[at], row):
            at += 1
        out.append(at)
        at += 1
    return np.array(out, dtype=int)


def test_the_listings_with_the_corner_test_only_leave_out_infeasible_triples():
    dropped = kept = 0
    for S in _parts():
        if len(S.lo) < 3:
            continue
        index = AngleIndex(S.angles)
        for G, exclude in ((2.2, None), (2.6, 2.2), (np.pi - S.closure_eps, 2.6),
                           (np.pi - S.closure_eps, None)):
            plain_T, plain_a = _rows_of(index.triples_and_alpha_within(G, exclude))
            T, a = _rows_of(index.triples_and_alpha_within(G, exclude, slabs=S))
            at = _is_subsequence(T, plain_T)
            assert np.array_equal(a, plain_a[at])          # the same alpha_max, bit for bit
            gone = np.setdiff1d(np.arange(len(plain_T)), at)
            fit = slab_triple_fit(S, *plain_T[gone].T)
            assert not fit.feasible.any()
            dropped, kept = dropped + len(gone), kept + len(T)
        for lo, hi in ((2 * np.pi / 3 - 1e-9, 2.3), (2.3, np.pi)):
            plain = list(_band_chunks(index, lo, hi))
            mine = list(_band_chunks(index, lo, hi, S))
            plain_T = np.concatenate(plain) if plain else np.zeros((0, 3), dtype=int)
            T = np.concatenate(mine) if mine else np.zeros((0, 3), dtype=int)
            at = _is_subsequence(T, plain_T)
            gone = np.setdiff1d(np.arange(len(plain_T)), at)
            assert not slab_triple_fit(S, *plain_T[gone].T).feasible.any()
    assert dropped > kept > 0


@pytest.mark.parametrize('n', [120, 300])
def test_on_the_thin_band_the_shortcut_slab_tests_few_of_the_triples_it_lists(n):
    S = validate_polygon(pg.thin_band(n)).slabs()
    st_: dict = {}
    rho, T, _ = sweep.sweep_optimal_triples(S, stats=st_)
    assert st_['path'] == 'shortcut' and len(T)
    assert st_['shortcut_tested'] * 10 < st_['shortcut_triples']


@pytest.mark.parametrize('family', sorted(pg.ADVERSARIAL) + ['triangle_1e-7', 'kinked'])
def test_the_compiled_listing_equals_numpys(family):
    """_kernels.list_thirds lists the same triples, in the same order, with the same alpha."""
    pytest.importorskip('grasp3_core._kernels')
    rng = np.random.default_rng(7)
    make = {**pg.ADVERSARIAL, **pg.TIES}[family]
    S = validate_polygon(make(150, rng)).slabs()
    index = AngleIndex(S.angles)
    for G, exclude, with_slabs in [(2.2, None, True), (2.6, 2.3, True), (3.0, 2.9, True),
                                   (np.pi, None, True), (2.8, 2.5, False)]:
        got = [list(index.triples_and_alpha_within(G, exclude, slabs=S if with_slabs else None,
                                                   compiled=c)) for c in (True, False)]
        T = [np.concatenate([t for t, _ in g]) if g else np.zeros((0, 3), int) for g in got]
        A = [np.concatenate([a for _, a in g]) if g else np.zeros(0) for g in got]
        assert np.array_equal(T[0], T[1]) and np.array_equal(A[0], A[1])
