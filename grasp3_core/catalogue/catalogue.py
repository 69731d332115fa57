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
A catalogue of known parts: build it once (plans of every hand), locate parts in observations.

:meth:`Catalogue.to_dict` and :meth:`Catalogue.from_dict` are the versioned file format
(JSON; the CLI and the node do the reading and writing).  docs/catalogue.md.
"""

from __future__ import annotations

from collections import OrderedDict
import threading
import time
from types import MappingProxyType
from typing import Any, Iterable, Iterator, Mapping

import numpy as np

from .budget import MIN_COVERAGE, MIN_INLIERS, SIGNATURE_BINS
from .fit import descriptors, Shape, shape_of
from .hands import (check_options, HAND_NAMES, HandOptions, move_plan, options_from_dict,
                    options_to_dict, plan_hand)
from .index import DescriptorIndex
from .location import Candidate, Location
from .model import build_model, json_field, Model
from .pose import Pose
from .search import canonical_pose, Fitted, same_pose, search
from .verify import check_grasps, seen_by
from .._version import __version__
from ..checks import check_count, check_real
from ..errors import CatalogueError, Grasp3Error
from ..polygon import DEFAULT_MAX_VERTICES, Polygon, validate_polygon
from ..tolerances import FIT_NOISE_FLOOR, SYMMETRY_TOL_RELATIVE, TWIN_DESCRIPTOR_TOL

__all__ = ['FORMAT', 'FORMAT_VERSION', 'Catalogue']

#: The ``format`` field of a catalogue file, and the version this grasp3 writes and reads.
FORMAT = 'grasp3-catalogue'
FORMAT_VERSION = 1

#: Count.  Model shapes kept in memory between locates (about 30 KB each; the index needs
#: none of them).
_SHAPE_CACHE = 4096


class Catalogue:
    """
    Known parts with their plans, and the index that recognises them.

    Immutable after construction (the shape cache aside, which only saves work).  Build with
    :meth:`build` (plans every model) or from models already built (:func:`build_model`,
    e.g. in worker processes); read a file's JSON with :meth:`from_dict`.

    Examples
    --------
    >>> from grasp3_core import PlanOptions
    >>> cat = Catalogue.build({'tri': [[0, 0], [0.1, 0], [0.03, 0.08]],
    ...                        'sq': [[0, 0], [0.06, 0], [0.06, 0.06], [0, 0.06]]},
    ...                       {'three-finger': PlanOptions()})
    >>> seen = Pose(0.5, 0.2, 1.0).apply([[0, 0], [0.1, 0], [0.03, 0.08]])
    >>> loc = cat.locate(seen)
    >>> loc.part, round(loc.pose.theta, 9), loc.grasps['three-finger']['check']['force_closure']
    ('tri', 1.0, True)

    """

    def __init__(self, models: Iterable[Model], *, hands: Mapping[str, HandOptions] | None = None,
                 allow_flip: bool = False,
                 symmetry_tolerance: float = SYMMETRY_TOL_RELATIVE) -> None:
        """Index ``models`` planned for ``hands`` (every model must hold every hand's plan)."""
        self._models = tuple(models)
        self._hands = MappingProxyType({h: check_options(h, o)
                                        for h, o in _ordered(hands or {}).items()})
        self._allow_flip = bool(allow_flip)
        self._tol = check_real(symmetry_tolerance, 'symmetry_tolerance', minimum=0.0)
        ids: dict[str, int] = {}
        for k, m in enumerate(self._models):
            if not isinstance(m, Model):
                raise CatalogueError(f'model {k} is not a Model')
            if m.name in ids:
                raise CatalogueError(f'two models are named {m.name!r} ({ids[m.name]} and {k})')
            ids[m.name] = k
            if set(m.plans) != set(self._hands):
                raise CatalogueError(f'model {m.name}: plans for {sorted(m.plans)} but the '
                                     f'catalogue has hands {sorted(self._hands)}')
            if not self._allow_flip and any(g.flipped for g in m.symmetry):
                raise CatalogueError(f'model {m.name}: a reflection in its symmetry group, but '
                                     'the catalogue does not allow flips')
        self._ids = ids
        self._cache: OrderedDict[int, Shape] = OrderedDict()
        self._lock = threading.Lock()
        self._index = DescriptorIndex(descriptors([m.vertices for m in self._models]))

    # --- construction ---------------------------------------------------------------------

    @classmethod
    def build(cls, models: Mapping[str, object] | Iterable[tuple[str, object]],
              hands: Mapping[str, HandOptions] | None = None, *, allow_flip: bool = False,
              symmetry_tolerance: float = SYMMETRY_TOL_RELATIVE,
              max_vertices: int = DEFAULT_MAX_VERTICES) -> Catalogue:
        """
        Build a catalogue in this process: every model validated and planned for every hand.

        ``models``: id -> outline (an (n, 2) array-like), or ``(id, outline)`` pairs.  For
        big catalogues build the models in bounded workers (:func:`build_model`, as
        ``grasp3 catalogue build`` does) and pass them to the constructor.
        """
        pairs = models.items() if isinstance(models, Mapping) else models
        checked = {h: check_options(h, o) for h, o in (hands or {}).items()}
        built = [build_model(i, v, checked, allow_flip=allow_flip,
                             symmetry_tolerance=symmetry_tolerance, max_vertices=max_vertices)
                 for i, v in pairs]
        return cls(built, hands=checked, allow_flip=allow_flip,
                   symmetry_tolerance=symmetry_tolerance)

    # --- access ---------------------------------------------------------------------------

    @property
    def models(self) -> tuple[Model, ...]:
        """Return the models, in catalogue order."""
        return self._models

    @property
    def hands(self) -> Mapping[str, HandOptions]:
        """Return hand name -> options of the stored plans (read-only)."""
        return self._hands

    @property
    def allow_flip(self) -> bool:
        """Return whether a part may be seen turned over (its mirror image is itself)."""
        return self._allow_flip

    @property
    def symmetry_tolerance(self) -> float:
        """Return the symmetry tolerance, relative to each model's radius."""
        return self._tol

    @property
    def index(self) -> DescriptorIndex:
        """Return the descriptor index."""
        return self._index

    def __len__(self) -> int:
        """Return the number of models."""
        return len(self._models)

    def __iter__(self) -> Iterator[Model]:
        """Iterate over the models."""
        return iter(self._models)

    def __contains__(self, model_id: object) -> bool:
        """Tell whether a model of this id is in the catalogue."""
        return model_id in self._ids

    def __getitem__(self, model_id: str) -> Model:
        """Return the model of this id (KeyError if none)."""
        return self._models[self._ids[model_id]]

    def shape(self, k: int) -> Shape:
        """Return the fitting :class:`Shape` of model ``k`` (computed once, cached)."""
        with self._lock:
            shape = self._cache.get(k)
            if shape is not None:
                self._cache.move_to_end(k)
                return shape
        shape = shape_of(self._models[k].vertices, SIGNATURE_BINS)
        with self._lock:
            self._cache[k] = shape
            while len(self._cache) > _SHAPE_CACHE:
                self._cache.popitem(last=False)
        return shape

    def twins(self) -> list[tuple[str, str]]:
        """
        Return the pairs of models that no observation can tell apart.

        Their outlines are the same up to a motion (and a reflection when flips are allowed).

        Candidates have equal descriptors (within TWIN_DESCRIPTOR_TOL); each is confirmed by
        locating one outline among the other alone, at the symmetry tolerance as its noise:
        a twin fits with every point of both outlines within the tolerance.  Twins form
        groups (congruence is an equivalence): each group is reported as its first model
        paired with each other one, and a pair already in one group is not fitted again, so
        k copies of an outline cost k - 1 fits.
        """
        D = self._index.descriptors
        order = np.argsort(D[:, 0], kind='stable') if len(D) else np.zeros(0, dtype=int)
        group = list(range(len(D)))

        def root(k: int) -> int:
            while group[k] != k:
                group[k] = group[group[k]]
                k = group[k]
            return k

        for at, i in enumerate(order):
            for j in order[at + 1:]:
                if D[j, 0] - D[i, 0] > TWIN_DESCRIPTOR_TOL:
                    break
                if (root(i) != root(j) and np.max(np.abs(D[j] - D[i])) <= TWIN_DESCRIPTOR_TOL
                        and self._congruent(i, j)):
                    group[max(root(i), root(j))] = min(root(i), root(j))
        names = [m.name for m in self._models]
        return sorted((names[root(k)], names[k]) for k in range(len(D)) if root(k) != k)

    def _congruent(self, i: int, j: int) -> bool:
        a, b = self._models[i], self._models[j]
        alone = Catalogue([Model(name=b.name, vertices=b.vertices, symmetry=b.symmetry)],
                          allow_flip=self._allow_flip, symmetry_tolerance=self._tol)
        radius = self.shape(j).radius
        loc = alone.locate(a.vertices, noise=max(self._tol, FIT_NOISE_FLOOR) * radius,
                           min_inliers=1.0, min_coverage=1.0)
        return loc.part is not None

    # --- recognition ----------------------------------------------------------------------

    def locate(self, vertices: object, *, noise: float | None = None, min_noise: float = 0.0,
               max_noise: float | None = None, min_inliers: float = MIN_INLIERS,
               min_coverage: float = MIN_COVERAGE, max_candidates: int = 5,
               plan_unknown: bool = False,
               max_vertices: int = DEFAULT_MAX_VERTICES) -> Location:
        """
        Recognise the part of an observed outline, find its pose, move its grasps there.

        Parameters
        ----------
        vertices : (n, 2) array-like
            The observed outline, a simple polygon, in the observation's frame and the
            catalogue's units (e.g. an extracted outline, a mask's contour, a polygon).
        noise : float, optional
            The outline's noise (standard deviation of its points' distance to the true
            boundary).  Default: estimated from the best fit (the 75th percentile of its
            distances, over the half-normal's).
        min_noise : float
            Floor of the estimated noise: what the source of the outline cannot resolve (an
            extracted outline's point noise, half a mask's pixel).
        max_noise : float, optional
            Cap of the estimated noise (default: MAX_NOISE_RELATIVE of the model's diameter).
        min_inliers, min_coverage : float
            Acceptance: fractions of the observed outline within the tolerance of the model,
            and of the model's outline within the tolerance of the observation.
        max_candidates : int
            How many other models to report.
        plan_unknown : bool
            When no model fits, plan every stored hand on the observed outline instead.
        max_vertices : int
            Largest accepted observation.

        Returns
        -------
        Location
            ``part`` None when no model fits; the score, pose, equivalent poses, moved and
            checked grasps and the candidates otherwise (docs/catalogue.md, "JSON").

        Raises
        ------
        Grasp3Error
            An observation that is not a simple polygon, or a bad parameter.

        """
        check_real(noise if noise is not None else 1.0, 'noise', minimum=0.0, exclusive=True)
        check_real(min_noise, 'min_noise', minimum=0.0)
        check_real(max_noise if max_noise is not None else 1.0, 'max_noise', minimum=0.0,
                   exclusive=True)
        check_real(min_inliers, 'min_inliers', minimum=0.0, maximum=1.0)
        check_real(min_coverage, 'min_coverage', minimum=0.0, maximum=1.0)
        check_count(max_candidates, 'max_candidates', minimum=0)
        start = time.perf_counter()
        polygon = validate_polygon(vertices, max_vertices=max_vertices)
        obs = shape_of(polygon.vertices, SIGNATURE_BINS)
        stats: dict[str, Any] = {}
        fitted = search(self, obs, noise=noise, min_noise=float(min_noise),
                        max_noise=max_noise, stats=stats)

        def fits(f: Fitted) -> bool:
            return f.score.inliers >= min_inliers and f.score.coverage >= min_coverage

        best = fitted[0] if fitted else None
        located = best is not None and fits(best)
        winner = best.model if located and best is not None else -1
        seen: set[int] = set()
        candidates: list[Candidate] = []
        for f in fitted:
            if f.model != winner and f.model not in seen and len(candidates) < max_candidates:
                seen.add(f.model)
                candidates.append(Candidate(self._models[f.model].name, f.pose, f.score, fits(f)))
        common: dict[str, Any] = {'score': None if best is None else best.score,
                                  'candidates': tuple(candidates), 'n_models': len(self),
                                  'stats': stats}
        if best is not None:
            common.update(self._margins(best, fitted))
        if not located:
            grasps = {h: plan_hand(h, polygon, o) for h, o in self._hands.items()} \
                if plan_unknown else {}
            stats['time_s'] = time.perf_counter() - start
            return Location(part=None, pose=None, grasps=grasps,
                            planned_on='observation' if grasps else None, **common)
        assert best is not None
        model = self._models[best.model]
        pose, equivalent = canonical_pose(best.pose, model.symmetry)
        grasps = self._moved(model, pose, polygon, best.score.tolerance)
        stats['time_s'] = time.perf_counter() - start
        return Location(part=model.name, pose=pose, equivalent_poses=equivalent, grasps=grasps,
                        planned_on='model' if grasps else None,
                        outline=pose.apply(model.vertices), **common)

    def _margins(self, best: Fitted, fitted: list[Fitted]) -> dict[str, float | None]:
        """Return the cost gaps to the next other model and to the next pose of this one."""
        other = [f.score.cost for f in fitted if f.model != best.model]
        pose = [f.score.cost for f in fitted if f.model == best.model and f is not best
                and not same_pose(self, best.model, f.pose, best.pose)]
        return {'margin': min(other) - best.score.cost if other else None,
                'pose_margin': min(pose) - best.score.cost if pose else None}

    def _moved(self, model: Model, pose: Pose, observed: Polygon,
               tolerance: float) -> dict[str, dict[str, Any]]:
        """Return every stored plan of ``model`` moved by ``pose``, checked on ``observed``."""
        out = {}
        seen = seen_by(observed.vertices, self.shape(self._ids[model.name]), pose, tolerance)
        for hand, stored in model.plans.items():
            try:
                moved = move_plan(hand, stored, pose)
                check_grasps(hand, moved, seen)
            except (KeyError, TypeError, ValueError, IndexError) as exc:
                if isinstance(exc, Grasp3Error):
                    raise
                raise CatalogueError(f'model {model.name}: its {hand} plan is malformed '
                                     f'({type(exc).__name__}: {exc})') from None
            out[hand] = moved
        return out

    # --- the file format ------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        """Return the catalogue file's JSON (format and fields: docs/catalogue.md)."""
        return {'format': FORMAT, 'version': FORMAT_VERSION,
                'written_by': f'grasp3 {__version__}', 'allow_flip': self._allow_flip,
                'symmetry_tolerance': self._tol,
                'hands': {h: options_to_dict(h, o) for h, o in self._hands.items()},
                'models': [m.to_dict() for m in self._models]}

    @classmethod
    def from_dict(cls, data: object, *, max_vertices: int = DEFAULT_MAX_VERTICES) -> Catalogue:
        """
        Return the catalogue of a file's JSON, checked.

        Raises
        ------
        CatalogueError
            Not a grasp3 catalogue, a version newer than :data:`FORMAT_VERSION`, or a field
            of the wrong type (naming the model); a bad outline or option raises its own
            Grasp3Error subclass, naming the model.

        """
        if not isinstance(data, Mapping) or data.get('format') != FORMAT:
            raise CatalogueError(f'not a grasp3 catalogue (no "format": "{FORMAT}")')
        version = data.get('version')
        if isinstance(version, bool) or not isinstance(version, int) or version < 1:
            raise CatalogueError(f'catalogue version must be a whole number >= 1, got '
                                 f'{version!r}')
        if version > FORMAT_VERSION:
            raise CatalogueError(f'catalogue version {version} is newer than this grasp3 '
                                 f'reads ({FORMAT_VERSION}): upgrade grasp3')
        hands_json = json_field(data, 'hands', Mapping, 'catalogue')
        hands = {h: options_from_dict(h, o) for h, o in hands_json.items()}
        allow_flip = json_field(data, 'allow_flip', bool, 'catalogue')
        tol = data.get('symmetry_tolerance', SYMMETRY_TOL_RELATIVE)
        models = [Model.from_dict(m, max_vertices=max_vertices, where=f'catalogue: model {k}')
                  for k, m in enumerate(json_field(data, 'models', list, 'catalogue'))]
        return cls(models, hands=hands, allow_flip=allow_flip, symmetry_tolerance=tol)


def _ordered(hands: Mapping[str, HandOptions]) -> dict[str, HandOptions]:
    """Return the hands in :data:`HAND_NAMES` order (unknown ones last: the check refuses)."""
    order = {h: k for k, h in enumerate(HAND_NAMES)}
    return dict(sorted(hands.items(), key=lambda kv: order.get(kv[0], len(order))))
