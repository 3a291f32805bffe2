"""Accumulates the active tiles' weights one tiling at a time, starting from the prior or from 0."""
import numpy as np


def q_value_reuse(weights, tiles, prior, initialise):
    q = np.array(prior, dtype=float) if initialise else np.zeros(len(prior))
    for tile in tiles:
        q += weights[:, tile]
    return q
