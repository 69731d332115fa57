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
Benchmark real inputs: outline accuracy and grasp quality vs noise, cloud times, batches.

Cloud-to-grasp time for 10k and 100k points; a batch of 1,000 generated parts with 1 and 2 jobs
and on a local Dask cluster.

Usage: ``.venv/bin/python bench/bench_inputs.py [--parts 1000] [--skip-batch] [--skip-dask]``.
Prints tables; numbers are this machine's (2 shared cores).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))

import clouds as cl  # noqa: E402  (the test suite's generators)
from grasp3_core import plan, PlanOptions  # noqa: E402
from grasp3_core.outline import extract_outline  # noqa: E402
import numpy as np  # noqa: E402
import polygons as pg  # noqa: E402


def accuracy(seeds: int = 3) -> None:
    """Print Hausdorff distance and rho_con (planned, at the planned centre on the truth)."""
    print('part           noise[mm]  dH mean/max [mm]  rho* true  planned mean  at-centre mean '
          ' feasible-at-centre')
    for name, V in cl.PARTS.items():
        true = plan(V).best.rho_con
        for noise in (0.0, 0.0005, 0.001, 0.002):
            dh, planned, at, ok = [], [], [], 0
            for seed in range(seeds):
                P = cl.top_face_cloud(V, noise=noise, table=True, outliers=50, holes=1,
                                      seed=seed)
                o = extract_outline(P)
                W = o.plane.points[:, :2]
                dh.append(cl.hausdorff(V, W))
                g = plan(W).best
                planned.append(g.rho_con)
                if g.feasible:
                    a = plan(V, PlanOptions(center=g.center)).best
                    at.append(a.rho_con)
                    ok += a.feasible
            print(f'{name:14s} {noise * 1e3:8.1f}  {np.mean(dh) * 1e3:6.2f} / '
                  f'{np.max(dh) * 1e3:5.2f}      {true:.4f}     {np.mean(planned):.4f}'
                  f'        {np.mean(at) if at else float("nan"):.4f}          '
                  f'{ok}/{seeds}')


def timing() -> None:
    """Print cloud -> grasp times (extraction, plan) for 10k and 100k points."""
    print('\npoints   extract [ms]  plan [ms]  total [ms]  (table in the cloud, 1 mm noise, '
          'median of 3)')
    for n in (10_000, 100_000):
        P = cl.top_face_cloud(cl.PARTS['hexagon_notch'], n=n // 2, noise=0.001, table=True,
                              outliers=100)
        ext, pl = [], []
        for _ in range(3):
            t0 = time.perf_counter()
            o = extract_outline(P)
            t1 = time.perf_counter()
            plan(o.vertices)
            t2 = time.perf_counter()
            ext.append(t1 - t0)
            pl.append(t2 - t1)
        e, p = np.median(ext) * 1e3, np.median(pl) * 1e3
        print(f'{len(P):7d}  {e:11.1f}  {p:9.1f}  {e + p:10.1f}')


def make_catalogue(folder: str, parts: int) -> None:
    """Write ``parts`` parts: 90% random polygons (JSON), 10% clouds of 10k points (.npy)."""
    rng = np.random.default_rng(0)
    names = sorted(cl.PARTS)
    for k in range(parts):
        if k % 10 == 9:
            V = cl.PARTS[names[k % len(names)]]
            P = cl.top_face_cloud(V, n=5000, noise=0.0005, table=True, seed=k)
            np.save(os.path.join(folder, f'part{k:05d}.npy'), P)
        else:
            V = pg.random_star(rng, int(rng.integers(5, 40)))
            with open(os.path.join(folder, f'part{k:05d}.json'), 'w') as fh:
                json.dump({'vertices': V.tolist()}, fh)


def batch(parts: int, dask: bool) -> None:
    """Print the wall time of ``grasp3 batch`` over ``parts`` parts."""
    grasp3 = os.path.join(os.path.dirname(sys.executable), 'grasp3')
    with tempfile.TemporaryDirectory() as tmp:
        folder = os.path.join(tmp, 'parts')
        os.mkdir(folder)
        make_catalogue(folder, parts)
        print(f'\nbatch of {parts} parts (90% polygons of 5-40 vertices, 10% clouds of 10k '
              'points)')
        runs = [('1 job', ['--jobs', '1']), ('2 jobs', ['--jobs', '2'])]
        if dask:
            runs.append(('Dask local, 2 workers', ['--dask', 'local', '--jobs', '2']))
        base = None
        for label, extra in runs:
            out = os.path.join(tmp, f'{len(extra)}{extra[-1]}.jsonl')
            t0 = time.perf_counter()
            proc = subprocess.run([grasp3, 'batch', folder, '--output', out, '--no-progress',
                                   *extra], capture_output=True, text=True)
            wall = time.perf_counter() - t0
            with open(out) as fh:
                recs = [json.loads(line) for line in fh]
            ok = sum(r['status'] == 'ok' for r in recs)
            base = base or wall
            print(f'  {label:22s} wall {wall:7.2f} s  ({base / wall:.2f}x)  {ok}/{len(recs)} '
                  f'planned  exit {proc.returncode}')
            if proc.returncode:
                print(proc.stderr[-2000:])


def main() -> None:
    """Run the benchmarks."""
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--parts', type=int, default=1000)
    ap.add_argument('--skip-batch', action='store_true')
    ap.add_argument('--skip-dask', action='store_true')
    args = ap.parse_args()
    accuracy()
    timing()
    if not args.skip_batch:
        batch(args.parts, not args.skip_dask)


if __name__ == '__main__':
    main()
