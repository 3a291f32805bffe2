"""Divides the gain by info(T), the entropy of the classes, instead of the split information.

Hint: this divides by the class entropy info(T)
"""
# `entropy` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def gain_ratio(values, labels):
    info = entropy(labels)
    gain = info - sum(np.mean(values == v) * entropy(labels[values == v]) for v in np.unique(values))
    return gain / info if info > 0 else 0.0
