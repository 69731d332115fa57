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
The grasp3 node's parameters: declarations with descriptors and ranges, and their checks.

Every value is checked when it is set: at run time ``ros2 param set`` prints the reason and
the old value stays; at start-up the node prints one line (``grasp3_node: error: ...``) and
exits with status 2. Types are strict. ``workers``, ``quick_workers`` and ``cloud_enabled``
are start-up only; any other change applies from the next plan. The defaults equal
``config/grasp3.yaml``; docs/ros.md, "Parameters", has the table and the rules that tie values.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
import os
from typing import Any

from grasp3_core import (ALGORITHMS, DEFAULT_ALGORITHM, DEFAULT_MAX_GRASPS, FixtureOptions,
                         Grasp3Error, GripperOptions, HANDS)
from grasp3_core.catalogue.budget import MIN_COVERAGE, MIN_INLIERS
from grasp3_core.fixtures import check_fixture_options
from grasp3_core.outline import DEFAULT_MAX_POINTS, MAX_INPUT_POINTS
from grasp3_core.split import SPLIT_KINDS
from grasp3_core.split import SPLIT_MIN_SIZE
from grasp3_core.tolerances import FIXTURE_PLATE_MAX
from grasp3_ros.known_parts import catalogue_info
from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                SetParametersResult)
from rclpy.parameter import Parameter

__all__ = ['CLOUD_HULLS', 'DEFAULTS', 'FIXTURE_PARAMETERS', 'GRIPPER_RANGES', 'LIMITS',
           'MIN_WORKER_MEMORY_MB', 'NOISE_RANGE', 'ParameterError', 'READ_ONLY', 'Settings',
           'catalogue_path', 'catalogue_problem', 'check_parameters', 'declare_parameters',
           'problem_of', 'range_problem', 'settings_of']

#: Smallest ``worker_memory_mb``: an idle worker with its imports takes about 53 MiB of
#: ``VmData`` (what RLIMIT_DATA counts), 86 MiB after a plan with keep-outs and friction
#: (measured with ``grasp3_core.runner.worker_info``, docs/ros.md); 256 leaves room to plan.
MIN_WORKER_MEMORY_MB = 256

#: The gripper defaults are the core's (one home: grasp3_core.GripperOptions).
_GRIPPER = GripperOptions()
_FIXTURE = FixtureOptions()

#: Default value of each parameter (as in config/grasp3.yaml).
DEFAULTS: dict[str, Any] = {
    'algorithm': DEFAULT_ALGORITHM,
    'max_vertices': 1000,       # below the core's limit: a node should answer in seconds
    'planarity_tolerance': 1e-3,
    'marker_scale': 0.005,
    'publish_markers': True,
    'workers': 2,
    'plan_timeout': 10.0,
    'worker_memory_mb': 2048,
    'max_grasps': DEFAULT_MAX_GRASPS,
    # The queues (docs/ros.md, "Queues").
    'queue_limit': 8,
    'quick_workers': 1,
    'split_plans': False,       # measured a loss here: docs/anytime.md, "Split plans in the node"
    'split_min_size': [SPLIT_MIN_SIZE[k] for k in SPLIT_KINDS],
    # The cloud path (docs/ros.md, "Point clouds").
    'cloud_enabled': False,
    'cloud_plane': [0.0, 0.0, 0.0, 0.0],     # all zero: fit the table in the cloud
    'cloud_noise': 0.0,                      # 0: estimated from the cloud
    'cloud_hull': 'concave',
    'cloud_max_points': DEFAULT_MAX_POINTS,
    'cloud_point_limit': 1_000_000,
    # The plan_gripper_grasp service's defaults (docs/ros.md, "Grippers").
    'gripper_hand': _GRIPPER.hand,
    'gripper_mu': _GRIPPER.mu,
    'gripper_finger_radius': _GRIPPER.finger_radius,
    'gripper_min_opening': _GRIPPER.min_opening,
    'gripper_max_opening': _GRIPPER.max_opening,
    'gripper_min_radius': _GRIPPER.min_radius,
    'gripper_max_radius': _GRIPPER.max_radius,
    # The plan_fingers service's defaults (docs/ros.md, "Services").
    'fingers_m': 4,
    'fingers_spacing': 0.0,                  # 0: a request names spacing or candidates
    # The plan_fixture service's defaults: the core's FixtureOptions.
    'fixture_pitch': _FIXTURE.pitch,
    'fixture_pin_radius': _FIXTURE.pin_radius,
    'fixture_plate': [int(v) for v in _FIXTURE.plate],
    'fixture_clamp_travel': _FIXTURE.clamp_travel,
    'fixture_clamp_radius': _FIXTURE.clamp_radius,
    # Known parts: the locate_part service (docs/ros.md, "Known parts").
    'catalogue': '',                         # '': none (locate_part says how to set it)
    'catalogue_noise': 0.0,                  # 0: estimated from the fit
    'catalogue_min_noise': 0.0,
    'catalogue_max_noise': 0.0,              # 0: 1 % of the model's diameter
    'catalogue_min_inliers': MIN_INLIERS,
    'catalogue_min_coverage': MIN_COVERAGE,
    'catalogue_plan_unknown': False,
}

FIXTURE_PARAMETERS = ('fixture_pitch', 'fixture_pin_radius', 'fixture_plate',
                      'fixture_clamp_travel', 'fixture_clamp_radius')

#: Pairs of gripper parameters (minimum, maximum): the minimum may not exceed the maximum.
GRIPPER_RANGES = (('gripper_min_opening', 'gripper_max_opening'),
                  ('gripper_min_radius', 'gripper_max_radius'))
#: The floor and the cap of a locate's estimated noise (a cap of 0: the core's default).
NOISE_RANGE = ('catalogue_min_noise', 'catalogue_max_noise')

#: Hull types of ``cloud_hull`` (:func:`grasp3_core.extract_outline`'s ``hull``).
CLOUD_HULLS = ('concave', 'convex')

#: Closed ranges of the numeric parameters.
LIMITS: dict[str, tuple[Any, Any]] = {
    'max_vertices': (3, 100_000),
    'planarity_tolerance': (0.0, 1.0),
    'marker_scale': (1e-4, 1.0),
    'workers': (1, 16),
    'plan_timeout': (0.01, 3600.0),
    'worker_memory_mb': (MIN_WORKER_MEMORY_MB, 1_048_576),
    'max_grasps': (1, 100_000),
    'queue_limit': (1, 32),
    'quick_workers': (0, 4),
    'cloud_noise': (0.0, 1.0),
    'cloud_max_points': (100, 1_000_000),
    'cloud_point_limit': (3, MAX_INPUT_POINTS),
    # mu > 0 (grippers need friction); lengths [m]: a maximum opening or radius is > 0.
    'gripper_mu': (1e-3, 10.0),
    'gripper_finger_radius': (0.0, 1.0),
    'gripper_min_opening': (0.0, 10.0),
    'gripper_max_opening': (1e-4, 10.0),
    'gripper_min_radius': (0.0, 10.0),
    'gripper_max_radius': (1e-4, 10.0),
    'fingers_m': (4, 6),
    'fingers_spacing': (0.0, 1.0),
    # Lengths [m]; pin, clamp and pitch must also agree (check_fixture_options).
    'fixture_pitch': (1e-4, 10.0),
    'fixture_pin_radius': (1e-5, 1.0),
    'fixture_clamp_travel': (0.0, 10.0),
    'fixture_clamp_radius': (1e-5, 1.0),
    # Lengths [m] (0: estimated, no floor, the default cap) and fractions.
    'catalogue_noise': (0.0, 1.0),
    'catalogue_min_noise': (0.0, 1.0),
    'catalogue_max_noise': (0.0, 1.0),
    'catalogue_min_inliers': (0.0, 1.0),
    'catalogue_min_coverage': (0.0, 1.0),
}

#: Parameters fixed at start-up (read only).
READ_ONLY = frozenset({'workers', 'quick_workers', 'cloud_enabled'})

_DESCRIPTIONS = {
    'algorithm': "solver: 'sweep' (the paper's O(n^2 log n) arrangement sweep), 'brute' (the "
                 "O(n^3) reference) or 'walk' (the sweep's walk in pure Python, the compiled "
                 "walk's reference); all exact",
    'max_vertices': 'polygons with more points are refused',
    'planarity_tolerance': 'largest distance [m] of a polygon point from the fitted plane',
    'marker_scale': 'arrow shaft diameter [m] of grasp_markers; other sizes follow it',
    'publish_markers': 'publish visualization markers on grasp_markers',
    'workers': 'worker processes, hence plans running at once (start-up only)',
    'plan_timeout': 'seconds a plan may run in its worker before it is stopped and answered '
                    '"timed out"',
    'worker_memory_mb': ('memory limit of a worker process [MiB] (RLIMIT_DATA); a plan past it '
                         'is answered "ran out of memory"'),
    'max_grasps': 'most grasps one top_k / all_optimal listing returns; a longer one is cut '
                  'and the message says "truncated"',
    'queue_limit': 'plans of one kind (a service and its action, or a topic) that may wait '
                   'for a worker; one more is answered "busy: N plans queued" at once',
    'quick_workers': 'worker processes reserved for quick plans (small three-finger plans), '
                     'beside workers; 0: none (start-up only)',
    'split_plans': 'run a large gripper, fingers or fixture plan as pieces on the idle workers '
                   '(more than one, nothing waiting), merged into the same answer; false: '
                   'every plan in one worker',
    'split_min_size': 'least size [gripper vertices, finger candidates, fixture vertices^3 x '
                      'plate holes / 1000] of a request split by split_plans; 0: never that '
                      'kind',
    'cloud_enabled': 'subscribe to cloud (sensor_msgs/PointCloud2) and publish outline '
                     '(start-up only)',
    'cloud_plane': 'support plane [a, b, c, d] (a x + b y + c z + d = 0, cloud frame) of clouds '
                   'of the object alone; all zero: fit the table in the cloud (RANSAC)',
    'cloud_noise': 'noise standard deviation of the cloud points [m]; 0: estimated',
    'cloud_hull': "outline hull: 'concave' (the silhouette) or 'convex'",
    'cloud_max_points': 'most points the outline extraction keeps (grid downsampling above)',
    'cloud_point_limit': 'clouds with more points (width x height) are refused',
    'gripper_hand': "plan_gripper_grasp's default hand: 'parallel' (two jaws) or 'three-jaw' "
                    '(a centric three-jaw gripper)',
    'gripper_mu': "plan_gripper_grasp's default Coulomb friction of the fingertips (> 0)",
    'gripper_finger_radius': "plan_gripper_grasp's default fingertip disk radius [m]; 0: point "
                             'fingertips',
    'gripper_min_opening': "plan_gripper_grasp's default smallest parallel-jaw opening [m]",
    'gripper_max_opening': "plan_gripper_grasp's default largest parallel-jaw opening [m]; the "
                           'jaws start this far apart',
    'gripper_min_radius': "plan_gripper_grasp's default smallest three-jaw radius [m]",
    'gripper_max_radius': "plan_gripper_grasp's default largest three-jaw radius [m]; the tips "
                          'start there',
    'fingers_m': "plan_fingers' default number of fingers (4, 5 or 6), for m 0",
    'fingers_spacing': "plan_fingers' default candidate spacing [m], for spacing 0 without "
                       'candidates; 0: such a request is refused',
    'fixture_pitch': "plan_fixture's default hole spacing of the plate [m]",
    'fixture_pin_radius': "plan_fixture's default locator pin and plunger tip radius [m]; "
                          'below half the pitch',
    'fixture_plate': "plan_fixture's default plate size in holes [W, H] (columns along x, "
                     'rows along y)',
    'fixture_clamp_travel': "plan_fixture's default plunger travel [m]",
    'fixture_clamp_radius': "plan_fixture's default clamp body radius [m]; between the pin "
                            'radius and pitch - pin radius',
    'catalogue': 'the catalogue file of locate_part (grasp3 catalogue build --output FILE), '
                 "read and checked when set; '': none",
    'catalogue_noise': "locate_part's outline noise [m] when the request's is 0; 0: estimated "
                       'from the fit',
    'catalogue_min_noise': 'floor of the estimated outline noise [m] (a cloud outline: at least '
                           'its point noise)',
    'catalogue_max_noise': 'cap of the estimated outline noise [m]; 0: 1 % of the model '
                           'diameter',
    'catalogue_min_inliers': 'a model fits when at least this fraction of the observed outline '
                             'lies within the tolerance of it (and catalogue_min_coverage)',
    'catalogue_min_coverage': 'a model fits when at least this fraction of its outline lies '
                              'within the tolerance of the observation',
    'catalogue_plan_unknown': 'when no model fits, plan every stored hand on the observed '
                              'outline (also when a request asks)',
}

_TYPE_NAMES = {
    Parameter.Type.BOOL: 'bool', Parameter.Type.INTEGER: 'integer',
    Parameter.Type.DOUBLE: 'double', Parameter.Type.STRING: 'string',
    Parameter.Type.BYTE_ARRAY: 'byte array', Parameter.Type.BOOL_ARRAY: 'bool array',
    Parameter.Type.INTEGER_ARRAY: 'integer array', Parameter.Type.DOUBLE_ARRAY: 'double array',
    Parameter.Type.STRING_ARRAY: 'string array', Parameter.Type.NOT_SET: 'unset',
}


class ParameterError(ValueError):
    """A start-up parameter value the node refuses (the message is the one line it prints)."""


@dataclass(frozen=True)
class Settings:
    """A consistent snapshot of the parameters, read once per plan."""

    algorithm: str
    max_vertices: int
    planarity_tolerance: float
    marker_scale: float
    publish_markers: bool
    workers: int
    plan_timeout: float
    worker_memory_mb: int
    max_grasps: int
    queue_limit: int
    quick_workers: int
    split_plans: bool
    split_min_size: tuple[int, ...]
    cloud_enabled: bool
    cloud_plane: tuple[float, ...]
    cloud_noise: float
    cloud_hull: str
    cloud_max_points: int
    cloud_point_limit: int
    gripper_hand: str
    gripper_mu: float
    gripper_finger_radius: float
    gripper_min_opening: float
    gripper_max_opening: float
    gripper_min_radius: float
    gripper_max_radius: float
    fingers_m: int
    fingers_spacing: float
    fixture_pitch: float
    fixture_pin_radius: float
    fixture_plate: tuple[int, ...]
    fixture_clamp_travel: float
    fixture_clamp_radius: float
    catalogue: str
    catalogue_noise: float
    catalogue_min_noise: float
    catalogue_max_noise: float
    catalogue_min_inliers: float
    catalogue_min_coverage: float
    catalogue_plan_unknown: bool


def _descriptor(name: str) -> ParameterDescriptor:
    d = ParameterDescriptor(description=_DESCRIPTIONS[name], read_only=name in READ_ONLY)
    if name == 'algorithm':
        d.additional_constraints = f"one of: {', '.join(ALGORITHMS)}"
    elif name == 'cloud_hull':
        d.additional_constraints = f"one of: {', '.join(CLOUD_HULLS)}"
    elif name == 'gripper_hand':
        d.additional_constraints = f"one of: {', '.join(HANDS)}"
    elif name == 'cloud_plane':
        d.additional_constraints = ('4 finite numbers, [0, 0, 0, 0] or with (a, b, c) not all '
                                    'zero')
    elif name == 'fixture_plate':
        d.additional_constraints = f'2 whole numbers [W, H], each in [2, {FIXTURE_PLATE_MAX}]'
    elif name == 'split_min_size':
        d.additional_constraints = '3 whole numbers >= 0 [gripper, fingers, fixture]'
    elif name in LIMITS:
        lo, hi = LIMITS[name]
        if isinstance(DEFAULTS[name], int):
            d.integer_range = [IntegerRange(from_value=lo, to_value=hi, step=1)]
        else:
            d.floating_point_range = [FloatingPointRange(from_value=lo, to_value=hi, step=0.0)]
    return d


def _plain(value: Any) -> str:
    """Write a value as a user would: plain numbers, quoted strings, true/false."""
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, float):
        return f'{value:g}' if abs(value) < 1e16 else repr(value)
    if isinstance(value, (list, tuple)) or hasattr(value, 'tolist'):
        items = value.tolist() if hasattr(value, 'tolist') else value
        return '[' + ', '.join(_plain(v) for v in items) + ']'
    return str(value)


def _type_of(value: Any) -> Parameter.Type:
    return Parameter.Type.from_parameter_value(value)


def problem_of(name: str, value: Any) -> str | None:
    """Say what is wrong with ``value`` for parameter ``name``, or None when it is valid."""
    if name not in DEFAULTS:
        return None
    want = _type_of(DEFAULTS[name])
    got = _type_of(value)
    if got != want:
        article = 'an' if _TYPE_NAMES[want][0] in 'aeiou' else 'a'
        return (f'parameter {name} must be {article} {_TYPE_NAMES[want]}, '
                f'got {_TYPE_NAMES[got]} {_plain(value)}')
    if name == 'algorithm' and value not in ALGORITHMS:
        return f"parameter algorithm must be one of {', '.join(ALGORITHMS)}, got {value!r}"
    if name == 'cloud_hull' and value not in CLOUD_HULLS:
        return f"parameter cloud_hull must be one of {', '.join(CLOUD_HULLS)}, got {value!r}"
    if name == 'gripper_hand' and value not in HANDS:
        return f"parameter gripper_hand must be one of {', '.join(HANDS)}, got {value!r}"
    if name == 'cloud_plane':
        plane = [float(v) for v in value]
        if (len(plane) != 4 or not all(math.isfinite(v) for v in plane)
                or (any(plane) and not any(plane[:3]))):
            return ('parameter cloud_plane must be 4 finite numbers [a, b, c, d] with (a, b, c) '
                    f'not all zero, or all zero (fit the table), got {_plain(value)}')
    if name == 'fixture_plate' and (len(value) != 2 or not all(
            2 <= v <= FIXTURE_PLATE_MAX for v in value)):
        return (f'parameter fixture_plate must be 2 whole numbers [W, H], each in '
                f'[2, {FIXTURE_PLATE_MAX}], got {_plain(value)}')
    if name == 'split_min_size' and (len(value) != 3 or not all(v >= 0 for v in value)):
        return ('parameter split_min_size must be 3 whole numbers >= 0 [gripper, fingers, '
                f'fixture], got {_plain(value)}')
    if name in LIMITS:
        lo, hi = LIMITS[name]
        if not lo <= value <= hi:
            return f'parameter {name} must be in [{_plain(lo)}, {_plain(hi)}], got {_plain(value)}'
    return None


def range_problem(values: dict[str, Any]) -> str | None:
    """
    Say which values (name -> value) disagree, or None.

    A gripper minimum above its maximum, or ``fixture_*`` values the core refuses together
    (:func:`grasp3_core.fixtures.check_fixture_options`: the pin radius below half the pitch,
    the clamp radius between the pin radius and pitch - pin radius).
    """
    for lo, hi in GRIPPER_RANGES:
        if lo in values and hi in values and values[lo] > values[hi]:
            return (f'parameter {lo} ({_plain(values[lo])}) must not exceed {hi} '
                    f'({_plain(values[hi])})')
    lo, hi = NOISE_RANGE
    if lo in values and values.get(hi, 0.0) > 0.0 and values[lo] > values[hi]:
        return (f'parameter {lo} ({_plain(values[lo])}) must not exceed {hi} '
                f'({_plain(values[hi])}) unless that is 0 (the default cap)')
    if all(name in values for name in FIXTURE_PARAMETERS):
        plate = [int(v) for v in values['fixture_plate']] + [0, 0]
        try:
            check_fixture_options(FixtureOptions(
                pitch=values['fixture_pitch'], pin_radius=values['fixture_pin_radius'],
                plate=(plate[0], plate[1]),
                clamp_travel=values['fixture_clamp_travel'],
                clamp_radius=values['fixture_clamp_radius']))
        except Grasp3Error as exc:
            return f'parameters fixture_*: {exc}'
    return None


def check_parameters(parameters: list[Parameter],
                     current: dict[str, Any] | None = None) -> SetParametersResult:
    """
    Accept or refuse a set of parameter changes (``rclpy.Parameter`` objects).

    rclpy itself enforces the declared types, ranges and read-only flags; this adds what a
    descriptor cannot say (the algorithm and hand names, a gripper minimum not above its
    maximum: ``current`` holds the other values, name -> value) and repeats the rest so the
    check holds on its own.
    """
    for p in parameters:
        problem = problem_of(p.name, p.value)
        if problem is not None:
            return SetParametersResult(successful=False, reason=problem)
    problem = range_problem({**(current or {}), **{p.name: p.value for p in parameters}})
    if problem is None:
        problem = next((catalogue_problem(p.value) for p in parameters
                        if p.name == 'catalogue' and p.value), None)
    if problem is not None:
        return SetParametersResult(successful=False, reason=problem)
    return SetParametersResult(successful=True)


def catalogue_path(value: str) -> str:
    """Give the file a ``catalogue`` value names: ``~`` expanded, absolute ('' stays '')."""
    return os.path.abspath(os.path.expanduser(value)) if value else ''


def catalogue_problem(value: str) -> str | None:
    """Read and check the catalogue file ``value`` names; say what is wrong, or None."""
    try:
        catalogue_info(catalogue_path(value))
    except Grasp3Error as exc:
        return f'parameter catalogue: {exc}'
    return None


def declare_parameters(node: Any) -> Settings:
    """
    Declare every parameter on ``node`` and register the run-time check.

    Raises
    ------
    ParameterError
        A value given at start-up (a params file, ``-p``) has the wrong type, is out of range
        names no algorithm or hand, or a gripper minimum exceeds its maximum; the message
        is one line for the user.

    """
    # Start-up values first, with our own message: rclpy's type and range errors are
    # exceptions with long texts (and 'Type.INTEGER' names).
    overrides = getattr(node, '_parameter_overrides', {})
    for name in DEFAULTS:
        if name in overrides:
            problem = problem_of(name, overrides[name].value)
            if problem is not None:
                raise ParameterError(problem)
    node.declare_parameters('', [(name, DEFAULTS[name], _descriptor(name))
                                 for name in DEFAULTS])
    result = check_parameters([node.get_parameter(name) for name in DEFAULTS])
    if not result.successful:
        raise ParameterError(result.reason)

    def check(parameters: list[Parameter]) -> SetParametersResult:
        current = {p.name: p.value for p in node.get_parameters(list(DEFAULTS))}
        return check_parameters(parameters, current)

    node.add_on_set_parameters_callback(check)
    return settings_of(node)


def settings_of(node: Any) -> Settings:
    """Return the node's current parameter values."""
    values = {p.name: p.value for p in node.get_parameters(list(DEFAULTS))}
    values['cloud_plane'] = tuple(float(v) for v in values['cloud_plane'])
    values['fixture_plate'] = tuple(int(v) for v in values['fixture_plate'])
    values['split_min_size'] = tuple(int(v) for v in values['split_min_size'])
    return Settings(**values)
