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

from .anytime import Budget, ProgressCallback
from .errors import Grasp3Error, InvalidParameterError, PieceFailedError
from .tolerances import PIECE_MIN_TIMEOUT, SPLIT_FLOOR_WORK

if TYPE_CHECKING:
    from .runner import Runner

__all__ = ['Piece', 'PieceResult', 'SPLIT_KINDS', 'SPLIT_MIN_SIZE', 'SplitRun', 'merge_pieces',
           'plan_in_pieces', 'plan_piece', 'split_plan', 'split_size', 'worth_splitting']

Options = Any

#: Size (:func:`split_size`: gripper vertices, finger candidates, fixture
#: vertices cubed times plate holes / 1000) from which the ROS node splits a request of a
#: kind when it has idle workers (its ``split_min_size``; 0: never).  Below it the split's
#: own costs (the setup again per piece, the floor search, the merge) take what the pieces
#: gain.  Grippers: never, measured a loss (a piece of poor candidates without a floor
#: certifies each of them: 55 s for a 100-vertex star's piece, 1 s unsplit).  Measured with
#: ``bench/ros_split.py``; docs/anytime.md, "Split plans in the node".
SPLIT_MIN_SIZE = {'gripper': 0, 'fingers': 120, 'fixture': 2000}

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


def split_plan(vertices: object, options: Options, pieces: int,
               deadline: float | None = None) -> list[Piece]:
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
    deadline : float or None
        A ``time.monotonic()`` value that also stops the short whole search of the floor (a
        floor found in less time is lower: still a valid floor, it prunes less).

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
        floor = _kth(search_representatives(
            setup, np.arange(len(setup.first)),
            Budget(options.hand, SPLIT_FLOOR_WORK, deadline)).value, setup.keep)
    elif kind == 'fingers':
        from .fingers.options import check_finger_options
        from .fingers.planner import setup_fingers
        from .fingers.search import search_sets, split_roots
        check_finger_options(options)
        fs = setup_fingers(vertices, options)
        groups = [tuple(g) for g in split_roots(fs.W, options.m, pieces, fs.roots)] \
            if len(fs.W) >= options.m else [()]
        work = options.max_evaluations
        pre = search_sets(fs.W, options.m, fs.keep,
                          budget=Budget('fingers', SPLIT_FLOOR_WORK, deadline),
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
               deadline: float | None = None,
               progress: ProgressCallback | None = None) -> PieceResult:
    """
    Run one piece (in any process: a runner's worker) under its share of the work bound.

    ``deadline`` is a ``time.monotonic()`` value of *this* process (the request's
    ``time_limit`` counts from the piece's start); ``progress`` gets the piece's reports (its
    best and bound), as a planner's ``progress`` does.
    """
    from .anytime import deadline_of
    end = deadline_of(options.time_limit, deadline)
    if piece.kind == 'gripper':
        from .grippers.planner import search_representatives, setup_gripper
        setup = setup_gripper(vertices, options)
        which = np.array(piece.items, dtype=np.intp)
        res = search_representatives(
            setup, which, Budget(options.hand, piece.budget, end, progress), piece.floor)
        return PieceResult(piece, (which, res))
    if piece.kind == 'fingers':
        from .fingers.planner import setup_fingers
        from .fingers.search import search_sets
        fs = setup_fingers(vertices, options)
        sets = search_sets(fs.W, options.m, fs.keep,
                           budget=Budget('fingers', piece.budget, end, progress),
                           roots=list(piece.items), floor=piece.floor)
        return PieceResult(piece, sets)
    from .fixtures._part import part_of
    from .fixtures.planner import plate_of
    from .fixtures.search import search_fixtures
    from .polygon import validate_polygon
    part = part_of(validate_polygon(vertices, max_vertices=options.max_vertices), options)
    found = search_fixtures(part, plate_of(part, options), piece.budget,
                            Budget('fixture', piece.budget, end, progress),
                            pairs=list(piece.items))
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


# -- a split plan served on a runner (the ROS node) ------------------------------------------

def split_size(vertices: object, options: Options) -> int:
    """
    Estimate a request's search size from what is known before any setup (cheap: O(n)).

    Grippers: the part's vertices (candidates grow as their pairs or triples); m fingers:
    the candidate points (the given ones, or the perimeter over ``spacing``); fixtures: the
    locator edge triples times the plate's holes, in thousands.  A request is split only from
    :data:`SPLIT_MIN_SIZE` of its kind (measured: docs/anytime.md,
    "Split plans in the node").

    >>> from grasp3_core import FingerOptions
    >>> split_size([[0, 0], [1, 0], [1, 1], [0, 1]], FingerOptions(spacing=0.1))
    40
    """
    V = np.asarray(vertices, dtype=float).reshape(-1, 2)
    kind = _kind(options)
    n = len(V)
    if kind == 'gripper':
        return n
    if kind == 'fingers':
        if options.candidates is not None:
            return len(options.candidates)
        spacing = options.spacing
        if spacing is None or not spacing > 0 or not np.all(np.isfinite(V)):
            return 0
        perimeter = float(np.hypot(*(np.roll(V, -1, axis=0) - V).T).sum())
        return int(min(perimeter / float(spacing), 1e9))
    w, h = options.plate
    return int(n * n * n * int(w) * int(h) // 1000)


#: The kinds :func:`split_plan` splits, in the order of a ``split_min_size`` array.
SPLIT_KINDS = ('gripper', 'fingers', 'fixture')


def worth_splitting(vertices: object, options: Options,
                    min_size: dict[str, int] | None = None) -> bool:
    """
    Tell whether a request is large enough to gain from pieces on idle workers.

    ``min_size``: the least :func:`split_size` of each kind (0: never split it); default
    :data:`SPLIT_MIN_SIZE`. Only the three split hands are split.
    """
    try:
        kind = _kind(options)
    except InvalidParameterError:
        return False
    least = (SPLIT_MIN_SIZE if min_size is None else min_size).get(kind, 0)
    return least > 0 and split_size(vertices, options) >= least


def _stage(vertices: object, options: Options, pieces: int) -> tuple[list[Piece], float | None]:
    """Split in a worker: the pieces, and the request's deadline (its time limit from now)."""
    from .anytime import deadline_of
    deadline = deadline_of(options.time_limit, None)
    return split_plan(vertices, options, pieces, deadline), deadline


class SplitRun:
    """
    A split plan on a :class:`~grasp3_core.runner.Runner`, seen as one task.

    It has what a server reads of a :class:`~grasp3_core.runner.Task` (``phase``,
    ``position``, ``report``, ``running_time``, ``wait``, ``result``, ``cancel``,
    ``outcome``). A worker first splits the request (:func:`split_plan`, bounded as a task);
    the pieces then run as tasks of the same ``kind`` (one per worker it was given), each
    under the request's deadline (the time limit counted from the split's start: the workers
    share this machine's monotonic clock) and the ``timeout`` left; the merge runs in the
    thread that waits for the outcome (:func:`merge_pieces`, cheap).

    A piece that fails (its hard stop, out of memory, a crash) is merged as a piece stopped
    at once (its candidates' bounds only): the plan is the anytime answer, ``certified``
    false with its gap, never a failure; the outcome's ``warnings`` say which piece failed.
    A cancel cancels every task (their workers are killed); a runner's shutdown ends every
    task: the outcome is ``cancelled`` or ``shutdown``.
    """

    def __init__(self, runner: 'Runner', vertices: object, options: Options, pieces: int, *,
                 timeout: float | None = None, memory_mb: float | None = None,
                 kind: str = '') -> None:
        import threading
        self._runner = runner
        self._V = np.asarray(vertices, dtype=float)
        self._options = options
        self.timeout, self.memory_mb, self.kind = timeout, memory_mb, kind
        self.submitted = time.monotonic()
        self._lock = threading.Lock()
        self._pieces_done = threading.Event()
        self._merging = threading.Lock()
        self._cancelled = False
        self._outcome: Any = None
        self._pieces: list[Piece] = []
        self._tasks: list[Any] = []
        self._left = 0
        self._end: float | None = None
        self._split = runner.submit(_stage, self._V, options, pieces, timeout=timeout,
                                    memory_mb=memory_mb, kind=kind)
        self._split.add_done_callback(self._on_split)

    # -- what a server reads
    @property
    def phase(self) -> str:
        """``queued`` (the split waits for a worker), ``running`` or ``done``."""
        if self._outcome is not None:
            return 'done'
        return 'queued' if self._split.phase == 'queued' else 'running'

    @property
    def outcome(self) -> Any:
        """Return the outcome, or None while not done."""
        return self._outcome

    @property
    def pieces(self) -> int:
        """Count the pieces submitted (0 while the request is being split)."""
        with self._lock:
            return len(self._tasks)

    def tasks(self) -> list[Any]:
        """Give the runner's tasks: the split, then the pieces."""
        with self._lock:
            return [self._split, *self._tasks]

    @property
    def report(self) -> Any:
        """Return the pieces' reports as one (best of all, the largest bound), or None."""
        from .anytime import Progress
        from .tolerances import EPSILON_MAX
        with self._lock:
            tasks = list(self._tasks)
        reports = [t.report for t in tasks]
        if not any(r is not None for r in reports):
            return None
        bests = [r.best for r in reports if r is not None and r.best is not None]
        hand = next(r.hand for r in reports if r is not None)
        return Progress(hand=hand, best=max(bests) if bests else None,
                        bound=max(EPSILON_MAX if r is None else r.bound for r in reports),
                        work=sum(r.work for r in reports if r is not None),
                        elapsed=self.running_time())

    def position(self) -> int | None:
        """Count the tasks that run before the split; None once it runs."""
        return self._split.position()

    def elapsed(self) -> float:
        """Seconds since submission."""
        return time.monotonic() - self.submitted

    def running_time(self) -> float:
        """Seconds since the split started in a worker, until the last piece ended (0: waits)."""
        started = self._split.started
        if started is None:
            return 0.0
        end = self._end
        return max(0.0, (time.monotonic() if end is None else end) - started)

    def done(self) -> bool:
        """Tell whether the plan has an outcome."""
        return self._outcome is not None

    def wait(self, timeout: float | None = None) -> bool:
        """Block until every piece is done (then merge them) or ``timeout`` passed."""
        if not self._pieces_done.wait(timeout):
            return False
        with self._merging:
            if self._outcome is None:
                self._outcome = self._merge()
        return True

    def result(self, timeout: float | None = None) -> Any:
        """Return the outcome (merging the pieces here), waiting at most ``timeout`` s."""
        if not self.wait(timeout):
            raise TimeoutError(f'split plan not done within {timeout} s')
        return self._outcome

    def cancel(self) -> bool:
        """Cancel the split and every piece (a running one's worker is killed at once)."""
        with self._lock:
            if self._pieces_done.is_set():
                return False
            self._cancelled = True
            tasks = [self._split, *self._tasks]
        for task in tasks:
            task.cancel()
        return True

    # -- the stages
    def _on_split(self, task: Any) -> None:
        outcome = task.outcome
        with self._lock:
            if self._cancelled or not outcome.ok:
                self._end = time.monotonic()
                self._pieces_done.set()
                return
            self._pieces, deadline = outcome.value
            left = (None if self.timeout is None
                    else max(self.timeout - outcome.elapsed, 0.0) or PIECE_MIN_TIMEOUT)
            self._left = len(self._pieces)
            self._tasks = [self._runner.submit(
                plan_piece, self._V, self._options, p, deadline, timeout=left,
                memory_mb=self.memory_mb, kind=self.kind, report='progress')
                for p in self._pieces]
            tasks = list(self._tasks)
        for t in tasks:
            t.add_done_callback(self._on_piece)

    def _on_piece(self, task: Any) -> None:
        with self._lock:
            self._left -= 1
            if self._left == 0:
                self._end = time.monotonic()
                self._pieces_done.set()

    def _merge(self) -> Any:
        """Make the outcome: the split's failure, a cancel or shutdown, or the merged plan."""
        from .runner import Outcome
        split = self._split.outcome
        assert split is not None            # the pieces are done only after the split
        elapsed = self.running_time()
        if self._cancelled:
            return Outcome('cancelled', message='cancelled', waited=split.waited,
                           elapsed=elapsed)
        if not split.ok:
            return split
        outcomes = [t.outcome for t in self._tasks]
        for status in ('cancelled', 'shutdown'):
            first = next((o for o in outcomes if o.status == status), None)
            if first is not None:
                return Outcome(status, message=first.message, waited=split.waited,
                               elapsed=elapsed)
        notes = list(split.warnings)
        results = []
        for p, o in zip(self._pieces, outcomes):
            notes += [w for w in o.warnings if w not in notes]
            if o.ok:
                results.append(o.value)
            else:
                notes.append(f'piece {p.index + 1} of {p.count} failed ({o.message}): merged '
                             'from its bounds only')
                results.append(plan_piece(self._V, self._options, p, deadline=0.0))
        report = self.report
        try:
            plan = merge_pieces(self._V, self._options, results)
        except Exception as exc:   # noqa: BLE001 -- an outcome, as a worker's error is
            import traceback
            return Outcome('error', error=exc, message=str(exc) or type(exc).__name__,
                           traceback=traceback.format_exc(), waited=split.waited,
                           elapsed=elapsed, report=report)
        return Outcome('ok', value=plan, warnings=tuple(notes[:20]), waited=split.waited,
                       elapsed=elapsed, report=report)
