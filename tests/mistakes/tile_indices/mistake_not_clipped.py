"""No clipping: a state beyond [0, 1] gets tiles outside its tiling (negative columns, or beyond the last).

Hint: clip each x_i to [0, 1] first
"""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    return (np.arange(n_tilings)[:, None] * (2 * np.arange(n_dims) + 1) % n_tilings) / n_tilings


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.asarray(x, dtype=float)
    side = tiles_per_dim + 1
    columns = np.floor(x * tiles_per_dim + asymmetric_offsets(n_tilings, len(x))).astype(int)
    return np.arange(n_tilings) * side ** len(x) + columns @ side ** np.arange(len(x))
