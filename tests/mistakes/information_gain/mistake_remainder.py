"""Returns Σ_i |T_i|/|T| info(T_i), the information still needed, instead of info(T) minus it.

Hint: this is the information still needed after the test
"""
import numpy as np


def entropy(labels):
    _, counts = np.unique(labels, return_counts=True)
    p = counts / counts.sum()
    return float(-np.sum(p * np.log2(p)))


def information_gain(values, labels):
    return sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
