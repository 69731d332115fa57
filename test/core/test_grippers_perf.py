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
Grippers at scale: the indexed clearance, the pruned triple listing and the exact intervals.

Every fast path against the plain one it replaces (all edges, all cone-compatible triples,
dense scans) and against the shapely references, on many small random convex and non-convex
parts; ``notched_circle`` is the bench's non-convex family (narrow notches).
"""

import math

import numpy as np
from polygons import TWO_PI


def notched_circle(n: int, depth: float = 0.3, width: float = 1 / 3) -> np.ndarray:
    """
    Make a non-convex part with about n vertices: a circle with narrow radial notches.

    ``n // 8`` of its ``n - 4 (n // 8)`` circle edges (every few, evenly spread) carry a
    rectangular-ish notch of ``width`` of the edge, ``depth`` deep (radius 1, counter-clockwise).
    """
    k = max(1, n // 8)
    m = n - 4 * k
    t = TWO_PI * np.arange(m) / m
    C = np.column_stack((np.cos(t), np.sin(t)))
    where = set(np.linspace(0, m, k, endpoint=False).astype(int).tolist())
    out = []
    for e in range(m):
        A, B = C[e], C[(e + 1) % m]
        out.append(A)
        if e in where:
            x1 = A + (0.5 - 0.5 * width) * (B - A)
            x2 = A + (0.5 + 0.5 * width) * (B - A)
            out += [x1, x1 * (1 - depth), x2 * (1 - depth), x2]
    return np.array(out)
