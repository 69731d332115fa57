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
Cold against warm: the first walk of a fresh process against the second, same part.

For each part (a walk-path part of ``test/polygons.py`` at ``--n``), ``--runs`` fresh
processes each solve it twice with the default sweep and the walk alone (``shortcut=False``),
printing CPU and wall time of the first and second solve and of importing the extension
(``grasp3_core._kernels``), medians over the runs.  The difference first - second is what a
fresh install's (or a fresh worker's) first request pays beyond a warm one: no compile, only
imports.  Usage: ``.venv/bin/python bench/bench_cold_walk.py [--n 1000] [--runs 5]``
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

_CHILD = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + '/test')
import numpy as np
import polygons as pg
from grasp3_core import validate_polygon
from grasp3_core.three_finger.sweep import solve_sweep
P = validate_polygon(pg.ADVERSARIAL[sys.argv[2]](int(sys.argv[3]), np.random.default_rng(7)),
                     max_vertices=10000)
out = {}
for key, shortcut in (('walk', False), ('default', True)):
    for rep in (1, 2):
        t, c = time.perf_counter(), time.process_time()
        if key == 'walk' and rep == 1:
            import grasp3_core._kernels   # noqa: F401  (its import, timed apart)
            out['import_cpu'] = time.process_time() - c
            out['import_wall'] = time.perf_counter() - t
        r = solve_sweep(P, shortcut=shortcut)
        out[f'{key}{rep}_cpu'] = time.process_time() - c
        out[f'{key}{rep}_wall'] = time.perf_counter() - t
    out[f'{key}_path'] = r.stats['path']
print(json.dumps(out))
"""


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    ap.add_argument('--n', type=int, default=1000)
    ap.add_argument('--runs', type=int, default=5)
    ap.add_argument('--families', default='band,lattice,twoopt')
    args = ap.parse_args()
    root = os.path.join(HERE, '..')
    print(f'# first vs second solve in fresh processes, n = {args.n}, median of {args.runs} '
          '[ms]; CPU (wall)')
    print(f'{"family":8} {"import ext":>16} {"walk 1st":>18} {"walk 2nd":>18} '
          f'{"default 1st":>18} {"default 2nd":>18} {"path":>9}')
    for family in args.families.split(','):
        runs = []
        for _ in range(args.runs):
            out = subprocess.run([sys.executable, '-c', _CHILD, root, family, str(args.n)],
                                 capture_output=True, text=True, check=True, timeout=600)
            runs.append(json.loads(out.stdout.strip().splitlines()[-1]))

        def med(key: str) -> str:
            cpu = statistics.median(r[f'{key}_cpu'] for r in runs) * 1e3
            wall = statistics.median(r[f'{key}_wall'] for r in runs) * 1e3
            return f'{cpu:8.1f} ({wall:7.1f})'
        print(f'{family:8} {med("import")} {med("walk1")} {med("walk2")} {med("default1")} '
              f'{med("default2")} {runs[0]["default_path"]:>9}', flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
