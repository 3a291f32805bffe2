"""Strides and blocks of tiles_per_dim instead of tiles_per_dim + 1: neighbouring rows of tiles collide.

Hint: a shifted tiling needs tiles_per_dim + 1 tiles per dimension
"""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    return (np.arange(n_tilings)[:, None] * (2 * np.arange(n_dims) + 1) % n_tilings) / n_tilings


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.clip(x, 0.0, 1.0)
    columns = (x * tiles_per_dim + asymmetric_offsets(n_tilings, len(x))).astype(int)
    n = tiles_per_dim
    return np.arange(n_tilings) * n ** len(x) + columns @ (n ** np.arange(len(x)))
