"""`np.asarray(features)` of integers: the scaled offsets are truncated when written back into it.

Hint: written into an *integer* array, (dx + 10)/21 is truncated
"""
import numpy as np


def mario_state_vector(features):
    vector = np.asarray(features)
    vector[4:] = (vector[4:] + 10) / 21
    return vector
