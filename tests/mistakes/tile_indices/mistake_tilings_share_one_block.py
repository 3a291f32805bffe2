"""Forgets the block of each tiling: tiling t's index is not offset by t·k^d.

Hint: each tiling has its own block of features
"""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    return (np.arange(n_tilings)[:, None] * (2 * np.arange(n_dims) + 1) % n_tilings) / n_tilings


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    side = tiles_per_dim + 1
    columns = np.floor(x * tiles_per_dim + asymmetric_offsets(n_tilings, len(x))).astype(int)
    return columns @ side ** np.arange(len(x))
