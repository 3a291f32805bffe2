"""Welch's statistic, but its p-value from the standard normal.

Hint: not from the normal
"""
import numpy as np
from scipy.stats import norm


def welch_p_value(a, b):
    se = np.sqrt(np.var(a, ddof=1) / len(a) + np.var(b, ddof=1) / len(b))
    return norm.sf((np.mean(a) - np.mean(b)) / se)
