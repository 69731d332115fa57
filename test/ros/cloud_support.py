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
``sensor_msgs/PointCloud2`` messages built byte by byte (``struct``), for the cloud tests.

Independent of the reader under test: each value is packed with ``struct.pack_into`` at its
field's offset, padding bytes are filled with a garbage pattern, rows are padded to
``row_step``.
"""

from __future__ import annotations

import struct

import numpy as np

#: ``struct`` codes of the PointField datatypes.
STRUCT_CODES = {1: 'b', 2: 'B', 3: 'h', 4: 'H', 5: 'i', 6: 'I', 7: 'f', 8: 'd'}
SIZES = {k: struct.calcsize(c) for k, c in STRUCT_CODES.items()}
FLOAT32, FLOAT64, UINT32, UINT16 = 7, 8, 6, 4
#: A byte padding is filled with (never a valid part of a point).
GARBAGE = 0xA7


def build_cloud(values: dict[str, np.ndarray], layout: list[tuple[str, int, int]], *,
                point_step: int, height: int = 1, row_padding: int = 0,
                big_endian: bool = False, frame_id: str = 'camera'):
    """
    Make a ``PointCloud2`` whose field ``name`` (datatype, offset) holds ``values[name]``.

    ``values[name]`` has ``height * width`` entries, row-major; ``layout`` lists
    ``(name, datatype, offset)`` in the order of ``cloud.fields``.
    """
    from sensor_msgs.msg import PointCloud2, PointField
    n = len(next(iter(values.values())))
    assert n % height == 0
    width = n // height
    order = '>' if big_endian else '<'
    row_step = width * point_step + row_padding
    data = bytearray([GARBAGE]) * (row_step * height)
    for i in range(n):
        base = (i // width) * row_step + (i % width) * point_step
        for name, datatype, offset in layout:
            value = values[name][i]
            value = float(value) if datatype in (7, 8) else int(value)
            struct.pack_into(order + STRUCT_CODES[datatype], data, base + offset, value)
    msg = PointCloud2(height=height, width=width, is_bigendian=big_endian,
                      point_step=point_step, row_step=row_step, data=bytes(data),
                      is_dense=False)
    msg.header.frame_id = frame_id
    msg.fields = [PointField(name=name, offset=offset, datatype=datatype, count=1)
                  for name, datatype, offset in layout]
    return msg


def xyz_cloud(points, *, frame_id: str = 'camera', height: int = 1, datatype: int = FLOAT32,
              extra: bool = True, row_padding: int = 0, big_endian: bool = False):
    """
    Make a cloud of (n, 3) ``points`` in a typical camera layout.

    x, y, z of ``datatype`` at 0, s, 2 s; with ``extra``, then 4 bytes of padding and an
    ``rgb`` UINT32 and a ``ring`` UINT16 field (point_step padded to a multiple of 8).
    Vectorised (numpy), for large clouds; :func:`build_cloud` is the byte-by-byte reference.
    """
    from sensor_msgs.msg import PointCloud2, PointField
    P = np.asarray(points, dtype=np.float64)
    n = len(P)
    size = SIZES[datatype]
    order = '>' if big_endian else '<'
    kind = {7: 'f4', 8: 'f8'}[datatype]
    names, formats, offsets = ['x', 'y', 'z'], [order + kind] * 3, [0, size, 2 * size]
    fields = [PointField(name=c, offset=o, datatype=datatype, count=1)
              for c, o in zip(names, offsets)]
    end = 3 * size
    if extra:
        names += ['rgb', 'ring']
        formats += [order + 'u4', order + 'u2']
        offsets += [end + 4, end + 8]
        fields += [PointField(name='rgb', offset=end + 4, datatype=UINT32, count=1),
                   PointField(name='ring', offset=end + 8, datatype=UINT16, count=1)]
        end += 10
    step = -(-end // 8) * 8
    dtype = np.dtype({'names': names, 'formats': formats, 'offsets': offsets, 'itemsize': step})
    arr = np.zeros(n, dtype=dtype)
    for k, c in enumerate('xyz'):
        arr[c] = P[:, k]
    assert n % height == 0
    width = n // height
    rows = np.frombuffer(arr.tobytes(), dtype=np.uint8).reshape(height, width * step)
    if row_padding:
        rows = np.hstack([rows, np.full((height, row_padding), GARBAGE, dtype=np.uint8)])
    msg = PointCloud2(height=height, width=width, is_bigendian=big_endian, point_step=step,
                      row_step=width * step + row_padding, data=rows.tobytes(), is_dense=False)
    msg.header.frame_id = frame_id
    msg.fields = fields
    return msg
