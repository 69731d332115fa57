"""grasp3_core: exact optimal three-finger frictionless planar grasps (no ROS).

Given a simple polygon, find three contact points on the open interiors of
three edges whose inner normals are concurrent and positively span the plane,
maximising the residual radius ``rho_con = cos(alpha_max / 2)``.

>>> from grasp3_core import solve
>>> r = solve([[0, 0], [2, 0], [2, 1], [0, 1]])   # no rectangle has one
>>> r.feasible
False
"""

from .polygon.default_part import DEFAULT_PART
from .errors import (Grasp3Error, InputFormatError, InvalidCenterError, InvalidKeepOutError,
                     InvalidParameterError, InvalidPolygonError, MalformedVerticesError,
                     NonFiniteCoordinateError, NonPlanarError, RepeatedVertexError,
                     SelfIntersectionError, TooFewVerticesError, TooManyVerticesError,
                     UnknownAlgorithmError, ZeroAreaError)
from .plan import Plan, PlanOptions, plan
from .polygon import DEFAULT_MAX_VERTICES, Polygon, validate_polygon
from .result import GraspResult
from .solve import ALGORITHMS, DEFAULT_ALGORITHM, solve

__all__ = [
    'ALGORITHMS', 'DEFAULT_ALGORITHM', 'DEFAULT_MAX_VERTICES', 'DEFAULT_PART',
    'Grasp3Error', 'GraspResult', 'InputFormatError', 'InvalidCenterError',
    'InvalidKeepOutError', 'InvalidParameterError', 'InvalidPolygonError', 'Plan', 'PlanOptions',
    'MalformedVerticesError', 'NonFiniteCoordinateError', 'NonPlanarError', 'Polygon',
    'RepeatedVertexError', 'SelfIntersectionError', 'TooFewVerticesError',
    'TooManyVerticesError', 'UnknownAlgorithmError', 'ZeroAreaError', 'plan', 'solve',
    'validate_polygon',
]
