"""Picks the cut of largest gain ratio instead of largest gain.

Hint: C4.5 picks the threshold by *gain*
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
        ratio = gain / entropy(np.array([0] * i + [1] * (n - i)))
        if ratio > best:
            best, threshold = ratio, x[i - 1]
    return threshold
