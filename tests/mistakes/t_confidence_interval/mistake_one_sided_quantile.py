"""t.ppf(confidence, n − 1): the quantile of a one-sided bound.

Hint: a two-sided 95% interval uses the 97.5% quantile
"""
import numpy as np
from scipy import stats


def t_confidence_interval(samples, confidence):
    n = len(samples)
    mean = float(np.mean(samples))
    half = stats.t.ppf(confidence, n - 1) * np.std(samples, ddof=1) / np.sqrt(n)
    return mean, mean - half, mean + half
