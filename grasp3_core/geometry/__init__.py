"""Shared planar geometry: inner normals, open slabs, their largest inscribed disk, metrics.

Below every hand: :mod:`.slabs` holds the edge geometry of paper section IV (inner normals,
open slabs, the largest disk inside an intersection of slabs, feet of normals) and
:mod:`.metrics` the grasp quality of section II (``alpha_max``, ``rho_con``, ``rho_max``,
equilibrium forces).
"""

from .metrics import (RHO_TIE, alpha_max_of_angles, equilibrium_forces, gaps_of_angles,
                      rho_con_of_alpha, rho_max_of_alpha)
from .slabs import (FORCE_CLOSURE_EPS, SLAB_TOL, TWO_PI, Slabs, edge_slabs, feet_on_edges,
                    inner_normals, normal_angles, site_slabs, slab_chebyshev_center,
                    slab_chebyshev_radius)

__all__ = [
    'FORCE_CLOSURE_EPS',
    'RHO_TIE',
    'SLAB_TOL',
    'TWO_PI',
    'Slabs',
    'alpha_max_of_angles',
    'edge_slabs',
    'equilibrium_forces',
    'feet_on_edges',
    'gaps_of_angles',
    'inner_normals',
    'normal_angles',
    'rho_con_of_alpha',
    'rho_max_of_alpha',
    'site_slabs',
    'slab_chebyshev_center',
    'slab_chebyshev_radius',
]
