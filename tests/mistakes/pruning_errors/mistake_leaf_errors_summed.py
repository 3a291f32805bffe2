"""The replacing leaf's E is the sum of the leaves' errors, not the cases outside the overall majority class.

Hint: the leaf that replaces the subtree predicts its majority class for all the cases
"""
import math
from statistics import NormalDist

import numpy as np


def pessimistic_error(n_cases, n_errors, confidence_factor):
    n = n_cases
    if n_errors == 0:
        return 1.0 - confidence_factor ** (1.0 / n)
    if n_errors + 0.5 >= n:
        return 1.0
    z = NormalDist().inv_cdf(1.0 - confidence_factor)
    f = (n_errors + 0.5) / n
    return (f + z * z / (2 * n) + z * math.sqrt(f / n - f * f / n + z * z / (4 * n * n))) / (1 + z * z / n)


def pruning_errors(leaf_class_counts, confidence_factor):
    counts = np.asarray(leaf_class_counts)
    sizes, errors = counts.sum(axis=1), counts.sum(axis=1) - counts.max(axis=1)
    subtree = sum(n * pessimistic_error(n, e, confidence_factor) for n, e in zip(sizes, errors))
    n, e = sizes.sum(), errors.sum()
    return np.array([subtree, n * pessimistic_error(n, e, confidence_factor)])
