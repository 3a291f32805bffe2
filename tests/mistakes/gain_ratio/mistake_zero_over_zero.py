"""gain / split info with no guard: a single-valued attribute gives 0/0 = NaN.

Hint: an attribute with one value does not split the cases
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def gain_ratio(values, labels):
    gain = entropy(labels) - sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.float64(gain) / np.float64(entropy(values))
