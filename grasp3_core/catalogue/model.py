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
One known part: its validated outline, its symmetry group and its plans, in its own frame.

:func:`build_model` is the unit of work of a catalogue build (one task of the bounded runner
per model in ``grasp3 catalogue build``).  docs/catalogue.md, "File format".
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
import math
from types import MappingProxyType
from typing import Any, Mapping

import numpy as np

from .hands import HandOptions, plan_hand
from .pose import Pose
from .shape import area_centroid
from .symmetry import symmetry_group
from .._arrays import FloatArray
from .._values import FrozenArrays
from ..checks import check_real
from ..errors import CatalogueError, Grasp3Error
from ..polygon import DEFAULT_MAX_VERTICES, validate_polygon
from ..tolerances import POSE_IDENTITY_TOL, SYMMETRY_TOL_RELATIVE

__all__ = ['Model', 'build_model', 'json_field', 'model_radius']


@dataclass(frozen=True, eq=False)
class Model(FrozenArrays):
    """
    A known part.  Coordinates in the model's own frame and units (the drawing's).

    Attributes
    ----------
    name : the part's id (unique in its catalogue; "id" in the file and in JSON).
    vertices : (n, 2) the validated outline (input order; edge i joins vertex i to i + 1).
    symmetry : the motions of the model frame mapping the outline onto itself, identity
        first (:func:`~grasp3_core.catalogue.symmetry.symmetry_group`): rotations, and
        reflections when the catalogue allows flips.
    plans : hand name -> that hand's CLI JSON for this outline (read-only mapping; use
        :meth:`plan` for a copy).
    source : where the outline came from (a file name), or ''.
    notes : what the reader said about the file.

    """

    name: str
    vertices: FloatArray
    symmetry: tuple[Pose, ...]
    plans: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    source: str = ''
    notes: tuple[str, ...] = ()

    _array_fields = ('vertices',)

    def __post_init__(self) -> None:
        """Freeze the arrays and wrap ``plans`` in a read-only mapping."""
        super().__post_init__()
        object.__setattr__(self, 'plans', MappingProxyType(dict(self.plans)))

    @property
    def rotations(self) -> int:
        """Return the number of rotations in the symmetry group (k of C_k or D_k)."""
        return sum(1 for g in self.symmetry if not g.flipped)

    def plan(self, hand: str) -> dict[str, Any]:
        """Return a copy of the stored plan of ``hand`` (KeyError if it was not planned)."""
        return copy.deepcopy(dict(self.plans[hand]))

    @classmethod
    def from_dict(cls, data: object, *, max_vertices: int = DEFAULT_MAX_VERTICES,
                  where: str = 'model') -> Model:
        """
        Return the model of a catalogue file's entry (:meth:`to_dict`), checked.

        Raises
        ------
        CatalogueError
            A field missing or of the wrong type, or a symmetry group not starting with the
            identity; a bad outline raises its own InvalidPolygonError; both name the model.

        """
        if not isinstance(data, Mapping):
            raise CatalogueError(f'{where} must be a JSON object')
        model_id = json_field(data, 'id', str, where)
        where = f'catalogue: model {model_id}'
        try:
            polygon = validate_polygon(_json_vertices(data.get('vertices')),
                                       max_vertices=max_vertices)
        except Grasp3Error as exc:
            raise type(exc)(f'{where}: {exc}') from None
        symmetry = tuple(_pose_from_dict(g, where)
                         for g in json_field(data, 'symmetry', list, where))
        scale = 1.0 + float(np.abs(polygon.vertices).max())
        if not symmetry or not symmetry[0].is_identity(POSE_IDENTITY_TOL * scale):
            raise CatalogueError(f'{where}: the symmetry group must start with the identity')
        plans = json_field(data, 'plans', Mapping, where)
        for hand, p in plans.items():
            if not isinstance(p, Mapping):
                raise CatalogueError(f'{where}: the plan of {hand} must be a JSON object')
        notes = data.get('notes', [])
        if not (isinstance(notes, list) and all(isinstance(n, str) for n in notes)):
            raise CatalogueError(f'{where}: "notes" must be a list of strings')
        source = data.get('source', '')
        if not isinstance(source, str):
            raise CatalogueError(f'{where}: "source" must be a string')
        return cls(name=model_id, vertices=polygon.vertices, symmetry=symmetry, plans=plans,
                   source=source, notes=tuple(notes))

    def to_dict(self) -> dict[str, Any]:
        """Return the model's entry of the catalogue file."""
        return {'id': self.name, 'source': self.source, 'vertices': self.vertices.tolist(),
                'symmetry': [g.to_dict() for g in self.symmetry],
                'plans': {h: copy.deepcopy(dict(p)) for h, p in self.plans.items()},
                'notes': list(self.notes)}


_KIND_NAMES = {Mapping: 'object', list: 'list', str: 'string', bool: 'true or false'}


def json_field(data: Mapping[str, Any], key: str, kind: type, where: str) -> Any:
    """Return ``data[key]``, or raise CatalogueError if it is missing or not of ``kind``."""
    value = data.get(key)
    if not isinstance(value, kind):
        raise CatalogueError(f'{where}: "{key}" must be a JSON {_KIND_NAMES[kind]}')
    return value


def _pose_from_dict(g: object, where: str) -> Pose:
    if not isinstance(g, Mapping):
        raise CatalogueError(f'{where}: a symmetry must be {{"x", "y", "theta", "flipped"}}')
    values = [g.get(k) for k in ('x', 'y', 'theta')]
    flipped = g.get('flipped', False)
    numbers = [float(v) for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
    if not (len(numbers) == 3 and all(map(math.isfinite, numbers)) and isinstance(flipped, bool)):
        raise CatalogueError(f'{where}: a symmetry must have finite numbers x, y, theta and '
                             'flipped true or false')
    return Pose(numbers[0], numbers[1], numbers[2], flipped)


def _json_vertices(value: Any) -> Any:
    """
    Return JSON vertices ``[[x, y], ...]`` of plain numbers as a float array (else as given).

    The array path of :func:`~grasp3_core.polygon.validate_polygon` is fast; its list path
    checks every number's type the slow way.  ``type`` is exact here (``bool`` is no number),
    so anything else, bools and strings included, goes the list path and its messages.
    """
    if isinstance(value, list) and all(type(r) is list and len(r) == 2 and type(r[0]) in _NUMBER
                                       and type(r[1]) in _NUMBER for r in value):
        try:
            return np.array(value, dtype=float)
        except OverflowError:           # an integer beyond float: the list path says so
            pass
    return value


#: The JSON number types (``json.loads`` gives int or float; bool is not one of them).
_NUMBER = (int, float)


def model_radius(vertices: FloatArray) -> float:
    """Return the largest distance of a vertex from the outline's area centroid."""
    _, c = area_centroid(vertices)
    return float(np.hypot(*(vertices - c).T).max())


def build_model(model_id: str, vertices: object, hands: Mapping[str, HandOptions], *,
                allow_flip: bool = False, symmetry_tolerance: float = SYMMETRY_TOL_RELATIVE,
                max_vertices: int = DEFAULT_MAX_VERTICES, source: str = '',
                notes: tuple[str, ...] = ()) -> Model:
    """
    Validate one model, find its symmetry group and plan it for every hand.

    Parameters
    ----------
    model_id : str
        The part's name (non-empty).
    vertices : (n, 2) array-like
        The outline in the model's frame (a simple polygon).
    hands : mapping
        Hand name -> its checked options (:mod:`grasp3_core.catalogue.hands`).
    allow_flip : bool
        Also find the reflections mapping the outline onto itself.
    symmetry_tolerance : float
        Relative to the model's radius: how close a symmetry must map every vertex.
    max_vertices : int
        The most vertices the outline may have.
    source : str
        Where the outline came from (a file name; stored).
    notes : tuple of str
        The reader's notes on it (stored).

    Returns
    -------
    Model
        The validated outline, its symmetry group and every hand's plan, as JSON.

    Raises
    ------
    Grasp3Error
        A bad outline or option, its message prefixed with ``model <id>:``.

    Examples
    --------
    >>> from grasp3_core import PlanOptions
    >>> m = build_model('square', [[0, 0], [1, 0], [1, 1], [0, 1]],
    ...                 {'three-finger': PlanOptions()}, allow_flip=True)
    >>> len(m.symmetry), m.rotations, m.plans['three-finger']['feasible']
    (8, 4, False)

    """
    if not isinstance(model_id, str) or not model_id.strip():
        raise CatalogueError(f'a model id must be a non-empty string, got {model_id!r}')
    rel = check_real(symmetry_tolerance, 'symmetry_tolerance', minimum=0.0)
    try:
        polygon = validate_polygon(vertices, max_vertices=max_vertices)
        tol = rel * model_radius(polygon.vertices)
        symmetry = symmetry_group(polygon.vertices, tol, flips=bool(allow_flip))
        plans = {hand: plan_hand(hand, polygon, options) for hand, options in hands.items()}
    except Grasp3Error as exc:
        raise type(exc)(f'model {model_id}: {exc}') from None
    return Model(name=model_id, vertices=polygon.vertices, symmetry=symmetry, plans=plans,
                 source=source, notes=tuple(notes))
