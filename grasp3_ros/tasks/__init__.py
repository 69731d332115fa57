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
What the node plans, one module a task, all through one protocol (:mod:`.protocol`).

:data:`SERVED` are the tasks served as a service and an action of one name each, in the order
the node creates them; a new task is a module here and a line in it. The topics' tasks are
:data:`POLYGON` (``polygon``) and :data:`CLOUD` (``cloud``).
"""

from grasp3_ros.tasks.cloud_outline import CloudRequest, CloudTask, TopicAnswer
from grasp3_ros.tasks.fingers import FingersTask
from grasp3_ros.tasks.fixture import FixtureTask
from grasp3_ros.tasks.gripper import GripperTask
from grasp3_ros.tasks.locate_part import LocatePartTask
from grasp3_ros.tasks.plan_grasp import PlanGraspTask
from grasp3_ros.tasks.protocol import (Answer, CloudOutline, Inputs, Job, PlanTask, Progress,
                                       Refused)

__all__ = ['Answer', 'CLOUD', 'CloudOutline', 'CloudRequest', 'Inputs', 'Job', 'POLYGON',
           'PlanTask', 'Progress', 'Refused', 'SERVED', 'TopicAnswer', 'WORKER_MODULES']

#: The tasks served as services and actions, by name.
SERVED: tuple[PlanTask, ...] = (PlanGraspTask(), GripperTask(), FingersTask(), FixtureTask(),
                                LocatePartTask())
#: The task of each polygon on the ``polygon`` topic (``plan_grasp`` of a plain request).
POLYGON: PlanTask = SERVED[0]
#: The task of each cloud on the ``cloud`` topic.
CLOUD: PlanTask = CloudTask()
#: What every worker imports before its first task (the tasks' modules).
WORKER_MODULES: tuple[str, ...] = tuple(sorted({m for t in (*SERVED, CLOUD)
                                                for m in t.worker_modules}))
