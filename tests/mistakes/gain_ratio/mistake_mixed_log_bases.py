"""The gain in bits (log₂) divided by a split information in nats (ln).

Hint: the gain is in bits but the split information in nats
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def gain_ratio(values, labels):
    gain = entropy(labels) - sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
    _, counts = np.unique(values, return_counts=True)
    shares = counts / counts.sum()
    split_info = -np.sum(shares * np.log(shares))
    return gain / split_info if split_info > 0 else 0.0
