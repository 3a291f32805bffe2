"""The brute force with `np.linalg.norm` in the exponent: the distance, not its square.

Hint: the exponent holds the *squared* distance
"""
import numpy as np


def demo_potential(s, a, demo_states, demo_actions, sigma):
    values = [np.exp(-np.linalg.norm(s - d) / (2 * sigma)) for d, b in zip(demo_states, demo_actions) if b == a]
    return max(values) if values else 0.0
