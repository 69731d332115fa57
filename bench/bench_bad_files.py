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
Print the bad-file table: each file of test/bad_files.py, the one error line, its length.

Usage: ``python bench/bench_bad_files.py [--markdown]``. Each file is planned through
``grasp3_cli.main.main`` with standard error captured; the exit status and the line (without
the temporary directory) are printed.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
sys.path.insert(0, os.path.join(HERE, '..', 'test'))

from bad_files import CASES  # noqa: E402  (the test suite's table)
from grasp3_cli.main import main as grasp3  # noqa: E402


def main() -> None:
    """Write every bad file, plan it, print the table."""
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--markdown', action='store_true')
    args = ap.parse_args()
    if args.markdown:
        print('| file | exit | the line (after `grasp3: error: FILE: `) | chars |')
        print('| --- | --- | --- | --- |')
    with tempfile.TemporaryDirectory() as tmp:
        for name, write, options, _ in CASES:
            path = os.path.join(tmp, name)
            write(path)
            err = io.StringIO()
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
                status = grasp3(['plan', path, *options])
            lines = err.getvalue().splitlines()
            line = lines[0] if lines else ''
            what = line.replace(f'grasp3: error: {path}: ', '')
            size = len(line) - len(path)
            extra = ' '.join(options)
            label = f'{name} {extra}'.strip()
            if args.markdown:
                print(f'| `{label}` | {status} | {what.replace("|", "/")} | {size} |')
            else:
                print(f'{label:28s} {status}  {size:4d}  {what}  ({len(lines)} line(s))')


if __name__ == '__main__':
    main()
