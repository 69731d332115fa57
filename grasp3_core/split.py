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
A large plan split into independent pieces, run anywhere (the runner's workers), merged.

:func:`split_plan` cuts a gripper, m-finger or fixture request into pieces (representative
candidates, search roots, or locator edge pairs), :func:`plan_piece` runs one in any process
and :func:`merge_pieces` makes the plan the unsplit planner would (the same optimum, listing
and certificate); :func:`plan_in_pieces` runs them on a :class:`~grasp3_core.runner.Runner`.
``docs/anytime.md``, "Split plans".
"""

from __future__ import annotations

from dataclasses import dataclass
import time
from typing import Any, TYPE_CHECKING

import numpy as np

from .anytime import Budget
from .errors import Grasp3Error, InvalidParameterError, PieceFailedError
from .tolerances import SPLIT_FLOOR_WORK

if TYPE_CHECKING:
    from .runner import Runner

__all__ = ['Piece', 'PieceResult', 'merge_pieces', 'plan_in_pieces', 'plan_piece',
           'split_plan']

Options = Any
#: A plan of any hand split by this module.
Plan = Any


@dataclass(frozen=True)
class Piece:
    """
    One independent part of a split plan (picklable, as the runner needs).

    Attributes
    ----------
    kind : 'gripper', 'fingers' or 'fixture'.
    index, count : this piece's rank and the number of pieces.
    items : what it searches: representative candidates (grippers, indices), search roots
        (fingers: ``(chosen set, allowed candidates)``) or ``(e1, e2)`` locator edge pairs
        (fixtures).
    budget : its share of the request's work bound.
    floor : an epsilon at most the K-th best of the whole request (a short search of it all
        found it): the piece prunes below it as the whole search would.

    """

    kind: str
    index: int
    count: int
    items: tuple[Any, ...]
    budget: int
    floor: float = -np.inf


@dataclass(frozen=True)
class PieceResult:
    """The search result of one piece (the hand's own), with the piece it answers."""

    piece: Piece
    result: Any


def _kind(options: Options) -> str:
    from .fingers import FingerOptions
    from .fixtures import FixtureOptions
    from .grippers import GripperOptions
    if isinstance(options, GripperOptions):
        return 'gripper'
    if isinstance(options, FingerOptions):
        return 'fingers'
    if isinstance(options, FixtureOptions):
        return 'fixture'
    raise InvalidParameterError(f'cannot split a plan with options of type '
                                f'{type(options).__name__}')


def split_plan(vertices: object, options: Options, pieces: int) -> list[Piece]:
    """
    Cut a request into at most ``pieces`` independent pieces of about equal work.

    Parameters
    ----------
    vertices : (n, 2) array-like
        The part.
    options : GripperOptions, FingerOptions or FixtureOptions
        The request (checked here); its work bound is shared among the pieces.
    pieces : int
        How many pieces (>= 1).

    Returns
    -------
    list of Piece
        Fewer when the request has fewer items to share.

    """
    if isinstance(pieces, bool) or not isinstance(pieces, int) or pieces < 1:
        raise InvalidParameterError(f'pieces must be a whole number >= 1, got {pieces!r}')
    kind = _kind(options)
    if kind == 'gripper':
        from .grippers.options import check_gripper_options
        from .grippers.planner import search_representatives, setup_gripper
        from .tolerances import GRIPPER_MAX_EVALUATIONS
        check_gripper_options(options)
        setup = setup_gripper(vertices, options)
        groups = _deal(list(range(len(setup.first))), pieces)
        work = GRIPPER_MAX_EVALUATIONS
        floor = _kth(search_representatives(setup, np.arange(len(setup.first)),
                                            Budget(options.hand, SPLIT_FLOOR_WORK)).value,
                     setup.keep)
    elif kind == 'fingers':
        from .fingers.options import check_finger_options
        from .fingers.planner import setup_fingers
        from .fingers.search import search_sets, split_roots
        check_finger_options(options)
        fs = setup_fingers(vertices, options)
        groups = [tuple(g) for g in split_roots(fs.W, options.m, pieces, fs.roots)] \
            if len(fs.W) >= options.m else [()]
        work = options.max_evaluations
        pre = search_sets(fs.W, options.m, fs.keep, budget=Budget('fingers', SPLIT_FLOOR_WORK),
                          roots=fs.roots) if len(fs.W) >= options.m else None
        floor = -np.inf if pre is None else _kth(np.array(list(pre.sets.values())), fs.keep)
    else:
        from .fixtures.options import check_fixture_options
        from .fixtures._part import part_of
        from .fixtures.search import edge_pairs
        from .polygon import validate_polygon
        check_fixture_options(options)
        part = part_of(validate_polygon(vertices, max_vertices=options.max_vertices), options)
        pairs = edge_pairs(part)
        size = max(1, -(-len(pairs) // pieces))
        groups = [tuple(pairs[i:i + size]) for i in range(0, len(pairs), size)] or [()]
        work = options.max_work
        floor = -np.inf                      # the fixture search lists every class anyway
    count = len(groups)
    return [Piece(kind, i, count, tuple(g), max(1, work // count), floor)
            for i, g in enumerate(groups)]


def _kth(values: Any, k: int) -> float:
    """Return the k-th largest finite value (-inf when there are fewer)."""
    v = np.sort(np.asarray(values, dtype=float)[np.isfinite(values)])[::-1]
    return float(v[k - 1]) if len(v) >= k else -np.inf


def _deal(items: list[Any], pieces: int) -> list[tuple[Any, ...]]:
    """Deal items round-robin into at most ``pieces`` non-empty groups."""
    groups = [tuple(items[p::pieces]) for p in range(pieces)]
    return [g for g in groups if g] or [()]


def plan_piece(vertices: object, options: Options, piece: Piece,
               deadline: float | None = None) -> PieceResult:
    """
    Run one piece (in any process: a runner's worker) under its share of the work bound.

    ``deadline`` is a ``time.monotonic()`` value of *this* process (the request's
    ``time_limit`` counts from the piece's start).
    """
    from .anytime import deadline_of
    end = deadline_of(options.time_limit, deadline)
    if piece.kind == 'gripper':
        from .grippers.planner import search_representatives, setup_gripper
        setup = setup_gripper(vertices, options)
        which = np.array(piece.items, dtype=np.intp)
        res = search_representatives(setup, which, Budget(options.hand, piece.budget, end),
                                     piece.floor)
        return PieceResult(piece, (which, res))
    if piece.kind == 'fingers':
        from .fingers.planner import setup_fingers
        from .fingers.search import search_sets
        fs = setup_fingers(vertices, options)
        sets = search_sets(fs.W, options.m, fs.keep, budget=Budget('fingers', piece.budget, end),
                           roots=list(piece.items), floor=piece.floor)
        return PieceResult(piece, sets)
    from .fixtures._part import part_of
    from .fixtures.planner import plate_of
    from .fixtures.search import search_fixtures
    from .polygon import validate_polygon
    part = part_of(validate_polygon(vertices, max_vertices=options.max_vertices), options)
    found = search_fixtures(part, plate_of(part, options), piece.budget,
                            Budget('fixture', piece.budget, end), pairs=list(piece.items))
    return PieceResult(piece, found)


def merge_pieces(vertices: object, options: Options, results: list[PieceResult]) -> Plan:
    """
    Merge the pieces' results into the plan the unsplit planner makes.

    Parameters
    ----------
    vertices : (n, 2) array-like
        The part (as given to :func:`split_plan`).
    options : GripperOptions, FingerOptions or FixtureOptions
        The request.
    results : list of PieceResult
        Every piece's result, in any order.

    Returns
    -------
    GripperPlan, FingerPlan or FixturePlan
        ``certified`` (``complete``) only when every piece finished.

    """
    t0 = time.perf_counter()
    results = sorted(results, key=lambda r: r.piece.index)
    kind = _kind(options)
    if kind == 'gripper':
        from .grippers.planner import finish_gripper, setup_gripper
        setup = setup_gripper(vertices, options)
        return finish_gripper(setup, [r.result for r in results],
                              Budget(options.hand, 1 << 62), t0)
    if kind == 'fingers':
        from .fingers.planner import finish_fingers, setup_fingers
        return finish_fingers(setup_fingers(vertices, options), [r.result for r in results],
                              t0)
    from .fixtures._part import part_of
    from .fixtures.planner import fixture_plan
    from .polygon import validate_polygon
    part = part_of(validate_polygon(vertices, max_vertices=options.max_vertices), options)
    return fixture_plan(part, options, [r.result for r in results], t0)


def plan_in_pieces(vertices: object, options: Options, jobs: int, *,
                   timeout: float | None = None, memory_mb: float | None = None,
                   runner: 'Runner | None' = None) -> Plan:
    """
    Split a request into ``jobs`` pieces, run them on a runner's workers, merge them.

    Parameters
    ----------
    vertices : (n, 2) array-like
        The part (plain float arrays travel to the workers).
    options : GripperOptions, FingerOptions or FixtureOptions
        The request; its ``time_limit`` applies to every piece.
    jobs : int
        Pieces and, without ``runner``, worker processes.
    timeout, memory_mb : float or None
        Each piece's bounds in its worker (:meth:`~grasp3_core.runner.Runner.submit`).
    runner : Runner or None
        Workers to use (their count may differ from ``jobs``); default: a new pool.

    Returns
    -------
    The hand's plan.  A piece that fails (timed out, out of memory) raises its error.

    """
    from .runner import Runner
    V = np.asarray(vertices, dtype=float)
    pieces = split_plan(V, options, jobs)
    own = runner is None
    pool = Runner(min(jobs, len(pieces))) if runner is None else runner
    try:
        tasks = [pool.submit(plan_piece, V, options, p, timeout=timeout, memory_mb=memory_mb)
                 for p in pieces]
        outcomes = [t.result() for t in tasks]
    finally:
        if own:
            pool.shutdown()
    for o in outcomes:
        if isinstance(o.error, Grasp3Error):
            raise o.error
        if not o.ok:
            raise PieceFailedError(f'a piece of the split plan failed: {o.message}')
    return merge_pieces(V, options, [o.value for o in outcomes if o.value is not None])
