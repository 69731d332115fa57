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
Point files: ``.npy``, ``.csv``, ``.xyz``, ``.ply`` (plyfile) and ``.pcd`` (pypcd4).

Each reader returns the points as an (n, 3) float64 array (or (n, 2) for two-column text and
``.npy`` files: points in the plane already), NaN rows kept (the outline extraction skips
them), or raises :class:`~grasp3_core.errors.InputFormatError`: one line naming the file.
Headers are checked against the data (a PLY element count, a PCD ``POINTS``) before the points
are trusted, and no file may hold more rows than the extraction accepts. Layouts and the bad-file
table: docs/inputs.md.
"""

from __future__ import annotations

import os

from grasp3_core.errors import InputFormatError
import numpy as np
import numpy.typing as npt

from ._extra import require
from ..files import bad_file, file_errors, quiet

__all__ = ['POINT_EXTENSIONS', 'read_points']

#: File name endings read as point clouds (lower case).
POINT_EXTENSIONS = ('.npy', '.csv', '.xyz', '.ply', '.pcd')
#: Bytes.  The longest PLY or PCD header read (real headers are a few hundred bytes).
_MAX_HEADER = 65_536
#: Sizes in bytes of the PLY scalar types.
_PLY_SIZES = {'char': 1, 'uchar': 1, 'int8': 1, 'uint8': 1, 'short': 2, 'ushort': 2,
              'int16': 2, 'uint16': 2, 'int': 4, 'uint': 4, 'int32': 4, 'uint32': 4,
              'float': 4, 'float32': 4, 'double': 8, 'float64': 8}
#: PCD ``TYPE`` letters and the ``SIZE`` values each allows.
_PCD_SIZES = {'F': (4, 8), 'U': (1, 2, 4, 8), 'I': (1, 2, 4, 8)}
#: PCD ``DATA`` encodings.
_PCD_DATA = ('ascii', 'binary', 'binary_compressed')


def _max_rows() -> int:
    from grasp3_core.outline import MAX_INPUT_POINTS    # lazy: the outline needs shapely
    return int(MAX_INPUT_POINTS)


def _too_many(path: str, rows: int) -> InputFormatError:
    return InputFormatError(f'{path}: {rows} points, more than the limit of {_max_rows()} '
                            '(downsample the cloud first)')


def _xyz_of_fields(label: str, data: npt.NDArray, what: str) -> npt.NDArray[np.float64]:
    names = data.dtype.names or ()
    missing = [f for f in 'xyz' if f not in names]
    if missing:
        return _fail_fields(label, what, missing, names)
    kinds = {f: data.dtype[f].kind for f in 'xyz'}
    if any(k not in 'iuf' for k in kinds.values()):
        raise InputFormatError(f'{label}: {what} has non-numeric x, y, z fields')
    return np.column_stack([np.asarray(data[f], dtype=np.float64) for f in 'xyz'])


def _fail_fields(label: str, what: str, missing: list[str], names) -> npt.NDArray[np.float64]:
    raise bad_file(label, f"{what} has no {', '.join(missing)} field",
                   f"fields: {', '.join(names) or 'none'}")


def _check_shape(label: str, P: npt.NDArray) -> npt.NDArray[np.float64]:
    if P.ndim != 2 or P.shape[1] not in (2, 3):
        raise InputFormatError(f'{label}: expected an (n, 3) or (n, 2) array of points, got '
                               f'shape {tuple(int(k) for k in P.shape)}')
    if len(P) == 0:
        raise InputFormatError(f'{label}: no points')
    if P.dtype.kind not in 'iuf':
        raise InputFormatError(f'{label}: points must be numbers, got dtype {P.dtype.name}')
    if len(P) > _max_rows():
        raise _too_many(label, len(P))
    return np.asarray(P, dtype=np.float64)


def _read_npy(path: str) -> npt.NDArray[np.float64]:
    if os.path.getsize(path) == 0:
        raise InputFormatError(f'{path}: empty file (not a numpy .npy array)')
    try:
        # Memory-mapped first: the shape and dtype are checked before any data is read.
        data = np.load(path, mmap_mode='r', allow_pickle=False)
    except (ValueError, EOFError, OSError) as exc:
        raise bad_file(path, 'not a numpy .npy array', exc) from None
    if not isinstance(data, np.ndarray):
        raise InputFormatError(f'{path}: not a numpy .npy array (an .npz archive?)')
    if data.size and len(data.reshape(-1) if data.dtype.names else data) > _max_rows():
        raise _too_many(path, len(data))
    if data.dtype.names:
        return _xyz_of_fields(path, np.asarray(data).reshape(-1), 'the structured array')
    return _check_shape(path, np.asarray(data))


def _read_text(path: str, delimiter: str | None) -> npt.NDArray[np.float64]:
    """Whitespace (``.xyz``) or comma (``.csv``) columns; ``#`` comments; one header line."""
    limit = _max_rows()
    rows = []
    with open(path, encoding='utf-8', errors='replace') as fh:
        k = 0
        for line in fh:
            if not line.strip() or line.lstrip().startswith('#'):
                continue
            k += 1
            fields = line.split(delimiter) if delimiter else line.split()
            try:
                rows.append([float(f) for f in fields[:3]])
            except ValueError:
                if k == 1:
                    continue        # a header line (x,y,z)
                raise bad_file(path, f'line {k} is not numbers', repr(line.strip()[:40])) \
                    from None
            if len(rows) > limit:
                raise _too_many(path, len(rows))
    if not rows:
        raise InputFormatError(f'{path}: no points')
    width = {len(r) for r in rows}
    if len(width) != 1 or width.pop() not in (2, 3):
        raise InputFormatError(f'{path}: every row needs x, y and optionally z (2 or 3 columns)')
    return _check_shape(path, np.array(rows, dtype=np.float64))


def _header(path: str, end: bytes, what: str) -> tuple[list[str], int]:
    """Return the header lines of a PLY or PCD file (up to ``end``) and the data's offset."""
    with open(path, 'rb') as fh:
        head = fh.read(_MAX_HEADER)
    lines, at = [], 0
    while True:
        stop = head.find(b'\n', at)
        if stop < 0:
            raise InputFormatError(f'{path}: not a {what} file (no complete header)')
        line = head[at:stop].decode('ascii', errors='replace').strip()
        at = stop + 1
        lines.append(line)
        if line.split()[:1] == [end.decode()]:
            return lines, at


def _ply_layout(path: str) -> tuple[str, list[tuple[str, int, int | None]], int]:
    """Check a PLY header: ``(format, [(element, count, row bytes or None)], data offset)``."""
    lines, offset = _header(path, b'end_header', 'PLY')
    if lines[0] != 'ply' or len(lines) < 2 or lines[1].split()[:1] != ['format']:
        raise InputFormatError(f'{path}: not a PLY file (no "ply" and "format" lines)')
    fmt = lines[1].split()[1:2]
    if fmt not in (['ascii'], ['binary_little_endian'], ['binary_big_endian']):
        raise bad_file(path, 'not a PLY file', f'unknown format {lines[1][7:30]!r}')
    elements: list[tuple[str, int, int | None]] = []
    for line in lines[2:-1]:
        words = line.split()
        if words[:1] == ['element'] and len(words) == 3 and words[2].isdigit():
            elements.append((words[1], int(words[2]), 0))
        elif words[:1] == ['property'] and elements:
            name, count, size = elements[-1]
            ok = (len(words) == 3 and words[1] in _PLY_SIZES) or (
                len(words) == 5 and words[1] == 'list' and words[2] in _PLY_SIZES
                and words[3] in _PLY_SIZES)
            if not ok:
                raise bad_file(path, 'not a PLY file', f'bad property line {line[:40]!r}')
            row = None if words[1] == 'list' or size is None else size + _PLY_SIZES[words[1]]
            elements[-1] = (name, count, row)
        elif words[:1] not in (['comment'], ['obj_info'], []):
            raise bad_file(path, 'not a PLY file', f'bad header line {line[:40]!r}')
    return fmt[0], elements, offset


def _ply_rows_match(path: str, fmt: str, elements, offset: int, data=None) -> None:
    """
    Refuse a PLY file whose data holds more or fewer rows than its header counts.

    ASCII rows are counted, binary sizes computed from the header (``data=None``: before
    decoding; elements with list properties are sized once ``data`` is decoded).
    """
    total = sum(count for _, count, _ in elements)
    if fmt == 'ascii':
        with open(path, 'rb') as fh:
            fh.seek(offset)
            rows = sum(1 for line in fh if line.strip())
        if rows != total:
            raise InputFormatError(f'{path}: the PLY header counts {total} rows, the data has '
                                   f'{rows} lines (the counts must match the data)')
        return
    if data is None and any(row is None for _, _, row in elements):
        return      # list properties: sized once decoded
    size = 0
    for name, count, row in elements:
        size += count * row if row is not None else _ply_list_bytes(data[name])
    extra = os.path.getsize(path) - offset - size
    if extra != 0:
        raise InputFormatError(f'{path}: the PLY data is {abs(extra)} bytes '
                               f"{'longer' if extra > 0 else 'shorter'} than its header's "
                               'counts (the counts must match the data)')


def _ply_list_bytes(element) -> int:
    """Bytes of a binary PLY element with list properties, as decoded."""
    size = 0
    for prop in element.properties:
        column = element.data[prop.name]
        if hasattr(prop, 'len_dtype'):
            lengths = np.fromiter((len(v) for v in column), dtype=np.int64, count=len(column))
            size += (len(column) * np.dtype(prop.len_dtype).itemsize
                     + int(lengths.sum()) * np.dtype(prop.val_dtype).itemsize)
        else:
            size += len(column) * np.dtype(prop.val_dtype).itemsize
    return size


def _read_ply(path: str) -> npt.NDArray[np.float64]:
    plyfile = require('plyfile', path, '.ply files')
    fmt, elements, offset = _ply_layout(path)
    counts = {name: count for name, count, _ in elements}
    if 'vertex' not in counts:
        raise InputFormatError(f'{path}: the PLY file has no vertex element')
    if counts['vertex'] > _max_rows():
        raise _too_many(path, counts['vertex'])
    _ply_rows_match(path, fmt, elements, offset)
    try:
        data = plyfile.PlyData.read(path)
    except (plyfile.PlyParseError, plyfile.PlyHeaderParseError, ValueError, EOFError,
            UnicodeDecodeError, IndexError) as exc:
        raise bad_file(path, 'not a PLY file', exc) from None
    if fmt != 'ascii':
        _ply_rows_match(path, fmt, elements, offset, data)
    return _check_shape(path, _xyz_of_fields(path, data['vertex'].data, 'the vertex element'))


def _pcd_layout(path: str) -> tuple[dict[str, list[str]], int]:
    """Check a PCD header; return its entries and the data's offset."""
    lines, offset = _header(path, b'DATA', 'PCD')
    head: dict[str, list[str]] = {}
    for line in lines:
        words = line.split()
        if words and not words[0].startswith('#'):
            head[words[0].upper()] = words[1:]
    need = ('FIELDS', 'SIZE', 'TYPE', 'WIDTH', 'HEIGHT', 'POINTS', 'DATA')
    missing = [k for k in need if k not in head]
    if missing:
        raise InputFormatError(f"{path}: not a PCD file (no {', '.join(missing)} in the header)")
    n = len(head['FIELDS'])
    head.setdefault('COUNT', ['1'] * n)
    for key in ('SIZE', 'TYPE', 'COUNT'):
        if len(head[key]) != n:
            raise InputFormatError(f'{path}: PCD {key} has {len(head[key])} entries for {n} '
                                   'FIELDS')
    for name, kind, size, count in zip(head['FIELDS'], head['TYPE'], head['SIZE'],
                                       head['COUNT']):
        if kind not in _PCD_SIZES:
            raise bad_file(path, f'PCD field {name[:20]} has unknown TYPE {kind[:10]!r}',
                           'F, U or I')
        if not (size.isdigit() and int(size) in _PCD_SIZES[kind] and count.isdigit()
                and int(count) >= 1):
            raise InputFormatError(f'{path}: PCD field {name[:20]} has SIZE {size[:10]} and '
                                   f'COUNT {count[:10]} (TYPE {kind} allows SIZE '
                                   f"{', '.join(map(str, _PCD_SIZES[kind]))})")
    for key in ('WIDTH', 'HEIGHT', 'POINTS'):
        if len(head[key]) != 1 or not head[key][0].isdigit():
            raise InputFormatError(f'{path}: PCD {key} is not a count')
    width, height, points = (int(head[k][0]) for k in ('WIDTH', 'HEIGHT', 'POINTS'))
    if width * height != points:
        raise InputFormatError(f'{path}: PCD POINTS {points} is not WIDTH {width} x HEIGHT '
                               f'{height}')
    if head['DATA'][:1] not in ([d] for d in _PCD_DATA):
        raise bad_file(path, 'PCD DATA is not ascii, binary or binary_compressed',
                       ' '.join(head['DATA'])[:20])
    if points > _max_rows():
        raise _too_many(path, points)
    return head, offset


def _pcd_bytes_match(path: str, head: dict[str, list[str]], offset: int) -> None:
    """Refuse binary PCD data longer or shorter than ``POINTS`` rows."""
    points = int(head['POINTS'][0])
    row = sum(int(s) * int(c) for s, c in zip(head['SIZE'], head['COUNT']))
    size = os.path.getsize(path) - offset
    if head['DATA'][0] == 'binary':
        expected = points * row
    else:
        with open(path, 'rb') as fh:
            fh.seek(offset)
            sizes = np.frombuffer(fh.read(8), dtype='<u4')
        if len(sizes) < 2:
            raise InputFormatError(f'{path}: PCD compressed data has no size header')
        if int(sizes[1]) != points * row:
            raise InputFormatError(f'{path}: PCD POINTS {points} x {row} bytes is '
                                   f'{points * row} bytes, the compressed data holds '
                                   f'{int(sizes[1])} (the counts must match the data)')
        expected = 8 + int(sizes[0])
    if size != expected:
        raise InputFormatError(f'{path}: the PCD data is {abs(size - expected)} bytes '
                               f"{'longer' if size > expected else 'shorter'} than POINTS "
                               f'{points} rows (the counts must match the data)')


def _read_pcd(path: str) -> npt.NDArray[np.float64]:
    pypcd4 = require('pypcd4', path, '.pcd files')
    head, offset = _pcd_layout(path)
    missing = [f for f in 'xyz' if f not in head['FIELDS']]
    if missing:
        _fail_fields(path, 'the PCD file', missing, head['FIELDS'])
    if head['DATA'][0] != 'ascii':
        _pcd_bytes_match(path, head, offset)
    try:
        cloud = pypcd4.PointCloud.from_path(path)
        P = np.asarray(cloud.numpy(('x', 'y', 'z')), dtype=np.float64).reshape(-1, 3)
    except Exception as exc:    # noqa: BLE001 -- pypcd4 raises many kinds on a bad file
        raise bad_file(path, 'not a PCD file', exc) from None
    if len(P) != int(head['POINTS'][0]):
        raise InputFormatError(f"{path}: PCD POINTS {head['POINTS'][0]}, the data has "
                               f'{len(P)} rows (the counts must match the data)')
    return _check_shape(path, P)


def read_points(path: str) -> npt.NDArray[np.float64]:
    """
    Read the points of a ``.npy``, ``.csv``, ``.xyz``, ``.ply`` or ``.pcd`` file.

    Parameters
    ----------
    path : str
        The file; its ending (any case) chooses the reader.

    Returns
    -------
    (n, 3) or (n, 2) float64 array
        Points in the file's frame and units (NaN rows kept).

    Raises
    ------
    InputFormatError
        One line naming the file: unreadable, no points, no x/y/z, a header whose counts do
        not match its data, more rows than the extraction accepts, a missing optional reader
        (naming the extra).

    """
    ext = path.lower().rsplit('.', 1)[-1]
    readers = {'npy': _read_npy, 'ply': _read_ply, 'pcd': _read_pcd,
               'csv': lambda p: _read_text(p, ','), 'xyz': lambda p: _read_text(p, None)}
    if ext not in readers:
        raise InputFormatError(f'{path}: not a point file (expected '
                               f'{", ".join(POINT_EXTENSIONS)})')
    with file_errors(path, 'point file'), quiet(path):
        return readers[ext](path)
