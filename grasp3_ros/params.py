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

"""The grasp3 node's parameters: declarations with descriptors and ranges, run-time checks.

All of them may change at run time; a change takes effect on the next plan. Values out of
their range, of the wrong type, or an unknown algorithm are refused (``ros2 param set`` then
prints the reason) and the old value stays. The defaults equal ``config/grasp3.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass

from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                SetParametersResult)

from grasp3_core import ALGORITHMS, DEFAULT_ALGORITHM

__all__ = ['DEFAULTS', 'LIMITS', 'Settings', 'check_parameters', 'declare_parameters',
           'settings_of']

#: Default value of each parameter (as in config/grasp3.yaml).
DEFAULTS = {
    'algorithm': DEFAULT_ALGORITHM,
    'max_vertices': 1000,       # below the core's limit: a node should answer in seconds
    'planarity_tolerance': 1e-3,
    'marker_scale': 0.005,
    'publish_markers': True,
}

#: Closed ranges of the numeric parameters.
LIMITS = {
    'max_vertices': (3, 100_000),
    'planarity_tolerance': (0.0, 1.0),
    'marker_scale': (1e-4, 1.0),
}


@dataclass(frozen=True)
class Settings:
    """A consistent snapshot of the parameters, read once per plan."""

    algorithm: str
    max_vertices: int
    planarity_tolerance: float
    marker_scale: float
    publish_markers: bool


def _descriptors() -> dict[str, ParameterDescriptor]:
    lo, hi = LIMITS['max_vertices']
    tol_lo, tol_hi = LIMITS['planarity_tolerance']
    sc_lo, sc_hi = LIMITS['marker_scale']
    return {
        'algorithm': ParameterDescriptor(
            description="solver: 'sweep' (the paper's O(n^2 log n) arrangement sweep) or "
                        "'brute' (the O(n^3) reference); both exact",
            additional_constraints=f"one of: {', '.join(ALGORITHMS)}"),
        'max_vertices': ParameterDescriptor(
            description='polygons with more points are refused',
            integer_range=[IntegerRange(from_value=lo, to_value=hi, step=1)]),
        'planarity_tolerance': ParameterDescriptor(
            description='largest distance [m] of a polygon point from the fitted plane',
            floating_point_range=[FloatingPointRange(from_value=tol_lo, to_value=tol_hi,
                                                     step=0.0)]),
        'marker_scale': ParameterDescriptor(
            description='arrow shaft diameter [m] of grasp_markers; other sizes follow it',
            floating_point_range=[FloatingPointRange(from_value=sc_lo, to_value=sc_hi,
                                                     step=0.0)]),
        'publish_markers': ParameterDescriptor(
            description='publish visualization markers on grasp_markers'),
    }


def check_parameters(parameters) -> SetParametersResult:
    """Accept or refuse a set of parameter changes (``rclpy.Parameter`` objects).

    rclpy itself enforces the declared types and ranges; this adds what a descriptor cannot
    say (the algorithm names) and repeats the ranges so the check holds on its own.
    """
    for p in parameters:
        value = p.value
        if p.name == 'algorithm' and value not in ALGORITHMS:
            return SetParametersResult(
                successful=False,
                reason=f"algorithm must be one of {', '.join(ALGORITHMS)}, got {value!r}")
        if p.name in LIMITS:
            lo, hi = LIMITS[p.name]
            if isinstance(value, bool) or not isinstance(value, (int, float)) \
                    or not lo <= value <= hi:
                return SetParametersResult(
                    successful=False, reason=f'{p.name} must be in [{lo}, {hi}], got {value!r}')
    return SetParametersResult(successful=True)


def declare_parameters(node) -> Settings:
    """Declare every parameter on ``node`` and register the run-time check.

    Raises
    ------
    rclpy.exceptions.InvalidParameterValueException
        A value given at start-up (a params file, ``-p``) is out of range.
    ValueError
        The start-up algorithm is unknown.
    """
    descriptors = _descriptors()
    node.declare_parameters('', [(name, DEFAULTS[name], descriptors[name])
                                 for name in DEFAULTS])
    result = check_parameters([node.get_parameter(name) for name in DEFAULTS])
    if not result.successful:
        raise ValueError(result.reason)
    node.add_on_set_parameters_callback(check_parameters)
    return settings_of(node)


def settings_of(node) -> Settings:
    """The node's current parameter values."""
    values = {p.name: p.value for p in node.get_parameters(list(DEFAULTS))}
    return Settings(**values)
