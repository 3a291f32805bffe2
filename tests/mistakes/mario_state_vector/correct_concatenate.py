"""Concatenates the booleans with the scaled offsets instead of editing a copy."""
import numpy as np


def mario_state_vector(features):
    features = np.asarray(features, dtype=float)
    return np.concatenate([features[:4], (features[4:] + 10.0) / 21.0])
