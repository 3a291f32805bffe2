"""Student's t with n degrees of freedom instead of n − 1.

Hint: the t distribution has n − 1 degrees of freedom, not n
"""
import numpy as np
from scipy import stats


def t_confidence_interval(samples, confidence):
    samples = np.asarray(samples, dtype=float)
    n = samples.size
    half = stats.t.ppf(0.5 + confidence / 2, n) * samples.std(ddof=1) / n**0.5
    return samples.mean(), samples.mean() - half, samples.mean() + half
