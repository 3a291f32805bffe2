"""Class shares from `np.bincount`: a class below the largest label with no case gives 0 · log 0 = NaN.

Hint: 0 · log 0 is NaN in NumPy: a class that does not occur contributes nothing
"""
import numpy as np


def entropy(labels):
    p = np.bincount(labels) / len(labels)
    return float(-np.sum(p * np.log2(p)))
