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
The hands a catalogue stores: their options as JSON, a plan per model, the plan moved.

Each hand's plan is kept as the CLI's JSON for that hand, in the model's frame; moving it into
an observation maps its points, directions and angles by the located :class:`Pose` (and
reorders a three-jaw chuck's jaws under a reflection).  docs/catalogue.md, "Grasps".
"""

from __future__ import annotations

import copy
import dataclasses
from typing import Any, Callable, Mapping, Union

import numpy as np

from .pose import Pose
from ..errors import InvalidParameterError, UnknownHandError
from ..fingers.options import check_finger_options, FingerOptions
from ..fixtures.options import check_fixture_options, FixtureOptions
from ..grippers.options import check_gripper_options, GripperOptions
from ..plan import _check_options as check_plan_options, plan, PlanOptions
from ..polygon import Polygon

__all__ = ['HAND_NAMES', 'HandOptions', 'check_options', 'default_options', 'move_plan',
           'options_from_dict', 'options_to_dict', 'plan_hand']

#: The hands a catalogue can store, by the names of ``grasp3 catalogue build --hands``.
HAND_NAMES = ('three-finger', 'parallel', 'three-jaw', 'fingers', 'fixture')

#: The options of one hand.
HandOptions = Union[PlanOptions, GripperOptions, FingerOptions, FixtureOptions]

#: Options that depend on one part (a fixed centre, keep-out regions, explicit candidates):
#: a catalogue plans every model with the same options, so they must keep their defaults.
_PER_PART = {'three-finger': ('keep_out', 'center'), 'fingers': ('keep_out', 'candidates')}

#: JSON fields holding points (moved by the pose), directions (turned) and headings.
_POINTS = frozenset({'contacts', 'center', 'intervals', 'position'})
_VECTORS = frozenset({'normals', 'closing', 'x_axis'})
#: The per-jaw fields of a three-jaw grasp (reordered when a reflection reverses the chuck).
_JAW_FIELDS = ('edges', 'contacts', 'normals', 'closing', 'margins', 'intervals')


def _option_class(hand: str) -> type:
    if hand == 'three-finger':
        return PlanOptions
    if hand in ('parallel', 'three-jaw'):
        return GripperOptions
    if hand == 'fingers':
        return FingerOptions
    if hand == 'fixture':
        return FixtureOptions
    raise UnknownHandError(f"unknown hand {hand!r}; choose from {', '.join(HAND_NAMES)}")


def default_options(hand: str) -> HandOptions:
    """
    Return the default options of ``hand`` (``fingers`` has none: it needs a spacing).

    Parameters
    ----------
    hand : str
        One of :data:`HAND_NAMES` (``'three-finger'``, ``'parallel'``, ``'three-jaw'``,
        ``'fingers'``, ``'fixture'``).

    Returns
    -------
    PlanOptions, GripperOptions, FingerOptions or FixtureOptions
        The hand's options with their defaults (a gripper's ``hand`` set).

    Examples
    --------
    >>> default_options('parallel').hand
    'parallel'

    """
    cls = _option_class(hand)
    if cls is GripperOptions:
        return GripperOptions(hand=hand)
    out: HandOptions = cls()
    return out


def check_options(hand: str, options: object) -> HandOptions:
    """
    Return ``options`` checked for ``hand`` (a Grasp3Error subclass names what is wrong).

    Parameters
    ----------
    hand : str
        One of :data:`HAND_NAMES` (``'three-finger'``, ``'parallel'``, ``'three-jaw'``,
        ``'fingers'``, ``'fixture'``).
    options : object
        The options a caller gave for it.

    Returns
    -------
    PlanOptions, GripperOptions, FingerOptions or FixtureOptions
        ``options``, checked by the hand's own rules.

    Raises
    ------
    UnknownHandError
        ``hand`` is not one of :data:`HAND_NAMES`.
    InvalidParameterError
        Options of another hand, a per-part option (keep-out, a fixed centre, explicit
        candidates) or a value out of range (the hand's own checks).

    """
    cls = _option_class(hand)
    if not isinstance(options, cls):
        raise InvalidParameterError(f'hand {hand}: options must be {cls.__name__}, got '
                                    f'{type(options).__name__}')
    for name in _PER_PART.get(hand, ()):
        value = getattr(options, name)
        if value is not None and not (hasattr(value, '__len__') and len(value) == 0):
            raise InvalidParameterError(
                f'hand {hand}: {name} depends on the part; a catalogue plans every model with '
                'the same options')
    if isinstance(options, PlanOptions):
        check_plan_options(options)
    elif isinstance(options, GripperOptions):
        if options.hand != hand:
            raise InvalidParameterError(f'hand {hand}: GripperOptions.hand is {options.hand!r}')
        check_gripper_options(options)
    elif isinstance(options, FingerOptions):
        check_finger_options(options)
    else:
        assert isinstance(options, FixtureOptions)
        check_fixture_options(options)
    return options


def options_to_dict(hand: str, options: HandOptions) -> dict[str, Any]:
    """
    Return the options of ``hand`` as JSON (per-part options left out).

    Parameters
    ----------
    hand : str
        One of :data:`HAND_NAMES` (``'three-finger'``, ``'parallel'``, ``'three-jaw'``,
        ``'fingers'``, ``'fixture'``).
    options : PlanOptions, GripperOptions, FingerOptions or FixtureOptions
        Checked options of that hand (:func:`check_options`).

    Returns
    -------
    dict
        Field name -> value (tuples as lists), what :func:`options_from_dict` reads back.

    Examples
    --------
    >>> options_to_dict('fixture', default_options('fixture'))['plate']
    [20, 20]

    """
    skip = _PER_PART.get(hand, ())
    out = {}
    for f in dataclasses.fields(options):
        if f.name not in skip:
            value = getattr(options, f.name)
            out[f.name] = list(value) if isinstance(value, tuple) else value
    return out


def options_from_dict(hand: str, data: object) -> HandOptions:
    """
    Return the checked options of ``hand`` from their JSON (missing fields: defaults).

    Parameters
    ----------
    hand : str
        One of :data:`HAND_NAMES` (``'three-finger'``, ``'parallel'``, ``'three-jaw'``,
        ``'fingers'``, ``'fixture'``).
    data : object
        The options' JSON object (:func:`options_to_dict`), as read from a catalogue file.

    Returns
    -------
    PlanOptions, GripperOptions, FingerOptions or FixtureOptions
        The checked options.

    Raises
    ------
    InvalidParameterError
        Not a JSON object, an unknown field, or a value the hand refuses.

    Examples
    --------
    >>> options_from_dict('fixture', {'plate': [8, 6]}).plate
    (8, 6)

    """
    cls = _option_class(hand)
    if not isinstance(data, Mapping):
        raise InvalidParameterError(f'hand {hand}: options must be a JSON object')
    names = {f.name for f in dataclasses.fields(cls)} - set(_PER_PART.get(hand, ()))
    extra = sorted(set(map(str, data)) - names)
    if extra:
        raise InvalidParameterError(f'hand {hand}: unknown option {extra[0]!r}')
    values = dict(data)
    if 'plate' in values and isinstance(values['plate'], list):
        values['plate'] = tuple(values['plate'])
    if cls is GripperOptions:
        values.setdefault('hand', hand)
    try:
        options = cls(**values)
    except TypeError as exc:
        raise InvalidParameterError(f'hand {hand}: {exc}') from None
    return check_options(hand, options)


def plan_hand(hand: str, polygon: Polygon, options: HandOptions) -> dict[str, Any]:
    """
    Plan ``polygon`` for ``hand``; return that hand's CLI JSON (input frame and units).

    The planners load on first use: a catalogue of three-finger plans never imports the
    fixture search.
    """
    if hand == 'three-finger':
        assert isinstance(options, PlanOptions)
        return plan(polygon, options).to_dict()
    if hand in ('parallel', 'three-jaw'):
        from ..grippers.planner import plan_gripper
        assert isinstance(options, GripperOptions)
        return plan_gripper(polygon, options).to_dict()
    if hand == 'fingers':
        from ..fingers.planner import plan_fingers
        assert isinstance(options, FingerOptions)
        return plan_fingers(polygon, options).to_dict()
    from ..fixtures.planner import plan_fixture
    assert isinstance(options, FixtureOptions)
    return plan_fixture(polygon, options).to_dict()


def move_plan(hand: str, plan_json: Mapping[str, Any], pose: Pose) -> dict[str, Any]:
    """
    Return a copy of a hand's plan JSON moved by ``pose`` (model frame to observation).

    Points (contacts, centres, jaw intervals, gripper positions) are moved, directions
    (normals, closing directions, gripper axes) turned, headings (``yaw``, ``theta_arc``)
    turned and, under a reflection, reversed; a disturbance wrench's torque changes sign
    under a reflection.  Edge indices stay the model's.  A fixture stays on its plate: each
    fixture gains ``transfer`` (the motion from the observation to its place on the plate) and
    ``contacts_observed`` (its contacts on the part where it lies now).
    """
    if hand == 'fixture':
        return _move_fixtures(plan_json, pose)
    out: dict[str, Any] = _move(plan_json, pose)
    if hand == 'three-jaw' and pose.flipped:
        for entry in [out, *out.get('grasps', [])]:
            _reverse_chuck(entry)
    return out


def _move(obj: Any, pose: Pose) -> Any:
    if not isinstance(obj, Mapping):
        return copy.deepcopy(obj)
    out: dict[str, Any] = {}
    for key, value in obj.items():
        if value is None:
            out[key] = None
        elif key in _POINTS:
            out[key] = _mapped(value, pose.apply)
        elif key in _VECTORS:
            out[key] = _mapped(value, pose.apply_vectors)
        elif key == 'yaw':
            out[key] = pose.apply_angle(float(value))
        elif key == 'theta_arc':
            lo, hi = float(value[0]), float(value[1])
            start = pose.apply_angle(hi if pose.flipped else lo)
            out[key] = [start, start + (hi - lo)]
        elif key == 'disturbance' and len(value) == 3:
            force = pose.apply_vectors(np.asarray(value[:2], dtype=float)).tolist()
            out[key] = [*force, -float(value[2]) if pose.flipped else float(value[2])]
        elif key == 'grasps' and isinstance(value, list):
            out[key] = [_move(g, pose) for g in value]
        elif key == 'gripper_pose':
            out[key] = _move(value, pose)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _mapped(value: Any, fn: Callable[[Any], Any]) -> Any:
    """Apply ``fn`` to a nested list of (x, y) pairs, keeping its shape."""
    arr = np.asarray(value, dtype=float)
    if arr.size == 0:
        return copy.deepcopy(value)
    return fn(arr.reshape(-1, 2)).reshape(arr.shape).tolist()


def _reverse_chuck(entry: dict[str, Any]) -> None:
    """Keep jaw 1 and list the others counter-clockwise again after a reflection."""
    for key in _JAW_FIELDS:
        value = entry.get(key)
        if isinstance(value, list) and len(value) == 3:
            entry[key] = [value[0], value[2], value[1]]


def _move_fixtures(plan_json: Mapping[str, Any], pose: Pose) -> dict[str, Any]:
    out = copy.deepcopy(dict(plan_json))
    for f in out.get('fixtures', []):
        p = f['pose']
        on_plate = Pose(p['x'], p['y'], p['theta'])
        f['transfer'] = (on_plate @ pose.inverse()).to_dict()
        f['contacts_observed'] = _mapped(f['contacts'], (pose @ on_plate.inverse()).apply)
    return out
