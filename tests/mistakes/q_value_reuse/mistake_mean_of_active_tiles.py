"""The mean of the active tiles' weights instead of their sum.

Hint: Q is the sum of the active tiles' weights, not their mean
"""
import numpy as np


def q_value_reuse(weights, tiles, prior, initialise):
    q = np.mean(weights[:, tiles], axis=1)
    return q + prior if initialise else q
