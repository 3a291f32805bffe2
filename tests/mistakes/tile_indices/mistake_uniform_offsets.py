"""Tiles of uniformly shifted tilings (t/n in every dimension).

Hint: these are the tiles of uniform offsets
"""
import numpy as np


def tile_indices(x, n_tilings, tiles_per_dim):
    x = np.clip(np.asarray(x, dtype=float), 0, 1)
    k = tiles_per_dim + 1
    out = []
    for t in range(n_tilings):
        columns = np.floor(x * tiles_per_dim + t / n_tilings).astype(int)
        out.append(t * k ** len(x) + int(np.dot(columns, k ** np.arange(len(x)))))
    return np.array(out)
