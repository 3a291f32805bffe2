"""The normal approximation with f = E/N, without the +0.5 continuity correction.

Hint: use the continuity correction f = (E + 0.5)/N
"""
import math
from statistics import NormalDist


def pessimistic_error(n_cases, n_errors, confidence_factor):
    n = n_cases
    if n_errors == 0:
        return 1 - confidence_factor ** (1 / n)
    if n_errors + 0.5 >= n:
        return 1.0
    z = NormalDist().inv_cdf(1 - confidence_factor)
    f = n_errors / n
    return (f + z * z / (2 * n) + z * math.sqrt(f / n - f * f / n + z * z / (4 * n * n))) / (1 + z * z / n)
