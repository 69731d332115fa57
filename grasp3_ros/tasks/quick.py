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
Which plans are quick (the quick lane's cost model), and how long one may run there.

A quick plan runs in the quick lane; past :data:`QUICK_TIME` it moves to the fair lane, so a
wrong guess costs the quick lane at most that. Measured on 2 shared cores (docs/ros.md,
"Queues"): the sweep plans a 300-vertex polygon in 2-9 ms, brute a 100-vertex one in 30-80 ms,
walk in 90 ms, a friction report costs about 1.4 ms a grasp; gripper, finger and fixture plans
take 0.1 s to minutes and are never quick; a locate takes 15-35 ms, once its worker has read
the catalogue.
"""

from __future__ import annotations

from grasp3_core import PlanOptions

__all__ = ['QUICK_CATALOGUE_BYTES', 'QUICK_REFERENCE_VERTICES', 'QUICK_LISTED', 'QUICK_TIME',
           'QUICK_VERTICES', 'quick_locate', 'quick_three_finger']

#: Seconds a quick plan may run in the quick lane before it moves to the fair lane: about
#: ten times the slowest plan the rules below call quick.
QUICK_TIME = 0.5
#: Most vertices of a quick sweep plan (a few ms up to here, tens of ms on the lattice family).
QUICK_VERTICES = 400
#: Most vertices of a quick plan by a reference solver (brute, O(n^3): 30-80 ms at 100; walk,
#: the sweep's walk in pure Python: about 90 ms).
QUICK_REFERENCE_VERTICES = 100
#: Most grasps a quick plan lists (top_k), each with its friction report: about 0.15 s.
QUICK_LISTED = 100
#: Largest catalogue file [bytes] whose locates are quick: a worker reads a catalogue once,
#: at about 0.6 s of CPU per MB of JSON (1,000 plates without plans, 0.59 MB: 0.37 s; 20 with
#: three-finger and parallel plans, 65 KB: 10 ms), so a quick worker's first locate stays
#: within QUICK_TIME up to here; a larger one is read by the fair lane's workers (warmed at
#: start-up) and never moved, killed and read again.
QUICK_CATALOGUE_BYTES = 500_000


def quick_three_finger(n: int, options: PlanOptions) -> bool:
    """
    Tell whether a three-finger plan of an ``n``-gon with ``options`` is quick.

    Listing every optimal grasp (``all_optimal``) is quick only when ``top`` caps it.
    """
    limit = QUICK_VERTICES if options.algorithm == 'sweep' else QUICK_REFERENCE_VERTICES
    listed = options.top if options.top else (0 if not options.all_optimal else None)
    return n <= limit and listed is not None and listed <= QUICK_LISTED


def quick_locate(catalogue_bytes: int, plan_unknown: bool) -> bool:
    """
    Tell whether a locate in a catalogue file of ``catalogue_bytes`` is quick.

    Planning an unknown part (``plan_unknown``) may run a gripper's or a fixture's search:
    never quick.
    """
    return catalogue_bytes <= QUICK_CATALOGUE_BYTES and not plan_unknown
