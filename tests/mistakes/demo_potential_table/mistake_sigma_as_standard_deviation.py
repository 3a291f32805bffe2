"""Reads σ as a standard deviation: exp(−d² / (2σ²)).

Hint: Σ = σI makes σ the variance
"""
import numpy as np


def demo_potential_table(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    table = np.zeros((len(cells), n_actions))
    for s_d, a in zip(demo_cells, demo_actions):
        g = np.exp(-np.sum((cells - s_d) ** 2, axis=1) / (2 * sigma**2))
        table[:, a] = np.maximum(table[:, a], g)
    table[terminal] = 0.0
    return table
