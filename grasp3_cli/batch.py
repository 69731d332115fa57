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
``grasp3 batch``: plan a catalogue of parts, bounded, resumable, on local cores or on Dask.

Each part (any file ``grasp3 plan`` reads; directories walked in sorted order) is read and
planned in a worker process of :class:`grasp3_core.runner.Runner` under ``--timeout`` and
``--memory-mb``; a failure is a record, and the batch goes on. Each record is one JSON line,
written whole; a re-run skips the parts already recorded, after dropping a line an
interruption cut. With ``--dask`` chunks of parts go to Dask tasks, each through its worker's
reused runner; :func:`run_tasks` runs any such task (the catalogue builds with it).
Options, records and measurements: docs/inputs.md, "grasp3 batch".
"""

from __future__ import annotations

import argparse
import json
import os
import queue
import sys
import threading
import time
from typing import Any, Callable, Iterable, Iterator

from grasp3_core.errors import Grasp3Error, InputFormatError
from grasp3_core.grippers import GripperOptions, plan_gripper
from grasp3_core.plan import plan, PlanOptions
from grasp3_core.polygon.parsing import parse_polygon_text
from grasp3_core.runner import Outcome, Runner

from .formats import EXTENSIONS, handles, INPUT_OPTIONS, input_options, Part, read_part
from .formats._extra import EXTRA
from .report import seconds

__all__ = ['BATCH_EXTENSIONS', 'add_batch_parser', 'add_runner_arguments', 'done_records',
           'expand', 'plan_part', 'progress_bar', 'read_vertices', 'repair_output', 'run_batch',
           'run_tasks', 'summarize']

#: Files a directory contributes: the point, mask and DXF formats and the polygon text files.
BATCH_EXTENSIONS = EXTENSIONS + ('.json', '.geojson', '.wkt', '.txt')
#: Most parts in one Dask task (fewer when that leaves under 8 tasks per Dask thread).
_MAX_CHUNK = 16
#: Dask tasks per Dask thread the chunking aims at (load balance against task overhead).
_CHUNKS_PER_THREAD = 8
#: A task of the runner: ``fn(part, options) -> record``.
Task = Callable[[str, dict[str, Any]], dict[str, Any]]


def _read(path: str, options: dict[str, Any]) -> tuple[Any, list[str], Part | None]:
    """Read one part file: ``(vertices, notes, part)`` (part: None for polygon text)."""
    if handles(path):
        part = read_part(path, argparse.Namespace(**{k: options.get(k)
                                                     for k in INPUT_OPTIONS}),
                         max_vertices=options['max_vertices'])
        return part.vertices, list(part.notes), part
    try:
        with open(path, encoding='utf-8') as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFormatError(f'{path}: cannot read ({exc})') from None
    try:
        return parse_polygon_text(text), [], None
    except InputFormatError as exc:
        raise InputFormatError(f'{path}: {exc}') from None


def read_vertices(path: str, options: dict[str, Any]) -> tuple[Any, list[str]]:
    """
    Read one part file of any format ``grasp3 plan`` reads.

    Parameters
    ----------
    path : str
        The part file.
    options : dict
        ``max_vertices`` and the input options (:data:`grasp3_cli.formats.INPUT_OPTIONS`).

    Returns
    -------
    vertices : (n, 2) array-like
        The polygon (not yet validated).
    notes : list of str
        The reader's notes.

    Raises
    ------
    Grasp3Error
        The reader's, naming the file.

    """
    vertices, notes, _ = _read(path, options)
    return vertices, notes


def plan_part(path: str, options: dict[str, Any]) -> dict[str, Any]:
    """
    Read and plan one part; return its JSON record (runs in a worker process).

    Parameters
    ----------
    path : str
        The part file.
    options : dict
        ``algorithm``, ``max_vertices``, the input options and ``gripper`` (a checked
        :class:`GripperOptions`, or None for three fingers).

    Returns
    -------
    dict
        The plan's JSON fields with ``part``, ``status: 'ok'``, ``notes``, ``read_s``,
        ``plan_s`` (and ``curves`` for a drawing whose grasp was placed on its curves).

    Raises
    ------
    Grasp3Error
        The reader's or the planner's, naming the file.

    """
    start = time.perf_counter()
    vertices, notes, part = _read(path, options)
    read = time.perf_counter()
    gripper: GripperOptions | None = options.get('gripper')
    try:
        if gripper is not None:
            out = plan_gripper(vertices, gripper).to_dict()
        else:
            result = plan(vertices, PlanOptions(algorithm=options['algorithm'],
                                                max_vertices=options['max_vertices']))
            if part is not None:    # a drawing's curves: the grasp placed on the true curves
                result, held = part.hold(result)
                notes += held
            out = result.best.to_dict()
            if part is not None and part.curves_report is not None:
                out['curves'] = part.curves_report
    except Grasp3Error as exc:
        raise type(exc)(f'{path}: {exc}') from None
    out.update(part=path, status='ok', notes=notes, read_s=seconds(read - start),
               plan_s=seconds(time.perf_counter() - read))
    return out


def _record(path: str, outcome: Outcome[dict[str, Any]]) -> dict[str, Any]:
    if outcome.ok and outcome.value is not None:
        rec = dict(outcome.value)
    else:
        rec = {'part': path, 'status': outcome.status, 'error': outcome.message}
    rec['elapsed_s'] = seconds(outcome.elapsed)
    return rec


def expand(paths: Iterable[str]) -> list[str]:
    """
    Return the parts of ``paths``: files as given, directories' files (sorted, recursive).

    Parameters
    ----------
    paths : iterable of str
        Files and directories.

    Returns
    -------
    list of str
        The part files (a directory contributes its files of :data:`BATCH_EXTENSIONS`).

    """
    parts: list[str] = []
    for p in paths:
        if os.path.isdir(p):
            for root, dirs, files in os.walk(p):
                dirs.sort()
                parts.extend(os.path.join(root, f) for f in sorted(files)
                             if f.lower().endswith(BATCH_EXTENSIONS))
        else:
            parts.append(p)
    return parts


def repair_output(output: str | None) -> str | None:
    """
    Drop a last line that an interruption cut (no newline, or not JSON) from ``output``.

    Parameters
    ----------
    output : str or None
        The JSONL file of a batch (None or missing: nothing to do).

    Returns
    -------
    str or None
        A note saying what was dropped, or None when the file was whole.

    """
    if output is None or not os.path.exists(output):
        return None
    with open(output, 'rb+') as fh:
        size = fh.seek(0, os.SEEK_END)
        fh.seek(max(0, size - 2**20))
        tail = fh.read()
        cut = tail.rstrip(b'\n').rfind(b'\n') + 1      # start of the last line in the tail
        last = tail[cut:]
        try:
            whole = last.endswith(b'\n') and isinstance(json.loads(last), dict)
        except ValueError:
            whole = False
        if whole or not last:
            return None
        fh.truncate(size - len(last))
    return (f'{output}: dropped a partial last line ({len(last)} bytes, cut by an '
            'interruption): its part is planned again')


def done_records(output: str | None) -> dict[str, dict[str, Any]]:
    """
    Return the records already in a batch's output.

    Parameters
    ----------
    output : str or None
        The JSONL file (None or missing: none).

    Returns
    -------
    dict
        The records by ``part`` (complete JSON lines only).

    """
    if output is None or not os.path.exists(output):
        return {}
    seen = {}
    with open(output, encoding='utf-8', errors='replace') as fh:
        for line in fh:
            try:
                rec = json.loads(line)
                seen[rec['part']] = rec
            except (ValueError, KeyError, TypeError):
                continue        # not a record: its part (if any) runs again
    return seen


class _Lines:
    """Append whole JSON lines: one ``write`` per record on an ``O_APPEND`` descriptor."""

    def __init__(self, output: str | None) -> None:
        self.fd = (os.open(output, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
                   if output else None)

    def write(self, rec: dict[str, Any]) -> None:
        """Write ``rec`` as one line (the rest of a short write follows at once)."""
        line = json.dumps(rec) + '\n'
        if self.fd is None:
            sys.stdout.write(line)
            sys.stdout.flush()
            return
        data = line.encode('utf-8')
        while data:
            data = data[os.write(self.fd, data):]

    def close(self) -> None:
        """Close the file (standard output stays open)."""
        if self.fd is not None:
            os.close(self.fd)


def _local(parts: list[str], options: dict[str, Any], jobs: int, timeout: float,
           memory_mb: float, fn: Task = plan_part) -> Iterator[dict[str, Any]]:
    """Yield the records as the runner finishes them."""
    done: queue.Queue[dict[str, Any]] = queue.Queue()
    with Runner(jobs) as runner:
        for p in parts:
            task = runner.submit(fn, p, options, timeout=timeout, memory_mb=memory_mb)

            def finished(t: Any, p: str = p) -> None:
                done.put(_record(p, t.outcome))
            task.add_done_callback(finished)
        for _ in parts:
            yield done.get()


#: This process's runner for Dask tasks: the batch's own for a local cluster (threads in this
#: process), else one per Dask worker process, made by its first task and kept.
_DASK_RUNNER: list[Runner] = []
_DASK_LOCK = threading.Lock()


def _dask_runner() -> Runner:
    """Return this process's runner for Dask tasks (one slot per thread of its Dask worker)."""
    with _DASK_LOCK:
        if not _DASK_RUNNER:
            from dask.distributed import get_worker
            _DASK_RUNNER.append(Runner(max(1, int(get_worker().state.nthreads))))
        return _DASK_RUNNER[0]


def _on_dask_worker(paths: list[str], options: dict[str, Any], timeout: float,
                    memory_mb: float, fn: Task = plan_part) -> list[dict[str, Any]]:
    """Run a chunk of parts' tasks in a Dask worker, through that process's reused runner."""
    runner = _dask_runner()
    tasks = [runner.submit(fn, p, options, timeout=timeout, memory_mb=memory_mb)
             for p in paths]
    return [_record(p, t.result()) for p, t in zip(paths, tasks)]


def _chunks(parts: list[str], threads: int) -> list[list[str]]:
    """Split ``parts`` into chunks of at most :data:`_MAX_CHUNK`, about 8 per Dask thread."""
    size = max(1, min(_MAX_CHUNK, -(-len(parts) // (_CHUNKS_PER_THREAD * max(1, threads)))))
    return [parts[k:k + size] for k in range(0, len(parts), size)]


def _dask(parts: list[str], options: dict[str, Any], jobs: int, timeout: float,
          memory_mb: float, address: str, fn: Task = plan_part) -> Iterator[dict[str, Any]]:
    """
    Yield the records of ``parts`` planned on Dask, chunk by chunk as chunks finish.

    ``local``: a LocalCluster of ``jobs`` threads in this process, sharing this process's
    runner of ``jobs`` worker processes (the bounds and the parallelism are the runner's; Dask
    processes would only add a hop). Else the scheduler at ``address``, where each Dask worker
    process keeps a runner with a slot per thread.
    """
    local = address == 'local'
    if local:       # its workers start while Dask is imported and the cluster starts
        _DASK_RUNNER[:] = [Runner(jobs)]
    cluster = None
    try:
        try:
            from dask.distributed import as_completed, Client, LocalCluster
        except ImportError:
            raise InputFormatError('--dask needs dask[distributed], which is not installed '
                                   '(pip install grasp3-planner[dask])') from None
        if local:
            cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=False,
                                   dashboard_address=None)
        with Client(cluster if cluster is not None else address) as client:
            threads = sum(client.nthreads().values()) or jobs
            futures = client.map(_on_dask_worker, _chunks(parts, threads), options=options,
                                 timeout=timeout, memory_mb=memory_mb, fn=fn, pure=False)
            for future in as_completed(futures):
                yield from future.result()
    finally:
        if local:
            for runner in _DASK_RUNNER:
                runner.shutdown()
            _DASK_RUNNER.clear()
        if cluster is not None:
            cluster.close()


def run_tasks(fn: Task, parts: list[str], options: dict[str, Any], *, jobs: int,
              timeout: float, memory_mb: float,
              dask: str | None = None) -> Iterator[dict[str, Any]]:
    """
    Run ``fn(part, options)`` for every part, bounded; yield each record as it finishes.

    On ``jobs`` local worker processes (:class:`~grasp3_core.runner.Runner`), or on Dask
    (``dask``: ``'local'`` or a scheduler address), each task under ``timeout`` seconds and
    ``memory_mb`` MiB.  A record is ``fn``'s dict, or ``{"part", "status", "error"}`` for a
    part that failed, timed out or ran out of memory; each gains ``elapsed_s``.  ``fn`` must
    be importable by name (a module-level function).
    """
    if dask:
        return _dask(parts, options, jobs, timeout, memory_mb, dask, fn)
    return _local(parts, options, jobs, timeout, memory_mb, fn)


def summarize(records: list[dict[str, Any]], wall: float) -> str:
    """
    Return the summary table of a batch's records (this run's and the skipped ones').

    Parameters
    ----------
    records : list of dict
        The records.
    wall : float
        This run's wall time [s].

    Returns
    -------
    str
        Rows of counts, failures by kind, quantiles of rho_con (or epsilon), times.

    """
    ok = [r for r in records if r.get('status') == 'ok']
    feasible = [r for r in ok if r.get('feasible')]
    failed: dict[str, int] = {}
    for r in records:
        if r.get('status') != 'ok':
            failed[r.get('status', '?')] = failed.get(r.get('status', '?'), 0) + 1
    rows = [('parts', str(len(records))), ('planned', str(len(ok))),
            ('feasible', str(len(feasible))), ('no grasp', str(len(ok) - len(feasible)))]
    rows += [(f'failed: {k}', str(v)) for k, v in sorted(failed.items())]
    for key in ('rho_con', 'epsilon'):     # three fingers' records, grippers' (with 'hand')
        values = sorted(float(r[key]) for r in feasible
                        if (key == 'epsilon') == ('hand' in r))
        if values:
            rows.append((f'{key} min/median/p90/max', _quantiles(values)))
    times = [float(r.get('elapsed_s', 0.0)) for r in records]
    if times:
        rows.append(('time per part mean/max [s]',
                     f'{sum(times) / len(times):.4f} / {max(times):.4f}'))
    rows.append(('wall time [s]', f'{wall:.2f}'))
    width = max(len(k) for k, _ in rows)
    return '\n'.join(f'{k:<{width}}  {v}' for k, v in rows)


def _quantiles(v: list[float]) -> str:
    """Return ``min / median / p90 / max`` of the sorted values ``v``."""
    def q(f: float) -> str:
        return f'{v[min(len(v) - 1, int(f * len(v)))]:.4f}'
    return f'{v[0]:.4f} / {q(0.5)} / {q(0.9)} / {v[-1]:.4f}'


def progress_bar(total: int, enabled: bool):
    """Return a tqdm bar on standard error (None when disabled or without tqdm: one note)."""
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:
        print(f'grasp3: note: no progress bar without tqdm ({EXTRA})', file=sys.stderr)
        return None
    return tqdm(total=total, unit='part', file=sys.stderr, disable=None)


def run_batch(args: argparse.Namespace, gripper: GripperOptions | None = None) -> int:
    """
    Run ``grasp3 batch``; return the exit status (0: every part recorded).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_batch_parser`.
    gripper : GripperOptions or None
        Plan every part for this (checked) gripper instead of three fingers.

    Returns
    -------
    int
        0 (bad parts are records; bad options raise InputFormatError).

    """
    paths = list(args.paths)
    if args.list is not None:
        try:
            with open(args.list, encoding='utf-8') as fh:
                paths += [ln.strip() for ln in fh if ln.strip() and not ln.startswith('#')]
        except OSError as exc:
            raise InputFormatError(f'{args.list}: cannot read ({exc.strerror or exc})') \
                from None
    if not paths:
        raise InputFormatError('no parts: give files, directories or --list FILE')
    parts = expand(paths)
    repaired = repair_output(args.output)
    if repaired:
        print(f'grasp3: note: {repaired}', file=sys.stderr)
    seen = done_records(args.output)
    unique = list(dict.fromkeys(parts))
    todo = [p for p in unique if p not in seen]
    options: dict[str, Any] = {'algorithm': args.algorithm, 'max_vertices': args.max_vertices,
                               'gripper': gripper}
    options.update(input_options(args))
    start = time.monotonic()
    bar = progress_bar(len(todo), not args.no_progress)
    out = _Lines(args.output)
    records = []
    try:
        stream = run_tasks(plan_part, todo, options, jobs=args.jobs, timeout=args.timeout,
                           memory_mb=args.memory_mb, dask=args.dask)
        for rec in stream:
            records.append(rec)
            out.write(rec)
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
        out.close()
    skipped = len(unique) - len(todo)
    table = summarize([seen[p] for p in unique if p in seen] + records,
                      time.monotonic() - start)
    head = f'{len(todo)} parts planned'
    if skipped:
        head += f', {skipped} skipped (already in {args.output})'
    print(head + '\n' + table, file=sys.stderr)
    return 0


def _at_least(minimum: float, kind: type):
    """Make an argparse type: a finite number of ``kind`` >= ``minimum``."""
    def convert(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f'not a number: {text!r}') from None
        if not value >= minimum or value != value or value == float('inf'):
            raise argparse.ArgumentTypeError(f'must be at least {minimum:g}, got {text}')
        return value
    return convert


def add_batch_parser(sub: Any, common: Any, summary: str) -> None:
    """
    Add the ``batch`` subcommand.

    Parameters
    ----------
    sub : argparse subparsers
        Where to add it.
    common : callable
        ``common(parser)`` adds the options shared with ``grasp3 plan``.
    summary : str
        The one-line help.

    """
    b = sub.add_parser('batch', help=summary,
                       description='Plan a catalogue of parts in bounded worker processes.')
    b.add_argument('paths', nargs='*', metavar='PATH',
                   help='part files (any format grasp3 plan reads) or directories of them')
    b.add_argument('--list', metavar='FILE', help='a file with one part path per line')
    b.add_argument('--output', metavar='OUT.jsonl',
                   help='append one JSON line per part here (parts already in it are '
                        'skipped: resume); default: standard output')
    add_runner_arguments(b, 60.0, 'part', 'read and plan')
    common(b)


def add_runner_arguments(p: Any, timeout: float, item: str, work: str) -> None:
    """
    Add ``--jobs``, ``--timeout``, ``--memory-mb``, ``--dask`` and ``--no-progress``.

    ``timeout`` is the default of ``--timeout`` [s]; ``item`` and ``work`` name what one task
    is and does, for the help (``'part'``, ``'read and plan'``).
    """
    p.add_argument('--jobs', type=_at_least(1, int), default=os.cpu_count() or 1, metavar='N',
                   help='worker processes (default: the number of cores)')
    p.add_argument('--timeout', type=_at_least(0.01, float), default=timeout, metavar='S',
                   help=f'seconds one {item} may take ({work}; default {timeout:g})')
    p.add_argument('--memory-mb', type=_at_least(256, float), default=2048.0, metavar='M',
                   help='memory limit of a worker [MiB] (default 2048)')
    p.add_argument('--dask', metavar='local|ADDRESS',
                   help="run on Dask: 'local' (a LocalCluster of --jobs workers) or a "
                        'scheduler address (needs grasp3-planner[dask])')
    p.add_argument('--no-progress', action='store_true', help='no progress bar')
