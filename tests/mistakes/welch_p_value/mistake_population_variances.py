"""Welch's t and degrees of freedom with NumPy's default ddof=0 variances.

Hint: use the sample variances (ddof=1)
"""
import numpy as np
from scipy import stats


def welch_p_value(a, b):
    va, vb = np.var(a) / len(a), np.var(b) / len(b)
    t = (np.mean(a) - np.mean(b)) / np.sqrt(va + vb)
    df = (va + vb) ** 2 / (va**2 / (len(a) - 1) + vb**2 / (len(b) - 1))
    return stats.t.sf(t, df)
