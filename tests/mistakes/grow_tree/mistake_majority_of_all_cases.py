"""Each leaf's class is the majority of all of y, not of the leaf's own rows.

Hint: a leaf predicts the majority class of *its own* cases
"""
import numpy as np

from rlfd_teach import choose_split


def grow_tree(X, y, rows):
    split = choose_split(X, y, rows)
    if split is None:
        return [(-1, 0.0, int(np.bincount(y).argmax()))]
    feature, threshold = split
    goes_left = X[rows, feature] <= threshold
    return [(feature, threshold, -1)] + grow_tree(X, y, rows[goes_left]) + grow_tree(X, y, rows[~goes_left])
