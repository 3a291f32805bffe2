"""Returns N·U_CF(E, N), the predicted number of errors, instead of the rate.

Hint: return the error *rate* U_CF(E, N)
"""
import math
from statistics import NormalDist


def pessimistic_error(n_cases, n_errors, confidence_factor):
    n, e = n_cases, n_errors
    if e == 0:
        return n * (1 - confidence_factor ** (1 / n))
    if e + 0.5 >= n:
        return float(n)
    z = NormalDist().inv_cdf(1 - confidence_factor)
    f = (e + 0.5) / n
    return n * (f + z * z / (2 * n) + z * math.sqrt(f / n - f * f / n + z * z / (4 * n * n))) / (1 + z * z / n)
