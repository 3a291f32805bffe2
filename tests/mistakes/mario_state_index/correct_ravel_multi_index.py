"""NumPy's ravel_multi_index over the shape (2, 2, 2, 2, 442) of booleans and position."""
import numpy as np


def mario_state_index(features):
    *booleans, dx, dy = (int(v) for v in features)
    position = 441 if dx == 11 and dy == 11 else (dy + 10) * 21 + (dx + 10)
    return int(np.ravel_multi_index((*booleans, position), (2, 2, 2, 2, 442)))
