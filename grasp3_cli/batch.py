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

::

    grasp3 batch PATH... [--list FILE] [--output OUT.jsonl] [--jobs N] [--timeout S]
                 [--memory-mb M] [--dask local|ADDRESS] [--no-progress] [plan and input options]
                 [--gripper parallel|three-jaw [--mu MU] [--finger-radius R] [gripper ranges]]

Each part (a file of any format ``grasp3 plan`` reads; a directory stands for its files, walked
in sorted order) is read *and* planned in a worker process of :class:`grasp3_core.runner.Runner`
(``--jobs`` of them) under ``--timeout`` seconds and ``--memory-mb`` MiB: a part that fails,
times out or runs out of memory is recorded with its status and message, and the batch goes
on. One JSON line per part (``part``, ``status``, ``feasible``, ``rho_con``, ...) is appended
to ``--output`` (or printed) as soon as it is done; parts already in the output are skipped,
so an interrupted batch resumes where it stopped. A summary table goes to standard error.
With ``--gripper`` every part is planned for that gripper instead (:func:`plan_gripper`; the
record is ``GripperPlan.to_dict()`` with the same ``part``, ``status``, ... fields, the table
summarises ``epsilon``; docs/grippers.md, "CLI and JSON").
With ``--dask`` the parts go to a Dask cluster (``local``: a ``LocalCluster`` of ``--jobs``
single-threaded worker processes; else a scheduler address), each Dask worker running them
through a one-slot runner of its own, with the same bounds. docs/inputs.md has an example.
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

from .formats import EXTENSIONS, handles, read_part
from .formats._extra import EXTRA

__all__ = ['BATCH_EXTENSIONS', 'add_batch_parser', 'add_runner_arguments', 'done_records',
           'expand', 'plan_part', 'progress_bar', 'read_vertices', 'run_batch', 'run_tasks',
           'summarize']

#: Files a directory contributes: the point, mask and DXF formats and the polygon text files.
BATCH_EXTENSIONS = EXTENSIONS + ('.json', '.geojson', '.wkt', '.txt')
#: Input options forwarded to the readers (the names of :func:`add_input_arguments`).
_INPUT_OPTIONS = ('plane', 'noise', 'hull', 'pixel_size', 'units', 'chord')
#: A task of the runner: ``fn(part, options) -> record``.
Task = Callable[[str, dict[str, Any]], dict[str, Any]]


def read_vertices(path: str, options: dict[str, Any]) -> tuple[Any, list[str]]:
    """
    Read one part file of any format ``grasp3 plan`` reads: ``(vertices, notes)``.

    ``options`` holds ``max_vertices`` and the input options (:data:`_INPUT_OPTIONS`).
    Raises the reader's :class:`~grasp3_core.errors.Grasp3Error`, naming the file.
    """
    if handles(path):
        part = read_part(path, argparse.Namespace(**{k: options.get(k)
                                                     for k in _INPUT_OPTIONS}),
                         max_vertices=options['max_vertices'])
        return part.vertices, part.notes
    try:
        with open(path, encoding='utf-8') as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFormatError(f'{path}: cannot read ({exc})') from None
    try:
        return parse_polygon_text(text), []
    except InputFormatError as exc:
        raise InputFormatError(f'{path}: {exc}') from None


def plan_part(path: str, options: dict[str, Any]) -> dict[str, Any]:
    """
    Read and plan one part; return its JSON record (runs in a worker process).

    ``options`` holds ``algorithm``, ``max_vertices``, the input options and ``gripper`` (a
    checked :class:`GripperOptions`, or None for three fingers). Raises the reader's or the
    planner's :class:`~grasp3_core.errors.Grasp3Error` for a bad part.
    """
    start = time.perf_counter()
    vertices, notes = read_vertices(path, options)
    read = time.perf_counter()
    gripper: GripperOptions | None = options.get('gripper')
    try:
        if gripper is not None:
            out = plan_gripper(vertices, gripper).to_dict()
        else:
            out = plan(vertices, PlanOptions(algorithm=options['algorithm'],
                                             max_vertices=options['max_vertices'])).best.to_dict()
    except Grasp3Error as exc:
        raise type(exc)(f'{path}: {exc}') from None
    out.update(part=path, status='ok', notes=notes, read_s=read - start,
               plan_s=time.perf_counter() - read)
    return out


def _record(path: str, outcome: Outcome[dict[str, Any]]) -> dict[str, Any]:
    if outcome.ok and outcome.value is not None:
        rec = dict(outcome.value)
    else:
        rec = {'part': path, 'status': outcome.status, 'error': outcome.message}
    rec['elapsed_s'] = outcome.elapsed
    return rec


def expand(paths: Iterable[str]) -> list[str]:
    """Return the parts of ``paths``: files as given, directories' files (sorted, recursive)."""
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


def done_records(output: str | None) -> dict[str, dict[str, Any]]:
    """Return the records of ``output`` by ``part`` (complete JSON lines only)."""
    if output is None or not os.path.exists(output):
        return {}
    seen = {}
    with open(output, encoding='utf-8') as fh:
        for line in fh:
            try:
                rec = json.loads(line)
                seen[rec['part']] = rec
            except (ValueError, KeyError, TypeError):
                continue        # a line cut by an interruption: that part runs again
    return seen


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


_WORKER_RUNNER: list[Runner] = []
_WORKER_LOCK = threading.Lock()


def _on_dask_worker(path: str, options: dict[str, Any], timeout: float,
                    memory_mb: float, fn: Task = plan_part) -> dict[str, Any]:
    """Run one part's task in a Dask worker, through that worker's own one-slot runner."""
    with _WORKER_LOCK:
        if not _WORKER_RUNNER:
            _WORKER_RUNNER.append(Runner(1))
        runner = _WORKER_RUNNER[0]
    return _record(path, runner.run(fn, path, options, timeout=timeout, memory_mb=memory_mb))


def _dask(parts: list[str], options: dict[str, Any], jobs: int, timeout: float,
          memory_mb: float, address: str, fn: Task = plan_part) -> Iterator[dict[str, Any]]:
    try:
        from dask.distributed import as_completed, Client, LocalCluster
    except ImportError:
        raise InputFormatError('--dask needs dask[distributed], which is not installed '
                               '(pip install grasp3-planner[dask])') from None
    cluster = (LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                            dashboard_address=None) if address == 'local' else None)
    try:
        with Client(cluster if cluster is not None else address) as client:
            futures = client.map(_on_dask_worker, parts, options=options, timeout=timeout,
                                 memory_mb=memory_mb, fn=fn, pure=False)
            for future in as_completed(futures):
                yield future.result()
    finally:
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
    """Return the summary table of a batch's records (this run's and the skipped ones')."""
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

    ``gripper``: plan every part for this (checked) gripper instead of three fingers.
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
    seen = done_records(args.output)
    unique = list(dict.fromkeys(parts))
    todo = [p for p in unique if p not in seen]
    options: dict[str, Any] = {'algorithm': args.algorithm, 'max_vertices': args.max_vertices,
                               'gripper': gripper}
    options.update({k: getattr(args, k) for k in _INPUT_OPTIONS})
    start = time.monotonic()
    bar = progress_bar(len(todo), not args.no_progress)
    out = open(args.output, 'a', encoding='utf-8') if args.output else sys.stdout
    if args.output and out.tell() > 0:
        with open(args.output, 'rb') as fh:
            fh.seek(-1, os.SEEK_END)
            if fh.read(1) != b'\n':
                out.write('\n')     # end a line cut by an interruption (it is ignored)
    records = []
    try:
        stream = run_tasks(plan_part, todo, options, jobs=args.jobs, timeout=args.timeout,
                           memory_mb=args.memory_mb, dask=args.dask)
        for rec in stream:
            records.append(rec)
            out.write(json.dumps(rec) + '\n')
            out.flush()
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
        if out is not sys.stdout:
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
    """Add the ``batch`` subcommand to ``sub`` (``common(parser)`` adds the plan options)."""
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
