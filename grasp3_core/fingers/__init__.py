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
m fingers on preselected points (paper VI.D): the optimal frictionless form-closure grasp.

:func:`plan_fingers` with :class:`FingerOptions` chooses m (4..6) of k candidate contacts
(generated along the edges at a spacing, or given) maximising the frictionless epsilon of
their unit normal wrenches, exactly (a certified branch and bound, tested against the plain
O(k^m) :mod:`~grasp3_core.fingers.reference`), and reports the contact forces resisting the
worst unit disturbance.  Algorithm, proof, bounds and JSON: docs/fingers.md.
"""

from .candidates import Candidates, explicit_candidates, generate_candidates
from .options import check_finger_options, FINGER_COUNTS, FingerOptions, normalize_candidates
from .planner import candidate_wrenches, place_candidates, plan_fingers
from .results import FingerGrasp, FingerPlan

__all__ = ['Candidates', 'FINGER_COUNTS', 'FingerGrasp', 'FingerOptions', 'FingerPlan',
           'candidate_wrenches', 'check_finger_options', 'explicit_candidates',
           'generate_candidates', 'normalize_candidates', 'place_candidates', 'plan_fingers']
