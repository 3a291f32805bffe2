"""θᵀφ(s, ·) only: `initialise` and `prior` never used.

Hint: initialising by Q-value reuse adds Φᴰ(s, a) to θᵀφ(s, a)
"""
import numpy as np


def q_value_reuse(weights, tiles, prior, initialise):
    return np.sum(weights[:, tiles], axis=1)
