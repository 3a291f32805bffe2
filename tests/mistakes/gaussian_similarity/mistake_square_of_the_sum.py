"""`np.sum(s - s_d) ** 2`: the square of the summed differences, not the sum of the squared ones.

Hint: the squared distance is the sum of the squares
"""
import numpy as np


def gaussian_similarity(s, s_d, sigma):
    return float(np.exp(-np.sum(s - s_d) ** 2 / (2 * sigma)))
