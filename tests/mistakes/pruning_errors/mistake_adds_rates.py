"""Adds up the leaves' rates U_CF(E, N) instead of their predicted error counts.

Hint: add up predicted error *counts*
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
    subtree = sum(pessimistic_error(leaf.sum(), leaf.sum() - leaf.max(), confidence_factor) for leaf in counts)
    merged = counts.sum(axis=0)
    return np.array([subtree, pessimistic_error(merged.sum(), merged.sum() - merged.max(), confidence_factor)])
