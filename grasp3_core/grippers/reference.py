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
Plain references for the gripper planners: every edge pair or triple, dense sampling.

Slow on purpose and independent of the planners' code: the rules are checked with shapely
predicates (:func:`check_parallel`, :func:`check_three_jaw`), epsilon with the plain
:func:`~grasp3_core.geometry.wrenches.grasp_epsilon`.  The tests require the exact planners
to reach at least the sampled best and their answers to pass these checks.  For small parts
only (O(n^2 k^2) and O(n^3 k) shapely calls for k samples).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import shapely

from .options import check_gripper_options, GripperOptions
from .results import GripperGrasp
from .._arrays import FloatArray
from ..geometry.wrenches import grasp_epsilon
from ..polygon import validate_polygon
from ..tolerances import ANGLE_EPS, EPSILON_CERTIFY, REFERENCE_SHRINK, SLAB_TOL, TINY

__all__ = ['check_parallel', 'check_three_jaw', 'reference_parallel', 'reference_three_jaw']


def _angle(a: FloatArray, b: FloatArray) -> float:
    return math.atan2(abs(a[0] * b[1] - a[1] * b[0]), float(a @ b))


class _Checker:
    """The part as shapely sees it, with an inner normal per edge found by probing."""

    def __init__(self, vertices: object, o: GripperOptions) -> None:
        self.poly = validate_polygon(vertices, max_vertices=o.max_vertices)
        V = self.poly.vertices
        self.V = V
        self.shape = shapely.Polygon(V)
        self.size = self.poly.scale
        self.tol = SLAB_TOL * self.size
        self.o = o
        self.a = math.atan(o.mu)
        n = len(V)
        self.edges = [(V[e], V[(e + 1) % n]) for e in range(n)]
        self.N = []
        for A, B in self.edges:
            t = (B - A) / np.linalg.norm(B - A)
            nrm = np.array([-t[1], t[0]])
            probe = shapely.Point(*(0.5 * (A + B) + 1e3 * self.tol * nrm))
            self.N.append(nrm if self.shape.contains(probe) else -nrm)

    def on_edge(self, p: FloatArray, e: int, why: list[str], name: str) -> None:
        A, B = self.edges[e]
        L = float(np.linalg.norm(B - A))
        t = (B - A) / L
        s = float((p - A) @ t)
        off = abs(float((p - A) @ self.N[e]))
        R = self.o.finger_radius
        if off > self.tol or not (R - self.tol <= s <= L - R + self.tol) or not 0 < s < L:
            why.append(f'{name} is not on the allowed part of edge {e}')

    def clear(self, a: FloatArray, b: FloatArray, why: list[str], name: str) -> None:
        R = self.o.finger_radius
        span = float(np.linalg.norm(b - a))
        if R == 0:                              # a point tip ends on the boundary: stop short
            if span <= 1e3 * self.tol:
                return
            b = b - 1e3 * self.tol * (b - a) / span
        line = shapely.LineString([a, b]) if span > 0 else shapely.Point(*a)
        if R > 0:
            disk = line.buffer(R * (1 - REFERENCE_SHRINK), quad_segs=64)
            hit = disk.intersection(self.shape).area
            if hit > REFERENCE_SHRINK * R * R:
                why.append(f'{name} sweeps through the part')
        elif shapely.relate_pattern(line, self.shape, 'T********'):
            why.append(f'{name} sweeps through the part')


def check_parallel(vertices: object, g: GripperGrasp, o: GripperOptions) -> list[str]:
    """Every rule a parallel grasp breaks (empty: it passes), checked independently."""
    check_gripper_options(o)
    ck = _Checker(vertices, o)
    why: list[str] = []
    i, j = g.edges
    p1, p2 = (np.asarray(p, dtype=float) for p in g.contacts)
    if not i < j:
        why.append('jaw 1 is not on the lower edge index')
    ck.on_edge(p1, i, why, 'contact 1')
    ck.on_edge(p2, j, why, 'contact 2')
    d = (p2 - p1) / np.linalg.norm(p2 - p1)
    if not _angle(d, ck.N[i]) < ck.a or not _angle(-d, ck.N[j]) < ck.a:
        why.append('the closing line leaves a friction cone')
    op = float(np.linalg.norm(p2 - p1))
    if not o.min_opening - ck.tol <= op <= o.max_opening + ck.tol:
        why.append(f'opening {op:g} outside the range')
    inset = 1e3 * ck.tol * d                      # the open chord, off the contacts' rounding
    if not shapely.contains_properly(ck.shape, shapely.LineString([p1 + inset, p2 - inset])):
        why.append('the chord leaves the part')
    R, travel = o.finger_radius, 0.5 * max(o.max_opening - op, 0.0)
    for p, e, sgn, name in ((p1, i, -1, 'jaw 1'), (p2, j, 1, 'jaw 2')):
        c = p - R * ck.N[e]
        ck.clear(c + sgn * travel * d, c, why, name)
    eps = grasp_epsilon(ck.V, g.contacts, [ck.N[i], ck.N[j]], o.mu)
    if abs(eps - g.epsilon) > EPSILON_CERTIFY:
        why.append(f'epsilon {g.epsilon!r} is not {eps!r}')
    return why


def _parallel_grasp(p1: FloatArray, p2: FloatArray, i: int, j: int, eps: float) -> GripperGrasp:
    d = (p2 - p1) / np.linalg.norm(p2 - p1)
    z = np.zeros((2, 2, 2))
    return GripperGrasp(hand='parallel', edges=(i, j), contacts=np.array([p1, p2]),
                        normals=np.zeros((2, 2)), closing=np.array([d, -d]), epsilon=eps,
                        margins=np.zeros(2), intervals=z, position=0.5 * (p1 + p2),
                        yaw=math.atan2(d[1], d[0]), opening=float(np.linalg.norm(p2 - p1)),
                        robustness=0.0)


def reference_parallel(vertices: object, o: GripperOptions,
                       samples: int = 15) -> GripperGrasp | None:
    """Best sampled parallel grasp: every edge pair, ``samples`` x ``samples`` positions."""
    ck = _Checker(vertices, o)
    best: GripperGrasp | None = None
    R = o.finger_radius
    t = (np.arange(samples) + 0.5) / samples
    for i, j in itertools.combinations(range(len(ck.V)), 2):
        (A1, B1), (A2, B2) = ck.edges[i], ck.edges[j]
        L1, L2 = np.linalg.norm(B1 - A1), np.linalg.norm(B2 - A2)
        if L1 < 2 * R or L2 < 2 * R:
            continue
        for s1 in R + t * (L1 - 2 * R):
            for s2 in R + t * (L2 - 2 * R):
                p1 = A1 + s1 * (B1 - A1) / L1
                p2 = A2 + s2 * (B2 - A2) / L2
                d = (p2 - p1) / np.linalg.norm(p2 - p1)
                if not (_angle(d, ck.N[i]) < ck.a and _angle(-d, ck.N[j]) < ck.a):
                    continue
                eps = grasp_epsilon(ck.V, [p1, p2], [ck.N[i], ck.N[j]], o.mu)
                if best is not None and eps <= best.epsilon:
                    continue
                g = _parallel_grasp(p1, p2, i, j, eps)
                if not check_parallel(vertices, g, o):
                    best = g
    return best


def check_three_jaw(vertices: object, g: GripperGrasp, o: GripperOptions) -> list[str]:
    """Every rule a centric three-jaw grasp breaks (empty: it passes), checked independently."""
    check_gripper_options(o)
    ck = _Checker(vertices, o)
    why: list[str] = []
    c = np.asarray(g.position, dtype=float)
    P = np.asarray(g.contacts, dtype=float)
    r = np.linalg.norm(P - c, axis=1)
    if np.ptp(r) > ck.tol or not o.min_radius - ck.tol <= r.mean() <= o.max_radius + ck.tol:
        why.append('tips not at one radius within the range')
    u = (P - c) / r[:, None]
    ang = np.arctan2(u[:, 1], u[:, 0])
    steps = (np.diff(np.r_[ang, ang[0]]) % (2 * math.pi))
    if np.max(np.abs(steps - 2 * math.pi / 3)) > ANGLE_EPS * 1e3:
        why.append('tips are not 120 degrees apart counter-clockwise')
    if g.edges[0] != min(g.edges):
        why.append('jaw 1 is not on the lowest edge index')
    for k, e in enumerate(g.edges):
        ck.on_edge(P[k], e, why, f'tip {k + 1}')
        if not _angle(-u[k], ck.N[e]) < ck.a:
            why.append(f'tip {k + 1} closes outside its friction cone')
        q = P[k] - o.finger_radius * ck.N[e]
        ck.clear(q + (o.max_radius - r[k]) * u[k], q, why, f'tip {k + 1}')
    eps = grasp_epsilon(ck.V, P, [ck.N[e] for e in g.edges], o.mu)
    if abs(eps - g.epsilon) > EPSILON_CERTIFY:
        why.append(f'epsilon {g.epsilon!r} is not {eps!r}')
    return why


def reference_three_jaw(vertices: object, o: GripperOptions,
                        samples: int = 720) -> GripperGrasp | None:
    """Best sampled centric grasp: every ordered edge triple, ``samples`` yaws each."""
    ck = _Checker(vertices, o)
    best: GripperGrasp | None = None
    n = len(ck.V)
    gam = np.array([0.0, 2 * math.pi / 3, 4 * math.pi / 3])
    for i, j, k in itertools.permutations(range(n), 3):
        if i > j or i > k:
            continue
        E = (i, j, k)
        N = np.array([ck.N[e] for e in E])
        b = np.array([N[m] @ ck.edges[e][0] for m, e in enumerate(E)])
        for th in (np.arange(samples) + 0.5) * 2 * math.pi / samples:
            U = np.column_stack((np.cos(th + gam), np.sin(th + gam)))
            if not all(_angle(-U[m], N[m]) < ck.a for m in range(3)):
                continue
            M = np.column_stack((N, np.einsum('ij,ij->i', N, U)))
            if abs(np.linalg.det(M)) <= TINY:
                continue
            x = np.linalg.solve(M, b)
            c, r = x[:2], x[2]
            if not r > 0:
                continue
            P = c + r * U
            eps = grasp_epsilon(ck.V, P, N, o.mu)
            if best is not None and eps <= best.epsilon:
                continue
            g = GripperGrasp(hand='three-jaw', edges=E, contacts=P, normals=N, closing=-U,
                             epsilon=eps, margins=np.zeros(3), intervals=np.zeros((3, 2, 2)),
                             position=c, yaw=float(th + math.pi), opening=float(r),
                             robustness=0.0)
            if not check_three_jaw(vertices, g, o):
                best = g
    return best
