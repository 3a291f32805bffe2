"""The interval over every episode of every trial, as if they were independent samples.

Hint: the episodes of one trial are not independent samples
"""
import numpy as np
from scipy import stats


def average_performance(curves, confidence):
    values = np.asarray(curves, dtype=float).ravel()
    n = len(values)
    half = stats.t.ppf(0.5 + confidence / 2, n - 1) * values.std(ddof=1) / np.sqrt(n)
    return values.mean(), values.mean() - half, values.mean() + half
