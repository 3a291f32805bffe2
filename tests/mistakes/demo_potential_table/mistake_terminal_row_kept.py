"""Φᴰ of every state by broadcasting, but the terminal states keep their potential.

Hint: the potential of a terminal state is 0
"""
import numpy as np


def demo_potential_table(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    d2 = ((cells[:, None, :] - demo_cells[None, :, :]) ** 2).sum(axis=2)
    g = np.exp(-d2 / (2 * sigma))
    table = np.zeros((len(cells), n_actions))
    for a in set(demo_actions.tolist()):
        table[:, a] = g[:, demo_actions == a].max(axis=1)
    return table
