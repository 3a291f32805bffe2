"""−Σ |T_j| log₂(|T_j|/|T|): the counts multiply the logarithm instead of the shares.

Hint: use the class *proportions*
"""
import numpy as np


def entropy(labels):
    _, counts = np.unique(labels, return_counts=True)
    return float(-np.sum(counts * np.log2(counts / counts.sum())))
