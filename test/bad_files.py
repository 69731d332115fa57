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
Bad input files of every reader, made here: what a factory's disk holds besides good parts.

:data:`CASES` lists ``(name, write, options, fragment)``: ``write(path)`` makes the file,
``options`` are the extra CLI arguments, ``fragment`` is what the one error line must say. The
tests (test/cli/test_formats_bad.py) and the bench (bench/bench_bad_files.py) share them.
"""

from __future__ import annotations

import os
import struct

import numpy as np

__all__ = ['CASES']


def _text(content: str):
    def write(path):
        with open(path, 'w', encoding='utf-8') as fh:
            fh.write(content)
    return write


def _bytes(content: bytes):
    def write(path):
        with open(path, 'wb') as fh:
            fh.write(content)
    return write


def _npy(array):
    return lambda path: np.save(path, array)


def _npy_huge(path):
    """Write a valid .npy header for 30 million rows, the data a sparse hole (no disk used)."""
    a = np.lib.format
    with open(path, 'wb') as fh:
        a.write_array_header_1_0(fh, {'descr': '<f8', 'fortran_order': False,
                                      'shape': (30_000_000, 3)})
        fh.truncate(fh.tell() + 30_000_000 * 24)


def _ply(count: int, rows: list[str], fmt: str = 'ascii', props: str = 'xyz',
         tail: bytes = b''):
    head = (f'ply\nformat {fmt} 1.0\nelement vertex {count}\n'
            + ''.join(f'property float {p}\n' for p in props) + 'end_header\n')

    def write(path):
        with open(path, 'wb') as fh:
            fh.write(head.encode('ascii'))
            if fmt == 'ascii':
                fh.write(''.join(r + '\n' for r in rows).encode('ascii'))
            else:
                fh.write(b''.join(struct.pack('<' + 'f' * len(props), *map(float, r.split()))
                                  for r in rows))
            fh.write(tail)
    return write


def _mesh(extra: bytes = b''):
    """Make a binary PLY with a face list (a mesh), and ``extra`` bytes after its data."""
    def write(path):
        import plyfile
        v = np.zeros(4, dtype=[('x', 'f4'), ('y', 'f4'), ('z', 'f4')])
        v['x'], v['y'] = [0, 1, 0, 1], [0, 0, 1, 1]
        f = np.empty(2, dtype=[('vertex_indices', 'O')])
        f['vertex_indices'][0] = np.array([0, 1, 2], 'i4')
        f['vertex_indices'][1] = np.array([1, 3, 2], 'i4')
        plyfile.PlyData([plyfile.PlyElement.describe(v, 'vertex'),
                         plyfile.PlyElement.describe(f, 'face')]).write(path)
        with open(path, 'ab') as fh:
            fh.write(extra)
    return write


def _pcd(fields='x y z', size='4 4 4', kind='F F F', count='1 1 1', width=3, points=None,
         data='ascii', rows=('0 0 0', '1 0 0', '0 1 0'), tail=b''):
    n = width if points is None else points
    head = (f'# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {kind}\n'
            f'COUNT {count}\nWIDTH {width}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\n'
            f'DATA {data}\n')

    def write(path):
        with open(path, 'wb') as fh:
            fh.write(head.encode('ascii'))
            if data == 'ascii':
                fh.write(''.join(r + '\n' for r in rows).encode('ascii'))
            else:
                fh.write(b''.join(struct.pack('<fff', *map(float, r.split())) for r in rows))
            fh.write(tail)
    return write


def _png(paint, shape=(20, 20)):
    def write(path):
        from skimage import io
        img = np.zeros(shape, dtype=np.uint8)
        paint(img)
        io.imsave(path, img, check_contrast=False)
    return write


def _dxf(draw, units=4):
    def write(path):
        import ezdxf
        doc = ezdxf.new()
        doc.header['$INSUNITS'] = units
        draw(doc.modelspace())
        doc.saveas(path)
    return write


TRIANGLE = ['0 0 0', '1 0 0', '0 1 0', '1 1 0.5']
PX = ['--pixel-size', '0.001']

#: ``(file name, write(path), extra options, fragment of the one error line)``.
CASES = [
    ('empty.npy', _bytes(b''), [], 'empty file'),
    ('truncated.npy', _bytes(b'\x93NUMPY\x01\x00v\x00{'), [], 'not a numpy .npy array'),
    ('objects.npy', lambda p: np.save(p, np.array([[1, 'a']], dtype=object)), [],
     'not a numpy .npy array'),
    ('nopoints.npy', _npy(np.zeros((0, 3))), [], 'no points'),
    ('shape.npy', _npy(np.zeros((4, 5))), [], 'got shape (4, 5)'),
    ('complex.npy', _npy(np.zeros((4, 3), dtype=complex)), [], 'points must be numbers'),
    ('huge.npy', _npy(np.full((10, 3), 1e200) * np.arange(10)[:, None]), [],
     'beyond the exact range'),
    ('nan.npy', _npy(np.full((10, 3), np.nan)), [], 'at least 3 finite points'),
    ('rows.npy', _npy_huge, [], '30000000 points, more than the limit'),
    ('empty.csv', _text(''), [], 'no points'),
    ('header.csv', _text('x,y,z\n'), [], 'no points'),
    ('words.xyz', _text('1 2 3\nfoo bar baz\n'), [], 'line 2 is not numbers'),
    ('ragged.csv', _text('1,2,3\n4,5\n'), [], '2 or 3 columns'),
    ('column.csv', _text('1\n2\n3\n'), [], '2 or 3 columns'),
    ('binary.xyz', _bytes(bytes(range(256)) * 8), [], 'is not numbers'),
    ('garbage.ply', _text('ply\nformat nonsense\n'), [], 'not a PLY file'),
    ('noheader.ply', _text('hello\n'), [], 'not a PLY file'),
    ('novertex.ply', _text('ply\nformat ascii 1.0\nelement face 0\nend_header\n'), [],
     'no vertex element'),
    ('low.ply', _ply(3, TRIANGLE), [], 'header counts 3 rows, the data has 4'),
    ('high.ply', _ply(8, TRIANGLE), [], 'the data has 4'),
    ('long.ply', _ply(4, TRIANGLE, 'binary_little_endian', tail=b'\0' * 12), [],
     '12 bytes longer'),
    ('short.ply', _ply(5, TRIANGLE, 'binary_little_endian'), [], '12 bytes shorter'),
    ('mesh.ply', _mesh(b'\0\0\0'), [], '3 bytes longer'),
    ('noz.ply', _ply(4, ['0 0', '1 0', '0 1', '1 1'], props='xy'), [], 'no z field'),
    ('type.pcd', _pcd(kind='Q Q Q'), [], "unknown TYPE 'Q'"),
    ('size.pcd', _pcd(size='3 4 4'), [], 'SIZE 3'),
    ('points.pcd', _pcd(points=5), [], 'POINTS 5 is not WIDTH 3'),
    ('extra.pcd', _pcd(rows=TRIANGLE), [], 'POINTS 3, the data has 4 rows'),
    ('fewer.pcd', _pcd(width=5, rows=TRIANGLE), [], 'POINTS 5, the data has 4 rows'),
    ('long.pcd', _pcd(data='binary', tail=b'\0' * 12), [], '12 bytes longer'),
    ('short.pcd', _pcd(width=5, data='binary'), [], 'bytes shorter'),
    ('nodata.pcd', _text('VERSION 0.7\nFIELDS x y z\n'), [], 'not a PCD file'),
    ('noz.pcd', _pcd(fields='x y w'), [], 'no z field'),
    ('encoding.pcd', _pcd(data='zip'), [], 'not ascii, binary or binary_compressed'),
    ('junk.png', _bytes(b'not a png'), PX, 'not a readable image'),
    ('empty.png', _bytes(b''), PX, 'not a readable image'),
    ('black.png', _png(lambda m: None), PX, 'empty mask'),
    ('white.png', _png(lambda m: m.fill(255)), PX, 'covers the whole image'),
    ('border.png', _png(lambda m: m.__setitem__((slice(0, 10), slice(5, 15)), 255)), PX,
     'touches the image border'),
    ('pixel.png', _png(lambda m: m.__setitem__((10, 10), 255)), PX, 'too small'),
    ('row.png', _png(lambda m: m.__setitem__((10, slice(3, 17)), 255)), PX, '14 x 1 pixels'),
    ('nosize.png', _png(lambda m: m.__setitem__((slice(5, 15), slice(5, 15)), 255)), [],
     'needs --pixel-size'),
    ('junk.dxf', _text('this is not a drawing'), [], 'not a readable DXF drawing'),
    ('empty.dxf', _bytes(b''), [], 'not a readable DXF drawing'),
    ('binary.dxf', _bytes(os.urandom(0) + bytes(range(256)) * 4), [],
     'not a readable DXF drawing'),
    ('blank.dxf', _dxf(lambda m: None), [], 'no visible lines, arcs'),
    ('open.dxf', _dxf(lambda m: (m.add_line((0, 0), (10, 0)), m.add_line((10, 0), (5, 8)))), [],
     'no closed outline'),
    ('bowtie.dxf', _dxf(lambda m: m.add_lwpolyline([(0, 0), (10, 10), (10, 0), (0, 10)],
                                                   close=True)), [], 'crosses itself'),
    ('circle.dxf', _dxf(lambda m: m.add_circle((0, 0), 1e200)), [], 'limit of 100000'),
    ('unitless.dxf', _dxf(lambda m: m.add_circle((0, 0), 10), units=0), [], 'no length unit'),
    ('two.dxf', _dxf(lambda m: (m.add_circle((0, 0), 10), m.add_circle((50, 0), 10))), [],
     '2 separate closed loops'),
    ('layer.dxf', _dxf(lambda m: m.add_circle((0, 0), 10)), ['--layer', 'X'],
     'no curves on layer x'),
]
