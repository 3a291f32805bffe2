"""Nested list comprehensions of Python integers, converted to an array at the end."""
import numpy as np


def asymmetric_offsets(n_tilings, n_dims):
    return np.array([[(t * (2 * i + 1) % n_tilings) / n_tilings for i in range(n_dims)] for t in range(n_tilings)])
