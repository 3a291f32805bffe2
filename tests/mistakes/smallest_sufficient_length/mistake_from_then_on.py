"""The first length from which every longer length stays above the threshold.

Hint: the claims take the first length that reaches the threshold
"""
import numpy as np


def smallest_sufficient_length(lengths, values, threshold):
    below = np.flatnonzero(np.asarray(values) < threshold)
    start = below[-1] + 1 if len(below) else 0
    return lengths[start]
