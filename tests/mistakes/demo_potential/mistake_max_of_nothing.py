"""`max` over a generator with no default: raises ValueError when no sample has action a.

Hint: there is nothing to take the max over and Φᴰ(s, a) = 0
"""
import numpy as np


def demo_potential(s, a, demo_states, demo_actions, sigma):
    return max(np.exp(-np.sum((s - d) ** 2) / (2 * sigma)) for d, b in zip(demo_states, demo_actions) if b == a)
