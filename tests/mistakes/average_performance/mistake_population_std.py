"""The trials' averages with NumPy's default ddof=0 in the standard deviation.

Hint: use the sample standard deviation (ddof=1) of the trials' averages
"""
import numpy as np
from scipy import stats


def average_performance(curves, confidence):
    averages = np.mean(curves, axis=1)
    n = averages.shape[0]
    half = stats.t.ppf(0.5 + confidence / 2, n - 1) * np.std(averages) / np.sqrt(n)
    return np.mean(averages), np.mean(averages) - half, np.mean(averages) + half
