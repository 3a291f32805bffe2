"""Puts 'no enemy' at (0, 0) instead of sending (11, 11) through the same formula.

Hint: 'no enemy' (dx = dy = 11) goes through the same formula and lands at
"""
import numpy as np


def mario_state_vector(features):
    v = np.array(features, dtype=float)
    if v[4] == 11 and v[5] == 11:
        v[4:] = 0.0
    else:
        v[4:] = (v[4:] + 10) / 21
    return v
