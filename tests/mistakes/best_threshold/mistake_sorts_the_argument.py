"""Right threshold, but `values.sort()` sorts the caller's column in place (labels were reordered first).

Hint: changed the contents of its argument `values`
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def best_threshold(values, labels):
    labels = labels[np.argsort(values, kind="stable")]
    values.sort(kind="stable")
    n, best, threshold = len(values), -np.inf, None
    for i in range(2, n - 1):
        if values[i - 1] == values[i]:
            continue
        gain = entropy(labels) - i / n * entropy(labels[:i]) - (n - i) / n * entropy(labels[i:])
        if gain > best:
            best, threshold = gain, values[i - 1]
    return threshold
