"""Lists the > subtree before the ≤ subtree.

Hint: after a test comes its ≤ subtree
"""
import numpy as np

from rlfd_teach import choose_split


def grow_tree(X, y, rows):
    split = choose_split(X, y, rows)
    if split is None:
        return [(-1, 0.0, int(np.argmax(np.bincount(y[rows]))))]
    f, t = split
    return ([(f, t, -1)] + grow_tree(X, y, rows[X[rows, f] > t]) + grow_tree(X, y, rows[X[rows, f] <= t]))
