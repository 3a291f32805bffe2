"""The offset is added to x before scaling, floor((x + offset) · tiles_per_dim): shifts of whole tiles.

Hint: the offsets are fractions of a *tile*
"""
# `asymmetric_offsets` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    side = tiles_per_dim + 1
    columns = np.floor((x + asymmetric_offsets(n_tilings, len(x))) * tiles_per_dim).astype(int)
    return np.arange(n_tilings) * side ** len(x) + columns @ side ** np.arange(len(x))
