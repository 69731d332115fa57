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
Located grasps checked on what was seen: contacts on the observed outline, normals as observed.

Each contact is matched to the observed points that the fit put on the same model edge near it;
their fitted line gives the observed normal there.  docs/catalogue.md, "Checks".
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any

import numpy as np

from .budget import CONTACT_WINDOW, SCORE_SAMPLES
from .fit import Shape
from .pose import Pose
from .shape import nearest, resample, Segments, segments_of
from .._arrays import FloatArray, IntArray
from ..geometry.metrics import alpha_max_of_angles
from ..tolerances import FORCE_CLOSURE_EPS

__all__ = ['Seen', 'check_grasps', 'seen_by']

#: Count.  Observed points a contact needs near it, on its model edge, to have a normal.
_MIN_POINTS = 3


@dataclass(frozen=True, eq=False)
class Seen:
    """
    The observation as the checks need it (lengths in its units).

    ``segments``: the observed outline's edges (observation frame); ``points``: its inlier
    samples moved into the model's frame and ``edge`` their nearest model edge; ``pose``
    the located pose; ``tolerance`` the fit's; ``window`` how far from a contact its
    observed points may lie (CONTACT_WINDOW tolerances, at least three samples' spacing).
    """

    segments: Segments
    points: FloatArray
    edge: IntArray
    pose: Pose
    tolerance: float
    window: float


def seen_by(observed: FloatArray, model: Shape, pose: Pose, tolerance: float) -> Seen:
    """Return the :class:`Seen` of the observed ring (n, 2) for ``model`` placed by ``pose``."""
    P, w = resample(observed, SCORE_SAMPLES)
    Q = pose.inverse().apply(P)
    d, _, seg = nearest(Q, model.segments)
    keep = d <= tolerance
    window = max(CONTACT_WINDOW * tolerance, _MIN_POINTS * float(w[0]))
    return Seen(segments=segments_of(observed), points=Q[keep], edge=seg[keep], pose=pose,
                tolerance=tolerance, window=window)


def _observed_normal(seen: Seen, contact: FloatArray, edge: int,
                     normal: FloatArray) -> FloatArray | None:
    """Return the observed unit normal at a contact of ``edge`` (model frame), or None."""
    sel = (seen.edge == edge) & (np.hypot(*(seen.points - contact).T) <= seen.window)
    if int(sel.sum()) < _MIN_POINTS:
        return None
    X = seen.points[sel] - seen.points[sel].mean(axis=0)
    t = np.linalg.svd(X, full_matrices=False)[2][0]    # the direction of largest spread
    n = np.array([-t[1], t[0]])
    out: FloatArray = n if float(n @ normal) >= 0 else -n
    return out


def _entries(hand: str, moved: dict[str, Any],
             pose: Pose) -> list[tuple[dict[str, Any], Any, Any, Any]]:
    """Each grasp of a moved plan: (entry, contacts, edges, normals), observation frame."""
    if hand != 'fixture':
        return [(e, e.get('contacts'), e.get('edges'), e.get('normals'))
                for e in [moved, *moved.get('grasps', [])]]
    out = []
    for f in moved.get('fixtures', []):
        p = f['pose']
        to_seen = pose @ Pose(p['x'], p['y'], p['theta']).inverse()
        edges = [lc['edge'] for lc in f['locators']] + [f['clamp']['edge']]
        out.append((f, f.get('contacts_observed'), edges,
                    to_seen.apply_vectors(f['normals']).tolist()))
    return out


def check_grasps(hand: str, moved: dict[str, Any], seen: Seen) -> None:
    """
    Add ``check`` to every grasp of a moved plan: does it hold on what was seen.

    ``max_distance``: the farthest contact from the observed outline; ``within_tolerance``:
    it is at most the fit's tolerance; ``observed``: every contact has observed points of its
    model edge within CONTACT_WINDOW tolerances; ``normal_error``: the largest angle [rad]
    between a contact's normal and the observed one (None when not observed).  Three
    fingers also get ``force_closure``: the observed normals positively span the plane and
    the line through each contact along its observed normal passes within the grasp's
    ``tolerance`` of its centre (the fingers, pushing along what was seen, still meet in
    its disk of centres).  A grasp without contacts (no plan) gets ``check: null``.
    """
    inv = seen.pose.inverse()
    for entry, contacts, edges, normals in _entries(hand, moved, seen.pose):
        if not contacts:
            entry['check'] = None
            continue
        C = np.asarray(contacts, dtype=float)
        d, _, _ = nearest(C, seen.segments)
        N = inv.apply_vectors(np.asarray(normals, dtype=float))
        local = [_observed_normal(seen, c, int(e), n)
                 for c, e, n in zip(inv.apply(C), edges, N)]
        observed = all(v is not None for v in local)
        check: dict[str, Any] = {'max_distance': float(d.max()),
                                 'within_tolerance': bool(d.max() <= seen.tolerance),
                                 'observed': observed, 'normal_error': None}
        if observed:
            seen_n = np.array(local)
            cross = seen_n[:, 0] * N[:, 1] - seen_n[:, 1] * N[:, 0]
            check['normal_error'] = float(np.arctan2(np.abs(cross),
                                                     np.einsum('ij,ij->i', seen_n, N)).max())
        if hand == 'three-finger':
            check['force_closure'] = observed and _holds(entry, inv, np.array(local)
                                                         if observed else None)
        entry['check'] = check


def _holds(entry: dict[str, Any], inv: Pose, normals: FloatArray | None) -> bool:
    """Return the three-finger test of :func:`check_grasps` on the observed normals."""
    if normals is None or entry.get('center') is None:
        return False
    angles = np.arctan2(normals[:, 1], normals[:, 0])
    if float(alpha_max_of_angles(*angles)) >= math.pi - FORCE_CLOSURE_EPS:
        return False
    c = inv.apply(np.asarray(entry['center'], dtype=float))
    P = inv.apply(np.asarray(entry['contacts'], dtype=float))
    off = np.abs((c - P)[:, 0] * normals[:, 1] - (c - P)[:, 1] * normals[:, 0])
    return bool(off.max() <= float(entry.get('tolerance', 0.0)))
