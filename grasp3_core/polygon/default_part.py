"""The embedded default part: a non-convex bracket, 12 vertices, metres."""

import numpy as np

__all__ = ['DEFAULT_PART']

#: A 12 cm bracket with a notch and a chamfer, counter-clockwise, metres.
DEFAULT_PART = np.array([
    [0.000, 0.000],
    [0.120, 0.000],
    [0.120, 0.030],
    [0.085, 0.030],
    [0.070, 0.055],
    [0.095, 0.080],
    [0.095, 0.100],
    [0.040, 0.110],
    [0.010, 0.085],
    [0.030, 0.060],
    [0.030, 0.040],
    [0.000, 0.025],
])
