"""The normal approximation for every E, also E = 0, where C4.5 uses the exact binomial limit.

Hint: for E = 0 C4.5 uses the exact limit U_CF(0, N) = 1 − CF^(1/N)
"""
import math
from statistics import NormalDist


def pessimistic_error(n_cases, n_errors, confidence_factor):
    n = n_cases
    if n_errors + 0.5 >= n:
        return 1.0
    z = NormalDist().inv_cdf(1 - confidence_factor)
    f = (n_errors + 0.5) / n
    return (f + z * z / (2 * n) + z * math.sqrt(f / n - f * f / n + z * z / (4 * n * n))) / (1 + z * z / n)
