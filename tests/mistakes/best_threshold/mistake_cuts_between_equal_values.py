"""Tries a cut at every position of the sorted values, also between two equal values.

Hint: a cut lies between two neighbouring *different* values only
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def best_threshold(values, labels):
    order = np.argsort(values, kind="stable")
    x, y = values[order], labels[order]
    n = len(x)
    gains = [entropy(y) - (i * entropy(y[:i]) + (n - i) * entropy(y[i:])) / n for i in range(2, n - 1)]
    i = 2 + int(np.argmax(gains))
    return x[i - 1]
