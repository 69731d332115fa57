"""The paper's hand: three frictionless point fingers, optimal under ``rho_con``.

One module per idea of *Three Finger Optimal Planar Grasp*:

- :mod:`.brute`: the O(n^3) reference of section IV;
- :mod:`.sweep`: the O(n^2 log n) arrangement walk of section V, with :mod:`.active_set`
  (the sorted active set) and :mod:`.triples` (best-first triple listing, its exact shortcut);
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
