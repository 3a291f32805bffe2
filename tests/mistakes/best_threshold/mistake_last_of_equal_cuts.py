"""Keeps a cut when its gain is >= the best so far, so of two equal cuts the last wins.

Hint: two cuts have exactly the same gain here, and C4.5 keeps the *first*
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def best_threshold(values, labels):
    order = np.argsort(values, kind="stable")
    x, y = values[order], labels[order]
    n, best, threshold = len(x), -np.inf, None
    for i in range(2, n - 1):
        if x[i - 1] == x[i]:
            continue
        gain = entropy(y) - i / n * entropy(y[:i]) - (n - i) / n * entropy(y[i:])
        if gain >= best:
            best, threshold = gain, x[i - 1]
    return threshold
