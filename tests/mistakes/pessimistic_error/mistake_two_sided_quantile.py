"""z = Φ⁻¹(1 − CF/2), the quantile of a two-sided interval.

Hint: U_CF is a one-sided limit
"""
import math
from statistics import NormalDist


def pessimistic_error(n_cases, n_errors, confidence_factor):
    n, e = n_cases, n_errors
    if e == 0:
        return 1 - confidence_factor ** (1 / n)
    if e + 0.5 >= n:
        return 1.0
    z = NormalDist().inv_cdf(1 - confidence_factor / 2)
    f = (e + 0.5) / n
    return (f + z * z / (2 * n) + z * math.sqrt(f / n - f * f / n + z * z / (4 * n * n))) / (1 + z * z / n)
