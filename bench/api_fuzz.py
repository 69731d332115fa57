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
Count fuzzed ``plan()``/``solve()`` calls that raise anything but a ``Grasp3Error``.

Draws ``--calls`` argument sets from test/core/test_api_fuzz.py's hypothesis strategies
(vertices with junk rows and values, out-of-range scales, every ``PlanOptions`` field with junk)
and calls the API on each, with warnings turned into errors. Prints how many answered, how many
raised a ``Grasp3Error``, and how many raised anything else (the target: 0), with the first few
of those. A bench, not a test: it never fails on what it finds.

Run: ``.venv/bin/python bench/api_fuzz.py [--calls 10000] [--seed 0]``
"""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path
import sys
import time
import warnings

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'test' / 'core'))

from grasp3_core import Grasp3Error, plan, PlanOptions, solve  # noqa: E402
from hypothesis import given, HealthCheck, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from test_api_fuzz import options, vertices  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--calls', type=int, default=10_000)
    parser.add_argument('--seed', type=int, default=0)
    args = parser.parse_args(argv)
    counts: Counter = Counter()
    others: list[str] = []

    @seed(args.seed)
    @settings(max_examples=args.calls, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(vertices(), options, st.booleans())
    def one(v, kw, use_plan):
        with warnings.catch_warnings():
            warnings.simplefilter('error')
            try:
                if use_plan:
                    plan(v, PlanOptions(**kw))
                else:
                    solve(v, **{k: kw[k] for k in ('algorithm', 'max_vertices') if k in kw})
                counts['answered'] += 1
            except Grasp3Error:
                counts['Grasp3Error'] += 1
            except Exception as exc:   # noqa: BLE001 -- what this bench counts
                counts['other'] += 1
                if len(others) < 5:
                    text = f'{type(exc).__name__}: {exc} (plan={use_plan}, kw={kw!r})'
                    others.append(text[:300])

    start = time.perf_counter()
    one()
    took = time.perf_counter() - start
    total = sum(counts.values())
    print(f'fuzzed plan()/solve() calls: {total} in {took:.1f} s (seed {args.seed}): '
          f'{counts["answered"]} answered, {counts["Grasp3Error"]} raised a Grasp3Error, '
          f'{counts["other"]} raised anything else')
    for line in others:
        print('  ' + line)
    return 0


if __name__ == '__main__':
    sys.exit(main())
