"""Off by one in the dimension: the displacement 2i + 1 with i counted from 1 (3, 5, 7, ...).

Hint: count the dimensions from 0
"""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    result = np.empty((n_tilings, n_dims))
    for t in range(n_tilings):
        for i in range(1, n_dims + 1):
            result[t, i - 1] = (t * (2 * i + 1)) % n_tilings / n_tilings
    return result
