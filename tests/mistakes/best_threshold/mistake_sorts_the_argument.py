"""Right threshold, but `values.sort()` sorts the caller's column in place (the labels were reordered first).

Hint: changed the contents of its argument `values`
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821
import numpy as np


def best_threshold(values, labels):
    labels = labels[np.argsort(values, kind="stable")]
    values.sort(kind="stable")
    cuts = [i for i in range(2, len(values) - 1) if values[i - 1] < values[i]]
    remainders = [(i * entropy(labels[:i]) + (len(values) - i) * entropy(labels[i:])) / len(values) for i in cuts]
    return values[cuts[int(np.argmin(remainders))] - 1]
