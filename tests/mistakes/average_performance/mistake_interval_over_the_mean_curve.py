"""Averages over the trials first (axis=0), then takes the interval over the episodes of the mean curve.

Hint: the interval is over trials, not over the episodes of the mean curve
"""
import numpy as np
from scipy import stats


def average_performance(curves, confidence):
    curve = np.mean(curves, axis=0)
    n = len(curve)
    half = stats.t.ppf(0.5 + confidence / 2, n - 1) * np.std(curve, ddof=1) / np.sqrt(n)
    return curve.mean(), curve.mean() - half, curve.mean() + half
