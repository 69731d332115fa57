"""Placeholder until the arrangement sweep lands: delegates to the reference."""
from .brute import solve_brute


def solve_sweep(polygon):
    return solve_brute(polygon)
