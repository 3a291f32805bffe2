"""The replacing leaf's E is the sum of the leaves' errors, not the cases outside the overall majority class.

Hint: the leaf that replaces the subtree predicts its majority class for all the cases
"""
# `pessimistic_error` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821


import numpy as np


def pruning_errors(leaf_class_counts, confidence_factor):
    counts = np.asarray(leaf_class_counts)
    sizes, errors = counts.sum(axis=1), counts.sum(axis=1) - counts.max(axis=1)
    subtree = sum(n * pessimistic_error(n, e, confidence_factor) for n, e in zip(sizes, errors))
    n, e = sizes.sum(), errors.sum()
    return np.array([subtree, n * pessimistic_error(n, e, confidence_factor)])
