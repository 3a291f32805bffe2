"""Off by one in the tiling: tilings numbered 1 … n, so that the first tiling is already shifted.

Hint: count the tilings from 0
"""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    t = np.arange(1, n_tilings + 1).reshape(-1, 1)
    i = np.arange(n_dims).reshape(1, -1)
    return (t * (2 * i + 1) % n_tilings) / n_tilings
