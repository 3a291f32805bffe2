"""The nearest demonstrated sample of any action, the same value in every column.

Hint: Φᴰ(s, a) takes the max over the samples demonstrated *with action a* only
"""
import numpy as np


def demo_potential_table(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    d2 = ((cells[:, None, :] - demo_cells[None, :, :]) ** 2).sum(axis=2)
    best = np.exp(-d2.min(axis=1) / (2 * sigma))
    best[terminal] = 0.0
    return np.tile(best[:, None], (1, n_actions))
