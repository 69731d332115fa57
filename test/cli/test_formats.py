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
Point files of every format (``.npy``, ``.csv``, ``.xyz``, ``.ply``, ``.pcd``) into grasp3 plan.

Every format carries the same generated cloud (a triangle's top face with its table, 0.5 mm
noise), so every format must give the same outline and the same grasp; PCD files are also
written by hand from the PCL documentation of the layout (ASCII, and binary with a padding
field) to test the reader against the format rather than against itself.
"""

from __future__ import annotations

import json
import struct

from cli_support import assert_one_error_line
import clouds as cl
from grasp3_cli.formats import read_part
from grasp3_cli.formats.points import read_points
import numpy as np
import pytest

plyfile = pytest.importorskip('plyfile')
pypcd4 = pytest.importorskip('pypcd4')

TRIANGLE = cl.PARTS['triangle']


@pytest.fixture(scope='module')
def cloud():
    return cl.top_face_cloud(TRIANGLE, noise=0.0005, table=True, outliers=20, seed=0)


def _write_ply(path, P, text):
    vertex = np.empty(len(P), dtype=[('x', 'f8'), ('y', 'f8'), ('z', 'f8'), ('red', 'u1')])
    vertex['x'], vertex['y'], vertex['z'], vertex['red'] = P[:, 0], P[:, 1], P[:, 2], 7
    plyfile.PlyData([plyfile.PlyElement.describe(vertex, 'vertex')], text=text).write(path)


def _pcd_header(fields, sizes, types, counts, n, data):
    return ('# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n'
            f"FIELDS {' '.join(fields)}\nSIZE {' '.join(map(str, sizes))}\n"
            f"TYPE {' '.join(types)}\nCOUNT {' '.join(map(str, counts))}\n"
            f'WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {data}\n')


def _write_pcd_by_hand(path, P, binary):
    if not binary:
        body = ''.join(f'{float(x)!r} {float(y)!r} {float(z)!r}\n' for x, y, z in P)
        path.write_text(_pcd_header('xyz', [8] * 3, 'FFF', [1] * 3, len(P), 'ascii') + body)
        return
    # x, y, z float32, then 4 bytes of an unsigned 'rgb' field: the layout PCL writes
    head = _pcd_header(['x', 'y', 'z', 'rgb'], [4, 4, 4, 4], 'FFFU', [1] * 4, len(P), 'binary')
    rows = b''.join(struct.pack('<fffI', *p, 0xFF00FF) for p in P)
    path.write_bytes(head.encode('ascii') + rows)


def _write(path, P, kind):
    if kind == 'npy':
        np.save(path, P)
    elif kind == 'npy-structured':
        a = np.empty(len(P), dtype=[('x', '<f4'), ('y', '<f4'), ('z', '<f4'), ('i', 'u2')])
        a['x'], a['y'], a['z'] = P.T
        np.save(path, a)
    elif kind == 'csv':
        np.savetxt(path, P, delimiter=',', header='x,y,z', comments='')
    elif kind == 'xyz':
        np.savetxt(path, np.column_stack([P, np.ones(len(P))]), fmt='%.17g')
    elif kind in ('ply-ascii', 'ply-binary'):
        _write_ply(str(path), P, kind == 'ply-ascii')
    elif kind in ('pcd-ascii', 'pcd-binary', 'pcd-compressed'):
        enc = {'pcd-ascii': pypcd4.Encoding.ASCII, 'pcd-binary': pypcd4.Encoding.BINARY,
               'pcd-compressed': pypcd4.Encoding.BINARY_COMPRESSED}[kind]
        pypcd4.PointCloud.from_xyz_points(P.astype(np.float32)).save(path, encoding=enc)
    elif kind in ('pcd-hand-ascii', 'pcd-hand-binary'):
        _write_pcd_by_hand(path, P, kind == 'pcd-hand-binary')
    else:
        raise AssertionError(kind)


KINDS = {'npy': 'npy', 'npy-structured': 'npy', 'csv': 'csv', 'xyz': 'xyz',
         'ply-ascii': 'ply', 'ply-binary': 'ply', 'pcd-ascii': 'pcd', 'pcd-binary': 'pcd',
         'pcd-compressed': 'pcd', 'pcd-hand-ascii': 'pcd', 'pcd-hand-binary': 'pcd'}


@pytest.mark.parametrize('kind', sorted(KINDS))
def test_every_point_format_reads_the_same_points(tmp_path, cloud, kind):
    path = tmp_path / f'part.{KINDS[kind]}'
    _write(path, cloud, kind)
    P = read_points(str(path))
    single = kind in ('npy-structured', 'pcd-binary', 'pcd-compressed', 'pcd-hand-binary') \
        or kind == 'pcd-ascii'
    assert P.shape == cloud.shape
    assert np.allclose(P, cloud, rtol=0, atol=1e-7 if single else 0.0)


@pytest.mark.parametrize('kind', ['npy', 'ply-binary', 'pcd-hand-binary', 'xyz'])
def test_plan_of_a_point_file_matches_the_plan_of_its_outline(tmp_path, cli, cloud, kind):
    path = tmp_path / f'part.{KINDS[kind]}'
    _write(path, cloud, kind)
    status, out, err = cli(['plan', str(path), '--json'])
    assert status == 0, err
    d = json.loads(out)
    part = read_part(str(path))
    assert d['n_vertices'] == len(part.vertices)
    assert d['feasible'] and abs(d['rho_con'] - 0.4472) < 0.05    # the triangle's optimum
    src = d['source']['outline']
    assert np.allclose(src['vertices'], part.vertices)
    P3 = np.asarray(src['points_3d'])
    assert cl.hausdorff(TRIANGLE, P3[:, :2]) < 0.005 and np.allclose(P3[:, 2], 0.015, atol=2e-3)


def test_a_binary_mesh_ply_reads_its_vertices(tmp_path):
    from bad_files import _mesh
    _mesh()(str(tmp_path / 'mesh.ply'))      # the faces' lists are sized, then ignored
    P = read_points(str(tmp_path / 'mesh.ply'))
    assert np.array_equal(P, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])


def test_two_column_points_are_in_plane_already(tmp_path, cli):
    Q = cl.sample_polygon(np.random.default_rng(0), TRIANGLE, 4000)
    np.savetxt(tmp_path / 'flat.csv', Q, delimiter=',')
    status, out, err = cli(['plan', str(tmp_path / 'flat.csv'), '--json'])
    assert status == 0, err
    contacts = np.asarray(json.loads(out)['contacts'])
    assert contacts.min() > -0.001 and contacts.max() < 0.101   # the file's own frame


def test_a_cloud_of_the_object_alone_takes_plane(tmp_path, cli):
    P = cl.top_face_cloud(TRIANGLE, noise=0.0005, table=False, seed=1)
    np.save(tmp_path / 'obj.npy', P)
    status, out, err = cli(['plan', str(tmp_path / 'obj.npy'), '--plane', '0,0,1,0', '--json'])
    assert status == 0, err
    assert json.loads(out)['feasible']
    status, out, err = cli(['plan', str(tmp_path / 'obj.npy')])
    assert_one_error_line(status, out, err, 'obj.npy', 'no object above the support plane')


@pytest.mark.parametrize('name, content, fragments', [
    ('empty.csv', '', ['empty.csv', 'no points']),
    ('words.xyz', '1 2 3\nfoo bar baz\n', ['words.xyz', 'line 2 is not numbers']),
    ('ragged.csv', '1,2,3\n4,5\n', ['ragged.csv', '2 or 3 columns']),
    ('bad.ply', 'ply\nformat nonsense\n', ['bad.ply', 'not a PLY file']),
    ('bad.pcd', 'VERSION 0.7\nFIELDS x\n', ['bad.pcd', 'not a PCD file']),
    ('bad.npy', 'not numpy', ['bad.npy', 'not a numpy .npy array']),
    ('few.csv', '0,0,0\n1,0,0\n', ['few.csv', 'at least 3 finite points']),
])
def test_bad_point_files_give_one_error_line(tmp_path, cli_in, name, content, fragments):
    (tmp_path / name).write_text(content)
    assert_one_error_line(*cli_in(['plan', str(tmp_path / name)]), *fragments)


def test_a_missing_point_file_and_a_pcd_without_z(tmp_path, cli_in):
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'none.ply')]), 'none.ply',
                          'no such file')
    head = _pcd_header(['x', 'y'], [4, 4], 'FF', [1, 1], 1, 'ascii')
    (tmp_path / 'xy.pcd').write_text(head + '1 2\n')
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'xy.pcd')]), 'xy.pcd', 'no z field')
    np.save(tmp_path / 'shape.npy', np.zeros((4, 5)))
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'shape.npy')]), 'shape.npy',
                          'got shape (4, 5)')


def test_nan_rows_are_skipped(tmp_path, cli_in, cloud):
    P = np.concatenate([cloud, np.full((100, 3), np.nan)])
    np.save(tmp_path / 'nan.npy', P)
    status, out, err = cli_in(['plan', str(tmp_path / 'nan.npy'), '--json'])
    assert status == 0, err
    assert json.loads(out)['source']['outline']['counts']['skipped'] == 100


def test_a_missing_optional_reader_names_the_extra(tmp_path, cli_in, cloud, monkeypatch):
    import sys
    _write(tmp_path / 'part.ply', cloud, 'ply-binary')
    monkeypatch.setitem(sys.modules, 'plyfile', None)     # import plyfile -> ImportError
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'part.ply')]), 'part.ply',
                          'needs plyfile', 'pip install grasp3-planner[inputs]')
