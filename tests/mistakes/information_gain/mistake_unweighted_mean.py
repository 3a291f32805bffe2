"""info(T) minus the plain mean of the subsets' entropies.

Hint: weight each subset's entropy by its share of the cases
"""
import numpy as np


def entropy(labels):
    _, counts = np.unique(labels, return_counts=True)
    p = counts / counts.sum()
    return float(-np.sum(p * np.log2(p)))


def information_gain(values, labels):
    return entropy(labels) - np.mean([entropy(labels[values == v]) for v in np.unique(values)])
