"""t·(2i + 1)/n without the modulo: offsets grow beyond one tile.

Hint: take the shift modulo one tile
"""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    return np.outer(np.arange(n_tilings), 2 * np.arange(n_dims) + 1) / n_tilings
