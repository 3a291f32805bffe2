"""mean ± t · s: the standard deviation instead of the standard error s/√n.

Hint: its width uses the standard error s/√n
"""
import numpy as np
from scipy import stats


def t_confidence_interval(samples, confidence):
    mean, s = np.mean(samples), np.std(samples, ddof=1)
    t = stats.t.ppf(0.5 + confidence / 2, len(samples) - 1)
    return mean, mean - t * s, mean + t * s
