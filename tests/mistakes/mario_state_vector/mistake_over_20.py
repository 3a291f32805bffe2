"""(dx + 10)/20: the window seen as 20 cells wide.

Hint: divide dx + 10 (and dy + 10) by 21
"""
import numpy as np


def mario_state_vector(features):
    v = np.array(features, dtype=float)
    v[4:] = (v[4:] + 10) / 20
    return v
