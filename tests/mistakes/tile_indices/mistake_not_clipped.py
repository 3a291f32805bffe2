"""No clipping: a state beyond [0, 1] gets tiles outside its tiling (negative columns, or beyond the last).

Hint: clip each x_i to [0, 1] first
"""
# `asymmetric_offsets` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.asarray(x, dtype=float)
    side = tiles_per_dim + 1
    columns = np.floor(x * tiles_per_dim + asymmetric_offsets(n_tilings, len(x))).astype(int)
    return np.arange(n_tilings) * side ** len(x) + columns @ side ** np.arange(len(x))
