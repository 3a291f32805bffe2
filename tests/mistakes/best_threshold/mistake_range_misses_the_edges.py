"""An off-by-one in the range of cuts: `range(3, n - 2)` never tries a cut with exactly 2 cases on a side.

Hint: the best cut here leaves exactly 2 cases on one side
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def best_threshold(values, labels):
    order = np.argsort(values, kind="stable")
    x, y = values[order], labels[order]
    n, best, threshold = len(x), -np.inf, None
    for i in range(3, n - 2):
        if x[i - 1] == x[i]:
            continue
        gain = entropy(y) - i / n * entropy(y[:i]) - (n - i) / n * entropy(y[i:])
        if gain > best:
            best, threshold = gain, x[i - 1]
    return threshold
