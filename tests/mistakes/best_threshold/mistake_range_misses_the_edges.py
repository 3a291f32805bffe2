"""An off-by-one in the range of cuts: never tries a cut with exactly 2 cases on a side (3 on each at least).

Hint: the best cut here leaves exactly 2 cases on one side
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821
import numpy as np


def best_threshold(values, labels):
    pairs = sorted(zip(values.tolist(), labels.tolist()))
    x = np.array([v for v, _ in pairs])
    y = np.array([c for _, c in pairs])
    candidates = {}
    for left in range(3, len(x) - 2):
        if x[left] > x[left - 1]:
            candidates[x[left - 1]] = -(left * entropy(y[:left]) + (len(x) - left) * entropy(y[left:]))
    return max(candidates, key=candidates.get)
