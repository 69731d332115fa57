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
Benchmark real inputs, per format: accuracy against baselines, bad files, batch throughput.

Clouds: noise x part shape, our outline against a plain Delaunay alpha shape (scipy) at the
documented 6 spacings on oracle-segmented points; far strays. Point formats agree. Masks:
pixel size x shape, exactness. DXF: chord x shape, the outline against the drawn geometry and
the old ezdxf path flattening, the grasp on the true curves. Batches with and without Dask
(CPU beside wall: the machine is shared).

Usage: ``python bench/bench_inputs.py [--seeds 3] [--skip-batch] [--parts 42,630]``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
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
import shapely  # noqa: E402

NOISES = (0.0, 0.0005, 0.001, 0.002)


def alpha_baseline(Q: np.ndarray, spacings: float = 6.0) -> np.ndarray:
    """Return a plain Delaunay alpha shape's outer ring (scipy), alpha = spacings x spacing."""
    from scipy.spatial import cKDTree, Delaunay
    s = float(np.median(cKDTree(Q).query(Q, k=2)[0][:, 1]))
    tri = Delaunay(Q)
    A, B, C = (Q[tri.simplices[:, k]] for k in range(3))
    la, lb, lc = np.hypot(*(B - C).T), np.hypot(*(C - A).T), np.hypot(*(A - B).T)
    area2 = np.abs((B - A)[:, 0] * (C - A)[:, 1] - (B - A)[:, 1] * (C - A)[:, 0])
    keep = tri.simplices[la * lb * lc <= 2.0 * spacings * s * area2]
    union = shapely.coverage_union_all(shapely.polygons(Q[keep]))
    best = max(shapely.get_parts(union), key=lambda g: g.area)
    return np.asarray(best.exterior.coords)[:-1]


def clouds(seeds: int) -> None:
    """Print noise x shape: our outline and grasp against the alpha-shape baseline."""
    parts = dict(cl.PARTS)
    parts.update(cl.CONCAVE)
    print('CLOUDS: table in the cloud, 10,000 + 10,000 points, a missing patch, '
          f'{seeds} seeds; Hausdorff to the true polygon [mm] mean / max; bound 4 noise + 8 s')
    print(f"{'part':14s} {'noise':>5s}  {'ours':>13s}  {'alpha 6s':>13s}  {'ours/bound':>10s}"
          f"  {'FC at centre':>12s}  {'rho* / at centre':>16s}  {'ms':>5s}")
    for name, V in parts.items():
        true = plan(V).best.rho_con
        for noise in NOISES:
            ours, base, ratio, ok, at, cpu = [], [], [], 0, [], []
            for seed in range(seeds):
                P = cl.top_face_cloud(V, noise=noise, table=True, holes=1, seed=seed)
                t = time.process_time()
                o = extract_outline(P)
                cpu.append(time.process_time() - t)
                W = o.plane.points[:, :2]
                ours.append(cl.hausdorff(V, W))
                ratio.append(ours[-1] / (4 * noise + 8 * o.spacing))
                top = P[P[:, 2] > 0.015][:, :2]      # oracle segmentation for the baseline
                base.append(cl.hausdorff(V, alpha_baseline(top)))
                g = plan(W).best
                if g.feasible:
                    a = plan(V, PlanOptions(center=g.center)).best
                    ok += a.feasible
                    at.append(a.rho_con)
            mean_at = f'{np.mean(at):.3f}' if at else '-'
            print(f'{name:14s} {noise * 1e3:5.1f}  {np.mean(ours) * 1e3:5.2f} / '
                  f'{np.max(ours) * 1e3:5.2f}  {np.mean(base) * 1e3:5.2f} / '
                  f'{np.max(base) * 1e3:5.2f}  {np.max(ratio):10.2f}  {ok:>5d} of {seeds:<4d}'
                  f'  {true:.3f} / {mean_at:>7s}  {np.median(cpu) * 1e3:5.0f}')


def strays() -> None:
    """Print how far strays change the outline (ours): none, 1, 3, 30 points 1-10 m away."""
    V = cl.PARTS['pentagon']
    P = cl.top_face_cloud(V, noise=0.001, table=True, seed=4)
    rng = np.random.default_rng(0)
    print('\nSTRAYS (pentagon, 1 mm noise, table): far points, Hausdorff [mm]')
    for k in (0, 1, 3, 30):
        far = rng.uniform(-10, 10, (k, 3))
        o = extract_outline(np.concatenate([P, far]))
        print(f'  {k:3d} strays: {cl.hausdorff(V, o.plane.points[:, :2]) * 1e3:5.2f}  '
              f"(dropped as strays: {o.counts['strays']})")


def point_formats() -> None:
    """Print: the same cloud in every point format gives the same outline."""
    import plyfile
    import pypcd4
    P = cl.top_face_cloud(cl.PARTS['hexagon_notch'], noise=0.0005, table=True, seed=1)
    from grasp3_cli.formats import read_part
    print('\nPOINT FORMATS (hexagon, 0.5 mm noise): outline vs the .npy one, read+extract')
    with tempfile.TemporaryDirectory() as tmp:
        writers = {
            'npy': lambda p: np.save(p, P),
            'csv': lambda p: np.savetxt(p, P, delimiter=',', fmt='%.17g'),
            'xyz': lambda p: np.savetxt(p, P, fmt='%.17g'),
            'ply': lambda p: plyfile.PlyData([plyfile.PlyElement.describe(
                np.rec.fromarrays(P.T, names='x,y,z'), 'vertex')]).write(p),
            'pcd': lambda p: pypcd4.PointCloud.from_xyz_points(P.astype(np.float32)).save(p),
        }
        ref = None
        for ext, write in writers.items():
            path = os.path.join(tmp, f'part.{ext}')
            write(path)
            t = time.process_time()
            V = read_part(path).vertices
            ms = (time.process_time() - t) * 1e3
            ref = V if ref is None else ref
            same = len(V) == len(ref) and float(np.max(np.abs(V - ref))) if len(V) == len(
                ref) else float('nan')
            print(f'  .{ext}: {len(V)} vertices, max difference {same:.2e} m, {ms:6.0f} ms CPU')


def masks() -> None:
    """Print pixel size x shape: Hausdorff [px] of our outline and of an alpha shape."""
    from skimage import io
    from grasp3_cli.formats import read_part
    print('\nMASKS: rendered by pixel centres; Hausdorff to the polygon [px] (ours: exact '
          'pixel-centre partition; alpha 1.5 px on the pixel centres)')
    parts = dict(cl.PARTS)
    parts.update(cl.CONCAVE)
    with tempfile.TemporaryDirectory() as tmp:
        for pixel in (0.002, 0.001, 0.0005):
            row = []
            for name, V in parts.items():
                W = V - V.min(axis=0) + 5 * pixel
                H, Wd = (np.ceil((W.max(axis=0) + 5 * pixel) / pixel).astype(int))[::-1]
                rows, cols = np.mgrid[0:H, 0:Wd]
                x, y = (cols + 0.5) * pixel, (H - rows - 0.5) * pixel
                on = shapely.contains_xy(shapely.Polygon(W), x, y)
                path = os.path.join(tmp, 'm.png')
                io.imsave(path, on.astype(np.uint8) * 255, check_contrast=False)
                ns = argparse.Namespace(pixel_size=pixel, units=None, chord=1e-4, plane=None,
                                        noise=None, hull='concave', layer=None, loop=None)
                ours = cl.hausdorff(W, read_part(path, ns).vertices) / pixel
                centres = np.column_stack([x[on], y[on]])
                base = cl.hausdorff(W, alpha_baseline(centres, 1.5)) / pixel
                row.append(f'{name} {ours:.2f}/{base:.2f}')
            print(f'  {pixel * 1e3:.1f} mm/px: ' + ', '.join(row))


def _drawings():
    """Drawings with curves: (name, draw(msp), exact distance of points to the true part)."""
    def ring(c, r):
        return lambda p: np.abs(np.hypot(*(p - c).T) - r)

    def ellipse(a, b):
        return lambda p: np.abs(np.hypot(p[:, 0] / a, p[:, 1] / b) - 1) * b

    return [
        ('disc r30', lambda m: m.add_circle((0, 0), 30), ring(0, 0.03)),
        ('disc r1000', lambda m: m.add_circle((0, 0), 1000), ring(0, 1.0)),
        ('ellipse 50x30', lambda m: m.add_ellipse((0, 0), (50, 0), 0.6), ellipse(0.05, 0.03)),
        ('ellipse 60x20', lambda m: m.add_ellipse((0, 0), (60, 0), 1 / 3), ellipse(0.06, 0.02)),
        ('slot 80x40', lambda m: (m.add_line((10, 0), (70, 0)), m.add_line((70, 40), (10, 40)),
                                  m.add_arc((70, 20), 20, -90, 90),
                                  m.add_arc((10, 20), 20, 90, 270)), None),
        ('spline', lambda m: m.add_spline([(40 * math.cos(a) * (1 + 0.3 * math.cos(3 * a)),
                                            40 * math.sin(a) * (1 + 0.3 * math.cos(3 * a)))
                                           for a in np.linspace(0, 2 * math.pi, 10)]), None),
    ]


def _old_flattening(path: str, chord: float) -> np.ndarray:
    """Flatten as the previous reader did: ezdxf's path (Bezier arcs), flattened."""
    import ezdxf
    from ezdxf import path as epath
    doc = ezdxf.readfile(path)
    lines = []
    for e in doc.modelspace():
        pts = [(v.x, v.y) for v in epath.make_path(e).flattening(distance=chord / 1e-3)]
        lines.append(shapely.LineString(pts))
    poly = max(shapely.get_parts(shapely.polygonize(lines)), key=lambda g: g.area)
    return np.asarray(poly.exterior.coords)[:-1] * 1e-3


def drawings() -> None:
    """Print chord x drawing: deviation from the true curve, ours and the old reader's; grasp."""
    import ezdxf
    from grasp3_cli.formats import read_part
    print('\nDXF: largest distance of outline vertices and chord midpoints from the true curve '
          '[mm] (ours / ezdxf path as before), the grasp on the outline and on the true curves')
    with tempfile.TemporaryDirectory() as tmp:
        for name, draw, exact in _drawings():
            doc = ezdxf.new()
            doc.header['$INSUNITS'] = 4
            draw(doc.modelspace())
            path = os.path.join(tmp, 'd.dxf')
            doc.saveas(path)
            for chord in (1e-3, 1e-4, 1e-5):
                ns = argparse.Namespace(pixel_size=None, units=None, chord=chord, plane=None,
                                        noise=None, hull='concave', layer=None, loop=None)
                t = time.process_time()
                part = read_part(path, ns)
                V = part.vertices
                held, _ = part.hold(plan(V))
                ms = (time.process_time() - t) * 1e3
                rep = part.curves_report or {}
                dev = old = '-'
                if exact is not None:
                    mids = 0.5 * (V + np.roll(V, -1, axis=0))
                    dev = f'{max(exact(V).max(), exact(mids).max()) * 1e3:.4f}'
                    W = _old_flattening(path, chord)
                    mid = 0.5 * (W + np.roll(W, -1, 0))
                    old = f'{max(exact(W).max(), exact(mid).max()) * 1e3:.4f}'
                print(f'  {name:14s} chord {chord * 1e3:6.3f} mm: {len(V):5d} vertices, '
                      f'deviation {dev} / {old}, rho outline '
                      f"{rep.get('outline_rho_con', float('nan')):.4f} -> curves "
                      f'{held.best.rho_con:.4f} holds {rep.get("holds")}, {ms:6.0f} ms CPU')


def _catalogue(folder: str, parts: int) -> None:
    """Write ``parts`` parts: 90% random polygons (JSON), 10% clouds of 10k points (.npy)."""
    rng = np.random.default_rng(0)
    names = sorted(cl.PARTS)
    for k in range(parts):
        if k % 10 == 9:
            P = cl.top_face_cloud(cl.PARTS[names[k % len(names)]], n=5000, noise=0.0005,
                                  table=True, seed=k)
            np.save(os.path.join(folder, f'part{k:05d}.npy'), P)
        else:
            with open(os.path.join(folder, f'part{k:05d}.json'), 'w') as fh:
                json.dump({'vertices': pg.random_star(rng, int(rng.integers(5, 40))).tolist()},
                          fh)


def _run(args: list[str], env: dict[str, str]) -> tuple[float, float, int]:
    """Run a command; return (wall [s], CPU of it and its children [s], exit status)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    proc = subprocess.run(args, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if proc.returncode:
        print(proc.stderr[-1500:])
    return wall, cpu, proc.returncode


def batches(sizes: list[int], old: str | None) -> None:
    """Print batch wall and CPU: --jobs 1, --jobs 2, --dask local --jobs 2 (and the old code)."""
    print('\nBATCH: 90% random polygons (JSON), 10% clouds of 10k points; wall and CPU [s] '
          '(CPU: the batch and all its workers)')
    trees = [('this branch', os.path.join(HERE, '..'))] + ([('before', old)] if old else [])
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            folder = os.path.join(tmp, f'parts{n}')
            os.mkdir(folder)
            _catalogue(folder, n)
            for label, tree in trees:
                env = dict(os.environ, PYTHONPATH=os.path.abspath(tree))
                for mode, extra in (('--jobs 2', ['--jobs', '2']),
                                    ('--dask local --jobs 2', ['--dask', 'local', '--jobs', '2'])):
                    out = os.path.join(tmp, f'{n}-{label}-{len(extra)}.jsonl')
                    wall, cpu, status = _run([sys.executable, '-m', 'grasp3_cli', 'batch',
                                              folder, '--output', out, '--no-progress', *extra],
                                             env)
                    with open(out) as fh:
                        recs = sum(1 for _ in fh)
                    print(f'  {n:4d} parts, {label:11s} {mode:22s} wall {wall:6.2f}  CPU '
                          f'{cpu:6.2f}  {recs} records, exit {status}')


def main() -> None:
    """Run the benchmarks."""
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--seeds', type=int, default=3)
    ap.add_argument('--parts', default='42,630')
    ap.add_argument('--skip-batch', action='store_true')
    ap.add_argument('--only', choices=('clouds', 'formats', 'masks', 'dxf', 'batch'))
    ap.add_argument('--before', metavar='TREE', help='a checkout of the code before, for the '
                    'batch comparison (git archive main | tar -x -C TREE)')
    args = ap.parse_args()
    run = {'clouds': lambda: (clouds(args.seeds), strays()), 'formats': point_formats,
           'masks': masks, 'dxf': drawings,
           'batch': lambda: batches([int(k) for k in args.parts.split(',')], args.before)}
    for key, fn in run.items():
        if args.only in (None, key) and not (key == 'batch' and args.skip_batch):
            fn()


if __name__ == '__main__':
    main()
