"""Writes the scaled offsets into the caller's `features` list, then converts it: right numbers, changed input.

Hint: changed the contents of its argument `features`
"""
import numpy as np


def mario_state_vector(features):
    features[4] = (features[4] + 10) / 21
    features[5] = (features[5] + 10) / 21
    return np.array(features, dtype=float)
