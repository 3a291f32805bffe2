"""Returns the gain, never divided by the split information.

Hint: this is the gain itself
"""
import numpy as np


def entropy(labels):
    _, counts = np.unique(labels, return_counts=True)
    p = counts / counts.sum()
    return -np.sum(p * np.log2(p))


def gain_ratio(values, labels):
    remainder = sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
    return entropy(labels) - remainder
