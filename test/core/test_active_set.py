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
The sweep's active set (a Fenwick tree, Python and compiled) against a sorted list.

``next_from(j)`` is the first present key >= j, cyclically; ``prev_from(j)``
the last present key <= j, cyclically; -1 when nothing is present.  The plain
reference keeps the multiset as a sorted list.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right

from grasp3_core.three_finger.active_set import ActiveSet
from hypothesis import given, settings, strategies as st
import numpy as np
import pytest


class SortedListSet:
    """The reference: a multiset of keys as a sorted Python list."""

    def __init__(self) -> None:
        self.items: list[int] = []

    def add(self, k: int) -> None:
        self.items.insert(bisect_left(self.items, k), k)

    def remove(self, k: int) -> None:
        self.items.pop(bisect_left(self.items, k))

    def next_from(self, j: int) -> int:
        if not self.items:
            return -1
        i = bisect_left(self.items, j)
        return self.items[i] if i < len(self.items) else self.items[0]

    def prev_from(self, j: int) -> int:
        if not self.items:
            return -1
        i = bisect_right(self.items, j)
        return self.items[i - 1] if i > 0 else self.items[-1]


def _kernel():
    return pytest.importorskip('grasp3_core.three_finger._walk_kernel')


class CompiledSet:
    """The compiled kernel's Fenwick functions over the same operations."""

    def __init__(self, K: int) -> None:
        self.kern = _kernel()
        self.K = K
        self.tree = np.zeros(K + 1, dtype=np.int64)
        self.count = np.zeros(K, dtype=np.int64)
        self.present = 0
        self.top = 1
        while self.top * 2 <= K:
            self.top *= 2

    def add(self, k: int) -> None:
        self.count[k] += 1
        if self.count[k] == 1:
            self.kern._fen_update(self.tree, self.K, k, 1)
            self.present += 1

    def remove(self, k: int) -> None:
        self.count[k] -= 1
        if self.count[k] == 0:
            self.kern._fen_update(self.tree, self.K, k, -1)
            self.present -= 1

    def next_from(self, j: int) -> int:
        return int(self.kern.next_from(self.tree, self.K, self.top, self.present, j))

    def prev_from(self, j: int) -> int:
        return int(self.kern.prev_from(self.tree, self.K, self.top, self.present, j))


ops = st.lists(st.tuples(st.sampled_from(['add', 'remove', 'next', 'prev']),
                         st.integers(0, 1000), st.integers(-2, 1002)), max_size=120)


@settings(max_examples=300, deadline=None)
@given(K=st.integers(1, 40), script=ops)
def test_active_set_equals_a_sorted_list_with_wraparound(K, script):
    ref = SortedListSet()
    fen = ActiveSet(K)
    for op, k, j in script:
        k %= K
        j = min(max(j, -1), K)      # queries take -1 .. K (before the first, past the last)
        if op == 'add':
            ref.add(k)
            assert fen.add(k) == (ref.items.count(k) == 1)
        elif op == 'remove':
            if k not in ref.items:
                continue
            ref.remove(k)
            assert fen.remove(k) == (k not in ref.items)
        elif op == 'next':
            assert fen.next_from(j) == ref.next_from(j), (ref.items, j)
        else:
            assert fen.prev_from(j) == ref.prev_from(j), (ref.items, j)
        assert fen.keys() == sorted(set(ref.items))


@settings(max_examples=150, deadline=None)
@given(K=st.integers(1, 40), script=ops)
def test_compiled_active_set_equals_a_sorted_list(K, script):
    ref = SortedListSet()
    cmp = CompiledSet(K)
    for op, k, j in script:
        k %= K
        j = min(max(j, -1), K)
        if op == 'add':
            ref.add(k)
            cmp.add(k)
        elif op == 'remove':
            if k not in ref.items:
                continue
            ref.remove(k)
            cmp.remove(k)
        elif op == 'next':
            assert cmp.next_from(j) == ref.next_from(j), (ref.items, j)
        else:
            assert cmp.prev_from(j) == ref.prev_from(j), (ref.items, j)


@pytest.mark.parametrize('K', [1, 2, 3, 7, 8, 9, 64, 100])
def test_every_query_on_every_subset_pattern(K):
    """Exhaustive over positions for a few fixed subsets, both wrap-around directions."""
    rng = np.random.default_rng(K)
    for _ in range(20):
        present = sorted(set(rng.integers(0, K, size=int(rng.integers(0, K + 1))).tolist()))
        fen = ActiveSet(K)
        ref = SortedListSet()
        for k in present:
            fen.add(k)
            ref.add(k)
        for j in range(-1, K + 1):
            assert fen.next_from(j) == ref.next_from(j)
            assert fen.prev_from(j) == ref.prev_from(j)


def test_empty_set_answers_minus_one():
    fen = ActiveSet(5)
    assert fen.next_from(0) == -1 and fen.prev_from(4) == -1
    fen.add(3)
    fen.remove(3)
    assert fen.next_from(0) == -1 and fen.prev_from(4) == -1
