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
What a gripper request asks for: the hand, its friction and its geometry (input units).

:class:`GripperOptions` is checked by :func:`check_gripper_options`, which raises a specific
:class:`~grasp3_core.errors.Grasp3Error` subclass for every bad value (``mu <= 0`` included:
two or three frictionless contacts never hold a planar part).  Models: ``docs/grippers.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

from .._values import plain
from ..anytime import check_time_limit
from ..checks import check_count, check_real
from ..errors import InvalidGripperError, UnknownHandError
from ..plan import DEFAULT_MAX_GRASPS
from ..polygon import DEFAULT_MAX_VERTICES
from ..tolerances import TOP_MAX

__all__ = ['DEFAULT_GRIPPER_MU', 'GripperOptions', 'HANDS', 'check_gripper_options']

#: The hands :func:`~grasp3_core.grippers.plan_gripper` plans for.
HANDS = ('parallel', 'three-jaw')

#: Default Coulomb friction of a gripper's fingertips (rubber pads on metal: about 0.5).
DEFAULT_GRIPPER_MU = 0.5


@dataclass(frozen=True)
class GripperOptions:
    """
    A gripper request.  Lengths are in the polygon's units (metres for ROS).

    Attributes
    ----------
    hand : 'parallel' (two jaws closing along one line) or 'three-jaw' (a centric gripper).
    mu : Coulomb friction of the fingertips, finite and > 0.
    finger_radius : fingertip disk radius, >= 0; contacts stay this far from edge ends.
    min_opening, max_opening : parallel jaw: the distance between the contacts lies in
        ``[min_opening, max_opening]``; the jaws start ``max_opening`` apart.
    min_radius, max_radius : three-jaw: the tips' common radius lies in
        ``[min_radius, max_radius]``; the tips start at ``max_radius``.
    top : also list the ``top`` best distinct grasps (distinct edge pairs or triples).
    max_grasps : at most this many grasps are listed (a longer listing is cut).
    max_vertices : largest accepted polygon.
    time_limit : seconds (> 0) or None: past it the search stops and the plan is the best
        found, ``certified = False`` with its ``gap`` (an anytime answer).

    """

    hand: str = 'parallel'
    mu: float = DEFAULT_GRIPPER_MU
    finger_radius: float = 0.0
    min_opening: float = 0.0
    max_opening: float = 0.085
    min_radius: float = 0.0
    max_radius: float = 0.1
    top: int = 0
    max_grasps: int = DEFAULT_MAX_GRASPS
    max_vertices: int = DEFAULT_MAX_VERTICES
    time_limit: float | None = None


def check_gripper_options(o: GripperOptions) -> None:
    """
    Refuse every option that is not of its documented type and range.

    Parameters
    ----------
    o : GripperOptions
        The options to check.

    Returns
    -------
    None
        The options are valid.

    Raises
    ------
    UnknownHandError
        ``hand`` is not one of :data:`HANDS`.
    InvalidGripperError
        ``mu`` not finite and > 0; a radius or opening negative or not finite; a maximum
        below its minimum or not > 0.
    InvalidParameterError
        ``top``, ``max_grasps`` or ``max_vertices`` not a whole number in range;
        ``time_limit`` not None nor a finite number > 0.

    Examples
    --------
    >>> check_gripper_options(GripperOptions(mu=0.0))
    Traceback (most recent call last):
    ...
    grasp3_core.errors.InvalidGripperError: mu must be finite and > 0, got 0.0

    """
    if not (isinstance(o.hand, str) and o.hand in HANDS):
        raise UnknownHandError(f"unknown hand {plain(o.hand)}; choose one of {', '.join(HANDS)}")
    check_real(o.mu, 'mu', minimum=0.0, exclusive=True, error=InvalidGripperError)
    check_real(o.finger_radius, 'finger_radius', minimum=0.0, error=InvalidGripperError)
    lo = check_real(o.min_opening, 'min_opening', minimum=0.0, error=InvalidGripperError)
    hi = check_real(o.max_opening, 'max_opening', minimum=0.0, exclusive=True,
                    error=InvalidGripperError)
    if lo > hi:
        raise InvalidGripperError(f'min_opening {lo:g} is larger than max_opening {hi:g}')
    lo = check_real(o.min_radius, 'min_radius', minimum=0.0, error=InvalidGripperError)
    hi = check_real(o.max_radius, 'max_radius', minimum=0.0, exclusive=True,
                    error=InvalidGripperError)
    if lo > hi:
        raise InvalidGripperError(f'min_radius {lo:g} is larger than max_radius {hi:g}')
    check_count(o.top, 'top', minimum=0, maximum=TOP_MAX)
    check_count(o.max_grasps, 'max_grasps', minimum=1)
    check_count(o.max_vertices, 'max_vertices', minimum=3)
    check_time_limit(o.time_limit)
