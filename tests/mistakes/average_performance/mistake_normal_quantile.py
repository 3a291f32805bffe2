"""The trials' averages are right, but the interval uses the normal's z instead of Student's t.

Hint: with n trials use Student's t with n − 1 degrees of freedom
"""
import numpy as np
from scipy import stats


def average_performance(curves, confidence):
    averages = np.asarray(curves).mean(axis=1)
    z = stats.norm.ppf(0.5 + confidence / 2)
    half = z * averages.std(ddof=1) / np.sqrt(len(averages))
    return averages.mean(), averages.mean() - half, averages.mean() + half
