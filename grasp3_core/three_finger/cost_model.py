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
What the sweep's paths cost, and so which one it takes (docs/sweep.md, "Cost model").

Every path is exact; these constants only decide how fast an answer comes.  Each says what it
measures and how it was measured (bench/bench_sweep.py, CPU time, one core).
"""

from __future__ import annotations

__all__ = ['CIRCULAR_MIN_N', 'FIRST_ROUND_PER_SITE', 'TRIPLES_PER_CROSSING', 'shortcut_budget']

#: Sites from which the circular test (paper VI.B: all slabs share a point) runs first.  Its
#: small LP costs a few milliseconds whatever n; below this the shortcut's first round, which
#: lists at most FIRST_ROUND_PER_SITE * n triples, is cheaper.
CIRCULAR_MIN_N = 64

#: The shortcut's first round aims at this many triples per site (later rounds double).  A
#: part whose force-closure triples are at most this many per site is listed whole and never
#: walked: its walk is not even priced.
FIRST_ROUND_PER_SITE = 16

#: Triples the shortcut may list per crossing the walk would make.  Measured (CPU, the kinked
#: 3k-gon of n = 1000, whose listing fails): a listed triple costs about 0.11 us with the C++
#: listing (the corner test drops most infeasible ones, the rest are slab-tested in numpy),
#: about 0.27 us without it; a crossing of the compiled walk about 0.08-0.1 us all in
#: (crossings, active-set updates, threshold tests), of the Python walk about 2 us.  So a
#: shortcut that fails adds at most about 25 % to either walk.
TRIPLES_PER_CROSSING = {'compiled': 0.2, 'python': 2.0}


def shortcut_budget(n: int, total: int, crossings: int, kernel: str) -> int:
    """
    Most triples the shortcut may list before it gives the part to the walk.

    Parameters
    ----------
    n : int
        Number of sites.
    total : int
        Force-closure triples by normals (``AngleIndex.count_within(pi - closure_eps)``).
    crossings : int
        Crossings the walk would make (``count_crossings``).
    kernel : str
        The walk that would run: ``'compiled'`` or ``'python'``.

    Returns
    -------
    int
        A share of the walk's own cost (TRIPLES_PER_CROSSING), at least the first round.

    """
    budget = int(crossings * TRIPLES_PER_CROSSING[kernel])
    return max(FIRST_ROUND_PER_SITE * n, min(budget, total))
