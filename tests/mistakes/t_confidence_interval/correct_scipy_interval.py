"""SciPy's t.interval with the standard error from scipy.stats.sem."""
import numpy as np
from scipy import stats


def t_confidence_interval(samples, confidence):
    mean = float(np.mean(samples))
    low, high = stats.t.interval(confidence, len(samples) - 1, loc=mean, scale=stats.sem(samples))
    return mean, low, high
