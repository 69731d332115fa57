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
``grasp3 batch``: every part recorded, failures included; resumable; bounded; on Dask.

Parts are generated here: random star polygons (JSON), a cloud (``.npy``), a bad file, and a
3,000-vertex polygon that the O(n^3) reference cannot plan within the timeout.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time

from cli_support import assert_one_error_line, ROOT, run_subprocess
import clouds as cl
from grasp3_cli import batch as batch_module
from grasp3_cli.batch import done_records
from grasp3_core import plan
import numpy as np
import polygons as pg
from processes import interactive
import pytest


@pytest.fixture
def catalogue(tmp_path):
    rng = np.random.default_rng(0)
    folder = tmp_path / 'parts'
    (folder / 'sub').mkdir(parents=True)
    polys = {}
    for k in range(12):
        V = pg.random_star(rng, 7)
        path = folder / ('sub' if k % 3 == 0 else '.') / f'p{k:02d}.json'
        path.write_text(json.dumps({'vertices': V.tolist()}))
        polys[str(path).replace('/./', '/')] = V
    cloud = cl.top_face_cloud(cl.PARTS['triangle'], noise=0.0005, table=True, seed=0)
    np.save(folder / 'cloud.npy', cloud)
    (folder / 'bad.json').write_text('{"vertices": [[0, 0], [1, 1]]}')
    (folder / 'notes.md').write_text('not a part: skipped by the directory walk')
    return folder, polys


def _lines(path):
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_batch_records_every_part_and_summarizes(tmp_path, cli_in, catalogue):
    folder, polys = catalogue
    out = tmp_path / 'out.jsonl'
    status, stdout, err = cli_in(['batch', str(folder), '--jobs', '2', '--output', str(out),
                                  '--no-progress'])
    assert status == 0, err
    recs = {r['part']: r for r in _lines(out)}
    assert len(recs) == 14 and not any(p.endswith('.md') for p in recs)
    for path, V in polys.items():
        rec = recs[path.replace('/./', '/')] if path in recs else recs[path]
        best = plan(V).best
        assert rec['status'] == 'ok' and rec['feasible'] == best.feasible
        assert rec['rho_con'] == pytest.approx(best.rho_con, abs=1e-12)
    bad = recs[str(folder / 'bad.json')]
    assert bad['status'] == 'error' and 'at least 3 vertices' in bad['error']
    assert recs[str(folder / 'cloud.npy')]['feasible']
    assert '14 parts planned' in err and 'failed: error' in err and 'rho_con' in err


#: Record fields that are timings (they differ between runs).
TIMINGS = ('read_s', 'plan_s', 'elapsed_s', 'time_s')


def _stable(recs):
    """Return the records by part, without their timings."""
    return {r['part']: {k: v for k, v in r.items() if k not in TIMINGS} for r in recs}


@pytest.mark.parametrize('cut', [20, -1, 0])
def test_a_resumed_batch_drops_a_cut_last_line_and_says_so(tmp_path, cli_in, catalogue, cut):
    folder, _ = catalogue
    out = tmp_path / 'out.jsonl'
    cli_in(['batch', str(folder), '--jobs', '2', '--output', str(out), '--no-progress'])
    clean = _lines(out)
    lines = out.read_text().splitlines()
    # an interrupted run: five lines and a sixth cut (20 bytes, all but its newline, nothing)
    out.write_text('\n'.join(lines[:5]) + '\n' + (lines[5][:cut] if cut else ''))
    status, _, err = cli_in(['batch', str(folder), '--output', str(out), '--no-progress'])
    assert status == 0
    assert '9 parts planned, 5 skipped' in err
    assert ('dropped a partial last line' in err) == bool(cut)
    recs = _lines(out)          # every line is a whole record
    assert len(recs) == 14 and _stable(recs) == _stable(clean)


#: Parts of the interrupted batch: enough that the signal, sent once a few records are
#: written, lands mid-run even when the test process is descheduled for a while.
KILLED_PARTS = 80


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGKILL])
def test_a_batch_killed_mid_run_resumes_to_the_same_records(tmp_path, sig):
    rng = np.random.default_rng(1)
    folder = tmp_path / 'parts'
    folder.mkdir()
    for k in range(KILLED_PARTS):
        (folder / f'p{k:03d}.json').write_text(
            json.dumps({'vertices': pg.random_star(rng, 7).tolist()}))
    clean = tmp_path / 'clean.jsonl'
    assert run_subprocess(['batch', str(folder), '--jobs', '1', '--output', str(clean),
                           '--no-progress'])[0] == 0
    out = tmp_path / 'out.jsonl'
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen(interactive('-m', 'grasp3_cli', 'batch', str(folder), '--jobs',
                                        '1', '--output', str(out), '--no-progress'), env=env,
                            stderr=subprocess.PIPE, stdout=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and (not out.exists() or out.stat().st_size < 2000):
        time.sleep(0.01)        # wait for a few records, then interrupt
    proc.send_signal(sig)
    proc.wait(timeout=30)
    proc.stderr.close()
    assert proc.returncode == (130 if sig == signal.SIGINT else -signal.SIGKILL)
    done = len(done_records(str(out)))
    assert 0 < done < KILLED_PARTS
    status, _, err = run_subprocess(['batch', str(folder), '--jobs', '2', '--output', str(out),
                                     '--no-progress'])
    assert status == 0 and f'{KILLED_PARTS - done} parts planned, {done} skipped' in err
    assert _stable(_lines(out)) == _stable(_lines(clean))


def test_dask_chunks_cover_every_part_once():
    parts = [f'p{k}' for k in range(101)]
    for threads in (1, 2, 7, 64):
        chunks = batch_module._chunks(parts, threads)
        assert [p for c in chunks for p in c] == parts
        assert max(map(len, chunks)) <= batch_module._MAX_CHUNK
        assert len(chunks) >= min(len(parts), 8 * threads) // batch_module._MAX_CHUNK


def test_a_part_past_its_timeout_is_recorded_and_the_batch_goes_on(tmp_path, cli_in):
    # the O(n^3) reference on 3,000 vertices: hours; a pentagon: milliseconds
    big = pg.random_star(np.random.default_rng(0), 3000)
    (tmp_path / 'big.json').write_text(json.dumps({'vertices': big.tolist()}))
    (tmp_path / 'ok.json').write_text(json.dumps({'vertices': pg.regular(5).tolist()}))
    status, stdout, err = cli_in(['batch', str(tmp_path / 'big.json'), str(tmp_path / 'ok.json'),
                                  '--jobs', '1', '--timeout', '3', '--algorithm', 'brute',
                                  '--no-progress'])
    assert status == 0
    recs = {r['part']: r for r in map(json.loads, stdout.splitlines())}
    assert recs[str(tmp_path / 'big.json')]['status'] == 'timeout'
    assert 'timed out' in recs[str(tmp_path / 'big.json')]['error']
    assert recs[str(tmp_path / 'ok.json')]['status'] == 'ok'


def test_a_list_file_and_bad_arguments(tmp_path, cli_in, catalogue):
    folder, polys = catalogue
    names = sorted(polys)[:3]
    (tmp_path / 'list.txt').write_text('# parts\n' + '\n'.join(names) + '\n')
    status, stdout, err = cli_in(['batch', '--list', str(tmp_path / 'list.txt'),
                                  '--no-progress'])
    assert status == 0 and len(stdout.splitlines()) == 3
    assert_one_error_line(*cli_in(['batch', str(folder), '--jobs', '0']), '--jobs',
                          'at least 1')
    assert_one_error_line(*cli_in(['batch']), 'no parts')


def test_batch_on_a_local_dask_cluster(tmp_path, cli_in, catalogue):
    pytest.importorskip('dask.distributed')
    folder, polys = catalogue
    out = tmp_path / 'dask.jsonl'
    status, _, err = cli_in(['batch', str(folder / 'sub'), str(folder / 'bad.json'),
                             '--dask', 'local', '--jobs', '1', '--output', str(out),
                             '--no-progress'])
    assert status == 0, err
    recs = {r['part']: r for r in _lines(out)}
    assert len(recs) == 5
    assert recs[str(folder / 'bad.json')]['status'] == 'error'
    for path, V in polys.items():
        if path in recs:
            assert recs[path]['rho_con'] == pytest.approx(plan(V).best.rho_con, abs=1e-12)
