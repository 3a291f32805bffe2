"""Adds up the similarities of the samples of each action instead of taking the largest.

Hint: not the sum over them
"""
import numpy as np


def demo_potential_table(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    table = np.zeros((len(cells), n_actions))
    for s_d, a in zip(demo_cells, demo_actions):
        table[:, a] += np.exp(-np.sum((cells - s_d) ** 2, axis=1) / (2 * sigma))
    table[terminal] = 0.0
    return table
