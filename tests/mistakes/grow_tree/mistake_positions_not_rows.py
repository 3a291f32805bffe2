"""Splits with `np.flatnonzero` of the node's mask: positions within `rows`, not the row indices themselves.

Hint: grow both sides from their own rows
"""
import numpy as np

from rlfd_teach import choose_split


def grow_tree(X, y, rows):
    split = choose_split(X, y, rows)
    if split is None:
        return [(-1, 0.0, int(np.argmax(np.bincount(y[rows]))))]
    feature, threshold = split
    left = np.flatnonzero(X[rows, feature] <= threshold)
    right = np.flatnonzero(X[rows, feature] > threshold)
    return [(feature, threshold, -1)] + grow_tree(X, y, left) + grow_tree(X, y, right)
