"""The gain is right, but its entropy uses `np.bincount`: a subset without some class gives NaN.

Hint: in T or a subset T_i, a class between 0 and the largest label has no case
"""
import numpy as np


def entropy(labels):
    p = np.bincount(labels) / len(labels)
    return -np.sum(p * np.log2(p))


def information_gain(values, labels):
    remainder = 0.0
    for v in set(values.tolist()):
        subset = labels[values == v]
        remainder += len(subset) / len(labels) * entropy(subset)
    return entropy(labels) - remainder
