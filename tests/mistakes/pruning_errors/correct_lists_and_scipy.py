"""Plain lists, with the pessimistic rate written with SciPy's normal quantile."""
import math

from scipy.stats import norm


def pessimistic_error(n_cases, n_errors, confidence_factor):
    if n_errors == 0:
        return 1.0 - confidence_factor ** (1.0 / n_cases)
    if n_errors + 0.5 >= n_cases:
        return 1.0
    z = norm.isf(confidence_factor)
    f = (n_errors + 0.5) / n_cases
    n = n_cases
    return (f + z**2 / (2 * n) + z * math.sqrt(f * (1 - f) / n + z**2 / (4 * n**2))) / (1 + z**2 / n)


def pruning_errors(leaf_class_counts, confidence_factor):
    leaves = [[int(c) for c in row] for row in leaf_class_counts]

    def predicted(row):
        return sum(row) * pessimistic_error(sum(row), sum(row) - max(row), confidence_factor)

    merged = [sum(column) for column in zip(*leaves)]
    return [sum(predicted(row) for row in leaves), predicted(merged)]
