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
The paper's hand, three frictionless point fingers optimal under ``rho_con``: a module an idea.

- :mod:`.brute`: the O(n^3) reference of section IV;
- :mod:`.sweep`: the O(n^2 log n) arrangement walk of section V (with :mod:`.arrangement`,
  :mod:`.active_set`, :mod:`.shortcut`, :mod:`.ties`, :mod:`.triples`: docs/sweep.md);
- :mod:`.circular`: the best triple of unit-circle points (VI.B, circular parts);
- :mod:`.centered`: the grasp through a fixed centre (VI.B);
- :mod:`.optima`: all optimal grasps, an epsilon band, the top k (VI.C);
- :mod:`.friction`: closure quality with friction (section III).
"""

from .brute import brute_optimal_triples, solve_brute
from .centered import check_center, solve_fixed_center
from .sweep import solve_sweep, sweep_optimal_triples

__all__ = [
    'brute_optimal_triples',
    'check_center',
    'solve_brute',
    'solve_fixed_center',
    'solve_sweep',
    'sweep_optimal_triples',
]
