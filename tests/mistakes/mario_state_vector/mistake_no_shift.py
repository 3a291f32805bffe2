"""dx/21 without the shift by 10, so that the offsets lie in [−0.48, 0.52].

Hint: shift the offsets by 10 before scaling
"""
import numpy as np


def mario_state_vector(features):
    return np.array([*features[:4], features[4] / 21, features[5] / 21], dtype=float)
