"""Shannon entropy with `np.log`: nats, not bits.

Hint: this is the entropy in nats
"""
import numpy as np


def entropy(labels):
    _, counts = np.unique(labels, return_counts=True)
    p = counts / len(labels)
    return -np.sum(p * np.log(p))
