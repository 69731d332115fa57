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
End-to-end latency of ``grasp3 plan`` on the default part, in fresh processes.

Runs ``--runs`` rounds; each round starts every command once, in turn (so a change in the
machine's load hits them alike): a bare ``python -c pass``, ``python -c "import numpy"``, the
console script ``grasp3 plan --json`` and ``python -m grasp3_cli plan --json``; with
``--baseline DIR`` also ``python -m grasp3_cli plan --json`` with DIR first on ``PYTHONPATH``
(an older checkout: ``git archive <commit> grasp3_core grasp3_cli | tar -x -C DIR``), for
before/after ratios within one run. Prints min, median and p90 of each [ms] and the ratios of
the medians to the bare interpreter and to ``import numpy`` (what is ours is the rest).

Usage: ``.venv/bin/python bench/cli_latency.py [--runs 30] [--baseline DIR]``
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import statistics
import subprocess
import sys
import time


def _commands(baseline: str | None) -> dict[str, tuple[list[str], dict[str, str]]]:
    """Return the commands to time: label -> (argv, environment)."""
    py = sys.executable
    script = str(Path(py).with_name('grasp3'))
    env = dict(os.environ)
    env.pop('PYTHONPATH', None)
    out = {
        'python -c pass': ([py, '-c', 'pass'], env),
        'python -c "import numpy"': ([py, '-c', 'import numpy'], env),
        'grasp3 plan --json': ([script, 'plan', '--json'], env),
        'python -m grasp3_cli plan --json': ([py, '-m', 'grasp3_cli', 'plan', '--json'], env),
    }
    if baseline is not None:
        out['baseline: python -m grasp3_cli plan'] = (
            [py, '-m', 'grasp3_cli', 'plan', '--json'],
            dict(env, PYTHONPATH=os.path.abspath(baseline)))
    return out


def _time(argv: list[str], env: dict[str, str]) -> float:
    """Run ``argv`` once (output discarded); return its wall-clock time [s]."""
    start = time.perf_counter()
    subprocess.run(argv, env=env, check=True, stdout=subprocess.DEVNULL, stdin=subprocess.DEVNULL,
                   cwd='/')     # not a checkout: ``-m`` and ``-c`` put the cwd first on sys.path
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.strip().split('\n')[0])
    parser.add_argument('--runs', type=int, default=30, help='rounds (default 30)')
    parser.add_argument('--warmup', type=int, default=2, help='untimed rounds first')
    parser.add_argument('--baseline', metavar='DIR', help='also time the checkout in DIR')
    args = parser.parse_args(argv)
    commands = _commands(args.baseline)
    samples: dict[str, list[float]] = {label: [] for label in commands}
    for k in range(args.warmup + args.runs):
        for label, (cmd, env) in commands.items():
            elapsed = _time(cmd, env)
            if k >= args.warmup:
                samples[label].append(elapsed * 1e3)
    load = os.getloadavg()[0]
    print(f'# grasp3 CLI latency, default part: {args.runs} rounds of fresh processes '
          f'(python {sys.version.split()[0]}, {os.cpu_count()} cpus, load {load:.1f})')
    bare = statistics.median(samples['python -c pass'])
    numpy = statistics.median(samples['python -c "import numpy"'])
    print(f'{"command":<38} {"min ms":>8} {"median":>8} {"p90":>8} {"/bare":>6} {"/numpy":>7}')
    for label, ms in samples.items():
        p90 = statistics.quantiles(ms, n=10, method='inclusive')[8]
        med = statistics.median(ms)
        print(f'{label:<38} {min(ms):8.1f} {med:8.1f} {p90:8.1f} {med / bare:6.2f} '
              f'{med / numpy:7.2f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
