"""The subtree's predicted errors as counts, but the replacing leaf's as a rate.

Hint: both numbers are predicted error *counts*
"""
# `pessimistic_error` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821


import numpy as np


def pruning_errors(leaf_class_counts, confidence_factor):
    counts = np.asarray(leaf_class_counts)
    subtree = sum(leaf.sum() * pessimistic_error(leaf.sum(), leaf.sum() - leaf.max(), confidence_factor)
                  for leaf in counts)
    n = counts.sum()
    return np.array([subtree, pessimistic_error(n, n - counts.sum(axis=0).max(), confidence_factor)])
