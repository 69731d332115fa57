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
The sweep's per-crossing loop compiled with numba (paper, section V).

The same walk as :func:`grasp3_core.three_finger.sweep._walk_python` over flat
arrays: the active set is a Fenwick tree over the direction keys (as
:class:`~grasp3_core.three_finger.active_set.ActiveSet`), the edges of each key
a doubly linked list, and the candidate radii come from a max-heap of pair gaps
(O(K) memory instead of the sorted list of all K^2 pair radii).  Importing this
module imports numba (about 0.3 s); :mod:`.sweep` does so only when a walk runs.
See docs/sweep.md.
"""

from __future__ import annotations

import logging
import os
import tempfile
from typing import Any, Callable, Mapping

import numpy as np

_log = logging.getLogger('grasp3_core')

#: Oldest numba the kernel is tested with (older ones: the pure-Python walk).
MIN_NUMBA = (0, 59)


def cache_dir_choice(source_dir: str, environ: Mapping[str, str],
                     writable: Callable[[str], bool]) -> str | None:
    """
    Where numba should cache the compiled kernel, if not next to the source.

    Returns None when numba's own choice works (``NUMBA_CACHE_DIR`` is set, or
    ``source_dir`` is writable: numba writes ``__pycache__`` there); otherwise
    the first writable of ``$XDG_CACHE_HOME/grasp3/numba`` (``~/.cache`` by
    default) and ``<tmp>/grasp3-numba-<uid>``, or None when neither is
    (then the kernel compiles without a cache).
    """
    if environ.get('NUMBA_CACHE_DIR'):
        return None
    if writable(source_dir):
        return None
    base = environ.get('XDG_CACHE_HOME') or os.path.join(os.path.expanduser('~'), '.cache')
    uid = os.getuid() if hasattr(os, 'getuid') else 0
    for cand in (os.path.join(base, 'grasp3', 'numba'),
                 os.path.join(tempfile.gettempdir(), f'grasp3-numba-{uid}')):
        parent = cand
        while not os.path.exists(parent):
            parent = os.path.dirname(parent)
        if writable(parent):
            return cand
    return None


def _dir_writable(path: str) -> bool:
    pyc = os.path.join(path, '__pycache__')
    target = pyc if os.path.isdir(pyc) else path
    return os.access(target, os.W_OK | os.X_OK)


_here = os.path.dirname(os.path.abspath(__file__))
_fallback = cache_dir_choice(_here, os.environ, _dir_writable)
if _fallback is not None:
    os.makedirs(_fallback, exist_ok=True)
    os.environ['NUMBA_CACHE_DIR'] = _fallback
    _log.info('grasp3: numba cache in %s (the package folder is read-only)', _fallback)

import numba  # noqa: E402, I100  (after the cache directory is chosen)

_version = tuple(int(p) for p in numba.__version__.split('.')[:2] if p.isdigit())
if _version < MIN_NUMBA:
    raise ImportError(f'numba {numba.__version__} is older than '
                      f'{".".join(map(str, MIN_NUMBA))}')


def _jit(fn: Any) -> Any:
    try:
        return numba.njit(cache=True, nogil=True)(fn)
    except RuntimeError:  # no cache locator works: compile on every start
        _log.info('grasp3: numba cannot cache the sweep kernel; compiling without a cache')
        return numba.njit(cache=False, nogil=True)(fn)


_TWO_PI = 2.0 * np.pi

# state_i slots
S_PASSED, S_FAILED, S_HAVE, S_E, S_F, S_G, S_HSIZE = 0, 1, 2, 3, 4, 5, 6
# state_f slots
F_ALPHA = 0


@_jit
def _gap(A: Any, a: int, b: int) -> Any:   # pragma: no cover - compiled
    d = A[b] - A[a]
    e = _TWO_PI - d
    return d if d <= e else e


@_jit
def _heap_move(hg: Any, ha: Any, hb: Any, hd: Any, src: int,
               dst: int) -> None:   # pragma: no cover - compiled
    """Copy heap entry ``src`` (gap and its pair's keys and step) to slot ``dst``."""
    hg[dst] = hg[src]
    ha[dst] = ha[src]
    hb[dst] = hb[src]
    hd[dst] = hd[src]


@_jit
def _heap_push(hg: Any, ha: Any, hb: Any, hd: Any, size: int, g: float, a: int, b: int,
               d: int) -> int:   # pragma: no cover - compiled
    i = size
    while i > 0:
        p = (i - 1) // 2
        if hg[p] >= g:
            break
        _heap_move(hg, ha, hb, hd, p, i)
        i = p
    hg[i] = g
    ha[i] = a
    hb[i] = b
    hd[i] = d
    return size + 1


@_jit
def _heap_pop(hg: Any, ha: Any, hb: Any, hd: Any, size: int) -> int:  # pragma: no cover
    size -= 1
    g, a, b, d = hg[size], ha[size], hb[size], hd[size]
    i = 0
    while True:
        c = 2 * i + 1
        if c >= size:
            break
        if c + 1 < size and hg[c + 1] > hg[c]:
            c += 1
        if hg[c] <= g:
            break
        _heap_move(hg, ha, hb, hd, c, i)
        i = c
    if size > 0:
        hg[i] = g
        ha[i] = a
        hb[i] = b
        hd[i] = d
    return size


@_jit
def init_thresholds(A: Any, top: float, low: float, hg: Any, ha: Any, hb: Any,
                    hd: Any) -> int:   # pragma: no cover - compiled
    """
    Fill the heap with, per key a, the largest pair gap below ``top`` of each branch.

    Pair (a, b), a < b, has gap ``min(d, 2 pi - d)``, ``d = A[b] - A[a]``:
    the branch ``d <= 2 pi - d`` (b below the split) grows with b, the other
    shrinks; each is walked from its largest value below ``top`` down to
    ``low``.  Returns the heap size.
    """
    K = A.shape[0]
    size = 0
    for a in range(K - 1):
        # split: first b > a with d > 2 pi - d
        lo, hi = a + 1, K
        while lo < hi:
            m = (lo + hi) // 2
            d = A[m] - A[a]
            if d <= _TWO_PI - d:
                lo = m + 1
            else:
                hi = m
        split = lo
        # rising branch b in (a, split): largest b with gap < top
        lo, hi = a + 1, split
        while lo < hi:
            m = (lo + hi) // 2
            if _gap(A, a, m) < top:
                lo = m + 1
            else:
                hi = m
        b = lo - 1
        if b > a:
            g = _gap(A, a, b)
            if g >= low:
                size = _heap_push(hg, ha, hb, hd, size, g, a, b, -1)
        # falling branch b in [split, K): smallest b with gap < top
        lo, hi = split, K
        while lo < hi:
            m = (lo + hi) // 2
            if _gap(A, a, m) < top:
                hi = m
            else:
                lo = m + 1
        b = lo
        if b < K:
            g = _gap(A, a, b)
            if g >= low:
                size = _heap_push(hg, ha, hb, hd, size, g, a, b, 1)
    return size


@_jit
def _advance(A: Any, low: float, hg: Any, ha: Any, hb: Any, hd: Any,
             size: int) -> int:   # pragma: no cover - compiled
    """Drop the current largest gap value (all its pairs); return the heap size."""
    v = hg[0]
    K = A.shape[0]
    while size > 0 and hg[0] == v:
        a, b, d = ha[0], hb[0], hd[0]
        size = _heap_pop(hg, ha, hb, hd, size)
        b2 = b + d
        if a < b2 < K:
            g = _gap(A, a, b2)
            if g >= low:
                size = _heap_push(hg, ha, hb, hd, size, g, a, b2, d)
    return size


@_jit
def _fen_update(tree: Any, K: int, k: int, delta: int) -> None:   # pragma: no cover
    i = k + 1
    while i <= K:
        tree[i] += delta
        i += i & -i


@_jit
def _insert(e: int, keys: Any, tree: Any, K: int, count: Any, head: Any, nxt: Any,
            prv: Any) -> int:   # pragma: no cover - compiled
    """Put site e at the head of its key's list; return 1 if the key became present."""
    k = keys[e]
    nxt[e] = head[k]
    prv[e] = -1
    if head[k] >= 0:
        prv[head[k]] = e
    head[k] = e
    count[k] += 1
    if count[k] == 1:
        _fen_update(tree, K, k, 1)
        return 1
    return 0


@_jit
def _fen_rank(tree: Any, j: int) -> Any:   # pragma: no cover - compiled
    s = 0
    while j > 0:
        s += tree[j]
        j -= j & -j
    return s


@_jit
def _fen_select(tree: Any, K: int, top: int, r: int) -> Any:   # pragma: no cover
    pos = 0
    bit = top
    while bit:
        nxt = pos + bit
        if nxt <= K and tree[nxt] < r:
            pos = nxt
            r -= tree[nxt]
        bit >>= 1
    return pos


@_jit
def next_from(tree: Any, K: int, top: int, present: int, j: int) -> Any:  # pragma: no cover
    """First present key >= j, cyclically; -1 if none (as ActiveSet.next_from)."""
    if present == 0:
        return -1
    r = _fen_rank(tree, j) if j < K else present
    return _fen_select(tree, K, top, r + 1 if r < present else 1)


@_jit
def prev_from(tree: Any, K: int, top: int, present: int, j: int) -> Any:  # pragma: no cover
    """Last present key <= j, cyclically; -1 if none (as ActiveSet.prev_from)."""
    if present == 0:
        return -1
    r = _fen_rank(tree, min(j, K - 1) + 1) if j >= 0 else 0
    return _fen_select(tree, K, top, r if r > 0 else present)


@_jit
def walk_rows(seq: Any, nlive: Any, sptr: Any, sidx: Any, keys: Any, A: Any, n: int,
              gap_eps: float, low: float, hg: Any, ha: Any, hb: Any, hd: Any,
              state_i: Any, state_f: Any, tree: Any, count: Any, head: Any, nxt: Any,
              prv: Any) -> None:   # pragma: no cover - compiled
    """
    Walk the zones of one chunk of lines; the state arrays carry over between chunks.

    Row r: the sites active all along (``sidx[sptr[r]:sptr[r+1]]``), then the
    crossings ``seq[r, :nlive[r]]`` (site e added, ``e + n`` removed).
    """
    K = A.shape[0]
    top = 1
    while top * 2 <= K:
        top *= 2
    size = state_i[S_HSIZE]
    passed = state_i[S_PASSED]
    failed = state_i[S_FAILED]
    for r in range(seq.shape[0]):
        tree[:] = 0
        count[:] = 0
        head[:] = -1
        present = 0
        for s in range(sptr[r], sptr[r + 1]):
            present += _insert(sidx[s], keys, tree, K, count, head, nxt, prv)
        for j in range(nlive[r]):
            x = seq[r, j]
            if x >= n:                      # deletion: rho~ cannot improve
                e = x - n
                k = keys[e]
                if prv[e] >= 0:
                    nxt[prv[e]] = nxt[e]
                else:
                    head[k] = nxt[e]
                if nxt[e] >= 0:
                    prv[nxt[e]] = prv[e]
                count[k] -= 1
                if count[k] == 0:
                    _fen_update(tree, K, k, -1)
                    present -= 1
                continue
            e = x
            k = keys[e]
            present += _insert(e, keys, tree, K, count, head, nxt, prv)
            theta = A[k]
            while size > 0:                 # threshold tests, increasing radius
                G = hg[0] + gap_eps
                lp = next_from(tree, K, top, present,
                               np.searchsorted(A, (theta - G) % _TWO_PI, side='left'))
                if lp != k:
                    rp = prev_from(tree, K, top, present,
                                   np.searchsorted(A, (theta + G) % _TWO_PI, side='right') - 1)
                    if rp != k and (A[lp] - A[rp]) % _TWO_PI <= G:
                        passed += 1
                        state_f[F_ALPHA] = hg[0]
                        state_i[S_HAVE] = 1
                        state_i[S_E] = e
                        state_i[S_F] = head[lp]
                        state_i[S_G] = head[rp]
                        size = _advance(A, low, hg, ha, hb, hd, size)
                        continue
                failed += 1
                break
    state_i[S_HSIZE] = size
    state_i[S_PASSED] = passed
    state_i[S_FAILED] = failed


def new_state(K: int, n: int, A: np.ndarray, top: float, low: float) -> dict[str, Any]:
    """Allocate the arrays :func:`walk_rows` works on, with the threshold heap filled."""
    hg = np.empty(2 * K + 2)
    ha = np.empty(2 * K + 2, dtype=np.int64)
    hb = np.empty(2 * K + 2, dtype=np.int64)
    hd = np.empty(2 * K + 2, dtype=np.int64)
    size = init_thresholds(A, top, low, hg, ha, hb, hd)
    state_i = np.zeros(8, dtype=np.int64)
    state_i[S_HSIZE] = size
    return {'hg': hg, 'ha': ha, 'hb': hb, 'hd': hd, 'state_i': state_i,
            'state_f': np.zeros(2), 'tree': np.zeros(K + 1, dtype=np.int64),
            'count': np.zeros(K, dtype=np.int64), 'head': np.full(K, -1, dtype=np.int64),
            'nxt': np.full(n, -1, dtype=np.int64), 'prv': np.full(n, -1, dtype=np.int64)}


# band_values' state slots (they carry over between calls)
B_ALPHA_ALL, B_ALPHA_SURE, B_NEAR, B_R_STAR = 0, 1, 2, 3


@_jit
def _cheb(u: Any, mid: Any, h: Any, i: int, j: int, k: int,
          slab_tol: float) -> Any:   # pragma: no cover - compiled
    """
    :func:`~grasp3_core.geometry.slabs.slab_chebyshev_radius` of one triple, same arithmetic.

    Returns ``(radius, points_only)``; for three point sites the radius is
    ``2 * slab_tol`` when their lines meet within ``1.5 * slab_tol`` (a
    superset of the reference's test), else -1.
    """
    cij = abs(u[i, 0] * u[j, 1] - u[i, 1] * u[j, 0])
    cjk = abs(u[j, 0] * u[k, 1] - u[j, 1] * u[k, 0])
    cki = abs(u[k, 0] * u[i, 1] - u[k, 1] * u[i, 0])
    a, b, c = i, j, k
    if cjk > cij and cjk >= cki:
        a, b, c = j, k, i
    elif cki > cij and cki > cjk:
        a, b, c = k, i, j
    det = u[a, 0] * u[b, 1] - u[a, 1] * u[b, 0]
    al = (u[c, 0] * u[b, 1] - u[c, 1] * u[b, 0]) / det
    be = (u[a, 0] * u[c, 1] - u[a, 1] * u[c, 0]) / det
    centre = al * mid[a] + be * mid[b]
    H = abs(al) * h[a] + abs(be) * h[b] + h[c]
    slack = H - abs(centre - mid[c])
    weight = 0.0
    cap = np.inf
    if h[a] > 0:
        weight += abs(al)
        cap = min(cap, h[a])
    if h[b] > 0:
        weight += abs(be)
        cap = min(cap, h[b])
    if h[c] > 0:
        weight += 1.0
        cap = min(cap, h[c])
    if weight > 0:
        return min(slack / weight, cap), False
    return (2 * slab_tol if slack >= -1.5 * slab_tol else -1.0), True


@_jit
def _alpha3(x: float, y: float, z: float) -> Any:   # pragma: no cover - compiled
    """:func:`~grasp3_core.geometry.metrics.alpha_max_of_angles` of angles in [0, 2 pi)."""
    if x > y:
        x, y = y, x
    if y > z:
        y, z = z, y
    if x > y:
        x, y = y, x
    return max(max(y - x, z - y), _TWO_PI - (z - x))


@_jit
def _lists(A: Any, A2: Any, n: int, g_lo: float, g_hi: float, eps: float, p: int, q: int,
           r: int) -> bool:   # pragma: no cover - compiled
    """
    Whether the listing of :func:`band_values` at limiting pair (p, q) holds third r.

    p in [0, n), p < q < r < p + n (positions in the doubled sorted angles); the
    same float expressions as the listing's ``searchsorted`` bounds, as comparisons.
    """
    if not A2[q] >= A[p] + g_lo - eps:
        return False
    if not A2[q] <= A[p] + g_hi + eps:
        return False
    arc = A2[q] - A[p]
    if not A2[r] >= A[p] + _TWO_PI - arc - eps:
        return False
    return bool(A2[r] <= A2[q] + arc + eps)


@_jit
def band_values(A: Any, A2: Any, order: Any, u: Any, mid: Any, h: Any, g_lo: float,
                g_hi: float, eps: float, top: float, slab_tol: float, rho_tie: float,
                margin: float, r_margin: float, alpha_sure: float, emit: bool, p_start: int,
                state: Any, out: Any) -> tuple[int, int]:   # pragma: no cover - compiled
    """
    Value the triples of :func:`~.triples._band_chunks` compiled; pass on only possible winners.

    The same index arithmetic as the listing, each triple once: a triple with
    two or three equal largest gaps is kept only at the limiting pair of
    smallest first position that lists it (:func:`_lists`, the listing's own
    bounds).  ``alpha_max`` is the reference's arithmetic on the same angles;
    the slab radius too (up to a few ulps: ``margin``, ``r_margin`` bound the
    differences).

    Pass 1 (``emit`` false) records in ``state[B_ALPHA_ALL]`` the smallest
    ``alpha_max`` below ``top`` of the band: no feasible triple has a larger
    ``rho_con`` than its.  Pass 2 (``emit`` true; ``alpha_sure``: the largest
    ``alpha_max`` whose ``rho_con`` is surely within RHO_TIE of every optimum,
    from pass 1) writes into ``out`` the possibly feasible (radius above
    ``slab_tol / 2``) force-closure triples that can still be the reference's
    choice: ``alpha_max <= state[B_NEAR]`` (within the tie of the best
    surely feasible triple so far, with margins: others are below every
    optimum) and radius at least ``state[B_R_STAR] - r_margin``, the largest
    radius of a surely feasible triple with ``alpha_max <= alpha_sure`` so
    far (a triple of smaller radius loses to that one).  Triples of three
    point sites (radius a stand-in) always pass when near.  Stops before a p
    whose triples might not fit; returns ``(next p, number written)``.
    """
    n = A.shape[0]
    cap = out.shape[0]
    cnt = 0
    for p in range(p_start, n):
        mark = cnt
        q_lo = max(np.searchsorted(A2, A[p] + g_lo - eps, side='left'), p + 1)
        q_hi = min(np.searchsorted(A2, A[p] + g_hi + eps, side='right'), p + n)
        for q in range(q_lo, q_hi):
            arc = A2[q] - A[p]
            r0 = max(q + 1, np.searchsorted(A2, A[p] + _TWO_PI - arc - eps, side='left'))
            r1 = min(p + n, np.searchsorted(A2, A2[q] + arc + eps, side='right'))
            pq = q - n if q >= n else q
            i = order[p]
            j = order[pq]
            for r in range(r0, r1):
                pr = r - n if r >= n else r
                # the other limiting pairs of this triple: (q, r) and (r, p + n)
                if pq < p and _lists(A, A2, n, g_lo, g_hi, eps, pq, r - (q - pq),
                                     p + n - (q - pq)):
                    continue
                if pr < p and _lists(A, A2, n, g_lo, g_hi, eps, pr, p + n - (r - pr),
                                     q + n - (r - pr)):
                    continue
                alpha = _alpha3(A[p], A[pq], A[pr])
                if not alpha < top:
                    continue
                if not emit:
                    if alpha < state[B_ALPHA_ALL]:
                        state[B_ALPHA_ALL] = alpha
                    continue
                if alpha > state[B_NEAR]:
                    continue
                k = order[pr]
                R, pts = _cheb(u, mid, h, i, j, k, slab_tol)
                if not R > 0.5 * slab_tol:
                    continue
                if not pts and R > slab_tol + r_margin:      # surely feasible
                    if alpha < state[B_ALPHA_SURE]:
                        state[B_ALPHA_SURE] = alpha
                        near = np.cos(alpha / 2) - rho_tie - margin
                        state[B_NEAR] = 2 * np.arccos(near) + margin if near > 0 else top
                    if alpha <= alpha_sure and R > state[B_R_STAR]:
                        state[B_R_STAR] = R
                if not pts and R < state[B_R_STAR] - r_margin:
                    continue
                if cnt >= cap:
                    return p, mark
                x, y, z = i, j, k
                if x > y:
                    x, y = y, x
                if y > z:
                    y, z = z, y
                if x > y:
                    x, y = y, x
                out[cnt, 0] = x
                out[cnt, 1] = y
                out[cnt, 2] = z
                cnt += 1
    return n, cnt
