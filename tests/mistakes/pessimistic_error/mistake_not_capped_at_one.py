"""No cap: when every case is wrong, f = (E + 0.5)/N exceeds 1 and the square root of the formula fails.

Hint: when E + 0.5 ≥ N the limit is 1
"""
import math

from scipy.stats import norm


def pessimistic_error(n_cases, n_errors, confidence_factor):
    n = n_cases
    if n_errors == 0:
        return 1 - confidence_factor ** (1 / n)
    z = norm.ppf(1 - confidence_factor)
    f = (n_errors + 0.5) / n
    return (f + z * z / (2 * n) + z * math.sqrt(f / n - f * f / n + z * z / (4 * n * n))) / (1 + z * z / n)
