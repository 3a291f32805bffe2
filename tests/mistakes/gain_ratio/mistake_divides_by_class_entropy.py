"""Divides the gain by info(T), the entropy of the classes, instead of the split information.

Hint: this divides by the class entropy info(T)
"""
import numpy as np


def entropy(labels):
    _, counts = np.unique(labels, return_counts=True)
    p = counts / counts.sum()
    return -np.sum(p * np.log2(p))


def gain_ratio(values, labels):
    info = entropy(labels)
    gain = info - sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
    return gain / info if info > 0 else 0.0
