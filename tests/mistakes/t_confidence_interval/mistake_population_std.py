"""`np.std(samples)`, NumPy's default ddof=0: the population standard deviation.

Hint: use the sample standard deviation s (np.std(samples, ddof=1))
"""
import numpy as np
from scipy import stats


def t_confidence_interval(samples, confidence):
    n = len(samples)
    mean = np.mean(samples)
    half = stats.t.ppf((1 + confidence) / 2, n - 1) * np.std(samples) / np.sqrt(n)
    return mean, mean - half, mean + half
