"""Returns the gain, never divided by the split information.

Hint: this is the gain itself
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def gain_ratio(values, labels):
    remainder = sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
    return entropy(labels) - remainder
