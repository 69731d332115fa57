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
From a drawing's pieces to the part's loop: snap, node, faces, loops, frames, the choice.

The closed loops are the outer boundaries of the faces the pieces enclose (adjacent faces
merged); a loop inside another is a hole or a feature of it. A sheet frame (a rectangle aligned
with the sheet around every other loop, with a title block, an inner border or a layer of its
own) is peeled off with what touches it; the part is the one loop left, or the one ``--loop``
names. The rule and its limits: docs/inputs.md, "Which loop is the part".
"""

from __future__ import annotations

from dataclasses import dataclass

from grasp3_core.errors import InputFormatError
import numpy as np
import shapely

from ._walk import Piece
from .curves import FloatArray

__all__ = ['Loop', 'choose_part', 'edge_sources', 'loops_of', 'snap_ends']

#: Relative (times a rectangle's size).  An edge this close to axis-parallel is aligned with
#: the sheet.
_ALIGN_TOL = 1e-9
#: Candidate loops a message lists (the rest are counted).
_LISTED = 3


@dataclass
class Loop:
    """
    A closed loop of the drawing: its region (holes dropped) and the shells it covers.

    ``faces`` are the outer shells of the faces that make the region (several when lines
    divide it), ``inner`` the shells inside them (holes, features, parts inside a frame).
    """

    shell: shapely.Polygon
    faces: list[shapely.Polygon]
    inner: list[shapely.Polygon]
    frame: str = ''

    def within(self) -> list[shapely.Polygon]:
        """Return every shell the region covers but its largest face (a frame's own)."""
        return sorted(self.faces, key=lambda f: -f.area)[1:] + self.inner

    def describe(self, number: int) -> str:
        """Say where the loop is, in metres: ``#2 0.06 x 0.04 m at (0.03, 0.02)``."""
        x0, y0, x1, y1 = self.shell.bounds
        c = self.shell.centroid
        size = max(x1 - x0, y1 - y0)
        cx, cy = (round(v / (1e-6 * size)) * 1e-6 * size + 0.0 for v in (c.x, c.y))
        return (f'#{number} {x1 - x0:.4g} x {y1 - y0:.4g} m at ({cx:.4g}, {cy:.4g})'
                + (f' [{self.frame}]' if self.frame else ''))


def snap_ends(pieces: list[Piece], gap: float) -> int:
    """
    Move piece ends closer than ``gap`` onto one point (the first piece's).

    Only the ends of pieces move (interior chord vertices never do), so straight pieces keep
    their exact direction up to ``gap`` at their ends.

    Parameters
    ----------
    pieces : list of Piece
        Changed in place.
    gap : float
        The snapping distance [m].

    Returns
    -------
    int
        How many ends moved.

    """
    ends = np.array([p.points[k] for p in pieces for k in (0, -1)])
    if len(ends) < 2 or gap <= 0:
        return 0
    geoms = shapely.points(ends)
    i, j = shapely.STRtree(geoms).query(geoms, predicate='dwithin', distance=gap)
    parent = list(range(len(ends)))

    def root(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    for a, b in zip(i.tolist(), j.tolist()):
        ra, rb = root(a), root(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    moved = 0
    for k, piece in enumerate(pieces):
        for end, idx in ((0, 2 * k), (-1, 2 * k + 1)):
            r = root(idx)
            if r != idx and not np.array_equal(piece.points[end], ends[r]):
                piece.points[end] = ends[r]
                moved += 1
    return moved


def _faces(pieces: list[Piece]) -> list[shapely.Polygon]:
    """Return the faces the noded pieces enclose (polygonize)."""
    if not pieces:
        return []
    lengths = [len(p.points) for p in pieces]
    lines = shapely.linestrings(np.concatenate([p.points for p in pieces]),
                                indices=np.repeat(np.arange(len(pieces)), lengths))
    noded = shapely.unary_union(shapely.multilinestrings(lines))
    faces = shapely.get_parts(shapely.polygonize(shapely.get_parts(noded)))
    return [f for f in faces if f.area > 0]


def _top(shells: list[shapely.Polygon]) -> tuple[list[Loop], list[shapely.Polygon]]:
    """Split shells into the top-level loops (with their inner shells) and nothing else."""
    if not shells:
        return [], []
    tree = shapely.STRtree(shells)
    inner = set()
    for k, s in enumerate(shells):
        for j in tree.query(s, predicate='covered_by'):
            if j != k and shells[j].area > s.area:
                inner.add(k)
                break
    top = [s for k, s in enumerate(shells) if k not in inner]
    union = shapely.unary_union(top)
    regions = [shapely.Polygon(g.exterior) for g in shapely.get_parts(union)]
    loops = [Loop(r, [t for t in top if r.covers(t)],
                  [shells[k] for k in sorted(inner) if r.covers(shells[k])]) for r in regions]
    _refuse_touching(loops)
    return loops, []


def _refuse_touching(loops: list[Loop]) -> None:
    """Refuse loops that meet at points (a self-crossing or self-touching outline)."""
    if len(loops) < 2:
        return
    shells = [lp.shell for lp in loops]
    tree = shapely.STRtree(shells)
    for k, s in enumerate(shells):
        for j in tree.query(s, predicate='touches'):
            if j > k:
                p = shapely.get_coordinates(shapely.intersection(s, shells[j]))[0]
                raise _Touch(f'the outline crosses or touches itself at ({p[0]:.6g}, '
                             f'{p[1]:.6g}) m (two loops meet there)')


class _Touch(Exception):
    """Loops that meet at a point (the message says where)."""


def loops_of(pieces: list[Piece]) -> list[Loop]:
    """
    Return the top-level loops of the pieces.

    Parameters
    ----------
    pieces : list of Piece
        The snapped pieces [m].

    Returns
    -------
    list of Loop
        The regions not inside another face, each with its faces and the shells inside it.

    Raises
    ------
    _Touch
        Two loops meet at a point.

    """
    return _top([shapely.Polygon(f.exterior) for f in _faces(pieces)])[0]


def _aligned_rectangle(poly: shapely.Polygon) -> bool:
    """Tell whether ``poly`` is a rectangle with edges parallel to the sheet's axes."""
    V = np.asarray(poly.exterior.coords)[:-1]
    d = np.roll(V, -1, axis=0) - V
    turn = d[:, 0] * np.roll(d, 1, axis=0)[:, 1] - d[:, 1] * np.roll(d, 1, axis=0)[:, 0]
    V = V[np.abs(turn) > _ALIGN_TOL * np.hypot(*d.T) * np.hypot(*np.roll(d, 1, axis=0).T)]
    if len(V) != 4:
        return False
    size = max(np.ptp(V[:, 0]), np.ptp(V[:, 1]))
    d = np.roll(V, -1, axis=0) - V
    return bool(np.all(np.min(np.abs(d), axis=1) <= _ALIGN_TOL * size))


def _layers_on(pieces: list[Piece], geom: object, boundary: bool, tol: float) -> set[str]:
    """Layers of the pieces on ``geom``'s boundary (or strictly inside it)."""
    mids = np.array([0.5 * (p.points[0] + p.points[1]) for p in pieces])
    d = shapely.distance(shapely.points(mids), shapely.get_exterior_ring(geom))
    inside = shapely.contains_xy(geom, mids[:, 0], mids[:, 1])
    pick = d <= tol if boundary else inside & (d > tol)
    return {pieces[k].layer for k in np.flatnonzero(pick)}


def _frame_evidence(loop: Loop, children: list[Loop], pieces: list[Piece],
                    tol: float) -> str:
    """Say why an aligned rectangle around other loops is a frame ('' if nothing says so)."""
    edge = loop.shell.exterior
    for c in children:
        if _aligned_rectangle(c.shell) and shapely.distance(c.shell.exterior, edge) <= tol:
            return 'a frame with a title block'
    if len(children) == 1 and _aligned_rectangle(children[0].shell) and children[0].within():
        return 'a frame with an inner border'
    own = _layers_on(pieces, loop.shell, True, tol)
    if own and not own & _layers_on(pieces, loop.shell, False, tol):
        return f"a frame on layer {', '.join(sorted(own))}"
    return ''


def _peel(loops: list[Loop], pieces: list[Piece], tol: float,
          frames: list[Loop]) -> tuple[list[Loop], str]:
    """
    Peel sheet frames off while the top level is one framed rectangle; return the rest.

    A frame takes with it the loops that touch it from inside (title blocks, zone strips); a
    "frame" with nothing left inside was the part (a plate, perhaps with a bend line).
    """
    while len(loops) == 1 and _aligned_rectangle(loops[0].shell):
        frame = loops[0]
        children = _top(frame.within())[0]
        why = _frame_evidence(frame, children, pieces, tol) if children else ''
        edge = frame.shell.exterior
        rest = [c for c in children if shapely.distance(c.shell.exterior, edge) > tol]
        if not why or not rest:
            note = ('the part is a rectangle aligned with the sheet around other loops: read '
                    'as a plate with holes (if it is a frame, give --loop N or --layer)'
                    if children else '')
            return loops, note
        frame.frame = why
        frames.append(frame)
        loops = rest
    return loops, ''


def choose_part(path: str, pieces: list[Piece], loop: int | None,
                tol: float) -> tuple[shapely.Polygon, list[str]]:
    """
    Return the part's loop (counter-clockwise, metres) and the notes of the choice.

    Parameters
    ----------
    path : str
        The drawing, as messages name it.
    pieces : list of Piece
        The snapped pieces.
    loop : int or None
        ``--loop``: the number of a loop in the listing (1: the largest), None: by the rule.
    tol : float
        Distance [m] within which loops touch (the snapping gap).

    Raises
    ------
    InputFormatError
        No closed loop, a self-touching outline, several candidate loops and no ``--loop``
        (listing them), a ``--loop`` past the listing.

    """
    try:
        top = loops_of(pieces)
        frames: list[Loop] = []
        candidates, note = _peel(top, pieces, tol, frames)
    except _Touch as exc:
        raise InputFormatError(f'{path}: {exc}') from None
    if not top:
        raise InputFormatError(f'{path}: no closed outline (the curves do not close a loop '
                               f'within {tol:g} m)')
    listing = sorted(candidates, key=lambda lp: -lp.shell.area) + frames
    notes = [f'{path}: {note}'] if note else []
    notes += [f'{path}: {f.describe(listing.index(f) + 1)} is {f.frame}: not the part'
              for f in frames]
    if loop is not None:
        if not 1 <= loop <= len(listing):
            raise InputFormatError(f'{path}: --loop {loop}, but the drawing has '
                                   f'{len(listing)} candidate loop(s) (1 to {len(listing)})')
        chosen = listing[loop - 1]
    elif len(candidates) == 1:
        chosen = candidates[0]
    else:
        raise InputFormatError(_ambiguous(path, listing[:len(candidates)]))
    return shapely.geometry.polygon.orient(chosen.shell), notes


def _ambiguous(path: str, candidates: list[Loop]) -> str:
    """One line: the candidate loops (largest first) and how to pick one."""
    shown = '; '.join(lp.describe(k + 1) for k, lp in enumerate(candidates[:_LISTED]))
    more = f'; {len(candidates) - _LISTED} more' if len(candidates) > _LISTED else ''
    return (f'{path}: {len(candidates)} separate closed loops could be the part: {shown}{more}: '
            'give --loop N (or --layer)')


def edge_sources(vertices: FloatArray, pieces: list[Piece], tol: float) -> list[int]:
    """
    Return, for each edge of the polygon, the index of the piece it lies on.

    Parameters
    ----------
    vertices : (n, 2) float64 array
        The part's loop; edge i joins vertex i to vertex i + 1.
    pieces : list of Piece
        The pieces it was made of.
    tol : float
        An edge's midpoint within this of a piece's chord lies on that piece [m].

    Returns
    -------
    list of int
        A piece index per edge (-1: none within ``tol``).

    """
    segments: list[FloatArray] = []
    owner: list[int] = []
    for k, p in enumerate(pieces):
        segments.extend(np.stack([p.points[:-1], p.points[1:]], axis=1))
        owner.extend([k] * (len(p.points) - 1))
    lines = shapely.linestrings(np.asarray(segments))
    mids = shapely.points(0.5 * (vertices + np.roll(vertices, -1, axis=0)))
    index, dist = shapely.STRtree(lines).query_nearest(mids, return_distance=True,
                                                       all_matches=False)
    out = [-1] * len(vertices)
    for (e, j), d in zip(index.T.tolist(), dist.tolist()):
        out[e] = owner[j] if d <= tol else -1
    return out
