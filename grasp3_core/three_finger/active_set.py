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
The active set of a cell: unit-circle points kept in angular order.

Paper, section V: "we maintain the elements of each active(C) in a clockwise
order in a dynamic balanced binary search tree".  The universe of points is
known in advance (the distinct normal directions of the polygon, sorted by
angle), so the balanced tree is implicit: a Fenwick tree over the universe,
counting how many active edges each direction has.  Insert, delete, and the
cyclic successor/predecessor queries the threshold test needs are O(log K).
"""

from __future__ import annotations

__all__ = ['ActiveSet']


class ActiveSet:
    """
    A multiset of direction keys 0..K-1 (sorted by angle) with cyclic order queries.

    A key is *present* while its multiplicity is positive; ``next_from`` and
    ``prev_from`` see present keys only, cyclically (after K-1 comes 0).
    """

    __slots__ = ('K', 'count', 'tree', 'present', '_top')

    def __init__(self, K: int):
        self.K = K
        self.count = [0] * K
        self.tree = [0] * (K + 1)
        self.present = 0
        top = 1
        while top * 2 <= K:
            top *= 2
        self._top = top

    def _update(self, k: int, delta: int) -> None:
        tree = self.tree
        K = self.K
        i = k + 1
        while i <= K:
            tree[i] += delta
            i += i & -i
        self.present += delta

    def add(self, k: int) -> bool:
        """Add one occurrence of key k; True if k was absent before."""
        c = self.count[k]
        self.count[k] = c + 1
        if c == 0:
            self._update(k, 1)
            return True
        return False

    def remove(self, k: int) -> bool:
        """Remove one occurrence of key k (which must be present); True if k is now absent."""
        c = self.count[k] - 1
        self.count[k] = c
        if c == 0:
            self._update(k, -1)
            return True
        return False

    def _rank(self, j: int) -> int:
        """Count the present keys among 0..j-1."""
        tree = self.tree
        s = 0
        while j > 0:
            s += tree[j]
            j -= j & -j
        return s

    def _select(self, r: int) -> int:
        """Find the r-th present key (1-based), by descent of the implicit tree."""
        tree = self.tree
        K = self.K
        pos = 0
        bit = self._top
        while bit:
            nxt = pos + bit
            if nxt <= K and tree[nxt] < r:
                pos = nxt
                r -= tree[nxt]
            bit >>= 1
        return pos

    def next_from(self, j: int) -> int:
        """First present key >= j, cyclically; -1 if the set is empty."""
        if self.present == 0:
            return -1
        r = self._rank(j) if j < self.K else self.present
        return self._select(r + 1 if r < self.present else 1)

    def prev_from(self, j: int) -> int:
        """Last present key <= j, cyclically; -1 if the set is empty."""
        if self.present == 0:
            return -1
        r = self._rank(min(j, self.K - 1) + 1) if j >= 0 else 0
        return self._select(r if r > 0 else self.present)

    def keys(self) -> list[int]:
        """Present keys in increasing order (for tests and debugging)."""
        return [k for k in range(self.K) if self.count[k] > 0]
