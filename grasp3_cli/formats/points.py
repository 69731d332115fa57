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
them), or raises :class:`~grasp3_core.errors.InputFormatError` naming the file and what is
wrong. Columns beyond x, y, z (colour, intensity) are ignored. Layouts: docs/inputs.md.
"""

from __future__ import annotations

from grasp3_core.errors import InputFormatError
import numpy as np
import numpy.typing as npt

from ._extra import require
from ..files import file_errors

__all__ = ['POINT_EXTENSIONS', 'read_points']

#: File name endings read as point clouds (lower case).
POINT_EXTENSIONS = ('.npy', '.csv', '.xyz', '.ply', '.pcd')


def _xyz_of_fields(label: str, data: npt.NDArray, what: str) -> npt.NDArray[np.float64]:
    names = data.dtype.names or ()
    missing = [f for f in 'xyz' if f not in names]
    if missing:
        raise InputFormatError(f"{label}: {what} has no {', '.join(missing)} field "
                               f"(fields: {', '.join(names) or 'none'})")
    return np.column_stack([np.asarray(data[f], dtype=np.float64) for f in 'xyz'])


def _check_shape(label: str, P: npt.NDArray) -> npt.NDArray[np.float64]:
    if P.ndim != 2 or P.shape[1] not in (2, 3):
        raise InputFormatError(f'{label}: expected an (n, 3) or (n, 2) array of points, got '
                               f'shape {tuple(int(k) for k in P.shape)}')
    if len(P) == 0:
        raise InputFormatError(f'{label}: no points')
    if P.dtype.kind not in 'iuf':
        raise InputFormatError(f'{label}: points must be numbers, got dtype {P.dtype}')
    return np.asarray(P, dtype=np.float64)


def _read_npy(path: str) -> npt.NDArray[np.float64]:
    try:
        data = np.load(path, allow_pickle=False)
    except ValueError as exc:
        raise InputFormatError(f'{path}: not a numpy .npy array ({exc})') from None
    if data.dtype.names:
        return _xyz_of_fields(path, data.reshape(-1), 'the structured array')
    return _check_shape(path, data)


def _read_text(path: str, delimiter: str | None) -> npt.NDArray[np.float64]:
    """Whitespace (``.xyz``) or comma (``.csv``) columns; ``#`` comments; one header line."""
    with open(path, encoding='utf-8', errors='replace') as fh:
        lines = [ln for ln in fh if ln.strip() and not ln.lstrip().startswith('#')]
    if not lines:
        raise InputFormatError(f'{path}: no points')
    rows = []
    for k, line in enumerate(lines):
        fields = line.split(delimiter) if delimiter else line.split()
        try:
            rows.append([float(f) for f in fields[:3]])
        except ValueError:
            if k == 0:
                continue        # a header line (x,y,z)
            raise InputFormatError(f'{path}: line {k + 1} is not numbers: '
                                   f'{line.strip()[:60]!r}') from None
    if not rows:
        raise InputFormatError(f'{path}: no points')
    width = {len(r) for r in rows}
    if len(width) != 1 or width.pop() not in (2, 3):
        raise InputFormatError(f'{path}: every row needs x, y and optionally z (2 or 3 columns)')
    return _check_shape(path, np.array(rows, dtype=np.float64))


def _read_ply(path: str) -> npt.NDArray[np.float64]:
    plyfile = require('plyfile', path, '.ply files')
    try:
        data = plyfile.PlyData.read(path)
    except (plyfile.PlyParseError, plyfile.PlyHeaderParseError, ValueError, EOFError,
            UnicodeDecodeError) as exc:
        raise InputFormatError(f'{path}: not a PLY file ({exc})') from None
    if 'vertex' not in data:
        raise InputFormatError(f'{path}: the PLY file has no vertex element')
    return _check_shape(path, _xyz_of_fields(path, data['vertex'].data, 'the vertex element'))


def _read_pcd(path: str) -> npt.NDArray[np.float64]:
    pypcd4 = require('pypcd4', path, '.pcd files')
    try:
        cloud = pypcd4.PointCloud.from_path(path)
        names = tuple(cloud.fields)
        missing = [f for f in 'xyz' if f not in names]
        if missing:
            raise InputFormatError(f"{path}: the PCD file has no {', '.join(missing)} field "
                                   f"(fields: {', '.join(names)})")
        P = np.asarray(cloud.numpy(('x', 'y', 'z')), dtype=np.float64)
    except InputFormatError:
        raise
    except Exception as exc:    # noqa: BLE001 -- pypcd4 raises many kinds on a bad file
        raise InputFormatError(f'{path}: not a PCD file ({type(exc).__name__}: {exc})') \
            from None
    return _check_shape(path, P.reshape(-1, 3))


def read_points(path: str) -> npt.NDArray[np.float64]:
    """
    Read the points of a ``.npy``, ``.csv``, ``.xyz``, ``.ply`` or ``.pcd`` file.

    Returns
    -------
    (n, 3) or (n, 2) float64 array
        Points in the file's frame and units (NaN rows kept).

    Raises
    ------
    InputFormatError
        Unreadable file, no points, no x/y/z, a missing optional reader (naming the extra).

    """
    ext = path.lower().rsplit('.', 1)[-1]
    with file_errors(path, 'point file'):
        if ext == 'npy':
            return _read_npy(path)
        if ext in ('csv', 'xyz'):
            return _read_text(path, ',' if ext == 'csv' else None)
        if ext == 'ply':
            return _read_ply(path)
        if ext == 'pcd':
            return _read_pcd(path)
    raise InputFormatError(f'{path}: not a point file (expected {", ".join(POINT_EXTENSIONS)})')
