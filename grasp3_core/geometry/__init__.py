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
Shared planar geometry: inner normals, open slabs, their largest inscribed disk, metrics.

Below every hand: :mod:`.slabs` holds the edge geometry of paper section IV (inner normals,
open slabs, the largest disk inside an intersection of three slabs, feet of normals),
:mod:`.lp` the largest disk inside *all* slabs (a small exact LP; paper VI.B) and
:mod:`.metrics` the grasp quality of section II (``alpha_max``, ``rho_con``, ``rho_max``,
equilibrium forces).
"""

from .lp import common_slab_point, largest_disk
from .metrics import (alpha_max_of_angles, equilibrium_forces, gaps_of_angles, rho_con_of_alpha,
                      rho_max_of_alpha, RHO_TIE)
from .slabs import (edge_slabs, feet_on_edges, FORCE_CLOSURE_EPS, inner_normals, normal_angles,
                    site_slabs, slab_chebyshev_center, slab_chebyshev_radius, SLAB_TOL,
                    slab_triple_fit, SlabFit, Slabs, TWO_PI)

__all__ = [
    'FORCE_CLOSURE_EPS',
    'RHO_TIE',
    'SLAB_TOL',
    'TWO_PI',
    'SlabFit',
    'Slabs',
    'alpha_max_of_angles',
    'common_slab_point',
    'edge_slabs',
    'equilibrium_forces',
    'feet_on_edges',
    'gaps_of_angles',
    'inner_normals',
    'largest_disk',
    'normal_angles',
    'rho_con_of_alpha',
    'rho_max_of_alpha',
    'site_slabs',
    'slab_chebyshev_center',
    'slab_chebyshev_radius',
    'slab_triple_fit',
]
