"""Adds up the leaves' rates U_CF(E, N) instead of their predicted error counts.

Hint: add up predicted error *counts*
"""
# `pessimistic_error` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821


import numpy as np


def pruning_errors(leaf_class_counts, confidence_factor):
    counts = np.asarray(leaf_class_counts)
    subtree = sum(pessimistic_error(leaf.sum(), leaf.sum() - leaf.max(), confidence_factor) for leaf in counts)
    merged = counts.sum(axis=0)
    return np.array([subtree, pessimistic_error(merged.sum(), merged.sum() - merged.max(), confidence_factor)])
