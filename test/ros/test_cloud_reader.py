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
grasp3_ros.cloud: x, y, z of PointCloud2 messages of every layout, exactly (no node).

Clouds are built byte by byte (cloud_support.build_cloud, ``struct``) with known values; the
reader must give exactly those points, NaN/inf points skipped, and refuse bad clouds with one
line. Where sensor_msgs_py is installed, it and the numpy reader are compared on every layout.
"""

import array
import math

from cloud_support import build_cloud, FLOAT32, FLOAT64, SIZES, xyz_cloud
from grasp3_core import Grasp3Error
from grasp3_ros import cloud as cloud_module
from grasp3_ros.cloud import check_cloud, CloudError, have_sensor_msgs_py, read_xyz, \
    read_xyz_numpy
from hypothesis import given, settings, strategies as st
import numpy as np
import pytest

#: Value ranges that every datatype holds exactly: integers in range, float32-exact floats.
RANGES = {1: (-128, 127), 2: (0, 255), 3: (-32768, 32767), 4: (0, 65535),
          5: (-2**31, 2**31 - 1), 6: (0, 2**32 - 1)}


def values_of(datatype, n, rng):
    """Draw ``n`` values that ``datatype`` holds exactly."""
    if datatype in RANGES:
        lo, hi = RANGES[datatype]
        v = rng.integers(lo, hi, n, endpoint=True, dtype=np.int64).astype(np.float64)
        v[:2] = [lo, hi][:n]
        return v
    v = rng.normal(0.0, 3.0, n)
    return v.astype(np.float32).astype(np.float64) if datatype == FLOAT32 else v


def xyz_values(datatypes, n, seed=0):
    rng = np.random.default_rng(seed)
    return {c: values_of(d, n, rng) for c, d in zip('xyz', datatypes)}


def expected(values):
    return np.column_stack([values[c] for c in 'xyz'])


def readers():
    """List the readers to check: numpy always, auto, sensor_msgs_py when installed."""
    return ['numpy', 'auto'] + (['sensor_msgs_py'] if have_sensor_msgs_py() else [])


def copy_of(cloud):
    """Copy a cloud, data buffer included (sensor_msgs_py may swap a buffer in place)."""
    from sensor_msgs.msg import PointCloud2
    return PointCloud2(header=cloud.header, height=cloud.height, width=cloud.width,
                       fields=list(cloud.fields), is_bigendian=cloud.is_bigendian,
                       point_step=cloud.point_step, row_step=cloud.row_step,
                       data=bytes(cloud.data), is_dense=cloud.is_dense)


@pytest.mark.parametrize('big_endian', [False, True], ids=['little', 'big'])
@pytest.mark.parametrize('datatype', range(1, 9))
def test_every_datatype_and_byte_order_is_read_exactly(datatype, big_endian):
    size = SIZES[datatype]
    n = 37
    values = xyz_values([datatype] * 3, n, seed=datatype)
    values['intensity'] = np.arange(n, dtype=np.float64)
    # x, y, z not in order, another field between them, padding inside and at the end.
    layout = [('z', datatype, 0), ('intensity', FLOAT32, size + 1), ('x', datatype, size + 6),
              ('y', datatype, 2 * size + 7)]
    cloud = build_cloud(values, layout, point_step=3 * size + 7 + 5, big_endian=big_endian)
    for reader in ('numpy', 'auto'):
        P = read_xyz(copy_of(cloud), reader=reader)
        assert P.dtype == np.float64 and P.shape == (n, 3)
        assert np.array_equal(P, expected(values)), reader
    assert np.array_equal(read_xyz_numpy(cloud), expected(values))


def test_mixed_datatypes_are_read_exactly():
    values = xyz_values([FLOAT64, FLOAT32, 3], 50, seed=4)
    cloud = build_cloud(values, [('x', FLOAT64, 0), ('y', FLOAT32, 8), ('z', 3, 12)],
                        point_step=16)
    assert np.array_equal(read_xyz(cloud), expected(values))


@pytest.mark.parametrize('big_endian', [False, True], ids=['little', 'big'])
def test_organized_cloud_with_row_padding_is_read_row_major(big_endian):
    height, width = 4, 6
    values = xyz_values([FLOAT32] * 3, height * width, seed=7)
    cloud = build_cloud(values, [('x', FLOAT32, 0), ('y', FLOAT32, 4), ('z', FLOAT32, 8)],
                        point_step=16, height=height, row_padding=13, big_endian=big_endian)
    assert (cloud.height, cloud.width, cloud.row_step) == (height, width, 6 * 16 + 13)
    for reader in ('numpy', 'auto'):
        assert np.array_equal(read_xyz(copy_of(cloud), reader=reader), expected(values))


def test_nan_and_inf_points_are_skipped_and_order_kept():
    height, width = 3, 5
    values = xyz_values([FLOAT32] * 3, height * width, seed=9)
    bad = {1: ('x', math.nan), 4: ('z', math.nan), 7: ('y', math.inf), 11: ('x', -math.inf)}
    for i, (c, v) in bad.items():
        values[c][i] = v
    for i in (12, 13):          # whole points missing, as a depth camera sends them
        for c in 'xyz':
            values[c][i] = math.nan
    cloud = build_cloud(values, [('x', FLOAT32, 0), ('y', FLOAT32, 4), ('z', FLOAT32, 8)],
                        point_step=16, height=height, row_padding=4)
    keep = [i for i in range(height * width) if i not in bad and i not in (12, 13)]
    for reader in readers():
        P = read_xyz(copy_of(cloud), reader=reader)
        assert np.array_equal(P, expected(values)[keep]), reader
    assert (~np.isfinite(read_xyz_numpy(cloud))).any(axis=1).sum() == 6   # the raw reader: kept


def test_a_deserialized_message_is_read_the_same():
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import PointCloud2
    values = xyz_values([FLOAT64] * 3, 20, seed=3)
    cloud = build_cloud(values, [('x', FLOAT64, 0), ('y', FLOAT64, 8), ('z', FLOAT64, 16)],
                        point_step=32, height=2, row_padding=8, big_endian=True)
    received = deserialize_message(serialize_message(cloud), PointCloud2)
    assert isinstance(received.data, array.array)
    assert np.array_equal(read_xyz(received), expected(values))
    assert np.array_equal(read_xyz(received), expected(values))      # data left untouched


def test_the_vectorised_test_cloud_equals_the_byte_by_byte_one():
    P = np.random.default_rng(1).normal(size=(40, 3)).astype(np.float32).astype(np.float64)
    for big in (False, True):
        assert np.array_equal(read_xyz(xyz_cloud(P, height=4, row_padding=3,
                                                 big_endian=big)), P)
        assert np.array_equal(read_xyz(xyz_cloud(P, datatype=FLOAT64, extra=False)), P)


DATATYPE = st.integers(1, 8)


@st.composite
def layouts(draw):
    """Draw a layout: x/y/z and 0-3 other fields in any order, any padding and byte order."""
    names = ['x', 'y', 'z'] + [f'extra{i}' for i in range(draw(st.integers(0, 3)))]
    names = draw(st.permutations(names))
    layout, offset = [], 0
    for name in names:
        datatype = draw(DATATYPE)
        offset += draw(st.integers(0, 5))           # padding before the field
        layout.append((name, datatype, offset))
        offset += SIZES[datatype]
    step = offset + draw(st.integers(0, 9))         # trailing padding
    height = draw(st.integers(1, 4))
    width = draw(st.integers(1, 6))
    return (layout, step, height, width, draw(st.integers(0, 11)), draw(st.booleans()),
            draw(st.integers(0, 2**32 - 1)))


@settings(max_examples=150, deadline=None)
@given(layouts())
def test_random_layouts_are_read_exactly(case):
    layout, step, height, width, row_padding, big, seed = case
    rng = np.random.default_rng(seed)
    values = {name: values_of(datatype, height * width, rng) for name, datatype, _ in layout}
    cloud = build_cloud(values, layout, point_step=step, height=height,
                        row_padding=row_padding, big_endian=big)
    want = expected(values)
    for reader in readers():
        assert np.array_equal(read_xyz(copy_of(cloud), reader=reader), want), reader


@pytest.mark.skipif(not have_sensor_msgs_py(), reason='sensor_msgs_py is not installed '
                    '(not on PyPI; a real ROS install has it)')
@pytest.mark.parametrize('datatype', [FLOAT32, FLOAT64])
@pytest.mark.parametrize('extra', [False, True])
def test_sensor_msgs_py_and_the_numpy_reader_agree(datatype, extra):
    P = np.random.default_rng(datatype).normal(size=(600, 3))
    P[::17] = np.nan
    for height in (1, 20):
        cloud = xyz_cloud(P, datatype=datatype, extra=extra, height=height)
        ours = read_xyz(copy_of(cloud), reader='numpy')
        theirs = read_xyz(copy_of(cloud), reader='sensor_msgs_py')
        assert np.array_equal(ours, theirs)


class _FakeSensorMsgsPy:
    """Stands in for sensor_msgs_py.point_cloud2 to see which clouds are sent to it."""

    def __init__(self):
        self.calls = 0

    def dtype_from_fields(self, *args, **kwargs):     # a version with point_step support
        raise NotImplementedError

    def read_points_numpy(self, cloud, field_names=None):
        self.calls += 1
        assert field_names == ['x', 'y', 'z']
        return read_xyz_numpy(cloud)


def test_auto_uses_sensor_msgs_py_only_for_clouds_it_reads_correctly(monkeypatch):
    fake = _FakeSensorMsgsPy()
    monkeypatch.setattr(cloud_module, '_point_cloud2', fake)
    P = np.arange(24.0).reshape(8, 3)
    native_big = cloud_module._NATIVE_BIG
    cases = [
        (xyz_cloud(P, big_endian=native_big), True),                    # the common layout
        (xyz_cloud(P, height=2, big_endian=native_big), True),          # organized, no padding
        (xyz_cloud(P, height=2, row_padding=4, big_endian=native_big), False),   # row padding
        (xyz_cloud(P, big_endian=not native_big), False),               # foreign byte order
        (build_cloud(xyz_values([FLOAT64, FLOAT32, FLOAT32], 8),
                     [('x', FLOAT64, 0), ('y', FLOAT32, 8), ('z', FLOAT32, 12)],
                     point_step=16, big_endian=native_big), False),     # mixed datatypes
    ]
    for cloud, used in cases:
        before = fake.calls
        read_xyz(cloud)
        assert (fake.calls > before) == used


def header_cloud(**changes):
    """Make a good 2 x 3 cloud of float32 x, y, z (point_step 12), then apply ``changes``."""
    from sensor_msgs.msg import PointField
    cloud = build_cloud(xyz_values([FLOAT32] * 3, 6),
                        [('x', FLOAT32, 0), ('y', FLOAT32, 4), ('z', FLOAT32, 8)],
                        point_step=12, height=2)
    for key, value in changes.items():
        if key == 'fields':
            value = [PointField(name=n, offset=o, datatype=d, count=c) for n, o, d, c in value]
        setattr(cloud, key, value)
    return cloud


XYZ_FIELDS = [('x', 0, FLOAT32, 1), ('y', 4, FLOAT32, 1), ('z', 8, FLOAT32, 1)]


@pytest.mark.parametrize('changes, message', [
    ({'width': 0, 'data': b''}, 'cloud is empty (width 0, height 2)'),
    ({'width': 3_000_000, 'data': b''},
     'cloud has 6000000 points (3000000 x 2), more than the limit of 1000000 '
     '(cloud_point_limit): downsample it first'),
    ({'data': bytes(71)}, 'cloud data has 71 bytes, but row_step 36 x height 2 is 72'),
    ({'data': bytes(80)}, 'cloud data has 80 bytes, but row_step 36 x height 2 is 72'),
    ({'row_step': 30, 'data': bytes(60)}, 'cloud row_step 30 is less than width 3 x '
     'point_step 12'),
    ({'fields': XYZ_FIELDS[:2] + [('rgb', 8, 6, 1)]},
     'cloud has no field z (its fields: x, y, rgb)'),
    ({'fields': []}, 'cloud has no field x or y or z (its fields: none)'),
    ({'fields': XYZ_FIELDS + [('x', 0, FLOAT32, 1)]}, 'cloud has two fields named x'),
    ({'fields': XYZ_FIELDS[:2] + [('z', 8, 9, 1)]},
     'cloud field z has unknown datatype 9 (PointField datatypes are 1 to 8)'),
    ({'fields': XYZ_FIELDS[:2] + [('z', 8, FLOAT32, 3)]}, 'cloud field z has count 3, not 1'),
    ({'fields': XYZ_FIELDS[:2] + [('z', 10, FLOAT32, 1)]},
     'cloud field z (offset 10, 4 bytes) does not fit in point_step 12'),
])
def test_bad_clouds_are_refused_with_one_line(changes, message):
    cloud = header_cloud(**changes)
    for reader in readers():
        with pytest.raises(CloudError) as info:
            read_xyz(cloud, 1_000_000, reader=reader)
        assert str(info.value) == message
    assert isinstance(info.value, Grasp3Error) and '\n' not in message


def test_the_point_limit_is_checked_before_any_data_is_read():
    cloud = header_cloud(width=10**9, height=10**9, data=b'')     # 10^18 points declared
    with pytest.raises(CloudError, match='more than the limit of 20000000'):
        check_cloud(cloud)
    assert check_cloud(header_cloud())['z'][0] == 8
