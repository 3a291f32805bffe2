"""Uniform offsets: every dimension of tiling t shifted by t/n.

Hint: these are uniform offsets
"""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    offsets = np.zeros((n_tilings, n_dims))
    for t in range(n_tilings):
        offsets[t, :] = t / n_tilings
    return offsets
