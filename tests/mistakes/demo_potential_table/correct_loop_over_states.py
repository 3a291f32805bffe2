"""A double loop over states and samples with math.exp, keeping the best similarity per action."""
import math

import numpy as np


def demo_potential_table(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    table = np.zeros((len(cells), n_actions))
    for i, s in enumerate(cells):
        if terminal[i]:
            continue
        for s_d, a in zip(demo_cells, demo_actions):
            distance2 = sum((x - y) ** 2 for x, y in zip(s, s_d))
            table[i, a] = max(table[i, a], math.exp(-distance2 / (2 * sigma)))
    return table
