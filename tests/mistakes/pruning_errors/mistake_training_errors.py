"""Counts the training errors (cases not of the majority class), no pessimistic estimate.

Hint: these are the training errors
"""
import numpy as np


def pruning_errors(leaf_class_counts, confidence_factor):
    counts = np.asarray(leaf_class_counts)
    subtree = np.sum(counts.sum(axis=1) - counts.max(axis=1))
    merged = counts.sum(axis=0)
    return np.array([subtree, merged.sum() - merged.max()], dtype=float)
