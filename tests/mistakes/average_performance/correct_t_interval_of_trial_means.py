"""SciPy's t.interval over the per-trial means, with the standard error from scipy.stats.sem."""
import numpy as np
from scipy import stats


def average_performance(curves, confidence):
    per_trial = [float(np.mean(trial)) for trial in curves]
    mean = float(np.mean(per_trial))
    low, high = stats.t.interval(confidence, len(per_trial) - 1, loc=mean, scale=stats.sem(per_trial))
    return mean, low, high
