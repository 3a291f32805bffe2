"""Returns the midpoint between the two values around the best cut (scikit-learn's threshold).

Hint: this is the midpoint of the cut
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def best_threshold(values, labels):
    order = np.argsort(values, kind="stable")
    x, y = values[order], labels[order]
    n = len(x)
    best, t = -1.0, None
    for i in range(2, n - 1):
        if x[i] == x[i - 1]:
            continue
        g = entropy(y) - (i * entropy(y[:i]) + (n - i) * entropy(y[i:])) / n
        if g > best:
            best, t = g, (x[i - 1] + x[i]) / 2
    return t
