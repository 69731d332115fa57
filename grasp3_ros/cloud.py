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
The x, y, z of a ``sensor_msgs/PointCloud2``, as an (n, 3) float64 array: the cloud path's input.

Any layout is read (organized or not, the eight ``PointField`` datatypes, either byte order,
padding in ``point_step`` and ``row_step``); points with a NaN or infinite coordinate are
skipped. The layout is checked first, without touching the data, and a bad one refused with
one line (:class:`CloudError`). ``sensor_msgs_py`` reads the clouds it reads correctly where
it is installed, a numpy reader the rest (:func:`read_xyz_numpy`). Which and why:
docs/inputs.md, "In the node: PointCloud2".
"""

from __future__ import annotations

import sys
from typing import Any, Literal

from grasp3_core.errors import InputFormatError
from grasp3_core.outline import MAX_INPUT_POINTS
import numpy as np

try:        # a real ROS install has it; PyPI has not
    from sensor_msgs_py import point_cloud2 as _point_cloud2
except ImportError:
    _point_cloud2 = None

__all__ = ['DATATYPES', 'XYZ', 'CloudError', 'check_cloud', 'have_sensor_msgs_py',
           'read_xyz', 'read_xyz_numpy']

#: numpy types of ``sensor_msgs/PointField`` datatypes (INT8 = 1 ... FLOAT64 = 8).
DATATYPES: dict[int, np.dtype] = {
    1: np.dtype(np.int8), 2: np.dtype(np.uint8), 3: np.dtype(np.int16), 4: np.dtype(np.uint16),
    5: np.dtype(np.int32), 6: np.dtype(np.uint32), 7: np.dtype(np.float32),
    8: np.dtype(np.float64)}
#: The fields read, in this order.
XYZ = ('x', 'y', 'z')
_NATIVE_BIG = sys.byteorder == 'big'


class CloudError(InputFormatError):
    """A ``PointCloud2`` the node cannot read (the message is one line for the log)."""


def have_sensor_msgs_py() -> bool:
    """Tell whether ``sensor_msgs_py`` is installed (then :func:`read_xyz` may use it)."""
    return _point_cloud2 is not None


def check_cloud(cloud: Any, max_points: int = MAX_INPUT_POINTS) -> dict[str, tuple[int, np.dtype]]:
    """
    Check a cloud's layout; return ``{'x': (offset, dtype), 'y': ..., 'z': ...}``.

    The dtypes carry the cloud's byte order. Only the header fields and ``len(data)`` are
    looked at (no point is read), so a huge or inconsistent cloud costs nothing.

    Raises
    ------
    CloudError
        Empty, more than ``max_points`` points, missing/duplicate/unknown x, y, z fields, or
        sizes (``point_step``, ``row_step``, ``len(data)``) that do not agree.

    """
    width, height = int(cloud.width), int(cloud.height)
    n = width * height
    if n == 0:
        raise CloudError(f'cloud is empty (width {width}, height {height})')
    if n > max_points:
        raise CloudError(f'cloud has {n} points ({width} x {height}), more than the limit of '
                         f'{max_points} (cloud_point_limit): downsample it first')
    step, row = int(cloud.point_step), int(cloud.row_step)
    order: Literal['<', '>'] = '>' if cloud.is_bigendian else '<'
    found: dict[str, tuple[int, np.dtype]] = {}
    for field in cloud.fields:
        if field.name not in XYZ:
            continue
        if field.name in found:
            raise CloudError(f'cloud has two fields named {field.name}')
        if field.datatype not in DATATYPES:
            raise CloudError(f'cloud field {field.name} has unknown datatype {field.datatype} '
                             '(PointField datatypes are 1 to 8)')
        if field.count != 1:
            raise CloudError(f'cloud field {field.name} has count {field.count}, not 1')
        dtype = DATATYPES[field.datatype].newbyteorder(order)
        if field.offset + dtype.itemsize > step:
            raise CloudError(f'cloud field {field.name} (offset {field.offset}, '
                             f'{dtype.itemsize} bytes) does not fit in point_step {step}')
        found[field.name] = (int(field.offset), dtype)
    missing = [name for name in XYZ if name not in found]
    if missing:
        names = ', '.join(f.name for f in cloud.fields) or 'none'
        raise CloudError(f"cloud has no field {' or '.join(missing)} (its fields: {names})")
    if row < width * step:
        raise CloudError(f'cloud row_step {row} is less than width {width} x point_step {step}')
    if len(cloud.data) != row * height:
        raise CloudError(f'cloud data has {len(cloud.data)} bytes, but row_step {row} x height '
                         f'{height} is {row * height}')
    return found


def read_xyz_numpy(cloud: Any, max_points: int = MAX_INPUT_POINTS) -> np.ndarray:
    """
    Read x, y, z of every point with numpy alone: an (width * height, 3) float64 array.

    Row-major (row ``r``, column ``c`` is row ``r * width + c``); NaN/inf points are kept.
    Each field is a strided view of ``data`` (strides ``row_step`` and ``point_step``, in the
    cloud's byte order), converted to float64.

    Raises
    ------
    CloudError
        See :func:`check_cloud`.

    """
    layout = check_cloud(cloud, max_points)
    height, width = int(cloud.height), int(cloud.width)
    buffer = np.frombuffer(cloud.data, dtype=np.uint8)
    out = np.empty((height * width, 3), dtype=np.float64)
    for k, name in enumerate(XYZ):
        offset, dtype = layout[name]
        view = np.ndarray(shape=(height, width), dtype=dtype, buffer=buffer, offset=offset,
                          strides=(int(cloud.row_step), int(cloud.point_step)))
        out[:, k] = view.reshape(-1)
    return out


def _sensor_msgs_py_reads(cloud: Any, layout: dict[str, tuple[int, np.dtype]]) -> bool:
    """Tell whether sensor_msgs_py reads this cloud correctly and without touching it."""
    if _point_cloud2 is None or bool(cloud.is_bigendian) != _NATIVE_BIG:
        return False
    if int(cloud.row_step) != int(cloud.width) * int(cloud.point_step):
        return False
    if len({layout[name][1] for name in XYZ}) != 1:
        return False
    if not hasattr(_point_cloud2, 'dtype_from_fields'):
        end = max(f.offset + DATATYPES.get(f.datatype, np.dtype(np.uint8)).itemsize * f.count
                  for f in cloud.fields)
        return end == int(cloud.point_step)
    return True


def _read_sensor_msgs_py(cloud: Any) -> np.ndarray:
    assert _point_cloud2 is not None
    try:
        xyz = _point_cloud2.read_points_numpy(cloud, field_names=list(XYZ))
    except AssertionError:
        # Some versions ask every field of the cloud (not just x, y, z) to share one datatype.
        structured = _point_cloud2.read_points(cloud, field_names=list(XYZ))
        xyz = np.column_stack([structured[name] for name in XYZ])
    return np.asarray(xyz, dtype=np.float64).reshape(-1, 3)


def read_xyz(cloud: Any, max_points: int = MAX_INPUT_POINTS, *,
             reader: str = 'auto') -> np.ndarray:
    """
    Return the finite x, y, z points of a ``PointCloud2``: an (m, 3) float64 array.

    Parameters
    ----------
    cloud : sensor_msgs.msg.PointCloud2
        Any layout (see the module docstring); coordinates in ``cloud.header.frame_id``.
    max_points : int
        Most points (``width * height``, NaN ones included) accepted.
    reader : 'auto', 'numpy' or 'sensor_msgs_py'
        ``auto``: sensor_msgs_py where it is installed and reads this cloud correctly, numpy
        otherwise; the other two force one (``sensor_msgs_py`` raises ``ImportError`` when it
        is not installed).

    Returns
    -------
    (m, 3) float64 array
        The points without a NaN or infinite coordinate, in row-major order.

    Raises
    ------
    CloudError
        See :func:`check_cloud`.

    """
    if reader not in ('auto', 'numpy', 'sensor_msgs_py'):
        raise ValueError(f"reader must be 'auto', 'numpy' or 'sensor_msgs_py', got {reader!r}")
    layout = check_cloud(cloud, max_points)
    if reader == 'sensor_msgs_py':
        if _point_cloud2 is None:
            raise ImportError('sensor_msgs_py is not installed')
        points = _read_sensor_msgs_py(cloud)
    elif reader == 'numpy' or not _sensor_msgs_py_reads(cloud, layout):
        points = read_xyz_numpy(cloud, max_points)
    else:
        points = _read_sensor_msgs_py(cloud)
    return points[np.isfinite(points).all(axis=1)]
