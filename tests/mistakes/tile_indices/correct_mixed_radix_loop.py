"""Builds each index digit by digit (Horner's scheme over the dimensions, the last first), with Python ints."""
import math


def tile_indices(x, n_tilings, tiles_per_dim):
    side = tiles_per_dim + 1
    d = len(x)
    indices = []
    for t in range(n_tilings):
        index = 0
        for i in reversed(range(d)):
            xi = min(max(float(x[i]), 0.0), 1.0)
            offset = (t * (2 * i + 1) % n_tilings) / n_tilings
            index = index * side + math.floor(xi * tiles_per_dim + offset)
        indices.append(t * side**d + index)
    return indices
