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
grasp3_core: exact optimal three-finger frictionless planar grasps (no ROS).

Given a simple polygon, find three contact points on the open interiors of
three edges whose inner normals are concurrent and positively span the plane,
maximising the residual radius ``rho_con = cos(alpha_max / 2)``.

>>> from grasp3_core import solve
>>> r = solve([[0, 0], [2, 0], [2, 1], [0, 1]])   # no rectangle has one
>>> r.feasible
False
"""

from typing import TYPE_CHECKING

from ._lazy import lazy_names
from .errors import (CatalogueError, CoordinateRangeError, Grasp3Error, InputFormatError,
                     InvalidCandidateError, InvalidCenterError, InvalidFingersError,
                     InvalidFixtureError, InvalidGripperError, InvalidKeepOutError,
                     InvalidParameterError, InvalidPolygonError, MalformedVerticesError,
                     NonFiniteCoordinateError, NonPlanarError, OutlineError, PieceFailedError,
                     RepeatedVertexError, SelfIntersectionError, TooFewVerticesError,
                     TooManyCandidatesError, TooManyVerticesError, UnknownAlgorithmError,
                     UnknownHandError, ZeroAreaError)
from .plan import DEFAULT_MAX_GRASPS, Plan, plan, PlanOptions
from .polygon import DEFAULT_MAX_VERTICES, Polygon, validate_polygon
from .polygon.default_part import DEFAULT_PART
from .result import GraspResult
from .solve import ALGORITHMS, DEFAULT_ALGORITHM, solve

if TYPE_CHECKING:  # the optional planners below load on first use (PEP 562 __getattr__)
    from .catalogue import Catalogue, Location
    from .fingers import FingerGrasp, FingerOptions, FingerPlan, plan_fingers
    from .fixtures import Fixture, FixtureOptions, FixturePlan, plan_fixture
    from .grippers import GripperGrasp, GripperOptions, GripperPlan, HANDS, plan_gripper
    from .outline import extract_outline, Outline

#: Public names of the optional planners and the subpackage that defines each. Importing
#: them eagerly would make every ``import grasp3_core`` (and every ``grasp3 plan``) pay for
#: four planners it does not use; they are imported on first access instead.
_LAZY = {
    'FingerGrasp': 'fingers', 'FingerOptions': 'fingers', 'FingerPlan': 'fingers',
    'plan_fingers': 'fingers',
    'Fixture': 'fixtures', 'FixtureOptions': 'fixtures', 'FixturePlan': 'fixtures',
    'plan_fixture': 'fixtures',
    'GripperGrasp': 'grippers', 'GripperOptions': 'grippers', 'GripperPlan': 'grippers',
    'HANDS': 'grippers', 'plan_gripper': 'grippers',
    'Outline': 'outline', 'extract_outline': 'outline',
    'Catalogue': 'catalogue', 'Location': 'catalogue',
}


# Import an optional planner's public name on first use (PEP 562).
__getattr__, __dir__ = lazy_names(__name__, _LAZY, globals())


__all__ = [
    'ALGORITHMS', 'DEFAULT_ALGORITHM', 'DEFAULT_MAX_GRASPS', 'DEFAULT_MAX_VERTICES',
    'DEFAULT_PART',
    'CoordinateRangeError', 'Grasp3Error', 'GraspResult', 'GripperGrasp', 'GripperOptions',
    'GripperPlan', 'HANDS',
    'InputFormatError', 'InvalidCenterError', 'InvalidGripperError',
    'InvalidKeepOutError', 'InvalidParameterError', 'InvalidPolygonError', 'Plan', 'PlanOptions',
    'MalformedVerticesError', 'NonFiniteCoordinateError', 'NonPlanarError', 'Outline',
    'OutlineError', 'Polygon',
    'RepeatedVertexError', 'SelfIntersectionError', 'TooFewVerticesError',
    'TooManyVerticesError', 'UnknownAlgorithmError', 'UnknownHandError', 'ZeroAreaError',
    'extract_outline', 'plan', 'plan_gripper', 'solve',
    'validate_polygon',
    'Fixture', 'FixtureOptions', 'FixturePlan', 'InvalidFixtureError', 'plan_fixture',
    'InvalidCandidateError', 'InvalidFingersError', 'TooManyCandidatesError',
    'FingerGrasp', 'FingerOptions', 'FingerPlan', 'plan_fingers',
    'Catalogue', 'CatalogueError', 'Location', 'PieceFailedError',
]
