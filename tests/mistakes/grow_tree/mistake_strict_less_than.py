"""Sends a case left when X < t: the cases equal to the threshold (t is a data value) go right.

Hint: send a case left when X[row, feature] ≤ threshold
"""
import numpy as np

from rlfd_teach import choose_split


def grow_tree(X, y, rows):
    split = choose_split(X, y, rows)
    if split is None:
        return [(-1, 0.0, int(np.argmax(np.bincount(y[rows]))))]
    feature, threshold = split
    left, right = rows[X[rows, feature] < threshold], rows[X[rows, feature] >= threshold]
    return [(feature, threshold, -1)] + grow_tree(X, y, left) + grow_tree(X, y, right)
