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
``--time-limit`` and ``--jobs``: of ``grasp3 plan --gripper``, ``fingers`` and ``fixture``.

A time limit makes the planner answer its best so far when it runs out (``certified:
false`` with its ``gap``); jobs split the search into pieces run in worker processes
(:func:`grasp3_core.split.plan_in_pieces`) and merged into the same plan.  docs/anytime.md.
"""

from __future__ import annotations

import argparse
from typing import Any, Callable

from .argtypes import int_at_least, positive

__all__ = ['PIECE_MARGIN_S', 'add_anytime_arguments', 'run_planner']

#: Seconds a piece's worker may run past the time limit before the runner stops it (the
#: piece answers at the limit; this only covers starting the worker and merging).
PIECE_MARGIN_S = 30.0


def add_anytime_arguments(parser: argparse.ArgumentParser) -> None:
    """Add ``--time-limit S`` and ``--jobs N`` to a planning command."""
    g = parser.add_argument_group('time and workers (docs/anytime.md)')
    g.add_argument('--time-limit', type=positive, metavar='S',
                   help='stop the search after S seconds and answer the best found so far '
                        '("certified": false, with its "gap" to the bound)')
    g.add_argument('--jobs', type=int_at_least(1), default=1, metavar='N',
                   help='split the search into N pieces planned in N worker processes '
                        '(the same plan; default 1: in this process)')


def run_planner(planner: Callable[..., Any], vertices: Any, options: Any, jobs: int) -> Any:
    """Plan in this process (``jobs`` 1) or in ``jobs`` pieces on as many workers."""
    if jobs <= 1:
        return planner(vertices, options)
    from grasp3_core.split import plan_in_pieces
    limit = getattr(options, 'time_limit', None)
    return plan_in_pieces(getattr(vertices, 'vertices', vertices), options, jobs,
                          timeout=None if limit is None else limit + PIECE_MARGIN_S)
