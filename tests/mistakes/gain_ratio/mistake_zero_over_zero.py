"""gain / split info with no guard: a single-valued attribute gives 0/0 = NaN.

Hint: an attribute with one value does not split the cases
"""
import numpy as np


def entropy(labels):
    _, counts = np.unique(labels, return_counts=True)
    p = counts / counts.sum()
    return -np.sum(p * np.log2(p))


def gain_ratio(values, labels):
    gain = entropy(labels) - sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.float64(gain) / np.float64(entropy(values))
