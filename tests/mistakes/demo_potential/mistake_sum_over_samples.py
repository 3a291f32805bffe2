"""Adds up the similarities of the same-action samples instead of taking their max.

Hint: the max over the same-action samples, not their sum
"""
import numpy as np


def demo_potential(s, a, demo_states, demo_actions, sigma):
    total = 0.0
    for state, action in zip(demo_states, demo_actions):
        if action == a:
            total += np.exp(-np.sum((s - state) ** 2) / (2 * sigma))
    return total
