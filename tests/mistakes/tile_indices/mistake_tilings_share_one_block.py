"""Forgets the block of each tiling: tiling t's index is not offset by t·k^d.

Hint: each tiling has its own block of features
"""
# `asymmetric_offsets` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    side = tiles_per_dim + 1
    columns = np.floor(x * tiles_per_dim + asymmetric_offsets(n_tilings, len(x))).astype(int)
    return columns @ side ** np.arange(len(x))
