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
The protocol every plan served by the node follows: prepare, submit, finish or fail, publish.

A :class:`PlanTask` turns a request into a :class:`Job` (the worker's call) and the worker's
value into a response and an :class:`Answer`; :class:`grasp3_ros.serving.Server` does the rest
for every task alike (queues, bounds, failures, feedback, publishing). One module per task
beside this one; docs/ros.md, "Serving".
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
import math
from typing import Any, Callable, ClassVar, Protocol

from geometry_msgs.msg import PolygonStamped
from grasp3_core.polygon import PlanarPolygon
from grasp3_ros.conversions import planar_polygon_from_msg
from grasp3_ros.params import Settings

__all__ = ['Answer', 'CloudOutline', 'Inputs', 'Job', 'PlanTask', 'Progress', 'Refused',
           'check_frame', 'plane_of_request']


class Refused(Exception):
    """A request answered before or instead of planning (the message is the answer)."""


@dataclass
class Job:
    """
    One plan of a task: the worker's call, the answer's header, and what ``finish`` needs.

    Attributes
    ----------
    header : std_msgs.msg.Header
        Frame and stamp of the answer (the input's).
    fn, args :
        The worker's call ``fn(*args)``: a picklable ``grasp3_core`` function.
    settings : Settings
        The node's parameters, read once for this plan.
    context :
        Whatever ``finish``, ``messages`` and ``progress`` need (the plane, keep-outs, ...).
    quick : bool
        Expected to take milliseconds: it may run in the quick lane (docs/ros.md, "Queues").
    report : bool
        ``fn`` takes ``report=`` and reports a best-so-far value while it runs (anytime).
    split : (vertices, options) or None
        The plan may run as pieces (:class:`grasp3_core.split.SplitRun`): its part and
        options, the same plan as ``fn(*args)``'s.

    """

    header: Any
    fn: Callable[..., Any]
    args: tuple
    settings: Settings
    context: Any = None
    quick: bool = False
    report: bool = False
    split: tuple[Any, Any] | None = None


@dataclass(frozen=True)
class Answer:
    """
    How a plan was answered: its one-line message, and whether the result is certified.

    ``certified`` false: an anytime best so far, within ``gap`` of the optimum (the task's
    quality measure); true: exact (``gap`` 0).
    """

    message: str
    certified: bool = True
    gap: float = 0.0


@dataclass(frozen=True)
class Progress:
    """What a running plan's report says: fraction done, best so far and its gap (NaN: none)."""

    progress: float = math.nan
    best: float = math.nan
    gap: float = math.nan


@dataclass(frozen=True)
class CloudOutline:
    """The outline extracted from a cloud of the ``cloud`` topic, and the cloud's header."""

    header: Any
    outline: Any            # grasp3_core.outline.Outline


class Inputs(Protocol):
    """What a task's ``prepare`` may ask of the node."""

    settings: Settings

    def polygon(self, requested: PolygonStamped) -> PolygonStamped:
        """Give ``requested``, or with no points the latest polygon on the topic (or refuse)."""

    def outline(self) -> CloudOutline:
        """Give the outline of the latest cloud; refuse when there is none yet."""


def check_frame(what: str, frame_id: str) -> None:
    """Refuse an empty or white-space ``frame_id``: tf and RViz could not place a result."""
    if not frame_id.strip():
        blank = ' (only white space)' if frame_id else ''
        raise Refused(f'{what} header.frame_id is empty{blank}: say which frame its points are '
                      'in (tf and RViz cannot place a result without one)')


def plane_of_request(request: Any, inputs: Inputs) -> tuple[PolygonStamped, PlanarPolygon]:
    """Give a request's polygon (or the latest on the topic) and its fitted plane."""
    polygon = inputs.polygon(request.polygon)
    check_frame('polygon', polygon.header.frame_id)
    return polygon, planar_polygon_from_msg(polygon, inputs.settings.planarity_tolerance)


class PlanTask(ABC):
    """
    One kind of plan the node serves: a service and an action of one name, or a topic's.

    Subclasses set :attr:`name`, :attr:`service` and :attr:`action` and implement
    :meth:`prepare` and :meth:`finish`; the other hooks have defaults.
    """

    #: The kind of plan: the service's and action's name, and the queue's.
    name: ClassVar[str]
    #: The service type (``grasp3.srv.*``), None for a topic's task.
    service: ClassVar[Any] = None
    #: The action type (``grasp3.action.*``): goal = request, result = response.
    action: ClassVar[Any] = None
    #: The modules of the worker's calls: every worker imports them before its first task.
    worker_modules: ClassVar[tuple[str, ...]] = ()

    @abstractmethod
    def prepare(self, request: Any, inputs: Inputs) -> Job:
        """Turn a request into a job; raise a ``Grasp3Error`` or :class:`Refused` to refuse it."""

    @abstractmethod
    def finish(self, value: Any, job: Job, response: Any) -> Answer:
        """Fill ``response`` from the worker's value (``success`` is set by the caller)."""

    def header_of(self, request: Any) -> Any:
        """Give the header of a request's answer before it is prepared."""
        return request.polygon.header

    def failed(self, response: Any, header: Any) -> None:
        """Make ``response`` a failure's answer: nothing computed (NaN floats), in ``header``."""

    def messages(self, value: Any, job: Job, *, markers: bool) -> dict[str, Any]:
        """Give what a ``publish`` request publishes, topic -> message (``markers``: drawn)."""
        return {'grasp_markers': self.markers(value, job)} if markers else {}

    def markers(self, value: Any, job: Job) -> Any:
        """Draw a plan: its ``grasp_markers`` array (:mod:`grasp3_ros.markers`)."""
        raise NotImplementedError(f'{self.name} draws no markers')

    def noted(self, value: Any, job: Job) -> dict[str, Any]:
        """Give what a finished plan leaves for later requests, by name (``outline``)."""
        return {}

    def progress(self, report: Any, job: Job) -> Progress:
        """Read a running plan's last report (an anytime planner's best so far)."""
        return Progress()

    def partial(self, report: Any, job: Job, response: Any) -> Answer | None:
        """Answer a timed-out plan from its last report (a best so far), or None: it failed."""
        return None
