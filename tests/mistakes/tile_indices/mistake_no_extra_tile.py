"""Strides and blocks of tiles_per_dim instead of tiles_per_dim + 1: neighbouring rows of tiles collide.

Hint: a shifted tiling needs tiles_per_dim + 1 tiles per dimension
"""
# `asymmetric_offsets` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.clip(x, 0.0, 1.0)
    columns = (x * tiles_per_dim + asymmetric_offsets(n_tilings, len(x))).astype(int)
    n = tiles_per_dim
    return np.arange(n_tilings) * n ** len(x) + columns @ (n ** np.arange(len(x)))
