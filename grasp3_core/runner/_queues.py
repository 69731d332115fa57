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
The tasks waiting for a worker: a quick lane, and a fair lane shared round robin by kinds.

A task submitted with ``quick`` waits in the quick lane, any other in its kind's line of the
fair lane. Quick slots take only quick tasks; other slots take the fair lane's next task (the
kinds in turn, first come first served within a kind) and, when it is empty, a quick one.
Why a lane and round robin: docs/ros.md, "Queues". Not thread-safe: the runner's lock guards it.
"""

from __future__ import annotations

from collections import deque, OrderedDict
from typing import Any

__all__ = ['Lanes']


class Lanes:
    """The waiting tasks (objects with ``kind`` and ``lane``), in the order they will run."""

    def __init__(self) -> None:
        self._quick: deque[Any] = deque()
        self._kinds: OrderedDict[str, deque[Any]] = OrderedDict()

    def __len__(self) -> int:
        return len(self._quick) + sum(len(line) for line in self._kinds.values())

    def push(self, task: Any, *, front: bool = False) -> None:
        """Queue ``task`` at the end of its line (``front``: at its head, as next of its kind)."""
        if task.lane == 'quick':
            line = self._quick
        else:
            line = self._kinds.setdefault(task.kind, deque())
        if front:
            line.appendleft(task)
        else:
            line.append(task)

    def take(self, *, quick_slot: bool) -> Any | None:
        """Give the next task for a quick slot or another slot, out of its line; None: none."""
        if not quick_slot:
            for kind, line in self._kinds.items():
                if line:
                    self._kinds.move_to_end(kind)      # the other kinds go first next time
                    return line.popleft()
        return self._quick.popleft() if self._quick else None

    def remove(self, task: Any) -> bool:
        """Take ``task`` out of its line; False when it was not waiting."""
        for line in (self._quick, *self._kinds.values()):
            if task in line:
                line.remove(task)
                return True
        return False

    def position(self, task: Any) -> int | None:
        """
        Count the tasks of its lane that will run before ``task`` (None: it is not waiting).

        In the fair lane, round ``r`` takes the ``r``-th task of each kind, the kinds in their
        turn: the task ``i``-th of its kind waits for ``min(len, i)`` tasks of every other kind,
        one more of each kind whose turn comes before its own.
        """
        if task in self._quick:
            return self._quick.index(task)
        line = self._kinds.get(task.kind)
        if line is None or task not in line:
            return None
        i = line.index(task)
        ahead, before = i, True
        for kind, other in self._kinds.items():
            if kind == task.kind:
                before = False
                continue
            ahead += min(len(other), i + 1 if before else i)
        return ahead

    def counts(self) -> dict[str, int]:
        """Give the number of waiting tasks by kind (both lanes; kinds with none left out)."""
        counts: dict[str, int] = {}
        for task in (*self._quick, *(t for line in self._kinds.values() for t in line)):
            counts[task.kind] = counts.get(task.kind, 0) + 1
        return counts

    def clear(self) -> list[Any]:
        """Empty every line; give the tasks that waited."""
        waiting = [*self._quick, *(t for line in self._kinds.values() for t in line)]
        self._quick.clear()
        self._kinds.clear()
        return waiting
